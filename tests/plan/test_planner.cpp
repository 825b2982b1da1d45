// The planner: physical bound, synchronized and per-joint plans against their certificates (the smooth method's
// guarantees are in tests/scheme/test_smooth.cpp).
#include <atomic>
#include <random>
#include <thread>

#include <gtest/gtest.h>

#include "armtraj/io/error.hpp"
#include "armtraj/plan/bound.hpp"
#include "armtraj/plan/planner.hpp"
#include "support.hpp"
#include "trajectory_checks.hpp"

using namespace armtraj;

TEST(Bound, RestToRestTimeIsBangBang) {
  EXPECT_DOUBLE_EQ(plan::rest_to_rest_time(1.0, 1.5, 2.0), 2 * std::sqrt(0.5));     // triangular: D < v²/a
  EXPECT_DOUBLE_EQ(plan::rest_to_rest_time(3.0, 1.5, 2.0), 3.0 / 1.5 + 1.5 / 2.0);  // trapezoidal
  EXPECT_DOUBLE_EQ(plan::rest_to_rest_time(-3.0, 1.5, 2.0), plan::rest_to_rest_time(3.0, 1.5, 2.0));
}

TEST(Bound, PaperTaskJoint6StopsOnlyWhereItReverses) {
  const auto b = plan::physical_lower_bound(plan::paper_task());
  // joint 6: 0.70 → −0.35 (reverses) → 0.17 → 0.52: runs of 1.05 and 0.87 rad, both triangular.
  EXPECT_NEAR(b.joint[5], 2 * std::sqrt(1.05 / 2) + 2 * std::sqrt(0.87 / 2), 1e-12);
  EXPECT_NEAR(b.cycle, b.joint[5], 1e-12);
  EXPECT_NEAR(b.cycle, 2.77, 5e-3);
}

TEST(Planner, SynchronizedPlansAreWithinTheirCertificates) {
  const auto out = plan::run_plan(plan::paper_task());
  ASSERT_EQ(out.certificates.size(), 1u);
  for (const auto& r : out.results) {
    EXPECT_TRUE(r.within_limits);
    EXPECT_GE(r.total_time, out.certificates[0].lower - 1e-12);
    EXPECT_NEAR(r.gap, r.total_time - out.certificates[0].lower, 1e-12)
        << "the gap is measured to the certified lower end";
    EXPECT_GE(r.gap, 0.0);
    EXPECT_LE(r.optimum_upper, out.certificates[0].upper);
    EXPECT_LE(r.optimum_upper - r.optimum_lower, out.task.certify_tolerance);
    test::expect_samples_within(r.trajectory, out.task.limits);
    test::expect_c2_and_waypoints(r.trajectory, out.task.waypoints, r.joints[0].segment_times);
    EXPECT_GE(r.total_time, r.lower_bound);
  }
  EXPECT_FALSE(out.baseline.within_limits) << "3, 8, 3 s: joint 2's quintic overshoots its range";
}

TEST(Planner, PerJointPlansHoldAndMatchTheirCertificates) {
  auto t = plan::paper_task();
  t.mode = plan::Mode::PerJoint;
  t.optimizers = {"gkso"};
  const auto out = plan::run_plan(t);
  ASSERT_EQ(out.certificates.size(), 6u);
  const auto& r = out.results.front();
  double slowest = 0;
  for (std::size_t j = 0; j < 6; ++j) {
    EXPECT_GE(r.joints[j].total_time, out.certificates[j].lower - 1e-12);
    slowest = std::max(slowest, r.joints[j].total_time);
  }
  EXPECT_DOUBLE_EQ(r.total_time, slowest);
  test::expect_samples_within(r.trajectory, t.limits);
}

TEST(Planner, InfeasibleLimitsAreAnInputError) {
  auto t = plan::paper_task();
  t.max_duration = 0.3;
  EXPECT_THROW((void)plan::run_plan(t), io::InputError);
}

