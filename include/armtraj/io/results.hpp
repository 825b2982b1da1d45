#pragma once
/// @file results.hpp
/// Writing a plan: trajectory CSVs, summary.json, ROS trajectory_msgs/JointTrajectory YAML and
/// gnuplot PNGs — into a temporary folder beside the destination, moved into place only when complete.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "armtraj/plan/planner.hpp"

namespace armtraj::io {

/// CSV header `t,q1..qn,qd1..qdn,qdd1..qddn`, preceded by a `#` line with the units; values are
/// printed in the shortest form that reads back to the same double.
void write_trajectory_csv(const std::string& path, const std::vector<trajectory::Sample>& samples);

/// The ROS 2 trajectory_msgs/JointTrajectory layout: joint_names, points with positions,
/// velocities, accelerations and time_from_start {sec, nanosec}.
void write_ros_trajectory(const std::string& path, const std::vector<std::string>& joint_names,
                          const std::vector<trajectory::Sample>& samples);

/// summary.json: every figure of the table, the task, settings, seed and program version.
nlohmann::json summary_json(const plan::PlanOutput& out);

struct WriteOptions {
  bool plots = true;  ///< render PNGs with gnuplot when it is installed
};

struct WriteReport {
  std::vector<std::string> files;  ///< written, relative to the destination folder
  std::vector<std::string> notes;  ///< e.g. "gnuplot not found: no plots"
};

/// Writes everything into `dir` atomically: a sibling temporary folder is filled, then renamed onto
/// `dir` (an existing `dir` is replaced only then). Throws InputError when `dir` cannot be created.
WriteReport write_plan(const plan::PlanOutput& out, const std::string& dir, const WriteOptions& opt = {});

/// True when a `gnuplot` executable is on PATH.
bool have_gnuplot();
/// Runs gnuplot on a script file; returns false on failure.
bool run_gnuplot(const std::string& script_path);

}  // namespace armtraj::io
