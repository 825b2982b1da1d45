#pragma once
/// @file error.hpp
/// Errors in the user's input (files, flags, values). The CLI prints what() as one line and exits 2.
#include <stdexcept>
#include <string>

namespace armtraj::io {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A result could not be written (disk full, I/O error): the CLI prints what() as one line and exits 1;
/// the previous results are left as they were.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Levenshtein distance, used to suggest the nearest valid key.
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace armtraj::io
