#pragma once
/// @file process.hpp
/// Running an external program without a shell: an argument vector, a working folder, no inherited
/// signal mask, standard streams from/to /dev/null, and a time limit.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace armtraj::io {

/// The absolute path of executable `name` found on PATH (no shell involved), or nothing.
std::optional<std::filesystem::path> find_program(const std::string& name);

struct ProcessResult {
  bool started = false;    ///< false when the program could not be started
  bool timed_out = false;  ///< killed after the time limit
  int exit_code = -1;      ///< exit status when it exited normally, else −1
};

/// Runs `program` with `args` (argv[1..]) in folder `cwd`, waiting at most `timeout_s` seconds
/// (then SIGKILL). Never throws for the child's failure.
ProcessResult run_program(const std::filesystem::path& program, const std::vector<std::string>& args,
                          const std::filesystem::path& cwd, double timeout_s);

/// Child processes currently running (for the signal cleanup).
std::vector<int> running_children();

}  // namespace armtraj::io
