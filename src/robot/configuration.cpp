#include "armtraj/robot/configuration.hpp"

#include <cmath>

namespace armtraj::robot {

namespace {
/// The frame whose origin the two elbow branches share: joint 4's when axes 2–4 are parallel (a UR-type arm: the
/// elbow turns in the plane through joint 4), otherwise the wrist centre (joint 5's origin, or the last joint's).
std::size_t wrist_frame(const Kinematics& kin, const std::vector<Frame>& f) {
  const auto& j = kin.robot().joints;
  const std::size_t n = j.size();
  if (n >= 4) {
    const Eigen::Vector3d a2 = f[2].linear() * j[1].axis, a3 = f[3].linear() * j[2].axis,
                          a4 = f[4].linear() * j[3].axis;
    if (a2.cross(a3).norm() < 1e-9 && a2.cross(a4).norm() < 1e-9) return 4;
  }
  return std::min<std::size_t>(5, n);
}

/// The three signed quantities behind the flags (0 where the arm is too short): shoulder, elbow, wrist.
std::array<double, 3> measures(const Kinematics& kin, const JointVector& q) {
  const std::size_t n = kin.dof();
  std::vector<Frame> f(n + 2);
  kin.body_frames(q, f);
  std::array<double, 3> m{0, 0, 0};
  // The last joint's origin is fixed by the pose: the same point for every IK branch.
  m[0] = f[1].linear().col(0).dot(f[n].translation() - f[1].translation());
  if (n >= 3) {  // which side of the shoulder–wrist line the elbow is on, seen along joint 2's axis
    const Eigen::Vector3d S = f[2].translation(), E = f[3].translation(), W = f[wrist_frame(kin, f)].translation();
    const Eigen::Vector3d z2 = kin.robot().joints[1].rotates()
                                   ? Eigen::Vector3d(f[2].linear() * kin.robot().joints[1].axis)
                                   : Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d up = Eigen::Vector3d::UnitZ().cross(f[1].linear().col(0));  // "above" in the front branch
    m[1] = (E - S).cross(W - S).dot(z2) * (up.dot(z2) >= 0 ? 1.0 : -1.0);
  }
  if (n >= 5) m[2] = std::sin(q[4]);  // the two wrist branches are q5 and −q5 (mod 2π)
  return m;
}
}  // namespace

Configuration configuration_of(const Kinematics& kin, const JointVector& q) {
  const auto m = measures(kin, q);
  Configuration c;
  c.front = m[0] >= 0;
  if (kin.dof() >= 3) c.elbow_up = m[1] >= 0;
  if (kin.dof() >= 5) c.wrist_positive = m[2] >= 0;
  return c;
}

bool matches(const Kinematics& kin, const JointVector& q, const Configuration& wanted) {
  const auto m = measures(kin, q);
  const auto fits = [](const std::optional<bool>& want, double x) {
    return !want || std::abs(x) <= 1e-9 || (x > 0) == *want;
  };
  return fits(wanted.front, m[0]) && fits(wanted.elbow_up, m[1]) && fits(wanted.wrist_positive, m[2]);
}

std::string to_string(const Configuration& c) {
  std::string s;
  const auto add = [&](const std::string& part) { s += (s.empty() ? "" : ", ") + part; };
  if (c.front) add(*c.front ? "shoulder front" : "shoulder back");
  if (c.elbow_up) add(*c.elbow_up ? "elbow up" : "elbow down");
  if (c.wrist_positive) add(*c.wrist_positive ? "wrist positive" : "wrist negative");
  return s.empty() ? "any" : s;
}

}  // namespace armtraj::robot
