#pragma once
/// @file kinematics.hpp
/// Forward kinematics (paper eq. 1–2) and the geometric Jacobian of a serial arm, in either DH
/// convention. Positions in mm, angles in rad.
#include <vector>

#include <Eigen/Geometry>

#include "armtraj/robot/robot.hpp"

namespace armtraj::robot {

using Frame = Eigen::Isometry3d;
using JointVector = Eigen::VectorXd;
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// Transform of one DH link for joint value q (θ = q + offset, or d = q + offset if prismatic).
Frame link_transform(const Joint& j, DhConvention c, double q);

/// Constant kinematic model built once from a validated Robot (Pinocchio-style Model).
class Kinematics {
 public:
  explicit Kinematics(Robot robot);

  [[nodiscard]] const Robot& robot() const { return robot_; }
  [[nodiscard]] std::size_t dof() const { return robot_.dof(); }

  /// End-effector pose in the base frame (paper eq. 2).
  [[nodiscard]] Frame forward(const JointVector& q) const;
  /// Frames 0..n: frames[0] is the base, frames[i] the frame after link i.
  [[nodiscard]] std::vector<Frame> frames(const JointVector& q) const;
  /// Geometric Jacobian [v; ω] of the end-effector origin in the base frame (rows: mm/s then rad/s).
  [[nodiscard]] Jacobian jacobian(const JointVector& q) const;
  /// True when every q_i lies inside [lower_i, upper_i] (with absolute tolerance tol).
  [[nodiscard]] bool within_limits(const JointVector& q, double tol = 1e-12) const;

 private:
  Robot robot_;
};

/// Fixed-axis X-Y-Z roll-pitch-yaw: R = Rz(yaw)·Ry(pitch)·Rx(roll), as in ROS.
Eigen::Matrix3d rpy_to_matrix(const Eigen::Vector3d& rpy);
Eigen::Vector3d matrix_to_rpy(const Eigen::Matrix3d& R);
Frame pose_from_xyz_rpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);

/// Numerical rank of the Jacobian (singular values above tol·σ_max).
int jacobian_rank(const Jacobian& J, double tol = 1e-9);

}  // namespace armtraj::robot
