#include "cli.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <fmt/format.h>

#include <fmt/ranges.h>

#include "armtraj/io/error.hpp"
#include "armtraj/io/number.hpp"
#include "armtraj/optim/optimizer.hpp"
#include "armtraj/plan/task.hpp"
#include "armtraj/scheme/scheme.hpp"
#include "armtraj/util/parallel.hpp"
#include "armtraj/version.hpp"

namespace armtraj::cli {

void refuse_empty_values(const CLI::App& app) {
  for (const CLI::Option* o : app.get_options()) {
    if (o->get_type_size() == 0 || o->count() == 0) continue;  // a flag, or not given
    for (const auto& v : o->results())
      if (v.empty())
        throw io::InputError(fmt::format("{}: empty value, expected {}", o->get_name(),
                                         o->get_description().empty() ? "a value" : o->get_description()));
  }
  for (const CLI::App* sub : app.get_subcommands()) refuse_empty_values(*sub);
}

std::string one_line(const std::string& s) {
  std::string o;
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n')
      o += "\\n";
    else if (c == '\r')
      o += "\\r";
    else if (c == '\t')
      o += "\\t";
    else if (u < 0x20 || u == 0x7f)
      o += fmt::format("\\x{:02x}", u);
    else
      o += c;
  }
  return o;
}

