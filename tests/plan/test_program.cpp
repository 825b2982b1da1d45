// Motion programs (plan/program.hpp): fly-by zones on the paper task beat TOTG and the fastest exact pass while
// jerk-limited; on random tasks every zone is kept (checked by dense sampling in the test, independent of the
// certificate) with no limit violated; stops and dwells are exact rests; bad programs are input errors naming the
// waypoint and key.
#include <gtest/gtest.h>

#include <random>

#include "armtraj/error.hpp"
#include "armtraj/io/task_file.hpp"
#include "armtraj/plan/planner.hpp"

namespace armtraj::plan {
namespace {

const std::string kExamples = std::string(ARMTRAJ_SOURCE_DIR) + "/examples/";

/// Closest approach of the joints to waypoint w over the whole trajectory, every dt [s] (the test's own oracle).
double closest(const trajectory::Trajectory& traj, const std::vector<double>& w, double dt) {
  double best = INFINITY;
  for (double t = 0; t <= traj.duration(); t += dt) {
    const auto s = traj.at(t);
    double d2 = 0;
    for (std::size_t j = 0; j < w.size(); ++j) d2 += (s.q[j] - w[j]) * (s.q[j] - w[j]);
    best = std::min(best, std::sqrt(d2));
  }
  return best;
}

TEST(Program, PaperTaskZonesBeatTotgAndTheFastestExactPass) {
  const Task task = io::load_task(kExamples + "paper_task_zones.yaml");
  const auto out = run_plan(task);
  ASSERT_EQ(out.results.size(), 1u);
  const auto& r = out.results.front();
  EXPECT_TRUE(r.within_limits);
  ASSERT_TRUE(r.program);
  EXPECT_TRUE(r.program->within) << r.program->violation;
  EXPECT_LT(r.total_time, 3.403) << "TOTG at the same 0.1-rad deviation";
  EXPECT_LT(r.total_time, 3.2304) << "the fastest exact pass (smooth, wind-up allowed: 3.230442 s)";
  EXPECT_LT(r.total_time, r.program->exact_cycle);
  for (const auto& j : r.joints) EXPECT_LE(j.peaks.j_abs, 20.0);
  for (std::size_t k : {1u, 2u}) {
    EXPECT_LE(r.program->waypoints[k].deviation, 0.1 + 1e-9);  // the certificate's pass tolerance [rad]
    EXPECT_LE(closest(r.trajectory, out.task.waypoints[k], 1e-4), 0.1);
  }
  for (std::size_t k : {0u, 3u}) EXPECT_LE(r.program->waypoints[k].deviation, 1e-9);
  // A reversing joint turns within the zone's radius of its waypoint: its wind-up is bounded by the zone.
  for (const auto& j : r.joints) EXPECT_LE(j.wind_up, 0.1 + 1e-9);
}

/// A random joint-space task of the paper arm: 4–6 waypoints, zones up to a third of the distance to a neighbour,
/// some exact stops and dwells.
Task random_task(std::mt19937_64& g) {
  std::uniform_real_distribution<double> u(0, 1);
  Task t = paper_task();
  t.method = "smooth";
  t.baseline_durations.clear();
  const std::size_t n = 4 + static_cast<std::size_t>(u(g) * 3);
  t.waypoints.clear();
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<double> q;
    for (const auto& J : t.robot.joints)
      q.push_back(std::max(J.lower, -1.5) + u(g) * (std::min(J.upper, 1.5) - std::max(J.lower, -1.5)));
    t.waypoints.push_back(q);
  }
  t.program.assign(n, {});
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double x = u(g);
    if (x < 0.15) {
      t.program[k].stop = true;
    } else if (x < 0.3) {
      t.program[k].dwell = 0.5 * u(g);
    } else {
      double near = INFINITY;
      for (const std::size_t m : {k - 1, k + 1}) {
        double d2 = 0;
        for (std::size_t j = 0; j < 6; ++j) d2 += std::pow(t.waypoints[k][j] - t.waypoints[m][j], 2);
        near = std::min(near, std::sqrt(d2));
      }
      t.program[k].zone = near / 3 * u(g);
    }
  }
  return t;
}

