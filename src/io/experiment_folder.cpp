#include "armtraj/io/experiment_folder.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "armtraj/experiment/report.hpp"
#include "armtraj/io/error.hpp"
#include "armtraj/io/gnuplot.hpp"
#include "armtraj/io/task_file.hpp"
#include "armtraj/io/viewer.hpp"
#include "armtraj/version.hpp"

namespace fs = std::filesystem;

namespace armtraj::io {

namespace {
std::string read_text(const fs::path& path, const std::string& what) {
  std::ifstream f(path);
  if (!f) throw InputError(fmt::format("{}: cannot open ({})", path.string(), what));
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

struct Shard {
  std::size_t seeds = 0, index = 0, count = 0, records = 0;
  std::string task, task_file;
};

Shard read_shard(const std::string& d) {
  const auto text = read_text(fs::path(d) / "shard.json", "no shard.json: not an experiment shard folder");
  nlohmann::json meta;
  try {
    meta = nlohmann::json::parse(text);
  } catch (const std::exception&) {
    throw InputError(fmt::format("{}/shard.json: malformed JSON", d));
  }
  Shard s;
  try {
    s.seeds = meta.at("seeds").get<std::size_t>();
    s.index = meta.at("shard").at(0).get<std::size_t>();
    s.count = meta.at("shard").at(1).get<std::size_t>();
    s.records = meta.at("records").get<std::size_t>();
    s.task = meta.at("task").get<std::string>();
    if (meta.contains("task_file")) s.task_file = meta.at("task_file").get<std::string>();
  } catch (const nlohmann::json::exception&) {
    throw InputError(fmt::format(
        "{}/shard.json: expected seeds, shard [k, n], records and task as written by armtraj experiment", d));
  }
  if (s.seeds == 0 || s.count == 0 || s.index == 0 || s.index > s.count)
    throw InputError(fmt::format("{}/shard.json: shard {}/{} of {} seeds is not valid", d, s.index, s.count, s.seeds));
  return s;
}
}  // namespace

std::vector<experiment::RunRecord> run_experiment(const plan::Task& task, const experiment::Options& opt,
                                                  OutputFolder& folder, const experiment::Progress& progress) {
  const auto recs = experiment::run(task, opt, progress);
  if (opt.shard_count != 1) folder.write("runs.csv", experiment::records_csv(recs));
  const nlohmann::json meta = {{"program", "armtraj"},  {"version", kVersion},
                               {"task", task.name},     {"task_file", opt.task_file},
                               {"seeds", opt.seeds},    {"shard", {opt.shard_index, opt.shard_count}},
                               {"records", recs.size()}};
  folder.write("shard.json", meta.dump(2) + "\n");
  if (opt.shard_count == 1) write_experiment_report(task, recs, opt.seeds, folder, opt.plots, progress);
  return recs;
}

std::vector<experiment::RunRecord> run_experiment(const plan::Task& task, const experiment::Options& opt,
                                                  const std::string& out, const experiment::Progress& progress) {
  OutputFolder folder(out, out);
  auto recs = run_experiment(task, opt, folder, progress);
  folder.commit();
  return recs;
}

void merge_experiment(const std::vector<std::string>& dirs, OutputFolder& folder, bool plots,
                      const experiment::Progress& progress) {
  if (dirs.empty()) throw InputError("experiment merge: no shard folders given");
  std::vector<experiment::RunRecord> all;
  std::optional<Shard> first;
  std::set<std::size_t> shards;
  for (const auto& d : dirs) {
    const Shard s = read_shard(d);
    if (first && (s.count != first->count || s.seeds != first->seeds || s.task != first->task))
      throw InputError(fmt::format("{}: shard {}/{} of task '{}' with {} seeds does not match the others", d, s.index,
                                   s.count, s.task, s.seeds));
    if (!first) first = s;
    if (!shards.insert(s.index).second)
      throw InputError(fmt::format("{}: shard {}/{} given twice", d, s.index, s.count));
    const auto path = fs::path(d) / "runs.csv";
    auto r = experiment::parse_records(read_text(path, "not a shard output folder?"), path.string());
    if (r.size() != s.records)
      throw InputError(fmt::format("{}/runs.csv: {} records, shard.json says {} (truncated or edited file?)", d,
                                   r.size(), s.records));
    all.insert(all.end(), r.begin(), r.end());
  }
  if (shards.size() != first->count)
    throw InputError(fmt::format("experiment merge: {} of {} shards given", shards.size(), first->count));
  write_experiment_report(first->task_file.empty() ? plan::paper_task() : load_task(first->task_file), all,
                          first->seeds, folder, plots, progress);
}

void merge_experiment(const std::vector<std::string>& dirs, const std::string& out, bool plots,
                      const experiment::Progress& progress) {
  OutputFolder folder(out, out);
  merge_experiment(dirs, folder, plots, progress);
  folder.commit();
}

void write_experiment_report(const plan::Task& task, std::vector<experiment::RunRecord> recs, std::size_t seeds,
                             OutputFolder& folder, bool plots, const experiment::Progress& progress) {
  const experiment::Tables tables(task, std::move(recs), seeds);
  folder.write("runs.csv", experiment::records_csv(tables.records()));
  if (progress) progress("writing tables, figures and report.md");
  for (const auto& [name, text] : tables.csv_files()) folder.write(name, text);
  std::vector<std::string> pngs;
  if (plots && have_gnuplot()) {
    const auto fig = experiment::figures_script(tables);
    pngs = fig.files;
    std::vector<std::string> produced;
    if (!render_gnuplot(folder, "figures.gp", fig.script, fig.files, true, &produced)) pngs = produced;
  }
  folder.write("report.md", experiment::report_markdown(tables, pngs));
  folder.write("report.html", experiment_page(tables));
}

}  // namespace armtraj::io
