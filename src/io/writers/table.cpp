// The output writers: a new output is its own file plus its lines here.
#include <fmt/format.h>

#include "armtraj/error.hpp"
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
      {"csv", write_ee_waypoints_csv},
      {"csv", write_convergence_csv},
      {"plots", write_plots},
      {"json", write_summary},  // last: it lists every file written
  };
  return t;
}
}  // namespace writers

std::vector<std::string> output_names() {
  return {"csv", "ros", "json", "plots"};
}

WriteReport write_plan(const plan::PlanOutput& out, OutputFolder& folder, const WriteOptions& opt) {
  const auto names = output_names();
  for (const auto& o : opt.outputs)
    if (std::find(names.begin(), names.end(), o) == names.end())
      throw InputError(fmt::format("outputs: value '{}' is not an output, expected csv, ros, json or plots", o),
                       "outputs");
  auto selected = opt.outputs;
  if (selected.count("plots")) selected.insert("csv");  // the plots read the csv files
  writers::Context c{out, {}, out.all_results(), {}};
  for (const auto& j : out.task.robot.joints) c.names.push_back(j.name);
  WriteReport rep;
  for (const auto* r : c.results) {
    c.warnings.push_back(limit_violation(*r, out.limits, c.names));
    if (!c.warnings.back().empty()) rep.notes.push_back(fmt::format("{}: {}", r->optimizer, c.warnings.back()));
  }
  for (std::size_t r = 0; r < c.results.size(); ++r)
    for (const auto& w : writers::result_files())
      if (selected.count(w.output)) w.write(c, r, folder);
  for (const auto& w : writers::plan_files())
    if (selected.count(w.output)) w.write(c, folder, rep);
  if (!selected.count("json")) {
    rep.files = folder.files();
    rep.summary = summary_text(out, rep.files);
  }
  return rep;
}

}  // namespace armtraj::io
