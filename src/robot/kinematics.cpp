#include "armtraj/robot/kinematics.hpp"

#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/SVD>

namespace armtraj::robot {

namespace {
Frame rot_x(double a) {
  return Frame(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()));
}
Frame rot_z(double a) {
  return Frame(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()));
}
Frame trans(double x, double y, double z) {
  Frame f = Frame::Identity();
  f.translation() = Eigen::Vector3d(x, y, z);
  return f;
}
}  // namespace

Frame link_transform(const Joint& j, DhConvention c, double q) {
  const bool prismatic = j.type == JointType::Prismatic;
  const double theta = prismatic ? j.offset : q + j.offset;
  const double d = prismatic ? j.d + q + j.offset : j.d;
  if (c == DhConvention::Standard) return rot_z(theta) * trans(0, 0, d) * trans(j.a, 0, 0) * rot_x(j.alpha);
  return rot_x(j.alpha) * trans(j.a, 0, 0) * rot_z(theta) * trans(0, 0, d);
}

Kinematics::Kinematics(Robot robot) : robot_(std::move(robot)) {
  robot_.validate();
}

static void check_size(const JointVector& q, std::size_t n) {
  if (static_cast<std::size_t>(q.size()) != n)
    throw std::invalid_argument(fmt::format("joint vector has {} entries, expected {}", q.size(), n));
}

Frame Kinematics::forward(const JointVector& q) const {
  check_size(q, dof());
  Frame T = Frame::Identity();
  for (std::size_t i = 0; i < dof(); ++i)
    T = T * link_transform(robot_.joints[i], robot_.convention, q[static_cast<Eigen::Index>(i)]);
  return T;
}

std::vector<Frame> Kinematics::frames(const JointVector& q) const {
  check_size(q, dof());
  std::vector<Frame> out;
  out.reserve(dof() + 1);
  out.push_back(Frame::Identity());
  for (std::size_t i = 0; i < dof(); ++i)
    out.push_back(out.back() * link_transform(robot_.joints[i], robot_.convention, q[static_cast<Eigen::Index>(i)]));
  return out;
}

Jacobian Kinematics::jacobian(const JointVector& q) const {
  const auto F = frames(q);
  const Eigen::Vector3d pe = F.back().translation();
  Jacobian J(6, static_cast<Eigen::Index>(dof()));
  for (std::size_t i = 0; i < dof(); ++i) {
    // Joint i moves about/along the z axis of the frame it rotates: the frame before the link in
    // the standard convention, and that frame times Rx(α)Tx(a) (before Rz) in the modified one.
    Frame A = F[i];
    if (robot_.convention == DhConvention::Modified)
      A = A * rot_x(robot_.joints[i].alpha) * trans(robot_.joints[i].a, 0, 0);
    const Eigen::Vector3d z = A.linear().col(2);
    const Eigen::Vector3d o = A.translation();
    const auto c = static_cast<Eigen::Index>(i);
    if (robot_.joints[i].type == JointType::Prismatic) {
      J.block<3, 1>(0, c) = z;
      J.block<3, 1>(3, c).setZero();
    } else {
      J.block<3, 1>(0, c) = z.cross(pe - o);
      J.block<3, 1>(3, c) = z;
    }
  }
  return J;
}

bool Kinematics::within_limits(const JointVector& q, double tol) const {
  check_size(q, dof());
  for (std::size_t i = 0; i < dof(); ++i) {
    const double v = q[static_cast<Eigen::Index>(i)];
    if (v < robot_.joints[i].lower - tol || v > robot_.joints[i].upper + tol) return false;
  }
  return true;
}

Eigen::Matrix3d rpy_to_matrix(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d matrix_to_rpy(const Eigen::Matrix3d& R) {
  // R = Rz(y)Ry(p)Rx(r): R(2,0) = −sin p.
  const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return {roll, pitch, yaw};
}

Frame pose_from_xyz_rpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Frame f = Frame::Identity();
  f.linear() = rpy_to_matrix(rpy);
  f.translation() = xyz;
  return f;
}

int jacobian_rank(const Jacobian& J, double tol) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  const auto& s = svd.singularValues();
  if (s.size() == 0 || s[0] == 0.0) return 0;
  int r = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s[i] > tol * s[0]) ++r;
  return r;
}

}  // namespace armtraj::robot