TEST(Planner, CertificatesOfLongTasksDoNotDependOnMachineLoad) {
  // Six waypoints: the general certificate stops at its box budget, never at a time limit, so a run on a loaded
  // machine reports the same interval as a run on an idle one.
  auto t = plan::paper_task();
  t.waypoints.push_back({1.0, -0.2, -0.8, 0.1, 0.45, 0.3});
  t.waypoints.push_back({0.4, 0.37, -0.05, 0.26, 0.12, 0.02});
  t.baseline_durations.clear();
  t.optimizers = {"gkso"};
  t.settings.iterations = 10;
  const auto quiet = plan::run_plan(t);
  std::atomic<bool> stop{false};
  std::vector<std::thread> load;
  for (int i = 0; i < 3; ++i)
    load.emplace_back([&] {
      volatile double x = 1;
      while (!stop) x = x * 1.0000001 + 1e-9;
    });
  const auto busy = plan::run_plan(t);
  stop = true;
  for (auto& th : load) th.join();
  ASSERT_EQ(quiet.certificates.size(), 1u);
  EXPECT_EQ(quiet.certificates[0].status, optim::Certificate::Status::Budget);
  EXPECT_EQ(quiet.certificates[0].boxes, busy.certificates[0].boxes);
  EXPECT_EQ(quiet.certificates[0].lower, busy.certificates[0].lower);
  EXPECT_EQ(quiet.results[0].optimum_lower, busy.results[0].optimum_lower);
  EXPECT_EQ(quiet.results[0].total_time, busy.results[0].total_time);
}

// Wind-up (motion against a monotone run of the waypoints) against dense sampling of every scheme's trajectory on
// the paper task, and against hand values: the 3, 8, 3 s baseline's joint 2 goes from B (−1.05 rad) down to its
// overshoot minimum inside the increasing run B→C→D; the stop trajectory never moves backwards.
TEST(Planner, WindUpIsExactAgainstDenseSampling) {
  for (const std::string m : {"spline353", "bspline", "smooth", "stop"}) {
    auto t = plan::paper_task();
    t.method = m;
    t.optimizers = {"gkso"};
    t.settings.iterations = 15;
    t.certify = false;
    const auto out = plan::run_plan(t);
    std::vector<const plan::MethodResult*> all = {&out.results.front()};
    if (m == "spline353") all.push_back(&out.baseline);
    for (const auto* r : all)
      for (std::size_t j = 0; j < t.joints(); ++j) {
        const auto W = plan::joint_path(t, j);
        const auto& times = r->joints[j].segment_times;
        // the runs: [start time, end time, direction], split where the waypoints reverse
        std::vector<std::array<double, 3>> runs;
        double tk = 0;
        for (std::size_t k = 0; k + 1 < W.size(); ++k) {
          const double dir = W[k + 1] > W[k] ? 1 : (W[k + 1] < W[k] ? -1 : 0);
          if (dir != 0 && (runs.empty() || runs.back()[2] != dir)) runs.push_back({tk, tk, dir});
          tk += times[k];
          if (!runs.empty()) runs.back()[1] = tk;
        }
        double sampled = 0;
        for (const auto& [ta, tb, dir] : runs) {
          double best = -1e300, q, qd, qdd;
          for (double s = ta;; s = std::min(tb, s + 1e-4)) {
            r->trajectory.joint(j).at(s, q, qd, qdd);
            best = std::max(best, dir * q);
            sampled = std::max(sampled, best - dir * q);
            if (s >= tb) break;
          }
        }
        EXPECT_GE(r->joints[j].wind_up, sampled - 1e-12) << m << " " << r->optimizer << " joint " << j + 1;
        EXPECT_LE(r->joints[j].wind_up, sampled + 1e-5) << m << " " << r->optimizer << " joint " << j + 1;
        if (m == "stop") {
          EXPECT_LE(r->joints[j].wind_up, 1e-12) << "joint " << j + 1;
        }
      }
    if (m == "spline353") {
      EXPECT_NEAR(out.baseline.joints[1].wind_up, -1.05 - out.baseline.joints[1].peaks.q_min, 1e-12);
    }
  }
}
