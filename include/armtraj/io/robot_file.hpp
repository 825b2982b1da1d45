#pragma once
/// @file robot_file.hpp
/// Robot files (YAML; schema in docs/file-formats.md, example examples/paper_robot.yaml).
#include <string>

#include "armtraj/robot/robot.hpp"

namespace armtraj::io {

/// Reads and validates a robot file; throws InputError naming file, line, field and problem.
robot::Robot load_robot(const std::string& path);
/// The same for text already read (`path` names it in messages).
robot::Robot load_robot_text(const std::string& text, const std::string& path);
/// Writes the schema back (used to ship examples/paper_robot.yaml and to test the round trip).
std::string robot_to_yaml(const robot::Robot& robot);

}  // namespace armtraj::io
