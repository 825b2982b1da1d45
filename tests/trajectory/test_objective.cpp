// The time objective: exact check agrees with dense sampling; +∞ / penalty behaviour.
#include <gtest/gtest.h>

#include "armtraj/trajectory/multipoint.hpp"
#include "armtraj/trajectory/objective.hpp"
#include "support.hpp"

using namespace armtraj::trajectory;

namespace {
/// Independent oracle: dense sampling of every segment (with a margin that sampling can resolve).
int sampled_verdict(const TimeObjective& obj, const double* t, double margin) {
  bool surely_bad = false, surely_ok = true;
  for (std::size_t j = 0; j < obj.joints(); ++j) {
    const auto& L = obj.limits()[j];
    for (std::size_t k = 0; k < obj.dimension(); ++k) {
      const auto s = multipoint_segment(obj.joint_waypoints(j), t, obj.waypoints(), k);
      for (int i = 0; i <= 4000; ++i) {
        const double x = s.duration * i / 4000;
        const double rv = std::abs(s.velocity(x)) / L.max_velocity,
                     ra = std::abs(s.acceleration(x)) / L.max_acceleration;
        const double q = s.position(x);
        if (rv > 1 + margin || ra > 1 + margin || q > L.upper + margin || q < L.lower - margin) surely_bad = true;
        if (rv > 1 - margin || ra > 1 - margin || q > L.upper - margin || q < L.lower + margin) surely_ok = false;
      }
    }
  }
  return surely_bad ? 0 : (surely_ok ? 1 : -1);  // -1: too close to call by sampling
}
}  // namespace

TEST(TimeObjective, ExactCheckAgreesWithDenseSamplingOnThePaperTask) {
  const auto W = armtraj::test::paper_waypoints();
  const auto L = armtraj::test::paper_limits();
  std::mt19937_64 g(30);
  std::uniform_real_distribution<double> T(0.3, 6);
  int decided = 0, feasible = 0;
  for (int j = 0; j < 6; ++j) {
    TimeObjective obj({W[j]}, {L[j]});
    for (int n = 0; n < armtraj::test::cases(2000); ++n) {
      double t[3] = {T(g), T(g), T(g)};
      const int v = sampled_verdict(obj, t, 1e-3);
      if (v < 0) continue;
      ++decided;
      const bool f = obj.feasible(t);
      feasible += f;
      ASSERT_EQ(f, v == 1) << "joint " << j + 1 << " t = " << t[0] << ", " << t[1] << ", " << t[2];
      ASSERT_EQ(obj(t), f ? t[0] + t[1] + t[2] : std::numeric_limits<double>::infinity());
    }
  }
  EXPECT_GT(feasible, 100);
  EXPECT_LT(feasible, decided - 100);
}

TEST(TimeObjective, PenaltyModeIsFiniteAndAboveTheTotal) {
  const auto W = armtraj::test::paper_waypoints();
  const auto L = armtraj::test::paper_limits();
  TimeObjective pen({W[0]}, {L[0]}, Infeasible::Penalty, 100.0), inf({W[0]}, {L[0]});
  const double bad[3] = {0.3, 0.3, 0.3}, good[3] = {4, 4, 4};
  EXPECT_TRUE(std::isinf(inf(bad)));
  EXPECT_TRUE(std::isfinite(pen(bad)));
  EXPECT_GT(pen(bad), 0.9);
  EXPECT_EQ(pen(good), 12.0);
  EXPECT_EQ(inf(good), 12.0);
}

TEST(TimeObjective, LowerBoundsAreTight) {
  // Problem-structure note 2: t1 ≥ max(3|Δ1|/v, √(6|Δ1|/a)); at that bound the end cubic touches a limit.
  JointLimits lim;
  lim.max_velocity = 1.5;
  lim.max_acceleration = 2;
  TimeObjective obj({{0, 1, 1.5, 0.5}}, {lim});
  const auto lb = obj.duration_lower_bounds();
  EXPECT_DOUBLE_EQ(lb[0], std::max(3 * 1 / 1.5, std::sqrt(6 * 1 / 2.0)));
  EXPECT_DOUBLE_EQ(lb[2], std::max(3 * 1 / 1.5, std::sqrt(6 * 1 / 2.0)));
  EXPECT_EQ(lb[1], 0.0);
}

TEST(TimeObjective, RejectsBadInput) {
  JointLimits lim;
  EXPECT_THROW(TimeObjective({{0, std::nan(""), 1, 2}}, {lim}), std::invalid_argument);
  EXPECT_THROW(TimeObjective({{0}}, {lim}), std::invalid_argument);
  JointLimits neg;
  neg.max_acceleration = -2;
  EXPECT_THROW(TimeObjective({{0, 1, 2, 3}}, {neg}), std::invalid_argument);
  TimeObjective ok({{0, 1, 2, 3}}, {lim});
  const double zero[3] = {1, 0, 1}, nan[3] = {1, std::nan(""), 1};
  EXPECT_TRUE(std::isinf(ok(zero)));
  EXPECT_TRUE(std::isinf(ok(nan)));
}
