#pragma once
/// @file urdf_file.hpp
/// URDF robot descriptions (read with urdfdom): one serial chain from a base link to a tip link. URDF lengths are
/// metres; armtraj works in millimetres, so translations, prismatic ranges and prismatic velocities are multiplied by
/// 1000 on import (docs/file-formats.md). Angles stay radians.
#include <string>

#include "armtraj/io/robot_file.hpp"
#include "armtraj/robot/robot.hpp"

namespace armtraj::io {

/// Reads a URDF file. Fixed joints are folded into the next placement (or the tool), revolute, continuous and
/// prismatic joints become robot joints with the URDF's ranges and velocity limits (no acceleration: URDF has none;
/// task files give it). Throws InputError naming the file and the element for malformed XML, an unknown base or tip,
/// several leaves, a tip not below the base, a closed loop, a mimic joint, a floating or planar joint, a missing
/// limit, or a .xacro file.
robot::Robot load_urdf(const std::string& path, const ChainEnds& ends = {});
/// The same for XML already read (`path` names it in messages).
robot::Robot load_urdf_text(const std::string& xml, const std::string& path, const ChainEnds& ends = {});

}  // namespace armtraj::io
