#pragma once
/// @file cell.hpp
/// The robot's cell: fixed objects (floor, conveyor, bins, fence), the tool's geometry and the contacts allowed
/// (the problem; io/cell_file.hpp reads it, cell/clearance.hpp certifies a motion against it). SI units: metres.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "armtraj/geometry/shape.hpp"
#include "armtraj/robot/robot.hpp"

namespace armtraj::cell {

/// A fixed object of the cell, placed in the robot's base frame.
struct Object {
  std::string name;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< base frame → shape [m]
  geometry::Shape shape;
};

/// The part the tool holds (the casting) between two waypoints: from the instant the arm passes waypoint `from` (the
/// pick) to the instant it passes `to` (the place) it moves with the end effector; outside that span it is not
/// modelled (it rests on the conveyor or in the bin).
struct Part {
  robot::Body body;      ///< placed in the end-effector frame (frame dof() + 1 once attached)
  std::size_t from = 0;  ///< waypoint index of the pick
  std::size_t to = 0;    ///< waypoint index of the place, > from
};

/// Largest clearance a task may ask for [m].
inline constexpr double kMaxClearance = 1.0;

struct Cell {
  std::vector<Object> objects;
  /// The tool's solids (gripper, the casting it holds), each placed in the robot's end-effector frame (the TCP the
  /// robot file ends at); attach_tool() puts them on frame dof() + 1.
  std::vector<robot::Body> tool;
  /// The held part, if any (its name is one allowed_contacts may use).
  std::optional<Part> part;
  /// Pairs of names (objects, robot bodies, tool solids) whose contact is allowed (the gripper resting on the
  /// conveyor, the base on the floor).
  std::vector<std::array<std::string, 2>> allowed_contacts;
  /// Self-collision pairs of the robot's bodies never to check, in addition to those found at load.
  std::vector<std::array<std::string, 2>> ignored_self_pairs;

  /// Throws std::invalid_argument naming the object or pair and the field: names follow the name rule and are unique
  /// among objects, tool solids and the robot's bodies; shapes valid (a half-space only as an object); poses finite
  /// rigid transforms; every name of allowed_contacts / ignored_self_pairs known.
  void validate(const robot::Robot& robot) const;
  [[nodiscard]] bool empty() const { return objects.empty() && tool.empty(); }
};

/// The robot with the cell's tool attached: the tool's solids become bodies on the end-effector frame (dof() + 1).
robot::Robot attach_tool(robot::Robot robot, const Cell& cell);

}  // namespace armtraj::cell
