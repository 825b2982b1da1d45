// The output writers: a new output is its own file plus its lines here.
#include <fmt/format.h>

#include <algorithm>

#include "armtraj/error.hpp"
#include "armtraj/util/names.hpp"
#include "io/writers/writers.hpp"

namespace armtraj::io {

namespace writers {
const std::vector<ResultFile>& result_files() {
  static const std::vector<ResultFile> t = {
      {"csv", write_trajectory_csv},
      {"ros", write_ros_yaml},
      {"csv", write_ee_path_csv},
      {"csv", write_waypoints_csv},
  };
  return t;
}
const std::vector<PlanFile>& plan_files() {
  static const std::vector<PlanFile> t = {
      {"csv", write_ee_waypoints_csv}, {"csv", write_convergence_csv}, {"plots", write_plots},
      {"html", write_viewer},          {"json", write_summary},  // last: it lists every file written
  };
  return t;
}
}  // namespace writers

std::vector<std::string> output_names() {
  return {"csv", "ros", "json", "plots", "html"};
}

std::string not_an_output(const std::string& name) {
  const auto names = output_names();
  if (std::find(names.begin(), names.end(), name) != names.end()) return {};
  return fmt::format("value '{}' is not an output, expected {}", name, util::or_list(names));
}

WriteReport write_plan(const plan::PlanOutput& out, OutputFolder& folder, const WriteOptions& opt) {
  for (const auto& o : opt.outputs)
    if (const auto e = not_an_output(o); !e.empty()) throw InputError("outputs: " + e, "outputs");
  auto selected = opt.outputs;
  if (selected.count("plots")) selected.insert("csv");  // the plots read the csv files
  writers::Context c{out, {}, out.all_results(), {}, {}};
  for (const auto& j : out.task.robot.joints) c.names.push_back(j.name);
  for (const auto* r : c.results) {
    c.warnings.push_back(limit_violation(*r, out.limits, out.task.robot));
    if (!c.warnings.back().empty()) c.labelled.push_back(fmt::format("{}: {}", r->optimizer, c.warnings.back()));
  }
  WriteReport rep;
  rep.notes = c.labelled;
  for (std::size_t r = 0; r < c.results.size(); ++r)
    for (const auto& w : writers::result_files())
      if (selected.count(w.output)) w.write(c, r, folder);
  for (const auto& w : writers::plan_files())
    if (selected.count(w.output)) w.write(c, folder, rep);
  if (!selected.count("json")) {
    rep.files = folder.files();
    rep.summary = writers::summary_text(out, rep.files, c.labelled);
  }
  return rep;
}

}  // namespace armtraj::io
