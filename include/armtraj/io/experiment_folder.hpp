#pragma once
/// @file experiment_folder.hpp
/// The experiment's files (experiment/): a shard's raw records (runs.csv, shard.json), the merge of shard
/// folders, and the report (tables as CSV, figures as PNG, report.md) in an armtraj results folder.
#include <string>
#include <vector>

#include "armtraj/experiment/runs.hpp"
#include "armtraj/io/output_folder.hpp"

namespace armtraj::io {

/// Runs this shard of the experiment and stages its files in `folder` (the caller commits): shard.json and
/// runs.csv; an unsharded run (1/1) also writes the report. Returns the records.
std::vector<experiment::RunRecord> run_experiment(const plan::Task& task, const experiment::Options& options,
                                                  OutputFolder& folder, const experiment::Progress& progress = {});
/// The same into the results folder `out` (opened, written and committed here).
std::vector<experiment::RunRecord> run_experiment(const plan::Task& task, const experiment::Options& options,
                                                  const std::string& out, const experiment::Progress& progress = {});

/// Reads the raw records of shard folders and stages the same report an unsharded run writes. Throws
/// InputError when a folder is not a shard output or the shards do not cover the seeds.
void merge_experiment(const std::vector<std::string>& shard_dirs, OutputFolder& folder, bool plots = true,
                      const experiment::Progress& progress = {});
void merge_experiment(const std::vector<std::string>& shard_dirs, const std::string& out, bool plots = true,
                      const experiment::Progress& progress = {});

/// Stages the tables (CSV), figures (PNG) and report.md for a complete set of records.
void write_experiment_report(const plan::Task& task, std::vector<experiment::RunRecord> records, std::size_t seeds,
                             OutputFolder& folder, bool plots, const experiment::Progress& progress = {});

}  // namespace armtraj::io