std::string dump(const nlohmann::json& j) {
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::uint64_t parse_count(const std::string& flag, const std::string& text, std::uint64_t lo, std::uint64_t hi,
                          const std::string& how_to_raise) {
  const bool digits = !text.empty() && text.size() <= 20 &&
                      std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  std::uint64_t v = 0;
  bool overflow = false;
  if (digits)
    for (char c : text) {
      const std::uint64_t d = static_cast<std::uint64_t>(c - '0');
      if (v > (UINT64_MAX - d) / 10) overflow = true;
      v = v * 10 + d;
    }
  if (!digits || overflow)
    throw io::InputError(fmt::format("{} '{}': expected a whole number in {}..{}", flag, text, lo, hi));
  if (v < lo || v > hi)
    throw io::InputError(fmt::format("{} {}: out of range, expected {}..{}{}", flag, v, lo, hi, how_to_raise));
  return v;
}

std::vector<double> parse_list(const std::string& flag, const std::string& text, std::size_t expected) {
  std::vector<double> v;
  std::vector<std::string> items;
  for (std::size_t start = 0;;) {  // every comma separates two items: "1,2," has an empty third item
    const auto c = text.find(',', start);
    items.push_back(text.substr(start, c == std::string::npos ? std::string::npos : c - start));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  for (const auto& item : items) {
    const auto x = io::parse_number(item);
    if (!x)
      throw io::InputError(fmt::format(
          "{} '{}': '{}' is not a finite number, expected {}comma-separated numbers (such as 0.5, -2e-3, pi/2)", flag,
          text, item, expected ? fmt::format("{} ", expected) : std::string()));
    v.push_back(*x);
  }
  if (expected != 0 && v.size() != expected)
    throw io::InputError(fmt::format("{} '{}': {} values, expected {}", flag, text, v.size(), expected));
  return v;
}

double ros_period(const std::string& flag, const std::string& text) {
  if (text == "knots") return 0.0;
  const auto v = io::parse_number(text);
  if (!v || *v < plan::kMinPeriod || *v > plan::kMaxDuration)
    throw io::InputError(fmt::format("{} '{}': expected knots or a period of {} to {} s", flag, text, plan::kMinPeriod,
                                     plan::kMaxDuration));
  return *v;
}

/// Worker threads: 0 = all cores; more than the machine has are capped (results do not depend on it).
unsigned effective_jobs(const std::string& flag, std::uint64_t jobs, bool quiet) {
  const unsigned cores = util::cores();
  if (jobs == 0) return cores;
  if (jobs > cores) {
    if (!quiet) say("armtraj: {} {}: this machine runs {} threads at once; using {}\n", flag, jobs, cores, cores);
    return cores;
  }
  return static_cast<unsigned>(jobs);
}

/// The default results folder for a task: results/<name> with the name reduced to a safe file name.
std::string default_out(const std::string& name) {
  std::string n;
  for (char c : name) n += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' ? c : '_';
  if (n.empty() || n == "." || n == "..") n = "task";
  return "results/" + n;
}

std::string with_flag(const std::string& message, const std::string& field) {
  static const std::pair<const char*, const char*> flags[] = {{"seeds", "--seeds"}, {"shard", "--shard"},
                                                              {"jobs", "--jobs"},   {"outputs", "--outputs"},
                                                              {"seed", "--seed"},   {"robot", "--robot"}};
  for (const auto& [f, flag] : flags)
    if (field == f && message.rfind(field + ":", 0) == 0) return flag + message.substr(field.size());
  return message;
}

std::pair<std::size_t, std::size_t> parse_shard(const std::string& flag, const std::string& text, std::uint64_t max) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw io::InputError(fmt::format("{} '{}': expected k/n, e.g. 1/4", flag, text));
  const auto n = parse_count(flag, text.substr(slash + 1), 1, max);
  const auto k = parse_count(flag, text.substr(0, slash), 1, n);
  return {static_cast<std::size_t>(k), static_cast<std::size_t>(n)};
}

double parse_number(const std::string& flag, const std::string& text, double lo, double hi) {
  const auto v = parse_list(flag, text, 1).front();
  if (!(v >= lo && v <= hi))
    throw io::InputError(fmt::format("{} {}: out of range, expected {} to {}", flag, v, lo, hi));
  return v;
}

namespace {
/// --robot, --base and --tip: the robot file and, for URDF trees, the chain's end links.
void add_robot_options(CLI::App* sub, std::string& file, io::ChainEnds& ends, const char* what) {
  sub->add_option("--robot", file, std::string("robot file: DH YAML or URDF (default: ") + what + ")");
  sub->add_option("--base", ends.base, "URDF base link of the chain (default: the root)");
  sub->add_option("--tip", ends.tip, "URDF tip link of the chain (default: the only leaf)");
  sub->add_option("--package-path", ends.package_path,
                  "folder holding ROS packages, for URDF meshes named package://pkg/file (repeatable)");
}
}  // namespace

Commands define(CLI::App& app, Args& a) {
  Commands c;
  app.set_version_flag("--version", std::string(kVersion));
  app.require_subcommand(1);

  c.fk = app.add_subcommand("fk", "forward kinematics of one configuration");
  c.fk->add_option("--q", a.qtext, "joint values q1,...,qn [rad]")->required();
  add_robot_options(c.fk, a.robot_file, a.robot_ends, "the built-in paper arm");
  c.fk->add_flag("--json", a.json, "machine-readable output on stdout");

  c.ik = app.add_subcommand("ik", "all inverse-kinematics solutions of a pose");
  c.ik->add_option("--xyz", a.xyz, "position x,y,z [m]")->required();
  c.ik->add_option("--rpy", a.rpy, "fixed-axis roll,pitch,yaw [rad]")->required();
  add_robot_options(c.ik, a.robot_file, a.robot_ends, "the built-in paper arm");
  c.ik->add_option("--from", a.from, "previous configuration for the selection (default zeros)");
  c.ik->add_flag("--json", a.json, "machine-readable output on stdout");

  c.workspace = app.add_subcommand("workspace", "Monte Carlo workspace: point cloud CSV, bounds, volume, 3-D plot");
  c.workspace->add_option("--samples", a.samples,
                          fmt::format("number of random configurations (1..{})", kMaxWorkspaceSamples));
  c.workspace->add_option("--seed", a.seed, "random seed");
  add_robot_options(c.workspace, a.robot_file, a.robot_ends, "the built-in paper arm");
  c.workspace->add_option("--out", a.out, "output folder")->default_val("results/workspace");
  c.workspace->add_flag("--json", a.json, "machine-readable output on stdout");
  c.workspace->add_flag("--quiet", a.quiet, "no progress or notes on stderr");

  c.plan = app.add_subcommand("plan", "plan the task (default: the built-in paper task)");
  c.plan->add_option("--task", a.plan.task, "task file (YAML)");
  add_robot_options(c.plan, a.plan.robot_file, a.plan.robot_ends, "the task's; ranges from it, limits from the task");
  auto optimizers = optim::optimizer_names();
  optimizers.push_back("all");
  c.plan
      ->add_option("--optimizer", a.plan.optimizer,
                   fmt::format("{} (default: the task's)", fmt::join(optimizers, " | ")))
      ->check(CLI::IsMember(optimizers));
  c.plan->add_option("--mode", a.plan.mode, "synchronized | per-joint")
      ->check(CLI::IsMember({"synchronized", "per-joint"}));
  std::vector<std::string> methods;
  for (const auto& s : scheme::schemes()) methods.push_back(s.name);
  c.plan->add_option("--method", a.plan.method, fmt::format("trajectory scheme: {}", fmt::join(methods, " | ")))
      ->check(CLI::IsMember(methods));
  c.plan
      ->add_option("--wind-up", a.plan.wind_up, "smooth: forbid (default) or allow passing reversal waypoints at speed")
      ->check(CLI::IsMember({"allow", "forbid"}));
  c.plan->add_option(
      "--wind-up-starts", a.plan.wind_up_starts,
      "smooth, wind-up allowed: searches from scattered states, 0 (fastest) ... 64 (default: the task's, 4)");
  c.plan->add_option("--jobs", a.plan.jobs,
                     "smooth, wind-up allowed: threads for those searches (default 0: all cores; capped to the cores; "
                     "the same plan with any number)");
  c.plan->add_option("--outputs", a.plan.outputs,
                     "comma-separated outputs to write: csv, ros, json, plots, html (default: all; plots adds csv)");
  c.plan->add_option("--seed", a.plan.seed, "seed of every optimizer (overrides the task's)");
  c.plan->add_option("--ros-period", a.plan.ros_period,
                     "time between the ROS file's points [s] (default 0.008), or knots: the piece ends only");
  c.plan->add_option("--cell", a.plan.cell, "cell file (YAML): objects, tool, allowed contacts (replaces the task's)");
  c.plan->add_option("--clearance", a.plan.clearance, "distance every checked pair keeps [m] (needs a cell)");
  c.plan->add_flag("--avoid", a.plan.avoid, "go around what a result collides with: OMPL via points, re-planned");
  c.plan->add_option("--out", a.plan.out, "output folder (default results/<task name>/)");
  c.plan->add_flag("--json", a.plan.json, "print summary.json on stdout");
  c.plan->add_flag("--quiet", a.plan.quiet, "no progress and no table");
  c.plan->add_flag("--no-plots", a.plan.no_plots, "skip the PNG figures (gnuplot): the same as leaving plots out");

  c.experiment =
      app.add_subcommand("experiment", "reproduce the paper's Tables 4-7 and Figures 9 and 11 with many seeds");
  c.experiment->add_option("--task", a.experiment.task, "task file (default: the built-in paper task)");
  add_robot_options(c.experiment, a.experiment.robot_file, a.experiment.robot_ends,
                    "the task's; ranges from it, limits from the task");
  c.experiment->add_option("--seeds", a.experiment.seeds, fmt::format("seeds 1..N per cell (N <= {})", kMaxSeeds));
  c.experiment->add_option("--jobs", a.experiment.jobs,
                           "worker threads (default 0: all cores; capped to the cores); results do not depend on it");
  c.experiment->add_option("--shard", a.experiment.shard,
                           "run slice k of n of the seeds (k/n), for spreading over machines");
  c.experiment->add_option("--out", a.experiment.out, "output folder (default results/experiment)");
  c.experiment->add_flag("--quiet", a.experiment.quiet, "no progress on stderr");
  c.experiment->add_flag("--no-plots", a.experiment.no_plots, "skip the PNG figures");
  c.merge = c.experiment->add_subcommand("merge", "combine shard folders into the report a single run writes");
  c.merge->add_option("dirs", a.experiment.merge_dirs, "shard output folders")->required();
  c.merge->add_option("--out", a.experiment.out, "output folder (default results/experiment)");
  c.merge->add_flag("--quiet", a.experiment.quiet, "no progress on stderr");
  c.merge->add_flag("--no-plots", a.experiment.no_plots, "skip the PNG figures");

  c.study = app.add_subcommand(
      "study-smooth",
      "the smooth method on random tasks: violations, wind-up, cycle against stop, 3-5-3 and both lower bounds");
  c.study->add_option("--tasks", a.study_tasks, "number of random tasks");
  c.study->add_option("--seed", a.study_seed, "task i is drawn from seed + i");
  c.study->add_option("--jobs", a.study_jobs, "worker threads (default 0: all cores; capped to the cores)");
  c.study->add_option("--out", a.study_out, "output folder (default results/smooth_study)");
  c.study->add_flag("--quiet", a.study_quiet, "no progress and no summary");
  c.study
      ->add_option("--distribution", a.study_distribution,
                   "wide (1-7 joints, 2-12 waypoints) or paper (paper arm, 3-6 waypoints)")
      ->check(CLI::IsMember({"wide", "paper"}));
  c.study->add_option("--wind-up", a.study_wind_up, "forbid (default) or allow, as plan's --wind-up")
      ->check(CLI::IsMember({"allow", "forbid"}));
  c.study->add_option("--wind-up-starts", a.study_wind_up_starts, "as plan's --wind-up-starts (default 4)");
  c.study->add_flag("--no-reference", a.study_no_reference, "skip the 3-5-3 / N-waypoint optimum of every task");

  auto& r = a.reliability;
  c.reliability =
      app.add_subcommand("study", "property run: random tasks planned end to end, every result checked (sharded)");
  c.reliability->add_option("--tasks", r.tasks, "number of random tasks (task i is drawn from seed + i)");
  c.reliability->add_option("--seed", r.seed, "seed of task 0");
  c.reliability->add_option("--shard", r.shard, "run tasks i with i mod n = k - 1 (k/n), for spreading over machines");
  c.reliability->add_option("--jobs", r.jobs, "worker threads (default 0: all cores; capped to the cores)");
  c.reliability->add_option("--smooth-share", r.smooth_share,
                            "fraction of tasks planned with the smooth method (0..1)");
  c.reliability->add_option("--out", r.out, "output folder (default results/study)");
  c.reliability->add_flag("--quiet", r.quiet, "no progress and no summary");
  c.reliability_merge = c.reliability->add_subcommand("merge", "add up the counts of shard folders");
  c.reliability_merge->add_option("dirs", r.merge_dirs, "shard output folders")->required();
  c.reliability_merge->add_option("--out", r.out, "output folder (default results/study)");
  c.reliability_merge->add_flag("--quiet", r.quiet, "no summary");
  c.view = app.add_subcommand("view", "write the 3-D viewer page (viewer.html) of a results folder again, no planning");
  c.view->add_option("dir", a.view_dir, "a results folder of armtraj plan (it holds viewer_scene.json)")->required();
  return c;
}

void check_values(const Args& a, const Commands& c) {
  if (*c.fk) (void)parse_list("--q", a.qtext, 0);
  if (*c.ik) {
    (void)parse_list("--xyz", a.xyz, 3);
    (void)parse_list("--rpy", a.rpy, 3);
  }
  if (*c.workspace) {
    (void)parse_count("--samples", a.samples, 1, kMaxWorkspaceSamples);
    (void)parse_count("--seed", a.seed, 0, UINT64_MAX);
  }
  if (*c.plan && !a.plan.seed.empty()) (void)parse_count("--seed", a.plan.seed, 0, optim::kMaxSeed);
  if (*c.plan && !a.plan.ros_period.empty()) (void)ros_period("--ros-period", a.plan.ros_period);
  if (*c.plan && !a.plan.wind_up_starts.empty())
    (void)parse_count("--wind-up-starts", a.plan.wind_up_starts, 0, plan::kMaxWindUpStarts);
  if (*c.plan && !a.plan.jobs.empty()) (void)parse_count("--jobs", a.plan.jobs, 0, 1'000'000);
  if (*c.experiment && !*c.merge) {
    (void)parse_count("--seeds", a.experiment.seeds, 1, kMaxSeeds,
                      " (each seed runs every optimizer in every configuration)");
    (void)parse_count("--jobs", a.experiment.jobs, 0, 1'000'000);
  }
  if (*c.reliability && !*c.reliability_merge) {
    (void)parse_count("--tasks", a.reliability.tasks, 1, kMaxStudyTasks);
    (void)parse_count("--seed", a.reliability.seed, 0, optim::kMaxSeed);
    (void)parse_shard("--shard", a.reliability.shard, kMaxStudyTasks);
    (void)parse_count("--jobs", a.reliability.jobs, 0, 1'000'000);
    (void)parse_number("--smooth-share", a.reliability.smooth_share, 0, 1);
  }
  if (*c.study) {
    (void)parse_count("--tasks", a.study_tasks, 1, kMaxStudyTasks);
    (void)parse_count("--seed", a.study_seed, 0, optim::kMaxSeed);
    (void)parse_count("--jobs", a.study_jobs, 0, 1'000'000);
  }
}

}  // namespace armtraj::cli
