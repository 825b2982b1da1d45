#pragma once
/// @file robot.hpp
/// The robot model: Denavit–Hartenberg parameters, joint ranges and joint limits (paper Section 2,
/// Tables 1–2). Lengths are in millimetres, angles in radians, time in seconds.
#include <optional>
#include <string>
#include <vector>

#include "armtraj/util/names.hpp"

namespace armtraj::robot {

/// Which DH convention the parameter table uses.
enum class DhConvention {
  Standard,  ///< frame i = Rz(θ_i)·Tz(d_i)·Tx(a_i)·Rx(α_i); row i holds α_i, a_i, d_i.
  Modified,  ///< Craig's: frame i = Rx(α_{i−1})·Tx(a_{i−1})·Rz(θ_i)·Tz(d_i) (paper eq. 1).
};

enum class JointType { Revolute, Prismatic };

/// One joint of a serial arm: its DH row, range and kinematic limits.
struct Joint {
  std::string name;  ///< e.g. "joint1"
  JointType type = JointType::Revolute;
  double alpha = 0.0;                 ///< link twist [rad] (α_i standard, α_{i−1} modified)
  double a = 0.0;                     ///< link length [mm] (a_i standard, a_{i−1} modified)
  double d = 0.0;                     ///< joint distance [mm] (variable for prismatic joints)
  double offset = 0.0;                ///< θ (revolute, [rad]) or d (prismatic, [mm]) at q = 0
  double lower = -3.141592653589793;  ///< position range lower end [rad] or [mm]
  double upper = 3.141592653589793;   ///< position range upper end [rad] or [mm]
  double max_velocity = 1.0;          ///< [rad/s] or [mm/s], > 0
  double max_acceleration = 1.0;      ///< [rad/s²] or [mm/s²], > 0
  std::optional<double> max_jerk;     ///< [rad/s³] or [mm/s³], > 0 when given
};

/// A serial arm. Plain data; call validate() before use.
struct Robot {
  std::string name = "robot";
  DhConvention convention = DhConvention::Standard;
  std::vector<Joint> joints;

  [[nodiscard]] std::size_t dof() const { return joints.size(); }
  /// Throws std::invalid_argument naming the joint, the field, the value and what is expected.
  void validate() const;
};

/// The paper's 6-axis casting-sorting arm: Table 1 read as standard DH (see docs/decisions.md,
/// errata item 5), Table 2 ranges, velocity and acceleration limits.
Robot paper_robot();

const char* to_string(DhConvention c);

}  // namespace armtraj::robot

template <>
struct armtraj::util::EnumNames<armtraj::robot::JointType> {
  static constexpr std::string_view what = "a joint type";
  static constexpr std::array<std::pair<robot::JointType, std::string_view>, 2> table{
      {{robot::JointType::Revolute, "revolute"}, {robot::JointType::Prismatic, "prismatic"}}};
};

template <>
struct armtraj::util::EnumNames<armtraj::robot::DhConvention> {
  static constexpr std::string_view what = "a DH convention";
  static constexpr std::array<std::pair<robot::DhConvention, std::string_view>, 2> table{
      {{robot::DhConvention::Standard, "standard"}, {robot::DhConvention::Modified, "modified"}}};
};