TEST(Program, RandomTasksKeepEveryZoneStopAndLimit) {
  std::mt19937_64 g(2323);
  int checked = 0, zones = 0;
  double gain = 0;
  const int tasks = ARMTRAJ_SANITIZED ? 25 : 500;  // the sanitizer build checks memory on a few
  for (int i = 0; i < tasks; ++i) {
    const Task task = random_task(g);
    SCOPED_TRACE(i);
    const auto out = run_plan(task);
    const auto& r = out.results.front();
    ASSERT_TRUE(r.program);
    EXPECT_TRUE(r.within_limits);
    EXPECT_TRUE(r.program->within) << r.program->violation;
    // Limits from the exact peaks against the task's own limits (not the planner's flag).
    const auto L = effective_limits(task);
    for (std::size_t j = 0; j < r.joints.size(); ++j) {
      const auto& p = r.joints[j].peaks;
      EXPECT_LE(p.v_abs, L[j].max_velocity);
      EXPECT_LE(p.a_abs, L[j].max_acceleration);
      EXPECT_LE(p.j_abs, L[j].max_jerk);
      EXPECT_GE(p.q_min, L[j].lower);
      EXPECT_LE(p.q_max, L[j].upper);
    }
    for (std::size_t k = 0; k < task.waypoints.size(); ++k) {
      const auto& w = r.program->waypoints[k];
      const auto& spec = task.spec(k);
      // The pass instant's distance, evaluated here from the trajectory.
      const auto s = r.trajectory.at(w.time);
      double d2 = 0;
      for (std::size_t j = 0; j < 6; ++j) d2 += std::pow(s.q[j] - task.waypoints[k][j], 2);
      EXPECT_LE(std::sqrt(d2), spec.zone + 1e-9);
      EXPECT_NEAR(std::sqrt(d2), w.deviation, 1e-12);
      zones += spec.zone > 0;
      if (spec.stops()) {  // at rest over the whole dwell, sampled every 1 ms
        for (double t = w.time; t <= w.time + spec.dwell; t += 1e-3) {
          const auto x = r.trajectory.at(t);
          for (std::size_t j = 0; j < 6; ++j) {
            EXPECT_LE(std::abs(x.qd[j]), 1e-12);
            EXPECT_LE(std::abs(x.qdd[j]), 1e-12);
            EXPECT_NEAR(x.q[j], task.waypoints[k][j], 1e-9);
          }
        }
      }
    }
    if (std::isfinite(r.program->exact_cycle)) {
      EXPECT_LE(r.total_time, r.program->exact_cycle + 1e-9) << "zones never slow the program down";
      gain += r.program->exact_cycle - r.total_time;
    }
    ++checked;
  }
  EXPECT_EQ(checked, tasks);
  std::printf("programs: %d random tasks, %d zones, total zone gain %.3f s\n", checked, zones, gain);
}

TEST(Program, DwellIsAnExactRestAndTheNextMoveStartsFromRest) {
  Task task = io::load_task(kExamples + "paper_task.yaml");
  task.method = "smooth";
  task.program.assign(4, {});
  task.program[1].dwell = 0.3;
  task.program[2].stop = true;
  const auto out = run_plan(task);
  const auto& r = out.results.front();
  ASSERT_TRUE(r.program);
  const double t1 = r.program->waypoints[1].time, t2 = r.program->waypoints[2].time;
  for (std::size_t j = 0; j < 6; ++j) {
    for (const double t : {t1, t1 + 0.1, t1 + 0.3, t2}) {
      EXPECT_LE(std::abs(r.trajectory.derivative(j, t, 1)), 1e-12) << t;
      EXPECT_LE(std::abs(r.trajectory.derivative(j, t, 2)), 1e-12) << t;
    }
    EXPECT_DOUBLE_EQ(r.trajectory.derivative(j, t1 + 0.15, 0), r.trajectory.derivative(j, t1, 0));
  }
  // Segment 1 holds the dwell: the planned motion from B starts 0.3 s after the arrival.
  EXPECT_GT(r.joints[0].segment_times[1], 0.3);
  // The stops cost time against flying through B and C.
  Task free = io::load_task(kExamples + "paper_task.yaml");
  free.method = "smooth";
  EXPECT_GT(r.total_time, run_plan(free).results.front().total_time + 0.3);
}

