#pragma once
/// @file results.hpp
/// Writing a plan into an armtraj results folder (io/output_folder.hpp). Each output is its own writer file
/// under src/io/writers/ and one line in the writer table (src/io/writers/table.cpp):
///   csv   — trajectory_<r>.csv (t, q, q̇, q̈ per joint), ee_path_<r>.csv, waypoints_<r>.csv, ee_waypoints.csv,
///           convergence.csv
///   ros   — ros_joint_trajectory_<r>.yaml (ROS 2 trajectory_msgs/JointTrajectory)
///   json  — summary.json (every figure of the table, the task, settings, seed, version, file list)
///   plots — gnuplot PNGs (needs the csv files, so it adds them)
///   html  — viewer.html, the 3-D page of the arm moving through its cell with linked plots, and viewer_scene.json,
///           its data (io/viewer.hpp)
/// A trajectory that violates a limit carries a first-line warning naming the limit in every file that holds
/// it (and in summary.json's "warnings"). The writers only format what the planner returned (PlanOutput).
#include <set>
#include <string>
#include <vector>

#include "armtraj/io/output_folder.hpp"
#include "armtraj/plan/planner.hpp"

namespace armtraj::io {

/// CSV header `t,q_<name>…,qd_<name>…,qdd_<name>…` with the robot's joint names (CSV-quoted where needed),
/// preceded by `#` lines (the warning, if any, then the unit of every column: rad, rad/s, rad/s² for joints that
/// rotate, m, m/s, m/s² for prismatic ones); values are printed in the shortest form that reads back to the same
/// double.
std::string trajectory_csv(const robot::Robot& robot, const std::vector<trajectory::Sample>& samples,
                           const std::string& warning = {});

/// The ROS 2 trajectory_msgs/JointTrajectory layout (written by yaml-cpp's emitter, names quoted): header.frame_id
/// (the chain's base link), joint_names, points with positions, velocities, accelerations (SI: rad or m per joint,
/// as JointTrajectoryPoint means them) and time_from_start {sec, nanosec}.
std::string ros_trajectory_yaml(const robot::Robot& robot, const std::vector<trajectory::Sample>& samples,
                                const std::string& warning = {});

/// The points of the ROS file: the trajectory at its knots (Trajectory::knots: every piece end of every joint) and,
/// when `ros_period` > 0, also every `ros_period` seconds — times closer than 1 ns merged. Controllers interpolate
/// between the points; with the knots among them a cubic Hermite through positions and velocities is exact for the
/// piecewise-cubic methods (smooth, stop), so it keeps every limit.
std::vector<trajectory::Sample> ros_points(const trajectory::Trajectory& traj, double ros_period);

/// "" when result `r` is within `limits`, else "WARNING: this trajectory violates a limit: …" naming each.
std::string limit_violation(const plan::MethodResult& r, const std::vector<trajectory::JointLimits>& limits,
                            const robot::Robot& robot);

/// summary.json's text: the warnings first, then every figure, and `files` as the list of files written.
std::string summary_text(const plan::PlanOutput& out, const std::vector<std::string>& files);

/// The output names: csv, ros, json, plots, html.
std::vector<std::string> output_names();
/// "" when `name` is an output, else "value 'x' is not an output, expected csv, ros, json, plots or html".
std::string not_an_output(const std::string& name);

struct WriteOptions {
  std::set<std::string> outputs = {"csv", "ros", "json", "plots", "html"};  ///< which outputs to write (output_names())
};

struct WriteReport {
  std::vector<std::string> files;  ///< written, relative to the destination folder
  std::vector<std::string> notes;  ///< e.g. "gnuplot not found: no plots", limit warnings
  std::string summary;             ///< the text of summary.json (also when json is not written)
};

/// Stages the selected outputs of the plan in `folder` (the caller commits it). Throws InputError for an
/// unknown output name (field "outputs").
WriteReport write_plan(const plan::PlanOutput& out, OutputFolder& folder, const WriteOptions& opt = {});

}  // namespace armtraj::io
