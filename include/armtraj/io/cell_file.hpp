#pragma once
/// @file cell_file.hpp
/// Cell descriptions (YAML: the task key `cell`, inline or a file; CLI --cell; schema in docs/file-formats.md, example
/// examples/cells/foundry.yaml). Lengths in metres, angles in radians.
#include <string>

#include "armtraj/cell/cell.hpp"
#include "armtraj/robot/robot.hpp"

namespace armtraj::io {

/// Reads a cell file for `robot` (the names of allowed_contacts are checked against its bodies). Mesh files resolve
/// against the cell file's folder. Throws InputError naming file:line:column, the object and the field.
cell::Cell load_cell(const std::string& path, const robot::Robot& robot);
/// The same for text already read (`path` names it in messages; mesh files resolve against its folder).
cell::Cell load_cell_text(const std::string& text, const std::string& path, const robot::Robot& robot);

}  // namespace armtraj::io
