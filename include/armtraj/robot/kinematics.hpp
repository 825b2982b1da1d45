#pragma once
/// @file kinematics.hpp
/// Forward kinematics (paper eq. 1–2, generalised to any serial chain) and the geometric Jacobian. Positions in m,
/// angles in rad.
#include <vector>

#include <Eigen/Geometry>

#include "armtraj/robot/robot.hpp"

namespace armtraj::robot {

using JointVector = Eigen::VectorXd;
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// Constant kinematic model built once from a validated Robot (Pinocchio-style Model). Internally every joint axis is
/// turned onto z (the rotation that does so is folded into the neighbouring placements), so a joint costs one
/// sine/cosine pair, a 3×3 product and a 3-vector update (docs/method.md §1).
class Kinematics {
 public:
  explicit Kinematics(Robot robot);

  [[nodiscard]] const Robot& robot() const { return robot_; }
  [[nodiscard]] std::size_t dof() const { return robot_.dof(); }

  /// End-effector pose in the base frame (paper eq. 2): Π_i placement_i · motion_i(q_i) · tool.
  [[nodiscard]] Frame forward(const JointVector& q) const;
  /// Frames 0..n+1: [0] the base, [i] joint i's frame after its motion (its axis is that frame's z after the
  /// internal axis turn), [n+1] the end effector.
  [[nodiscard]] std::vector<Frame> frames(const JointVector& q) const;
  /// The robot's own frames (Robot::Body::frame numbering, without the internal axis turn) into `out`, which must
  /// hold dof() + 2 frames: [0] the base, [i] joint i's frame after its motion, [n+1] the end effector. No allocation.
  void body_frames(const JointVector& q, std::vector<Frame>& out) const;
  /// Geometric Jacobian [v; ω] of the end-effector origin in the base frame (rows: m/s then rad/s).
  [[nodiscard]] Jacobian jacobian(const JointVector& q) const;
  /// True when every q_i lies inside [lower_i, upper_i] (with absolute tolerance tol).
  [[nodiscard]] bool within_limits(const JointVector& q, double tol = 1e-12) const;
  /// Sum of the chain's fixed translation lengths [m] (≥ 0.001): the scale of IK tolerances.
  [[nodiscard]] double length_scale() const { return length_scale_; }

  /// Joint i's placement in the internal frames (its parent's internal frame → its own before the motion).
  struct Link {
    Eigen::Matrix3d R;  ///< placement rotation, axis turned onto z
    Eigen::Vector3d p;  ///< placement translation [m]
    bool prismatic;
  };
  [[nodiscard]] const Link& link(std::size_t i) const { return links_[i]; }
  /// Joint i's internal frame → the robot's frame i (A_iᵀ, a rotation).
  [[nodiscard]] const Eigen::Matrix3d& turn(std::size_t i) const { return turn_[i]; }
  /// The end-effector frame in the last joint's internal frame.
  [[nodiscard]] Frame internal_tool() const;

 private:
  Robot robot_;
  std::vector<Link> links_;
  std::vector<Eigen::Matrix3d> turn_;  ///< A_iᵀ per joint: internal frame i → the robot's frame i
  Eigen::Matrix3d tool_R_;
  Eigen::Vector3d tool_p_;
  double length_scale_ = 1.0;
};

/// Fixed-axis X-Y-Z roll-pitch-yaw: R = Rz(yaw)·Ry(pitch)·Rx(roll), as in ROS.
Eigen::Matrix3d rpy_to_matrix(const Eigen::Vector3d& rpy);
Eigen::Vector3d matrix_to_rpy(const Eigen::Matrix3d& R);
Frame pose_from_xyz_rpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);

/// Numerical rank of the Jacobian (singular values above tol·σ_max).
int jacobian_rank(const Jacobian& J, double tol = 1e-9);

}  // namespace armtraj::robot
