#pragma once
/// @file error.hpp
/// The library's two error types. An InputError is the user's: a task field, a file or a value out of
/// range; its message names the field (task-file key, e.g. "limits.velocity") and the value, never a CLI
/// flag — the CLI maps fields to its flags. An OutputError is a result that could not be written (disk
/// full, I/O error). The CLI prints what() as one line and exits 2 (input) or 1 (output).
#include <stdexcept>
#include <string>

namespace armtraj {

class InputError : public std::runtime_error {
 public:
  /// `message` should start with the field it concerns ("seeds: 0, expected at least 1").
  explicit InputError(const std::string& message, std::string field = {})
      : std::runtime_error(message), field_(std::move(field)) {}
  /// The task field (or option) the error is about, when the thrower knew it; "" otherwise.
  [[nodiscard]] const std::string& field() const { return field_; }

 private:
  std::string field_;
};

/// A result could not be written: the previous results are left as they were.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace armtraj
