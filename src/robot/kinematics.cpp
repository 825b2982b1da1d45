#include "armtraj/robot/kinematics.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/SVD>

namespace armtraj::robot {

namespace {
/// A rotation taking z onto the unit vector `axis` (identity when axis = z).
Eigen::Matrix3d z_onto(const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
}

void check_size(const JointVector& q, std::size_t n) {
  if (static_cast<std::size_t>(q.size()) != n)
    throw std::invalid_argument(fmt::format("joint vector has {} entries, expected {}", q.size(), n));
}

/// Joint i's motion applied to the running frame (R, p): about or along the local z axis.
inline void move(Eigen::Matrix3d& R, Eigen::Vector3d& p, bool prismatic, double q) {
  if (prismatic) {
    p.noalias() += q * R.col(2);
    return;
  }
  const double c = std::cos(q), s = std::sin(q);
  const Eigen::Vector3d x = R.col(0);
  R.col(0) = c * x + s * R.col(1);
  R.col(1) = c * R.col(1) - s * x;
}
}  // namespace

Kinematics::Kinematics(Robot robot) : robot_(std::move(robot)) {
  robot_.validate();
  // placement'_i = A_{i−1}^T · placement_i · A_i with A_i turning z onto axis_i; tool' = A_n^T · tool.
  Eigen::Matrix3d prev = Eigen::Matrix3d::Identity();
  double length = 0.0;
  for (const auto& j : robot_.joints) {
    const Eigen::Matrix3d A = z_onto(j.axis);
    links_.push_back({prev.transpose() * j.placement.linear() * A, prev.transpose() * j.placement.translation(),
                      j.type == JointType::Prismatic});
    length += j.placement.translation().norm();
    turn_.push_back(A.transpose());
    prev = A;
  }
  tool_R_ = prev.transpose() * robot_.tool.linear();
  tool_p_ = prev.transpose() * robot_.tool.translation();
  length_scale_ = std::max(1e-3, length + tool_p_.norm());
}

Frame Kinematics::internal_tool() const {
  Frame T = Frame::Identity();
  T.linear() = tool_R_;
  T.translation() = tool_p_;
  return T;
}

Frame Kinematics::forward(const JointVector& q) const {
  check_size(q, dof());
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const Link& L = links_[i];
    p.noalias() += R * L.p;
    R = R * L.R;
    move(R, p, L.prismatic, q[static_cast<Eigen::Index>(i)]);
  }
  Frame T = Frame::Identity();
  T.translation() = p + R * tool_p_;
  T.linear() = R * tool_R_;
  return T;
}

std::vector<Frame> Kinematics::frames(const JointVector& q) const {
  check_size(q, dof());
  std::vector<Frame> out;
  out.reserve(dof() + 2);
  out.push_back(Frame::Identity());
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Frame F = Frame::Identity();
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const Link& L = links_[i];
    p.noalias() += R * L.p;
    R = R * L.R;
    move(R, p, L.prismatic, q[static_cast<Eigen::Index>(i)]);
    F.linear() = R;
    F.translation() = p;
    out.push_back(F);
  }
  F.translation() = p + R * tool_p_;
  F.linear() = R * tool_R_;
  out.push_back(F);
  return out;
}

void Kinematics::body_frames(const JointVector& q, std::vector<Frame>& out) const {
  check_size(q, dof());
  if (out.size() != dof() + 2) throw std::invalid_argument("body_frames: output holds the wrong number of frames");
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  out[0] = Frame::Identity();
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const Link& L = links_[i];
    p.noalias() += R * L.p;
    R = R * L.R;
    move(R, p, L.prismatic, q[static_cast<Eigen::Index>(i)]);
    out[i + 1].linear().noalias() = R * turn_[i];
    out[i + 1].translation() = p;
  }
  out.back().linear().noalias() = R * tool_R_;
  out.back().translation() = p + R * tool_p_;
}

Jacobian Kinematics::jacobian(const JointVector& q) const {
  const auto F = frames(q);
  const Eigen::Vector3d pe = F.back().translation();
  Jacobian J(6, static_cast<Eigen::Index>(dof()));
  for (std::size_t i = 0; i < dof(); ++i) {
    // Joint i moves about/along the z axis of its own frame (a rotation about z leaves that axis in place).
    const Eigen::Vector3d z = F[i + 1].linear().col(2);
    const Eigen::Vector3d o = F[i + 1].translation();
    const auto c = static_cast<Eigen::Index>(i);
    if (links_[i].prismatic) {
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
