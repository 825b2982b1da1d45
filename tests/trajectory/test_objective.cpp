// The time objective: exact check agrees with dense sampling; +∞ / penalty behaviour.
#include <algorithm>
#include <cmath>
#include <random>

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

// Problem-structure note 2 against the trajectory itself: at the bound the end cubic, sampled densely, touches its
// velocity or acceleration limit, and 0.1 % faster it breaks one — on random waypoints, limits and other durations.
TEST(TimeObjective, LowerBoundsAreTight) {
  std::mt19937_64 g(67);
  std::uniform_real_distribution<double> u(0, 1);
  for (int c = 0; c < armtraj::test::cases(200); ++c) {
    const std::size_t n = 4 + static_cast<std::size_t>(c % 3);
    std::vector<double> q(n);
    for (auto& x : q) x = 4 * u(g) - 2;
    JointLimits lim;
    lim.max_velocity = 0.2 + 3 * u(g);
    lim.max_acceleration = 0.2 + 6 * u(g);
    const TimeObjective obj({q}, {lim});
    const auto lb = obj.duration_lower_bounds();
    for (const std::size_t k : {std::size_t{0}, n - 2}) {
      std::vector<double> t(n - 1);
      for (auto& x : t) x = 0.5 + 4 * u(g);
      const auto peak = [&](double Tk) {  // max(|v|/V, |a|/A) of segment k by 4001 samples
        t[k] = Tk;
        const Segment s = multipoint_segment(q.data(), t.data(), n, k);
        double r = 0;
        for (int i = 0; i <= 4000; ++i) {
          const double x = s.duration * i / 4000.0;
          r = std::max(
              {r, std::abs(s.velocity(x)) / lim.max_velocity, std::abs(s.acceleration(x)) / lim.max_acceleration});
        }
        return r;
      };
      const double at = peak(lb[k]), faster = peak(lb[k] * (1 - 1e-3));
      EXPECT_NEAR(at, 1.0, 1e-6) << "case " << c << " segment " << k << ": touches a limit at the bound";
      EXPECT_GT(faster, 1.0 + 1e-4) << "case " << c << " segment " << k << ": breaks one below it";
    }
  }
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
