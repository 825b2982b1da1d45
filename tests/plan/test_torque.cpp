// The torque certificate against dense sampling (an independent check: the point recursion every 0.1 ms), on planned
// results of random tasks with random payloads and torque limits; the planner's reports and the gravity-hold check.
#include <gtest/gtest.h>

#include <array>
#include <random>

#include "armtraj/error.hpp"
#include "armtraj/io/urdf_file.hpp"
#include "armtraj/plan/planner.hpp"
#include "armtraj/plan/torque.hpp"
#include "plan/torque_study.hpp"

using namespace armtraj;

namespace {
constexpr int kTasks = ARMTRAJ_SANITIZED ? 4 : 40;

/// Largest |τ_j| over samples every `h` seconds.
std::vector<double> dense_peaks(const robot::Dynamics& dyn, const trajectory::Trajectory& traj, double h) {
  std::vector<double> peak(traj.joints(), 0.0), tau(traj.joints());
  for (double t = 0; t <= traj.duration() + 1e-12; t += h) {
    const auto s = traj.at(std::min(t, traj.duration()));
    dyn.inverse_dynamics(s.q.data(), s.qd.data(), s.qdd.data(), tau.data());
    for (std::size_t j = 0; j < tau.size(); ++j) peak[j] = std::max(peak[j], std::abs(tau[j]));
  }
  return peak;
}

robot::Inertial random_payload(std::mt19937& rng, double max_mass) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  robot::Inertial p;
  p.mass = max_mass * u(rng);
  p.com = Eigen::Vector3d(0.02 * (u(rng) - 0.5), 0.02 * (u(rng) - 0.5), 0.08 * u(rng));
  const double r = 0.03 + 0.03 * u(rng);
  p.inertia = robot::cylinder_inertia(p.mass, r, 2 * r, Eigen::Vector3d::UnitZ());
  return p;
}

/// The paper task with one small optimizer run (the torque figures, not the optimum, are under test).
plan::Task quick_paper_task() {
  plan::Task t = plan::paper_task();
  t.optimizers = {"gkso"};
  t.settings.population = 10;
  t.settings.iterations = 10;
  return t;
}

plan::Task random_ur5e_task(std::mt19937& rng) {
  plan::Task t = plan::paper_task();
  t = plan::with_robot(t, io::load_urdf(std::string(ARMTRAJ_SOURCE_DIR) + "/examples/robots/ur5e.urdf"));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  t.waypoints.clear();
  const int n = 3 + static_cast<int>(rng() % 3);
  for (int k = 0; k < n; ++k) {
    std::vector<double> w(6);
    for (int j = 0; j < 6; ++j) w[static_cast<std::size_t>(j)] = (j == 1 ? -1.2 : 0.0) + 1.2 * u(rng);
    t.waypoints.push_back(w);
  }
  t.baseline_durations.clear();
  t.payload = random_payload(rng, 5.0);
  t.settings.population = 10;
  t.settings.iterations = 10;
  t.optimizers = {"gkso"};
  return t;
}
}  // namespace

TEST(Torque, CertifiedBoundIsAboveEveryDenseSampleAndAgreesWithIt) {
  std::mt19937 rng(21);
  int within = 0, over = 0;
  for (int k = 0; k < kTasks; ++k) {
    plan::Task t = random_ur5e_task(rng);
    t.method = std::array<const char*, 3>{"spline353", "smooth", "topp"}[static_cast<std::size_t>(k) % 3];
    // Torque limits near the motion's own peaks, so that some results pass and some fail.
    const robot::Kinematics kin(t.robot);
    const robot::Dynamics dyn(kin, t.gravity, t.payload);
    plan::PlanOutput out;
    try {
      out = plan::run_plan(t);
    } catch (const InputError&) {
      continue;  // a limit the arm cannot hold at a waypoint (the planner refuses it: tested below)
    }
    for (const auto* r : out.all_results()) {
      ASSERT_TRUE(r->torque.has_value());
      const auto dense = dense_peaks(dyn, r->trajectory, 1e-4);
      std::vector<double> limits(6);
      const double scale = *std::max_element(dense.begin(), dense.end());  // the arm's torque scale [N m]
      for (std::size_t j = 0; j < 6; ++j) {
        ASSERT_GE(r->torque->joints[j].bound, dense[j] * (1 - 1e-9)) << "task " << k << " joint " << j;
        ASSERT_GE(r->torque->joints[j].bound, r->torque->joints[j].peak * (1 - 1e-12));
        // Not loose: within 5 % of the sampled peak plus 2 % of the arm's largest torque (the boxes are 2 ms wide,
        // and the interval recursion couples a small joint's torque to the large ones).
        EXPECT_LE(r->torque->joints[j].bound, 1.05 * dense[j] + 0.02 * scale) << "task " << k << " joint " << j;
        limits[j] = dense[j] * (0.97 + 0.06 * std::uniform_real_distribution<double>(0, 1)(rng));
      }
      limits[static_cast<std::size_t>(k) % 6] = 0.98 * dense[static_cast<std::size_t>(k) % 6];  // one joint surely over
      // Re-certify under limits around the peaks: "within" must never hide a dense sample over a limit, and a dense
      // sample over a limit must make it fail.
      const std::vector<plan::TorquePhase> phases{{0.0, &dyn}};
      // Limits 1 % above the certified bounds: proven within, with no sample over them.
      std::vector<double> roomy(6);
      for (std::size_t j = 0; j < 6; ++j) roomy[j] = 1.01 * r->torque->joints[j].bound + 1e-12;
      const auto proven = plan::certify_torque(phases, r->trajectory, roomy);
      EXPECT_TRUE(proven.within) << "task " << k << ": " << proven.violation;
      ++within;
      const auto rep = plan::certify_torque(phases, r->trajectory, limits);
      bool dense_over = false;
      for (std::size_t j = 0; j < 6; ++j) dense_over = dense_over || dense[j] > limits[j];
      if (dense_over) {
        EXPECT_FALSE(rep.within) << "task " << k;
        EXPECT_FALSE(rep.violation.empty());
        ++over;
      }
    }
  }
  EXPECT_GT(within, 0);
  EXPECT_GT(over, 0);
}

