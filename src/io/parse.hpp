#pragma once
// Internal: the parsers over the strict YAML reader (yaml-cpp stays out of the public headers).
#include <string>

#include "armtraj/plan/task.hpp"
#include "armtraj/robot/robot.hpp"
#include "io/yaml_reader.hpp"

namespace armtraj::io {

/// Reads a robot from a YAML mapping (also used for robots written inline in task files).
robot::Robot parse_robot(const YamlReader& r, const YAML::Node& n, const std::string& path);
/// Reads mass properties {mass [kg], com [m × length_unit], inertia {ixx, ixy, ixz, iyy, iyz, izz} [kg m²]}
/// (every key
/// optional, 0 when absent) and validates them, naming the field.
robot::Inertial parse_inertial(const YamlReader& r, const YAML::Node& n, const std::string& path,
                               double length_unit = 1.0, bool waypoint_span = false);
/// Reads a cell from a YAML mapping (a cell file's root, path "", or a task's inline `cell`); mesh files resolve
/// against `dir`; names are checked against `robot`'s bodies.
cell::Cell parse_cell(const YamlReader& r, const YAML::Node& n, const std::string& path, const std::string& dir,
                      const robot::Robot& robot);
/// Reads a task from a reader.
plan::Task parse_task(const YamlReader& r, const std::string& path);

}  // namespace armtraj::io
