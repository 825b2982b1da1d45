#pragma once
/// @file configuration.hpp
/// The arm configuration flags robot controllers use to tell IK branches apart (shoulder front/back, elbow up/down,
/// wrist sign), computed from the geometry of a configuration so that they mean the same on any serial arm.
#include <optional>
#include <string>

#include "armtraj/robot/kinematics.hpp"

namespace armtraj::robot {

/// A wanted configuration: each flag given, or free.
struct Configuration {
  /// Shoulder: the origin of the last joint's frame (fixed by the pose: the same for every IK branch) on the +x side of
  /// joint 1's frame after its motion (front; the DH convention's direction of the arm) or on the −x side (back).
  std::optional<bool> front;
  /// Elbow: which side of the line from joint 2's origin S to the wrist point W (joint 4's origin when axes 2–4 are
  /// parallel, as on a UR; else the wrist centre, joint 5's) the origin E of joint 3's frame is on: the sign of
  /// ((E − S) × (W − S))·z₂ along joint 2's axis, "up" being the side where, in the shoulder-front branch, the
  /// elbow is above the line. Like a controller's flag it follows the branch (shoulder back mirrors it). 3 joints.
  std::optional<bool> elbow_up;
  /// Wrist: the sign of sin q5 (positive: the wrist branch with q5 in [0, π] modulo 2π). Needs 5 joints.
  std::optional<bool> wrist_positive;
  [[nodiscard]] bool any() const { return front || elbow_up || wrist_positive; }
};

/// The flags of configuration q (all three given; those the arm is too short for are left free).
Configuration configuration_of(const Kinematics& kin, const JointVector& q);

/// True when q has every flag `wanted` gives (a flag within 1e-9 m or rad of its boundary matches both ways).
bool matches(const Kinematics& kin, const JointVector& q, const Configuration& wanted);

/// "shoulder front, elbow up, wrist positive" (the given flags).
std::string to_string(const Configuration& c);

}  // namespace armtraj::robot
