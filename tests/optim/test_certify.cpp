// The certificate against independent oracles: a closed form (2 waypoints), dense grids, and
// every metaheuristic result (none may beat the certified lower bound).
#include <gtest/gtest.h>

#include "armtraj/optim/certify.hpp"
#include "armtraj/optim/gkso.hpp"
#include "optim/certify_detail.hpp"
#include "support.hpp"

using namespace armtraj;

namespace {
/// One joint through N random waypoints in ±2 rad, range ±range, |q̇| and |q̈| limits drawn from [lo, hi).
trajectory::TimeObjective random_joint(std::mt19937_64& g, std::size_t N, double range, double lo, double hi) {
  std::uniform_real_distribution<double> u(-2, 2), L(lo, hi);
  std::vector<double> q(N);
  for (auto& x : q) x = u(g);
  trajectory::JointLimits lim;
  lim.lower = -range;
  lim.upper = range;
  lim.max_velocity = L(g);
  lim.max_acceleration = L(g);
  return trajectory::TimeObjective({q}, {lim});
}
}  // namespace

TEST(Certify, TwoWaypointsMatchesTheClosedForm) {
  // Rest-to-rest quintic: max|q̇| = 15|Δ|/(8T), max|q̈| = (10/√3)|Δ|/T².
  std::mt19937_64 g(40);
  std::uniform_real_distribution<double> u(-2, 2), L(0.3, 3);
  for (int n = 0; n < armtraj::test::cases(50); ++n) {
    const double a = u(g), b = u(g);
    trajectory::JointLimits lim;
    lim.max_velocity = L(g);
    lim.max_acceleration = L(g);
    trajectory::TimeObjective obj({{a, b}}, {lim});
    const double expect = std::max(15 * std::abs(b - a) / (8 * lim.max_velocity),
                                   std::sqrt(10 / std::sqrt(3.0) * std::abs(b - a) / lim.max_acceleration));
    const auto c = optim::certify_optimum(obj, {0.01}, {20});
    ASSERT_TRUE(c.certified());
    EXPECT_LE(c.lower, expect + 1e-9);
    EXPECT_GE(c.upper, expect - 1e-9);
    EXPECT_LE(c.gap(), 1e-6 + 1e-12);
  }
}

TEST(Certify, NoGridPointBeatsTheLowerBound) {
  // Random 3-5-3 problems. Whatever the status, `lower` must be a valid bound: no feasible grid point
  // lies below it, and a returned x is feasible with total `upper`. Most must certify outright.
  std::mt19937_64 g(41);
  int certified = 0, problems = 0;
  for (int n = 0; n < armtraj::test::cases(20); ++n) {
    const auto obj = random_joint(g, 4, 2.5, 0.5, 3);
    auto lo = obj.duration_lower_bounds();
    for (auto& x : lo) x = std::max(x, 0.05);
    const std::vector<double> hi = {lo[0] + 8, 8.0, lo[2] + 8};
    optim::CertifyOptions opt;
    opt.max_boxes = 200000;
    const auto c = optim::certify_optimum(obj, lo, hi, opt);
    ++problems;
    certified += c.certified();
    if (c.certified()) {
      ASSERT_LE(c.gap(), 1e-6 + 1e-12);
    }
    if (!c.x.empty()) {
      ASSERT_TRUE(obj.feasible(c.x.data()));
      ASSERT_NEAR(c.x[0] + c.x[1] + c.x[2], c.upper, 1e-12);
    }
    const int G = ARMTRAJ_SANITIZED ? 12 : 40;
    for (int i = 0; i < G; ++i)
      for (int j = 0; j < G; ++j)
        for (int k = 0; k < G; ++k) {
          const double t[3] = {lo[0] + (hi[0] - lo[0]) * i / (G - 1), lo[1] + (hi[1] - lo[1]) * j / (G - 1),
                               lo[2] + (hi[2] - lo[2]) * k / (G - 1)};
          if (obj.feasible(t)) {
            ASSERT_GE(t[0] + t[1] + t[2], c.lower - 1e-12);
          }
        }
  }
  EXPECT_GE(certified, problems * 3 / 4);
}

TEST(Certify, MetaheuristicsNeverBeatTheBoundOnThePaperTask) {
  const auto W = armtraj::test::paper_waypoints();
  const auto L = armtraj::test::paper_limits();
  for (int j = 0; j < 6; ++j) {
    trajectory::TimeObjective obj({W[j]}, {L[j]});
    const auto box = optim::default_duration_box(obj);
    const auto c = optim::certify_optimum(obj, box.lower, box.upper);
    ASSERT_TRUE(c.certified());
    optim::TimeProblem p(obj, box.lower, box.upper);
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      optim::Settings s;
      s.seed = seed;
      s.iterations = 200;
      const auto r = optim::Gkso(s).run(p);
      ASSERT_GE(r.best_f, c.lower - 1e-12);
    }
  }
}

