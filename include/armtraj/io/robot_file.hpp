#pragma once
/// @file robot_file.hpp
/// Robot files: DH tables in YAML (schema in docs/file-formats.md, example examples/paper_robot.yaml) and URDF
/// (io/urdf_file.hpp), chosen by a registry of formats keyed by file extension.
#include <functional>
#include <string>
#include <vector>

#include "armtraj/robot/robot.hpp"

namespace armtraj::io {

/// Which chain of a tree-shaped description (URDF) to use. Empty names choose the root and the single leaf.
struct ChainEnds {
  std::string base;  ///< base link name ("" = the tree's root)
  std::string tip;   ///< tip link name ("" = the only leaf below base; an error lists the leaves when several)
  /// Folders holding ROS packages, where a URDF mesh "package://pkg/file" is looked up as <folder>/pkg/file (in
  /// order; then the URDF's own folder's parents, as a checkout of the package would hold it).
  std::vector<std::string> package_path = {};
  [[nodiscard]] bool empty() const { return base.empty() && tip.empty(); }
};

/// One robot description format: its name, the file name endings it claims and its reader.
struct RobotFormat {
  std::string name;                     ///< "yaml", "urdf"
  std::vector<std::string> extensions;  ///< e.g. {".urdf"}; matched case-insensitively at the end of the path
  bool takes_chain_ends = false;        ///< whether --base/--tip apply
  std::function<robot::Robot(const std::string& path, const ChainEnds& ends)> load;
};

/// The registered formats (yaml, urdf, and xacro, which only explains how to expand the file).
const std::vector<RobotFormat>& robot_formats();
/// Registers another format (its extensions checked after the built-in ones); throws std::invalid_argument on a taken
/// name or a missing reader.
void add_robot_format(RobotFormat format);

/// Reads and validates a robot file in the format its name (or, for other names, its first character: '<' is
/// URDF) says; throws InputError naming file, line, field or element and problem.
robot::Robot load_robot(const std::string& path, const ChainEnds& ends = {});
/// The same for YAML text already read (`path` names it in messages).
robot::Robot load_robot_text(const std::string& text, const std::string& path);
/// Writes a DH-described robot back as YAML (used to ship examples/paper_robot.yaml and to test the round trip);
/// throws std::invalid_argument for a robot without a DH table.
std::string robot_to_yaml(const robot::Robot& robot);

}  // namespace armtraj::io
