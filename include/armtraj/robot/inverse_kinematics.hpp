#pragma once
/// @file inverse_kinematics.hpp
/// Inverse kinematics (paper Section 2.1): all analytic solutions for 6R arms with a spherical wrist
/// (Pieper's method on the Craig parameters derived from the joint axes, whatever the description), a numeric
/// multi-start damped-least-squares solver for any chain, and the selection rule "inside the ranges, minimal joint
/// motion".
#include <cstdint>
#include <optional>
#include <vector>

#include "armtraj/robot/kinematics.hpp"

namespace armtraj::robot {

struct IkSolution {
  JointVector q;               ///< joint values [rad]/[m]; revolute angles shifted by 2π into the range where possible
  bool within_limits = false;  ///< every q_i inside its range
};

/// True when the arm is 6R and its last three axes intersect in one point (a spherical wrist),
/// so that analytic_ik() applies.
bool has_spherical_wrist(const Kinematics& kin);

/// All distinct analytic solutions (up to 8, rotating joints modulo 2π) of FK(q) = target. Empty when the pose is
/// unreachable. Throws std::invalid_argument when !has_spherical_wrist(kin).
std::vector<IkSolution> analytic_ik(const Kinematics& kin, const Frame& target);

struct NumericIkOptions {
  int max_iterations = 100;     ///< per start
  int restarts = 96;            ///< at most this many seeded random starts after the given start
  int patience = 48;            ///< stop after this many starts in a row found no new solution
  double position_tol = 1e-13;  ///< [m]
  double rotation_tol = 1e-12;  ///< [rad]
  std::uint64_t seed = 1;       ///< seed of the random restarts
};

/// Levenberg–Marquardt / damped least squares with multi-start: from `start`, then from seeded random
/// configurations inside the ranges, until `restarts` or `patience` runs out. Returns every distinct solution found
/// (rotating joints compared modulo 2π), each shifted by 2π multiples towards `start`; empty when none converged.
std::vector<IkSolution> numeric_ik(const Kinematics& kin, const Frame& target, const JointVector& start,
                                   const NumericIkOptions& opt = {});

/// Every solution: analytic_ik() when has_spherical_wrist() (detected from the axes, not declared), numeric_ik()
/// otherwise. Rotating joints are shifted by 2π multiples to the in-range value nearest `near`; solutions inside the
/// ranges come first, nearest `near` first.
std::vector<IkSolution> inverse_kinematics(const Kinematics& kin, const Frame& target, const JointVector& near,
                                           const NumericIkOptions& opt = {});

/// Selection rule: among solutions inside the ranges, the one closest to `previous` in the
/// Euclidean joint distance (minimal joint motion); nullopt when none is inside the ranges.
std::optional<JointVector> select_solution(const std::vector<IkSolution>& solutions, const JointVector& previous);

/// Pose error: position distance [m] and rotation angle [rad] between FK(q) and target.
std::pair<double, double> pose_error(const Kinematics& kin, const JointVector& q, const Frame& target);

}  // namespace armtraj::robot