TEST(Program, BadProgramsNameTheWaypointAndKey) {
  const std::string base =
      "robot: paper\nmethod: smooth\nlimits: {velocity: 1.5, acceleration: 2}\nwaypoints:\n  joint:\n";
  const std::string a = "    - [-1.57, -0.79, 0.17, 0.35, 0.52, 0.70]\n";
  const std::string d = "    - [1.40, 0.17, -1.05, 0.26, 0.52, 0.52]\n";
  const auto b = [](const std::string& keys) {
    return "    - {q: [-0.79, -1.05, -0.34, 0.00, 0.17, -0.35]" + keys + "}\n";
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {base + a + b(", zone: 2") + d, "waypoints.joint[1].zone: 2 rad is more than half the distance to waypoint"},
      {base + a + b(", dwell: -1") + d, "waypoints.joint[1].dwell"},
      {base + a + b(", move: lin") + d, "waypoints.joint[1].move: lin needs a pose"},
      {base + a + b(", move: circle") + d, "waypoints.joint[1].move: value 'circle'"},
      {base + a + b(", zone: 0.1, stop: true") + d, "waypoints.joint[1].zone: a waypoint with a stop"},
      {base + a + b(", zone: .nan") + d, "waypoints.joint[1].zone"},
      {"robot: paper\nlimits: {velocity: 1.5, acceleration: 2}\nwaypoints:\n  joint:\n" + a + b(", stop: true") + d,
       "waypoints.joint[1]: stop, dwell, zone and move: lin need a method that plans motion programs"},
      {"robot: paper\nmethod: smooth\nlimits: {velocity: 1.5, acceleration: 2}\nwaypoints:\n  joint:\n" +
           std::string("    - {q: [-1.57, -0.79, 0.17, 0.35, 0.52, 0.70], zone: 0.1}\n") + d,
       "waypoints.joint[0].zone: the first and last waypoints are reached exactly"},
  };
  for (const auto& [text, needle] : cases) {
    SCOPED_TRACE(text);
    try {
      (void)run_plan(io::load_task_text(text, "t.yaml"));
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  }
}

TEST(Program, Ur5ePickPlaceKeepsItsLinesAndDwells) {
  const Task task = io::load_task(kExamples + "ur5e_pick_place.yaml");
  const auto out = run_plan(task);
  const auto& r = out.results.front();
  ASSERT_TRUE(r.program);
  EXPECT_TRUE(r.within_limits);
  EXPECT_TRUE(r.program->within) << r.program->violation;
  ASSERT_EQ(r.program->lin.size(), 4u);
  for (const auto& l : r.program->lin) {
    EXPECT_LE(l.deviation.position, 1e-6);
    EXPECT_LE(l.deviation.orientation, 1e-6);
    EXPECT_LE(l.deviation.peak_speed, 0.25);
    EXPECT_NEAR(l.length, 0.12, 1e-9);
    EXPECT_GE(l.duration, l.lower_bound);
  }
  for (std::size_t k : {1u, 6u}) {
    EXPECT_TRUE(r.program->waypoints[k].stop);
    EXPECT_EQ(r.program->waypoints[k].dwell, 0.3);
    EXPECT_LE(r.program->waypoints[k].rest_speed, 1e-12);
  }
  for (std::size_t k : {3u, 4u}) EXPECT_LE(r.program->waypoints[k].deviation, 0.02);
  EXPECT_LE(r.total_time, r.program->exact_cycle);
}

}  // namespace
}  // namespace armtraj::plan
