#pragma once
// Internal: reading a robot or task file whole, with the checks every input format shares.
#include <string>

namespace armtraj::io {

/// The bytes of the regular file `path` (at most 16 MiB); InputError naming the file otherwise.
std::string read_input_file(const std::string& path);

}  // namespace armtraj::io
