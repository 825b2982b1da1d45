#pragma once
// The command line of `armtraj`: flags and their values, parsed without doing anything (so the fuzzer can
// drive it), and the strict value parsers every command uses.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "armtraj/io/robot_file.hpp"

namespace armtraj::cli {

inline constexpr std::uint64_t kMaxWorkspaceSamples = 10'000'000;
inline constexpr std::uint64_t kMaxSeeds = 10'000;
inline constexpr std::uint64_t kMaxStudyTasks = 10'000'000;

/// Writes a message to stderr. A failed write (stderr closed, /dev/full) is ignored: the exit code still tells,
/// and a message about a message cannot be written either.
template <class... T>
void say(fmt::format_string<T...> format, T&&... args) noexcept {
  try {
    const std::string s = fmt::format(format, std::forward<T>(args)...);
    (void)std::fwrite(s.data(), 1, s.size(), stderr);
  } catch (...) {
  }
}

/// Throws InputError for an option given with an empty value (`--seed ""`): never silently the default.
void refuse_empty_values(const CLI::App& app);

/// Text safe to print on one line: control characters shown as escapes.
std::string one_line(const std::string& s);
/// JSON text (2-space indent); invalid UTF-8 (e.g. in a path) is replaced, never an exception.
std::string dump(const nlohmann::json& j);
/// A decimal integer in [lo, hi]: no sign, no spaces, no trailing characters, no overflow (InputError).
std::uint64_t parse_count(const std::string& flag, const std::string& text, std::uint64_t lo, std::uint64_t hi,
                          const std::string& how_to_raise = {});
/// Exactly `expected` (0: any number of) finite numbers separated by commas (InputError naming the flag).
std::vector<double> parse_list(const std::string& flag, const std::string& text, std::size_t expected);
/// Worker threads: 0 = all cores; more than the machine has are capped, with a note unless quiet.
unsigned effective_jobs(const std::string& flag, std::uint64_t jobs, bool quiet);
/// The default results folder of a task: results/<name> reduced to a safe file name.
std::string default_out(const std::string& name);

struct PlanArgs {
  std::string task, optimizer = "all", mode, method, out, seed, outputs, robot_file, wind_up, wind_up_starts,
                    ros_period, cell, clearance, jobs;
  io::ChainEnds robot_ends;
  bool json = false, quiet = false, no_plots = false, avoid = false;
};
struct ExperimentArgs {
  std::string task, shard = "1/1", out, seeds = "30", jobs = "0", robot_file;
  io::ChainEnds robot_ends;
  bool quiet = false, no_plots = false;
  std::vector<std::string> merge_dirs;
};
struct StudyArgs {
  std::string tasks = "1000", seed = "1", shard = "1/1", jobs = "0", smooth_share = "0", out;
  bool quiet = false;
  std::vector<std::string> merge_dirs;
};

struct Args {
  std::string robot_file, qtext, xyz, rpy, from, out;
  io::ChainEnds robot_ends;  ///< --base / --tip
  bool json = false, quiet = false;
  std::string samples = "30000", seed = "1";
  PlanArgs plan;
  ExperimentArgs experiment;
  std::string study_tasks = "1000", study_seed = "1", study_jobs = "0", study_out, study_distribution = "wide",
              study_wind_up = "forbid", study_wind_up_starts;
  bool study_quiet = false, study_no_reference = false;
  StudyArgs reliability;
  std::string view_dir;  ///< armtraj view DIR
};

struct Commands {
  CLI::App *fk = nullptr, *ik = nullptr, *workspace = nullptr, *plan = nullptr, *experiment = nullptr, *merge = nullptr,
           *study = nullptr, *reliability = nullptr, *reliability_merge = nullptr, *view = nullptr;
};

/// "k/n" with 1 <= k <= n <= max (InputError naming the flag).
std::pair<std::size_t, std::size_t> parse_shard(const std::string& flag, const std::string& text, std::uint64_t max);
/// A number in [lo, hi] (InputError naming the flag).
double parse_number(const std::string& flag, const std::string& text, double lo, double hi);
/// --ros-period: "knots" (0) or a period [s] within the task's period bounds.
double ros_period(const std::string& flag, const std::string& text);

/// The message of a library InputError with its task field named as the flag that sets it, when the
/// message starts with a field this command line has a flag for ("seeds: 0, …" → "--seeds: 0, …").
std::string with_flag(const std::string& message, const std::string& field);

/// Adds every subcommand and flag to `app`, bound to `a`.
Commands define(CLI::App& app, Args& a);

/// Checks the values of the given flags that CLI11 stores as text (counts, seeds, lists): InputError.
void check_values(const Args& a, const Commands& c);

}  // namespace armtraj::cli