TEST(Torque, PlannerReportsAViolationNamingTheJoint) {
  plan::Task t = quick_paper_task();
  const auto free = plan::run_plan(t);
  const auto& peaks = free.results.front().torque->joints;
  // Joint 2 limited to 90 % of its sampled peak, but above what holding the arm needs at the waypoints.
  t.torque_limits = t.torque_limit();
  const robot::Kinematics kin(t.robot);
  const robot::Dynamics dyn(kin);
  double hold = 0;
  for (const auto& w : t.waypoints)
    hold = std::max(hold, std::abs(dyn.gravity(Eigen::Map<const Eigen::VectorXd>(w.data(), 6))[1]));
  t.torque_limits[1] = std::max(0.9 * peaks[1].peak, 1.01 * hold);
  ASSERT_LT(t.torque_limits[1], peaks[1].peak);
  t.torque_slow_down = false;  // report only
  const auto out = plan::run_plan(t);
  const auto& r = out.results.front();
  EXPECT_FALSE(r.within_limits);
  EXPECT_FALSE(r.torque->within);
  EXPECT_NE(r.torque->violation.find("joint2"), std::string::npos) << r.torque->violation;
  EXPECT_EQ(r.torques.size(), r.samples.size());
}

TEST(Torque, ALimitThatCannotHoldTheArmIsAnInputError) {
  plan::Task t = plan::paper_task();
  t.payload.mass = 2.0;
  t.torque_limits = std::vector<double>(6, 50.0);
  t.torque_limits[1] = 0.5;  // joint 2 holds the upper arm and the payload against gravity
  try {
    t.validate();
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("joint2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("limits.torque[1]"), std::string::npos) << e.what();
  }
}

TEST(Torque, PhasesSwitchTheModelAtTheirStart) {
  plan::Task t = quick_paper_task();
  const auto out = plan::run_plan(t);
  const auto& traj = out.results.front().trajectory;
  const robot::Kinematics kin(t.robot);
  robot::Inertial part;
  part.mass = 1.5;
  const robot::Dynamics empty(kin), loaded(kin, robot::kStandardGravity, part);
  const double half = traj.duration() / 2;
  const std::vector<plan::TorquePhase> phases{{0.0, &empty}, {half, &loaded}};
  const auto both = plan::certify_torque(phases, traj, std::vector<double>(6, INFINITY));
  // Independent: the first half's peaks under the empty model, the second's under the loaded one, densely sampled.
  std::vector<double> tau(6), peak(6, 0.0);
  for (double s = 0; s <= traj.duration(); s += 1e-4) {
    const auto x = traj.at(s);
    (s < half ? empty : loaded).inverse_dynamics(x.q.data(), x.qd.data(), x.qdd.data(), tau.data());
    for (int j = 0; j < 6; ++j) peak[j] = std::max(peak[j], std::abs(tau[j]));
  }
  for (int j = 0; j < 6; ++j) EXPECT_GE(both.joints[j].bound, peak[j] * (1 - 1e-9)) << "joint " << j;
}

TEST(Torque, SlowDownBringsAViolatingResultWithinAndReportLeavesIt) {
  plan::Task t = plan::paper_task();
  t.method = "smooth";
  t.optimizers.clear();
  t.payload.mass = 2.5;  // the paper arm's assumed joint-3 motor (6 N m) cannot follow the box-limited smooth motion
  t.payload.com = Eigen::Vector3d(0, 0, 0.05);
  t.torque_slow_down = false;
  const auto reported = plan::run_plan(t).results.front();
  ASSERT_FALSE(reported.torque->within);
  EXPECT_FALSE(reported.within_limits);
  EXPECT_EQ(reported.torque_slowdown, 1.0);
  t.torque_slow_down = true;
  const auto slowed = plan::run_plan(t).results.front();
  EXPECT_TRUE(slowed.torque->within);
  EXPECT_TRUE(slowed.within_limits);
  EXPECT_GT(slowed.torque_slowdown, 1.0);
  EXPECT_NEAR(slowed.total_time, reported.total_time * slowed.torque_slowdown, 1e-9);
  // Independent: dense samples of the slowed motion keep every torque limit, and 1 % less slow-down does not.
  const robot::Kinematics kin(t.robot);
  const robot::Dynamics dyn(kin, t.gravity, t.payload);
  const auto limits = t.torque_limit();
  const auto dense = dense_peaks(dyn, slowed.trajectory, 1e-4);
  for (std::size_t j = 0; j < 6; ++j) EXPECT_LE(dense[j], limits[j]) << "joint " << j;
  const auto faster = dense_peaks(dyn, reported.trajectory.scaled_in_time(0.99 * slowed.torque_slowdown), 1e-4);
  bool over = false;
  for (std::size_t j = 0; j < 6; ++j) over = over || faster[j] > limits[j] * (1 - 2e-3);
  EXPECT_TRUE(over) << "the slow-down is not the smallest (to 1e-3)";
}

TEST(Torque, ScaledTrajectoryIsTheSameMotionSlower) {
  plan::Task t = plan::paper_task();
  t.method = "smooth";
  t.optimizers.clear();
  const auto traj = plan::run_plan(t).results.front().trajectory;
  const double k = 1.7;
  const auto slow = traj.scaled_in_time(k);
  EXPECT_NEAR(slow.duration(), k * traj.duration(), 1e-12);
  for (double s = 0; s < traj.duration(); s += 0.0137)
    for (std::size_t j = 0; j < 6; ++j)
      for (int o = 0; o < 4; ++o)
        EXPECT_NEAR(slow.derivative(j, k * s, o), traj.derivative(j, s, o) / std::pow(k, o), 1e-9);
}

// The short run of the torque study (6 tasks; `make soak` runs 1,000): every method, random payloads and torque limits
// that bite; no result reported within has a dense sample over any limit, and the certificate agrees with the samples.
TEST(Torque, StudyEveryMethodKeepsEveryLimitAtDenseSamples) {
  const auto study = test::torque_study(0, ARMTRAJ_SANITIZED ? 1 : 6);
  for (const auto& f : study.failures) ADD_FAILURE() << f;
  std::size_t within = 0, slowed = 0;
  for (const auto& [name, m] : study.methods) within += m.within, slowed += m.slowed;
  EXPECT_GT(within, 0u);
  if (!ARMTRAJ_SANITIZED) {
    EXPECT_GT(slowed, 0u);  // the limits bite: some results needed the slow-down
  }
  EXPECT_GT(study.methods.at("topp").within, 0u);
}

// A casting picked at waypoint 1 and placed at waypoint 2: the certificate and the sampled torques switch models at
// the instants the result passes them (dense samples with the model of each span), for the smooth and topp methods.
TEST(Torque, PayloadPickedAndPlacedSwitchesTheModelAtThoseWaypoints) {
  plan::Task t = quick_paper_task();
  t.payload.mass = 2.0;
  t.payload.com = Eigen::Vector3d(0, 0, 0.05);
  t.payload.inertia = robot::cylinder_inertia(2.0, 0.04, 0.1, Eigen::Vector3d::UnitZ());
  t.payload_from = 1;
  t.payload_to = 2;
  const robot::Kinematics kin(t.robot);
  const robot::Dynamics held(kin, t.gravity, t.payload), bare(kin, t.gravity);
  for (const char* method : {"smooth", "topp"}) {
    t.method = method;
    const auto out = plan::run_plan(t);
    const auto& r = out.results.front();
    ASSERT_TRUE(r.torque.has_value());
    EXPECT_TRUE(r.within_limits) << method << ": " << r.torque->violation;
    const auto& d = r.joints.front().segment_times;
    const double pick = d[0], place = d[0] + d[1];
    std::vector<double> tau(6);
    std::size_t checked = 0;
    for (std::size_t k = 0; k < r.samples.size(); ++k) {
      const auto& s = r.samples[k];
      if (std::abs(s.t - pick) < 1e-9 || std::abs(s.t - place) < 1e-9) continue;  // either model at the instant
      const auto& dyn = s.t > pick && s.t < place ? held : bare;
      dyn.inverse_dynamics(s.q.data(), s.qd.data(), s.qdd.data(), tau.data());
      for (std::size_t j = 0; j < 6; ++j) {
        ASSERT_NEAR(r.torques[k][j], tau[j], 1e-9 * (1 + std::abs(tau[j]))) << method << " t " << s.t;
        ASSERT_LE(std::abs(tau[j]), r.torque->joints[j].bound * (1 + 1e-9)) << method << " t " << s.t;
      }
      ++checked;
    }
    EXPECT_GT(checked, r.samples.size() / 2);
  }
  // Out-of-range spans and per-joint mode are refused, naming the key.
  plan::Task bad = t;
  bad.payload_to = 1;
  EXPECT_THROW(bad.validate(), InputError);
  try {
    bad.validate();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("payload.to_waypoint"), std::string::npos) << e.what();
  }
  bad = t;
  bad.method = "spline353";
  bad.mode = plan::Mode::PerJoint;
  EXPECT_THROW(bad.validate(), InputError);
}
