#pragma once
// Internal: the writer table. A writer formats part of a PlanOutput into files of the results folder;
// per-result writers run for every result (baseline first), in table order, then the per-plan writers.
#include <functional>
#include <string>
#include <vector>

#include "armtraj/io/results.hpp"

namespace armtraj::io::writers {

/// What every writer gets: the plan, the joint names and each result's limit warning ("" when within).
struct Context {
  const plan::PlanOutput& out;
  std::vector<std::string> names;
  std::vector<const plan::MethodResult*> results;  ///< out.all_results()
  std::vector<std::string> warnings;               ///< per entry of `results`
  std::vector<std::string> labelled;  ///< "optimizer: warning" of each result that has one (summary, notes)
};

/// The unit of every joint's `order`-th derivative (0 position, 1 velocity, 2 acceleration): one unit when all joints
/// share it ("rad"), else one per joint in joint order ("m rad rad"). The CSV and ROS files' unit lines.
std::string joint_units(const robot::Robot& robot, int order);

/// summary.json's text with the warnings already computed (summary_text() computes them).
std::string summary_text(const plan::PlanOutput& out, const std::vector<std::string>& files,
                         const std::vector<std::string>& labelled_warnings);

struct ResultFile {
  const char* output;  ///< which output it belongs to ("csv", …)
  std::function<void(const Context&, std::size_t result, OutputFolder&)> write;
};
struct PlanFile {
  const char* output;
  std::function<void(const Context&, OutputFolder&, WriteReport&)> write;
};

const std::vector<ResultFile>& result_files();  // table.cpp
const std::vector<PlanFile>& plan_files();      // table.cpp

// The writers (one file each).
void write_trajectory_csv(const Context& c, std::size_t r, OutputFolder& f);       // trajectory_csv.cpp
void write_ee_path_csv(const Context& c, std::size_t r, OutputFolder& f);          // trajectory_csv.cpp
void write_waypoints_csv(const Context& c, std::size_t r, OutputFolder& f);        // trajectory_csv.cpp
void write_ee_waypoints_csv(const Context& c, OutputFolder& f, WriteReport& rep);  // trajectory_csv.cpp
void write_convergence_csv(const Context& c, OutputFolder& f, WriteReport& rep);   // trajectory_csv.cpp
void write_ros_yaml(const Context& c, std::size_t r, OutputFolder& f);             // ros_yaml.cpp
void write_plots(const Context& c, OutputFolder& f, WriteReport& rep);             // plots.cpp
void write_viewer(const Context& c, OutputFolder& f, WriteReport& rep);            // viewer_html.cpp
void write_summary(const Context& c, OutputFolder& f, WriteReport& rep);           // summary_json.cpp

}  // namespace armtraj::io::writers
