// LIN moves (plan/lin_move.hpp): on random reachable lines of three arms the tool stays on its line at 0.1-ms samples
// (forward kinematics in the test, independent of the certificate), below its speed limit, inside every joint limit
// (exact peaks), from rest to rest; lines through a singularity or out of reach are input errors.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Geometry>

#include "armtraj/error.hpp"
#include "armtraj/io/robot_file.hpp"
#include "armtraj/io/urdf_file.hpp"
#include "armtraj/plan/lin_move.hpp"
#include "armtraj/plan/task.hpp"
#include "armtraj/robot/robot.hpp"

namespace armtraj::plan {
namespace {

robot::Robot arm(const std::string& which) {
  if (which == "paper") return robot::paper_robot();
  return io::load_robot(std::string(ARMTRAJ_SOURCE_DIR) + "/examples/robots/" + which + ".urdf");
}

std::vector<trajectory::JointLimits> limits_of(const robot::Robot& r, double v, double a, double j) {
  const std::size_t n = r.dof();
  return joint_limits(r, std::vector<double>(n, v), std::vector<double>(n, a), std::vector<double>(n, j));
}

/// Largest distance of FK(q(t)) from the line a→b and largest TCP speed, every `dt` [s] (the test's own oracle).
struct Sampled {
  double distance = 0, speed = 0, orientation = 0;
};
Sampled sample_line(const robot::Kinematics& kin, const trajectory::Trajectory& traj, const robot::Frame& a,
                    const robot::Frame& b, double dt) {
  Sampled s;
  const Eigen::Vector3d p0 = a.translation(), d = b.translation() - a.translation();
  const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
  const auto nj = static_cast<Eigen::Index>(traj.joints());
  for (double t = 0; t <= traj.duration() + 0.5 * dt; t += dt) {
    const auto x = traj.at(std::min(t, traj.duration()));
    const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(x.q.data(), nj);
    const Eigen::VectorXd qd = Eigen::Map<const Eigen::VectorXd>(x.qd.data(), nj);
    const auto f = kin.forward(q);
    const Eigen::Vector3d r = f.translation() - p0;
    const double u = d.squaredNorm() > 0 ? std::clamp(r.dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    s.distance = std::max(s.distance, (r - u * d).norm());
    s.speed = std::max(s.speed, (kin.jacobian(q).topRows<3>() * qd).norm());
    if (d.squaredNorm() > 0) {
      const Eigen::Quaterniond want = qa.slerp(u, qb);
      s.orientation = std::max(s.orientation, want.angularDistance(Eigen::Quaterniond(f.linear())));
    }
  }
  return s;
}

TEST(LinMove, RandomLinesStayOnTheLineWithinEveryLimit) {
  std::mt19937_64 g(23);
  std::uniform_real_distribution<double> u(-1, 1);
  const TcpLimits tcp;
  int planned = 0, refused = 0;
  double worst = 0, worst_certified = 0, worst_orientation = 0;
  const int per_arm = ARMTRAJ_SANITIZED ? 8 : 67;  // 201 lines; the sanitizer build checks memory on 24
  for (const std::string which : {"ur5e", "irb120", "paper"}) {
    const auto robot = arm(which);
    const robot::Kinematics kin(robot);
    const auto L = limits_of(robot, 2.0, 4.0, 40.0);
    int here = 0;
    for (int attempt = 0; attempt < 2000 && here < per_arm; ++attempt) {
      Eigen::VectorXd q0(static_cast<Eigen::Index>(robot.dof()));
      for (std::size_t j = 0; j < robot.dof(); ++j) {
        const auto& J = robot.joints[j];
        const double lo = std::max(J.lower, -2.5), hi = std::min(J.upper, 2.5);
        q0[static_cast<Eigen::Index>(j)] = lo + (hi - lo) * 0.5 * (1 + u(g));
      }
      const auto a = kin.forward(q0);
      robot::Frame b = a;
      const Eigen::Vector3d dir = Eigen::Vector3d(u(g), u(g), u(g)).normalized();
      b.translation() += dir * (0.05 + 0.3 * 0.5 * (1 + u(g)));
      b.linear() =
          a.linear() * Eigen::AngleAxisd(0.4 * u(g), Eigen::Vector3d(u(g), u(g), u(g)).normalized()).toRotationMatrix();
      LinMove m;
      try {
        m = plan_lin(kin, std::vector<double>(q0.data(), q0.data() + q0.size()), b, L, tcp, "line");
      } catch (const InputError&) {
        ++refused;  // out of reach, singular or out of range on the way: refused, never a bad trajectory
        continue;
      }
      ++here;
      ++planned;
      const auto s = sample_line(kin, m.trajectory, a, b, 1e-4);
      worst = std::max(worst, s.distance);
      worst_orientation = std::max(worst_orientation, s.orientation);
      EXPECT_LE(s.distance, 1e-6) << which << " line " << here;
      EXPECT_LE(s.orientation, 1e-6) << which << " line " << here;
      EXPECT_LE(s.speed, tcp.velocity) << which << " line " << here;
      const auto c = lin_deviation(kin, m.trajectory, a, b, 2.5e-7, 0.005 * tcp.velocity);
      worst_certified = std::max(worst_certified, c.position);
      EXPECT_LE(c.position, 1e-6);
      EXPECT_GE(c.position, s.distance - 1e-12) << "the certificate bounds every sample";
      EXPECT_LE(c.peak_speed, tcp.velocity);
      EXPECT_GE(c.peak_speed, s.speed - 1e-9);
      for (const auto& p : trajectory::exact_peaks(m.trajectory)) {
        EXPECT_LE(p.v_abs, 2.0);
        EXPECT_LE(p.a_abs, 4.0);
        EXPECT_LE(p.j_abs, 40.0);
      }
      for (std::size_t j = 0; j < robot.dof(); ++j) {
        EXPECT_EQ(m.trajectory.derivative(j, 0, 1), 0.0);
        EXPECT_NEAR(m.trajectory.derivative(j, m.trajectory.duration(), 1), 0.0, 1e-12);
        EXPECT_NEAR(m.trajectory.derivative(j, m.trajectory.duration(), 2), 0.0, 1e-12);
      }
      EXPECT_GE(m.trajectory.duration(), m.lower_bound * (1 - 1e-12));
      const Eigen::VectorXd qe = Eigen::Map<const Eigen::VectorXd>(m.end.data(), q0.size());
      EXPECT_LE((kin.forward(qe).translation() - b.translation()).norm(), 1e-9);
    }
    EXPECT_EQ(here, per_arm) << which;
  }
  EXPECT_GE(planned, 3 * per_arm);
  RecordProperty("worst_sampled_m", std::to_string(worst));
  RecordProperty("worst_certified_m", std::to_string(worst_certified));
  RecordProperty("refused", refused);
  std::printf("LIN: %d lines, %d refused, worst sampled %.3g m, certified %.3g m, orientation %.3g rad\n", planned,
              refused, worst, worst_certified, worst_orientation);
}

TEST(LinMove, PureReorientationKeepsThePosition) {
  const auto robot = arm("ur5e");
  const robot::Kinematics kin(robot);
  const Eigen::VectorXd q0 = (Eigen::VectorXd(6) << 0.3, -1.2, 1.4, -1.6, -1.5, 0.2).finished();
  const auto a = kin.forward(q0);
  robot::Frame b = a;
  b.linear() = a.linear() * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto m = plan_lin(kin, std::vector<double>(q0.data(), q0.data() + 6), b, limits_of(robot, 2, 4, 40), {}, "x");
  EXPECT_EQ(m.length, 0);
  EXPECT_NEAR(m.angle, 0.5, 1e-12);
  EXPECT_LE(sample_line(kin, m.trajectory, a, b, 1e-4).distance, 1e-6);
  // The rotation's limit sets the pace: at least the rest-to-rest time of 0.5 rad under 1.5 rad/s, 6 rad/s²,
  // 60 rad/s³.
  EXPECT_GE(m.trajectory.duration(), m.lower_bound);
  EXPECT_GT(m.lower_bound, 0.5 / 1.5);
}

TEST(LinMove, SingularOrUnreachableLinesAreInputErrors) {
  const auto robot = arm("ur5e");
  const robot::Kinematics kin(robot);
  const auto L = limits_of(robot, 2, 4, 40);
  // Into the elbow singularity: the target pose is the stretched arm's (q3 = 0), where the Jacobian loses rank.
  const Eigen::VectorXd q0 = (Eigen::VectorXd(6) << 0.0, -1.2, 0.8, -1.6, 0.3, 0.0).finished();
  const Eigen::VectorXd q1 = (Eigen::VectorXd(6) << 0.0, -1.2, 0.0, -1.6, 0.3, 0.0).finished();
  const auto target = kin.forward(q1);
  try {
    (void)plan_lin(kin, std::vector<double>(q0.data(), q0.data() + 6), target, L, {}, "waypoints.cartesian[2].move");
    ADD_FAILURE() << "a line into the elbow singularity was planned";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("waypoints.cartesian[2].move"), std::string::npos) << e.what();
    EXPECT_EQ(e.field(), "waypoints.cartesian[2].move");
  }
  // Out of reach: 3 m away.
  robot::Frame far = kin.forward(q0);
  far.translation() += Eigen::Vector3d(3, 0, 0);
  EXPECT_THROW((void)plan_lin(kin, std::vector<double>(q0.data(), q0.data() + 6), far, L, {}, "m"), InputError);
}

}  // namespace
}  // namespace armtraj::plan
