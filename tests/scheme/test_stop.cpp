// The stop scheme and the jerk-aware lower bound: every segment is the slowest joint's time-optimal rest-to-rest
// motion, every joint at rest at every waypoint; on random tasks every scheme's cycle is at least the bound.
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "armtraj/error.hpp"
#include "armtraj/plan/bound.hpp"
#include "armtraj/plan/planner.hpp"
#include "armtraj/trajectory/scurve.hpp"
#include "support.hpp"
#include "trajectory_checks.hpp"

using namespace armtraj;

using test::random_paper_arm_task;

TEST(Stop, PaperTaskStopsAtEveryWaypointInTheSlowestJointsMinimalTime) {
  auto t = plan::paper_task();
  t.method = "stop";
  const auto out = plan::run_plan(t);
  const auto& r = out.results.front();
  EXPECT_EQ(r.optimizer, "stop");
  EXPECT_TRUE(r.within_limits);
  double total = 0, at = 0;
  for (std::size_t k = 0; k + 1 < t.waypoints.size(); ++k) {
    double slowest = 0;
    for (std::size_t j = 0; j < 6; ++j)
      slowest = std::max(slowest, trajectory::rest_to_rest_time(t.waypoints[k + 1][j] - t.waypoints[k][j], 1.5, 2, 20));
    EXPECT_DOUBLE_EQ(r.joints[0].segment_times[k], slowest);
    total += slowest;
    at += slowest;
    const auto s = r.trajectory.at(at);
    for (std::size_t j = 0; j < 6; ++j) {
      EXPECT_NEAR(s.q[j], t.waypoints[k + 1][j], 1e-9);
      EXPECT_NEAR(s.qd[j], 0, 1e-9);
      EXPECT_NEAR(s.qdd[j], 0, 1e-9);
    }
  }
  EXPECT_NEAR(r.total_time, total, 1e-12);
  EXPECT_NEAR(r.total_time, 4.697, 5e-4) << "the published figure of a jerk-limited generator stopping at each one";
  EXPECT_NEAR(out.jerk_bound.joint[0], 2.83, 1e-12);  // joint 1 alone, A to D at rest
  // shared arrivals: reaching B takes joint 6 (1.05 rad from rest) 0.1 + 0.65 + 0.1 + (1.05 − 0.6375)/1.5 s, and the
  // rest from B takes joint 1 (2.19 rad to rest) 0.85 + (2.19 − 0.6375)/1.5 s
  const double shared = 0.85 + 0.4125 / 1.5 + 0.85 + 1.5525 / 1.5;
  // stop never winds up, so the segment floors apply too: joint 6 from rest at A to rest at B (1.05 rad, bang-bang
  // triangle 2√(D/a)), joint 1 from B to C at its velocity limit, joint 4 from rest at C to rest at D; A and D are at
  // rest with zero acceleration, so those two segments add the jerk lag a/(2J) = 0.05 s over D − a³/(24J²)
  const double lag = 2.0 / 40, shift = 8.0 / (24 * 400);
  const double floors = lag + 2 * std::sqrt((1.05 - shift) / 2) + 1.40 / 1.5 + lag + 2 * std::sqrt((0.61 - shift) / 2);
  EXPECT_NEAR(out.jerk_bound.cycle, std::max(shared, floors), 1e-9);
  EXPECT_GT(out.jerk_bound.cycle, shared + 0.4) << "stop never winds up: the floors raise the bound";
  EXPECT_GE(r.total_time, out.jerk_bound.cycle);
}

