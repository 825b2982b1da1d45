#pragma once
/// @file report.hpp
/// The experiment's report.md and its gnuplot figures, from the tables. The paper's published numbers
/// (data/paper_tables.json) are set beside ours when the task is comparable with the paper's (6 joints,
/// 4 waypoints, the 3-5-3 scheme) and the optimizer is one the paper ran.
#include <string>
#include <vector>

#include "armtraj/experiment/tables.hpp"

namespace armtraj::experiment {

/// report.md; `figures` are the PNG files to show (those gnuplot produced).
std::string report_markdown(const Tables& tables, const std::vector<std::string>& figures);

/// The gnuplot script of the figures (Fig. 9 per mode over iterations and evaluations, Fig. 11) reading the
/// CSV tables from the working folder, and the PNG files it writes.
struct Figures {
  std::string script;
  std::vector<std::string> files;
};
Figures figures_script(const Tables& tables);

}  // namespace armtraj::experiment
