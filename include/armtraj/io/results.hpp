#pragma once
/// @file results.hpp
/// Writing a plan into an armtraj results folder (io/output_folder.hpp): trajectory CSVs, summary.json,
/// ROS trajectory_msgs/JointTrajectory YAML and gnuplot PNGs. A trajectory that violates a limit carries a
/// first-line warning naming the limit in every file that holds it (and in summary.json's "warnings").
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "armtraj/io/output_folder.hpp"
#include "armtraj/plan/planner.hpp"

namespace armtraj::io {

/// CSV header `t,q1..qn,qd1..qdn,qdd1..qddn`, preceded by `#` lines (the warning, if any, then the units);
/// values are printed in the shortest form that reads back to the same double.
std::string trajectory_csv(const std::vector<trajectory::Sample>& samples, const std::string& warning = {});

/// The ROS 2 trajectory_msgs/JointTrajectory layout (written by yaml-cpp's emitter, names quoted):
/// joint_names, points with positions, velocities, accelerations and time_from_start {sec, nanosec}.
std::string ros_trajectory_yaml(const std::vector<std::string>& joint_names,
                                const std::vector<trajectory::Sample>& samples, const std::string& warning = {});

/// "" when result `r` is within `limits`, else "WARNING: this trajectory violates a limit: …" naming each.
std::string limit_violation(const plan::MethodResult& r, const std::vector<trajectory::JointLimits>& limits,
                            const std::vector<std::string>& joint_names);

/// summary.json: every figure of the table, the task, settings, seed and program version.
nlohmann::json summary_json(const plan::PlanOutput& out);

struct WriteOptions {
  bool plots = true;  ///< render PNGs with gnuplot when it is installed
};

struct WriteReport {
  std::vector<std::string> files;  ///< written, relative to the destination folder
  std::vector<std::string> notes;  ///< e.g. "gnuplot not found: no plots", limit warnings
  std::string summary;             ///< the text of summary.json
};

/// Stages every file of the plan in `folder` (the caller commits it).
WriteReport write_plan(const plan::PlanOutput& out, OutputFolder& folder, const WriteOptions& opt = {});

}  // namespace armtraj::io