TEST(JerkAwareBound, NoSchemeBeatsItOnRandomTasks) {
  std::mt19937_64 g(9);
  int planned = 0;
  for (int c = 0; c < test::cases(40); ++c) {
    auto t = random_paper_arm_task(g, 2 + static_cast<std::size_t>(c % 4));
    t.optimizers = {"gkso"};
    t.settings.iterations = 20;
    t.settings.population = 20;  // the bound is compared with every cycle, certified or not
    for (const std::string m : {"stop", "bspline", "spline353", "topp"}) {
      t.method = m;
      try {
        const auto out = plan::run_plan(t);
        ++planned;
        for (const auto& r : out.results) {
          ASSERT_TRUE(r.within_limits);
          ASSERT_GE(r.total_time, out.jerk_bound.cycle * (1 - 1e-12)) << m << " case " << c;
          ASSERT_GE(out.jerk_bound.cycle, out.bound.cycle * (1 - 1e-15));
        }
      } catch (const InputError&) {  // no durations in the box: nothing to compare
      }
    }
  }
  EXPECT_GT(planned, test::cases(40)) << "most draws must plan, or the bound is not compared with anything";
}

// The smooth method returns the stop trajectory whenever stopping at every waypoint is faster, so its cycle is never
// above the stop baseline's by construction; what can fail is the soundness of what it returns: dense samples
// within the limits, C2, every waypoint at its time (independent of the exact check), and a cycle no shorter than
// the jerk-aware bound.
TEST(Smooth, NeverSlowerThanStopAndSoundByDenseSampling) {
  std::mt19937_64 g(21);
  int fallbacks = 0;
  for (int c = 0; c < std::max(2, test::cases(8)); ++c) {
    auto t = random_paper_arm_task(g, 3 + static_cast<std::size_t>(c % 4));
    t.method = "stop";
    const auto stop = plan::run_plan(t);
    t.method = "smooth";
    const auto smooth = plan::run_plan(t);
    const auto& r = smooth.results.front();
    ASSERT_TRUE(r.within_limits) << "case " << c;
    test::expect_samples_within(r.trajectory, smooth.limits);
    test::expect_c2_and_waypoints(r.trajectory, t.waypoints, r.joints.front().segment_times);
    EXPECT_LE(r.total_time, stop.results.front().total_time * (1 + 1e-9)) << "case " << c;
    EXPECT_GE(r.total_time, smooth.jerk_bound.cycle * (1 - 1e-12)) << "case " << c;
    fallbacks += r.total_time == stop.results.front().total_time;
  }
  RecordProperty("stop_chosen", fallbacks);
}

// rest_to_reach_time against a second algorithm: the fastest-accelerating motion integrated step by step
// (q̈ = min(A, J t, √(2J(V − q̇))), Euler, 1 µs), and against its closed form past the acceleration phase.
TEST(JerkAwareBound, RestToReachTimeMatchesTheGreedyMotionIntegrated) {
  std::mt19937_64 g(4);
  std::uniform_real_distribution<double> u(0, 1);
  for (int c = 0; c < test::cases(40); ++c) {
    trajectory::JointLimits L;
    L.max_velocity = 0.3 + 2 * u(g);
    L.max_acceleration = 0.3 + 3 * u(g);
    L.max_jerk = c % 5 == 0 ? INFINITY : 2 + 40 * u(g);
    const double D = 0.01 + 3 * u(g);
    const double dt = 1e-6, V = L.max_velocity, A = L.max_acceleration, J = L.max_jerk;
    double t = 0, x = 0, v = 0;
    while (x < D) {
      const double a = std::min({A, J * t, std::sqrt(std::max(0.0, 2 * J * (V - v)))});
      x += v * dt + a * dt * dt / 2;
      v = std::min(V, v + a * dt);
      t += dt;
    }
    const double bound = plan::rest_to_reach_time(D, L);
    EXPECT_NEAR(bound, t, 2e-5) << "case " << c;
    const double ta = V / A + (std::isfinite(J) ? A / J : 0.0);  // rest-to-rest acceleration time, A reached
    if (V >= A * A / J && D >= V * ta / 2) {
      EXPECT_NEAR(bound, D / V + ta / 2, 1e-12) << "case " << c;
    }
    EXPECT_LE(bound, trajectory::rest_to_rest_time(D, V, A, J));
  }
}
