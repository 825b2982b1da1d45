#pragma once
/// @file experiment.hpp
/// The paper's experiment (Section 5.3–5.4, Tables 4–7, Figs. 9 and 11) with many seeds, equal
/// budgets, certified optima and rank tests. Runs can be spread over threads (identical results) and
/// over machines (shards, merged into the same report).
#include <functional>
#include <string>
#include <vector>

#include "armtraj/io/output_folder.hpp"
#include "armtraj/plan/task.hpp"

namespace armtraj::plan {

struct ExperimentOptions {
  std::size_t seeds = 30;                  ///< seeds 1..seeds
  unsigned jobs = 1;                       ///< worker threads (results do not depend on it)
  std::size_t shard_index = 1;             ///< k of k/n: this shard runs the seeds s with (s − 1) mod n = k − 1
  std::size_t shard_count = 1;             ///< n of k/n
  std::string out = "results/experiment";  ///< used by the overloads that open the folder themselves
  bool plots = true;
  std::string task_file;  ///< recorded in shard.json so that a merge can reload the task ("" = built-in)
};

/// One optimizer run of the experiment.
struct RunRecord {
  std::string mode;       ///< per-joint | synchronized
  std::string config;     ///< e.g. "50x50", "50x100", "70x50", "it30", "budget", "safe30"
  std::string algorithm;  ///< gkso | pso | ipso
  std::size_t seed = 0;
  int group = -1;              ///< joint index (per-joint) or −1 (synchronized)
  double final_time = 0;       ///< best total time [s]
  double first_iteration = 0;  ///< best after iteration 1 [s]
  std::size_t evaluations = 0;
  double runtime_ms = 0;
  std::vector<double> x;      ///< best durations [s]
  std::vector<double> curve;  ///< best per iteration ("50x50") or per 100 evaluations ("budget"); else empty
};

using ExperimentProgress = std::function<void(const std::string&)>;

/// Runs this shard's part of the experiment and stages raw records (runs.csv) in `folder` (the caller commits);
/// an unsharded run (1/1) also writes the report. Returns the records.
std::vector<RunRecord> run_experiment(const Task& task, const ExperimentOptions& opt, io::OutputFolder& folder,
                                      const ExperimentProgress& progress = {});

/// The same, into the armtraj results folder options.out (opened, written and committed here).
std::vector<RunRecord> run_experiment(const Task& task, const ExperimentOptions& opt,
                                      const ExperimentProgress& progress = {});

/// Reads the raw records of shard folders and writes the same report an unsharded run writes.
/// Throws io::InputError when a folder is not a shard output or the shards do not cover the seeds.
void merge_experiment(const std::vector<std::string>& shard_dirs, io::OutputFolder& folder, bool plots = true,
                      const ExperimentProgress& progress = {});

/// The same, into the armtraj results folder `out` (opened, written and committed here).
void merge_experiment(const std::vector<std::string>& shard_dirs, const std::string& out, bool plots = true,
                      const ExperimentProgress& progress = {});

/// Writes the tables (CSV), figures (PNG) and report.md for a complete set of records.
void write_experiment_report(const Task& task, std::vector<RunRecord> records, std::size_t seeds,
                             io::OutputFolder& folder, bool plots, const ExperimentProgress& progress = {});

/// Two-sided Wilcoxon rank-sum (Mann–Whitney) test, normal approximation with tie correction.
struct RankSum {
  double u = 0, z = 0, p = 1;
};
RankSum wilcoxon_rank_sum(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace armtraj::plan
