#pragma once
/// @file urdf_file.hpp
/// URDF robot descriptions (read with urdfdom): one serial chain from a base link to a tip link — any two links of
/// the tree: the chain runs up from the base to their common ancestor and down to the tip, as KDL's tree-to-chain
/// does, so UR's `base` frame (a sibling of `base_link`) can be the base. Units are URDF's own, SI: metres, radians
/// (docs/file-formats.md). The base link's name is the frame positions are given in (ROS header.frame_id).
#include <string>

#include "armtraj/io/robot_file.hpp"
#include "armtraj/robot/robot.hpp"

namespace armtraj::io {

/// Reads a URDF file. Fixed joints are folded into the next placement (or the tool), revolute, continuous and
/// prismatic joints become robot joints with the URDF's ranges and velocity limits (no acceleration: URDF has none;
/// task files give it). Throws InputError naming the file and the element for malformed XML, an unknown base or tip,
/// several leaves, a closed loop, a mimic joint, a floating or planar joint, a missing
/// limit, or a .xacro file.
robot::Robot load_urdf(const std::string& path, const ChainEnds& ends = {});
/// The same for XML already read (`path` names it in messages).
robot::Robot load_urdf_text(const std::string& xml, const std::string& path, const ChainEnds& ends = {});

}  // namespace armtraj::io
