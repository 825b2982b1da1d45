// The stop scheme and the jerk-aware lower bound: every segment is the slowest joint's time-optimal rest-to-rest
// motion, every joint at rest at every waypoint; on random tasks every scheme's cycle is at least the bound.
#include <random>

#include <gtest/gtest.h>

#include "armtraj/error.hpp"
#include "armtraj/plan/bound.hpp"
#include "armtraj/plan/planner.hpp"
#include "armtraj/trajectory/scurve.hpp"
#include "support.hpp"

using namespace armtraj;

namespace {
/// The paper arm with n random waypoints (10–90 % of each range) and random limits, drawn as in the 40-task study
/// (docs/method.md §9): velocity 0.5–2 rad/s, acceleration 0.5–3 rad/s², jerk 5–40 rad/s³.
plan::Task random_paper_arm_task(std::mt19937_64& g, std::size_t n) {
  std::uniform_real_distribution<double> u(0, 1);
  auto t = plan::paper_task();
  t.baseline_durations.clear();
  t.certify = false;
  t.max_duration = 30;
  t.waypoints.clear();
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<double> w;
    for (const auto& j : t.robot.joints) w.push_back(j.lower + (0.1 + 0.8 * u(g)) * (j.upper - j.lower));
    t.waypoints.push_back(w);
  }
  for (auto& l : t.limits) {
    l.max_velocity = 0.5 + 1.5 * u(g);
    l.max_acceleration = 0.5 + 2.5 * u(g);
  }
  t.smooth_jerk = 5 + 35 * u(g);
  return t;
}
}  // namespace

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
  EXPECT_NEAR(out.jerk_bound.cycle, 2.83, 1e-12);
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
    for (const std::string m : {"stop", "bspline", "spline353"}) {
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

// The smooth method returns the stop trajectory whenever stopping at every waypoint is faster, so it is never slower
// than the stop baseline (on tasks drawn as in docs/method.md §9's study it often was before).
TEST(Smooth, NeverSlowerThanStoppingAtEveryWaypoint) {
  std::mt19937_64 g(21);
  int fallbacks = 0;
  for (int c = 0; c < std::max(2, test::cases(8)); ++c) {
    auto t = random_paper_arm_task(g, 3 + static_cast<std::size_t>(c % 4));
    t.method = "stop";
    const auto stop = plan::run_plan(t);
    t.method = "smooth";
    const auto smooth = plan::run_plan(t);
    ASSERT_TRUE(smooth.results.front().within_limits) << "case " << c;
    EXPECT_LE(smooth.results.front().total_time, stop.results.front().total_time * (1 + 1e-9)) << "case " << c;
    fallbacks += smooth.results.front().total_time == stop.results.front().total_time;
  }
  RecordProperty("stop_chosen", fallbacks);
}
