#pragma once
/// @file dynamics.hpp
/// Rigid-body dynamics of a serial arm with a fixed base: τ = M(q)q̈ + C(q, q̇)q̇ + g(q) + friction
/// (docs/method.md §16).
/// Inverse dynamics by the recursive Newton–Euler algorithm (eq. 16.1–16.4), the mass matrix by composite rigid
/// bodies (eq. 16.5), both without allocation for up to kStackJoints joints, and a certified enclosure of τ over boxes
/// of states by the same recursion in interval arithmetic (eq. 16.6). SI units: N·m (revolute), N (prismatic).
#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "armtraj/robot/kinematics.hpp"
#include "armtraj/robot/robot.hpp"

namespace armtraj::robot {

/// Standard gravity down the base z axis [m/s²] (the task's default).
inline const Eigen::Vector3d kStandardGravity{0.0, 0.0, -9.80665};

/// Chains up to this many joints are computed in stack buffers (no allocation); longer ones allocate per call.
inline constexpr std::size_t kStackJoints = 16;

/// A box of joint values: per joint [lo, hi] (both arrays of dof() entries).
struct JointBox {
  const double* lo;
  const double* hi;
};

/// The dynamics model of one robot with one payload, built once (Pinocchio-style Model + Data in one const object;
/// every method is const and thread-safe).
class Dynamics {
 public:
  /// `gravity`: the gravitational acceleration in the base frame [m/s²]; `payload`: a body held at the end effector,
  /// in the end-effector frame (merged into the last link). Throws std::invalid_argument for a non-finite gravity or an
  /// invalid payload.
  explicit Dynamics(const Kinematics& kin, const Eigen::Vector3d& gravity = kStandardGravity,
                    const Inertial& payload = {});

  [[nodiscard]] std::size_t dof() const { return links_.size(); }
  [[nodiscard]] const Eigen::Vector3d& gravity_vector() const { return gravity_; }

  /// τ(q, q̇, q̈) with friction (eq. 16.4); every array has dof() entries. No allocation (dof() ≤ kStackJoints).
  void inverse_dynamics(const double* q, const double* qd, const double* qdd, double* tau) const;
  [[nodiscard]] Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                                 const Eigen::VectorXd& qdd) const;
  /// M(q) with the armatures on its diagonal (eq. 16.5), into the dof()×dof() matrix `M`. No allocation.
  void mass_matrix(const double* q, Eigen::Ref<Eigen::MatrixXd> M) const;
  [[nodiscard]] Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) const;
  /// g(q): the torque that holds the arm still at q (no friction).
  [[nodiscard]] Eigen::VectorXd gravity(const Eigen::VectorXd& q) const;
  /// C(q, q̇)q̇: the Coriolis and centrifugal torque (no gravity, no friction).
  [[nodiscard]] Eigen::VectorXd coriolis(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const;
  /// Viscous and Coulomb friction at q̇ (sign(0) = 0).
  [[nodiscard]] Eigen::VectorXd friction(const Eigen::VectorXd& qd) const;

  /// The torque along a path q(s) in terms of x = ṡ² and u = s̈ (the `topp` method, eq. 17.2): since q̇ = q′ṡ
  /// and q̈ = q′u + q″x, τ = a·u + b·x + c + friction with a = M(q)q′, b = M(q)q″ + C(q, q′)q′,
  /// c = g(q), q′ = dq/ds (`qs`), q″ = d²q/ds² (`qss`). Arrays of dof() entries; no allocation
  /// (dof() ≤ kStackJoints).
  void path_torque(const double* q, const double* qs, const double* qss, double* a, double* b, double* c) const;
  /// Joint j's viscous [N·m·s/rad or N·s/m] and Coulomb [N·m or N] friction coefficients.
  [[nodiscard]] double viscous(std::size_t j) const { return links_[j].viscous; }
  [[nodiscard]] double coulomb(std::size_t j) const { return links_[j].coulomb; }
  /// An enclosure [lo, hi] of τ_i(q, q̇, q̈) over every state in the boxes (eq. 16.6): interval Newton–Euler,
  /// widened by 1e-9 relative for rounding. Coulomb friction contributes [−F, F] where the velocity box holds 0.
  void torque_bounds(JointBox q, JointBox qd, JointBox qdd, double* lo, double* hi) const;

 private:
  struct Link {
    Eigen::Matrix3d R;  ///< parent internal frame → this joint's internal frame before the motion
    Eigen::Vector3d p;  ///< origin in the parent internal frame [m]
    bool prismatic = false;
    double mass = 0;            ///< [kg]
    Eigen::Vector3d com;        ///< in the internal frame [m]
    Eigen::Vector3d h;          ///< first moment mass·com [kg·m]
    Eigen::Matrix3d inertia;    ///< about the centre of mass, internal axes [kg·m²]
    Eigen::Matrix3d inertia_o;  ///< about the frame origin, internal axes [kg·m²]
    double armature = 0, viscous = 0, coulomb = 0;
  };
  template <class S>
  void rnea(const S* q, const S* qd, const S* qdd, const Eigen::Vector3d& gravity, bool with_friction, S* tau) const;
  std::vector<Link> links_;
  Eigen::Vector3d gravity_;
};

}  // namespace armtraj::robot
