#pragma once
/// @file runs.hpp
/// The runs of the paper's experiment (Section 5.3–5.4): every registered optimizer, in per-joint and
/// synchronized mode, over an iteration sweep, population sizes, an equal evaluation budget and 30 %
/// limits, for seeds 1..S, on the task's scheme. Runs can be spread over threads (identical results) and
/// over machines (shards: seed s belongs to shard ((s − 1) mod n) + 1).
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "armtraj/plan/task.hpp"
#include "armtraj/scheme/scheme.hpp"

namespace armtraj::experiment {

struct Options {
  std::size_t seeds = 30;       ///< seeds 1..seeds
  unsigned jobs = 1;            ///< worker threads (results do not depend on it)
  std::size_t shard_index = 1;  ///< k of k/n
  std::size_t shard_count = 1;  ///< n of k/n
  bool plots = true;
  std::string task_file;  ///< recorded in shard.json so that a merge can reload the task ("" = built-in)
  /// Throws InputError naming the field (seeds, shard, jobs) and the value.
  void validate() const;
};

/// One configuration of the sweep.
struct Config {
  std::string name;  ///< "50x50", "50x100", "70x50", "it30", …, "budget", "safe30", …
  std::size_t population, iterations;
  std::optional<std::size_t> budget;  ///< equal-budget run: this many evaluations for every optimizer
  bool safe = false;                  ///< limits at 30 % of the robot's maximum speed and acceleration (paper Table 6)
};
const std::vector<Config>& configs();
/// Iterations of the Table 6 / Fig. 11 sweep and the config that has them (task limits, then 30 %).
const std::vector<std::pair<std::size_t, std::string>>& sweep();
const std::vector<std::pair<std::size_t, std::string>>& safe_sweep();
inline constexpr std::size_t kBudget = 6000, kBudgetStep = 100;

/// One optimizer run.
struct RunRecord {
  std::string mode;       ///< per-joint | synchronized
  std::string config;     ///< a Config name
  std::string algorithm;  ///< a registered optimizer
  std::size_t seed = 0;
  int group = -1;              ///< joint index (per-joint) or −1 (synchronized)
  double final_time = 0;       ///< best total time [s]
  double first_iteration = 0;  ///< best after iteration 1 [s]
  std::size_t evaluations = 0;
  double runtime_ms = 0;
  std::vector<double> x;      ///< best decision vector (the segment durations for spline353 and bspline) [s]
  std::vector<double> curve;  ///< best per iteration ("50x50") or per 100 evaluations ("budget"); else empty
};
/// Order of the records in every file: mode, config, algorithm, group, seed.
bool key_less(const RunRecord& a, const RunRecord& b);

/// The limits of a run: the task's, or 30 % of the robot's maxima.
std::vector<trajectory::JointLimits> limits_for(const plan::Task& task, bool safe);
/// The scheme instance of group g (−1 = every joint) under the task's or the 30 % limits.
std::unique_ptr<scheme::Scheme> make_scheme(const plan::Task& task, int group, bool safe);

using Progress = std::function<void(const std::string&)>;

/// This shard's runs, sorted by key_less. Throws InputError for invalid options, or when the task's
/// method has its own solver (the experiment compares optimizers).
std::vector<RunRecord> run(const plan::Task& task, const Options& options, const Progress& progress = {});

/// runs.csv: a header and one line per record (`x` and `curve` as ';'-separated lists).
std::string records_csv(const std::vector<RunRecord>& records);
/// The records of a runs.csv text; throws InputError "<name>:<line>: …" for a malformed file.
std::vector<RunRecord> parse_records(const std::string& text, const std::string& name);

}  // namespace armtraj::experiment