TEST(Certify, InfeasibleBoxIsReported) {
  trajectory::JointLimits lim;
  lim.max_velocity = 1;
  lim.max_acceleration = 1;
  trajectory::TimeObjective obj({{0, 1, 2, 3}}, {lim});
  const auto c = optim::certify_optimum(obj, {0.1, 0.1, 0.1}, {0.5, 0.5, 0.5});
  EXPECT_EQ(c.status, optim::Certificate::Status::Infeasible);
  EXPECT_TRUE(c.x.empty());
}

TEST(Certify, TenWaypointsAreUnsupported) {
  trajectory::JointLimits lim;
  trajectory::TimeObjective obj({{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}}, {lim});
  EXPECT_EQ(optim::certify_optimum(obj, std::vector<double>(9, 1), std::vector<double>(9, 2)).status,
            optim::Certificate::Status::Unsupported);
}

TEST(Certify, GeneralCertifierEqualsTheMonomialOneOnFourWaypoints) {
  // Two independent bounding schemes (monomials vs interval gradients) must certify the same optimum.
  std::mt19937_64 g(43);
  std::uniform_real_distribution<double> u(-2, 2), L(0.5, 3);
  int compared = 0;
  for (int n = 0; n < armtraj::test::cases(20); ++n) {
    trajectory::JointLimits lim;
    lim.lower = -2.5;
    lim.upper = 2.5;
    lim.max_velocity = L(g);
    lim.max_acceleration = L(g);
    trajectory::TimeObjective obj({{u(g), u(g), u(g), u(g)}}, {lim});
    const auto box = optim::default_duration_box(obj, 0.05, 10);
    optim::CertifyOptions o;
    o.max_boxes = 300000;
    const auto a = optim::certify_optimum(obj, box.lower, box.upper, o);
    const auto b = optim::detail::certify_general(obj, box.lower, box.upper, o, {});
    if (!a.certified() || !b.certified()) continue;
    ++compared;
    EXPECT_NEAR(a.upper, b.upper, 2e-6);
    EXPECT_LE(b.lower, a.upper + 1e-12);
    EXPECT_LE(a.lower, b.upper + 1e-12);
  }
  EXPECT_GE(compared, armtraj::test::cases(20) / 2);
}

TEST(Certify, FiveAndSixWaypointBoundsAreValid) {
  std::mt19937_64 g(44);
  int closed = 0, problems = 0;
  for (int n = 0; n < (ARMTRAJ_SANITIZED ? 3 : 8); ++n) {
    const std::size_t N = 5 + static_cast<std::size_t>(n % 2);
    const auto obj = random_joint(g, N, 3, 0.8, 3);
    const auto box = optim::default_duration_box(obj, 0.05, 8);
    optim::CertifyOptions o;
    o.tolerance = 1e-4;
    o.max_boxes = ARMTRAJ_SANITIZED ? 20000 : 80000;  // a box budget: the same outcome on any machine load
    const auto c = optim::certify_optimum(obj, box.lower, box.upper, o);
    ++problems;
    // a closed search is a complete proof: certified optimum, or no feasible durations at all
    closed += c.certified() || c.status == optim::Certificate::Status::Infeasible;
    if (!c.x.empty()) {
      ASSERT_TRUE(obj.feasible(c.x.data()));
    }
    if (c.certified()) {
      ASSERT_LE(c.gap(), 1e-4 + 1e-12);
    }
    // no feasible point of a random sample of the box lies below the bound
    std::uniform_real_distribution<double> unit(0, 1);
    for (int s = 0; s < (ARMTRAJ_SANITIZED ? 2000 : 20000); ++s) {
      std::vector<double> t(N - 1);
      for (std::size_t k = 0; k + 1 < N; ++k) t[k] = box.lower[k] + unit(g) * (box.upper[k] - box.lower[k]);
      if (obj.feasible(t.data())) {
        double sum = 0;
        for (double x : t) sum += x;
        ASSERT_GE(sum, c.lower - 1e-12);
      }
    }
    optim::Settings st;
    st.iterations = 100;
    const auto r = optim::Gkso(st).run(optim::TimeProblem(obj, box.lower, box.upper));
    if (std::isfinite(r.best_f)) {
      ASSERT_GE(r.best_f, c.lower - 1e-12);
    }
  }
  EXPECT_GE(closed, 1) << "of " << problems;
}
