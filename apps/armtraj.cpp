// armtraj — command-line program over the library: fk, ik, workspace, plan, experiment.
// Errors in the user's input: one line on stderr, exit code 2. Internal errors: exit code 1.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "armtraj/io/cell_file.hpp"
#include "armtraj/io/error.hpp"
#include "armtraj/io/experiment_folder.hpp"
#include "armtraj/io/gnuplot.hpp"
#include "armtraj/io/output_folder.hpp"
#include "armtraj/io/results.hpp"
#include "armtraj/io/robot_file.hpp"
#include "armtraj/io/task_file.hpp"
#include "armtraj/io/viewer.hpp"
#include "armtraj/plan/planner.hpp"
#include "armtraj/plan/reliability.hpp"
#include "armtraj/plan/smooth_study.hpp"
#include "armtraj/robot/inverse_kinematics.hpp"
#include "armtraj/robot/workspace.hpp"
#include "armtraj/util/stats.hpp"
#include "armtraj/version.hpp"
#include "cli.hpp"

using namespace armtraj;
using cli::dump;
using cli::ExperimentArgs;
using cli::one_line;
using cli::parse_count;
using cli::parse_list;
using cli::PlanArgs;
namespace fs = std::filesystem;

namespace {

robot::Robot load_robot_opt(const std::string& path, const io::ChainEnds& ends) {
  if (path.empty() && !ends.empty()) throw io::InputError("--base/--tip: give the URDF with --robot");
  return path.empty() ? robot::paper_robot() : io::load_robot(path, ends);
}

std::string fmt_num(double x, int prec = 4) {
  return std::isfinite(x) ? fmt::format("{:.{}f}", x, prec) : std::string("—");
}

/// One line naming the robot bodies whose mesh could not be read ("" when none): kinematics work without them, a
/// clearance check (a cell) refuses.
std::string missing_geometry(const robot::Robot& robot) {
  std::vector<std::string> missing;
  for (const auto& b : robot.bodies)
    if (!b.missing.empty()) missing.push_back(fmt::format("link '{}' ({})", b.name, b.missing));
  if (missing.empty()) return "";
  return fmt::format(
      "{} collision mesh(es) not found, the robot is used for kinematics only (a cell would need "
      "them): {}",
      missing.size(), fmt::join(missing, ", "));
}

/// The table's clearance column: "free 0.0312" (the closest approach, m) or the failed status.
std::string clearance_cell(const plan::MethodResult& r) {
  if (!r.clearance) return "";
  const auto& c = *r.clearance;
  if (c.status == cell::ClearanceStatus::Free)
    return std::isfinite(c.min_distance) ? fmt::format("free {:.4f}", c.min_distance) : "free";
  if (c.status == cell::ClearanceStatus::Unproven) return "UNPROVEN";
  return c.status == cell::ClearanceStatus::Colliding ? "COLLIDING" : fmt::format("CLOSE {:.4f}", c.min_distance);
}

/// A motion program's figures: the zones' gain, each LIN move's certificate.
void print_program(const plan::MethodResult& r, const plan::Task& t) {
  if (!r.program) return;
  const auto& p = *r.program;
  if (std::isfinite(p.exact_cycle))
    fmt::print("{}: fly-by zones save {} s (every waypoint exact: {} s)\n", r.optimizer,
               fmt_num(p.exact_cycle - r.total_time), fmt_num(p.exact_cycle));
  for (const auto& l : p.lin)
    fmt::print(
        "{}: lin into {}: {:.4f} m in {} s (TCP limits alone: {} s), peak TCP speed ≤ {:.4f} m/s, off the line "
        "≤ {:.2e} m and {:.2e} rad (certified)\n",
        r.optimizer, t.waypoint_key(l.to), l.length, fmt_num(l.duration), fmt_num(l.lower_bound),
        l.deviation.peak_speed, l.deviation.position, l.deviation.orientation);
  if (!p.within) fmt::print("{}: program VIOLATED: {}\n", r.optimizer, p.violation);
}

/// The torque certificate: per joint the certified peak as a share of its limit, the worst joint named.
void print_torque(const plan::MethodResult& r, const plan::Task& t) {
  if (!r.torque) return;
  std::string parts;
  for (std::size_t k = 0; k < r.torque->joints.size(); ++k) {
    const auto& x = r.torque->joints[k];
    parts += fmt::format("{}{} {:.3g}", k ? ", " : "", t.robot.joints[k].name, x.bound);
    if (std::isfinite(x.limit)) parts += fmt::format("/{:.3g}", x.limit);
  }
  fmt::print("{}: torque ≤ {} N m (certified/limit){}{}\n", r.optimizer, parts,
             r.torque_slowdown > 1 ? fmt::format(", slowed down {:.4f}× to keep them", r.torque_slowdown) : "",
             r.torque->within ? "" : " — VIOLATED: " + r.torque->violation);
}

void print_table(const plan::PlanOutput& out) {
  const auto& t = out.task;
  const std::size_t nseg = t.waypoints.size() - 1;
  std::string seg_head;
  for (std::size_t k = 0; k < nseg && k < 6; ++k) seg_head += fmt::format("{:>9}", fmt::format("t{}", k + 1));
  fmt::print("\narmtraj plan — task '{}', {} waypoints, {} mode, method {}, seed {}\n", t.name, t.waypoints.size(),
             plan::to_string(t.mode), t.method, t.settings.seed);
  const bool cell = t.cell.has_value();
  const std::string head = fmt::format("{:<9} {:<7}{} {:>9} {:>9} {:>10} {:>8} {:>10} {:>8}{}", "optimizer", "joint",
                                       seg_head, "total[s]", "optimum", "gap[s]", "evals", "runtime", "limits",
                                       cell ? fmt::format(" {:>14}", "clearance[m]") : "");
  fmt::print("{}\n{}\n", head, std::string(head.size(), '-'));
  auto rows = [&](const plan::MethodResult& r) {
    const bool shared = r.mode == plan::Mode::Synchronized;
    for (std::size_t j = 0; j < (shared ? 1 : r.joints.size()); ++j) {
      const auto& jr = r.joints[j];
      std::string segs;
      for (std::size_t k = 0; k < nseg && k < 6; ++k) segs += fmt::format("{:>9}", fmt_num(jr.segment_times[k]));
      fmt::print("{:<9} {:<7}{} {:>9} {:>9} {:>10} {:>8} {:>10} {:>8}{}\n", j == 0 ? r.optimizer : "",
                 shared ? "all" : t.robot.joints[j].name, segs, fmt_num(jr.total_time), fmt_num(jr.optimum),
                 std::isfinite(jr.gap) ? fmt::format("{:.2e}", jr.gap) : "—",
                 j == 0 && r.optimizer != "baseline" ? fmt::format("{}", r.evaluations) : "",
                 j == 0 && r.optimizer != "baseline" ? fmt::format("{:.1f} ms", r.runtime_ms) : "",
                 r.within_limits ? "ok" : "VIOLATED", j == 0 && cell ? fmt::format(" {:>14}", clearance_cell(r)) : "");
    }
    if (!shared)
      fmt::print("{:<9} {:<7}{} {:>9}   (cycle: last joint arrives)\n", "", "cycle",
                 std::string(9 * std::min<std::size_t>(nseg, 6), ' '), fmt_num(r.total_time));
  };
  if (!t.baseline_durations.empty()) rows(out.baseline);
  for (const auto& r : out.results) rows(r);
  // Every task prints both bounds: the physical one, and the one of this method's kind (plan/bound.hpp), which the
  // ratio uses (summary.json: physical_lower_bound, jerk_lower_bound with their `kind`, jerk_bound_ratio).
  fmt::print("physical lower bound of the cycle ({}): {} s\n", out.bound.kind, fmt_num(out.bound.cycle));
  if (!out.results.empty() && out.jerk_bound.cycle > 0) {
    const auto best = std::min_element(out.results.begin(), out.results.end(), [](const auto& a, const auto& b) {
                        return a.total_time < b.total_time;
                      })->total_time;
    fmt::print(
        "lower bound of this method's cycle ({}), under the limits planned with: {} s (best cycle / bound: "
        "{:.3f})\n",
        out.jerk_bound.kind, fmt_num(out.jerk_bound.cycle), best / out.jerk_bound.cycle);
  }
  for (const auto& r : out.results)
    if (!std::isfinite(r.optimum) && std::isfinite(r.optimum_lower))
      fmt::print(
          "{}: the optimal cycle is certified to lie in [{}, {}] s (wider than the tolerance, so no optimum is named); "
          "gap to the lower end ≤ {} s\n",
          r.optimizer, fmt_num(r.optimum_lower), fmt_num(r.optimum_upper), fmt_num(r.gap));
  for (const auto& r : out.results)
    if (std::isfinite(r.reference))
      fmt::print("{}: cycle {} s = {:.3f} × stopping at every waypoint ({} s); wind-up {}\n", r.optimizer,
                 fmt_num(r.total_time), r.total_time / r.reference, fmt_num(r.reference),
                 out.task.allow_wind_up ? "allowed" : "none (no joint moves against a run of its waypoints)");
  for (const auto& r : out.results) print_program(r, out.task);
  for (const auto* r : out.all_results()) print_torque(*r, out.task);
}

int cmd_fk(const std::string& robot_file, const io::ChainEnds& ends, const std::string& qtext, bool json) {
  robot::Kinematics kin(load_robot_opt(robot_file, ends));
  const auto qv = parse_list("--q", qtext, kin.dof());
  const robot::JointVector q = Eigen::Map<const Eigen::VectorXd>(qv.data(), static_cast<Eigen::Index>(qv.size()));
  const auto T = kin.forward(q);
  const Eigen::Vector3d p = T.translation(), rpy = robot::matrix_to_rpy(T.linear());
  nlohmann::json j;
  j["position"] = {p.x(), p.y(), p.z()};
  j["rpy"] = {rpy.x(), rpy.y(), rpy.z()};
  j["matrix"] = nlohmann::json::array();
  for (int r = 0; r < 4; ++r)
    j["matrix"].push_back({T.matrix()(r, 0), T.matrix()(r, 1), T.matrix()(r, 2), T.matrix()(r, 3)});
  if (json) {
    std::cout << dump(j) << '\n';
  } else {
    fmt::print("position [m]: {:.9f} {:.9f} {:.9f}\nrpy [rad]:    {:.9f} {:.9f} {:.9f}\n", p.x(), p.y(), p.z(), rpy.x(),
               rpy.y(), rpy.z());
  }
  return 0;
}

int cmd_ik(const std::string& robot_file, const io::ChainEnds& ends, const std::string& xyz, const std::string& rpy,
           const std::string& from, bool json) {
  robot::Kinematics kin(load_robot_opt(robot_file, ends));
  const auto p = parse_list("--xyz", xyz, 3), r = parse_list("--rpy", rpy, 3);
  robot::JointVector prev = robot::JointVector::Zero(static_cast<Eigen::Index>(kin.dof()));
  if (!from.empty()) {
    const auto f = parse_list("--from", from, kin.dof());
    prev = Eigen::Map<const Eigen::VectorXd>(f.data(), static_cast<Eigen::Index>(f.size()));
  }
  const auto pose = robot::pose_from_xyz_rpy({p[0], p[1], p[2]}, {r[0], r[1], r[2]});
  const auto sols = robot::inverse_kinematics(kin, pose, prev);
  if (sols.empty())
    throw io::InputError(fmt::format("--xyz {} --rpy {}: unreachable pose: no inverse-kinematics solution", xyz, rpy));
  const auto pick = robot::select_solution(sols, prev);
  nlohmann::json j;
  j["solutions"] = nlohmann::json::array();
  for (const auto& s : sols)
    j["solutions"].push_back(
        {{"q", std::vector<double>(s.q.data(), s.q.data() + s.q.size())}, {"within_limits", s.within_limits}});
  j["selected"] =
      pick ? nlohmann::json(std::vector<double>(pick->data(), pick->data() + pick->size())) : nlohmann::json(nullptr);
  if (json) {
    std::cout << dump(j) << '\n';
  } else {
    for (std::size_t i = 0; i < sols.size(); ++i)
      fmt::print("solution {}: [{:.6f}]{}\n", i + 1,
                 fmt::join(std::vector<double>(sols[i].q.data(), sols[i].q.data() + sols[i].q.size()), ", "),
                 sols[i].within_limits ? "" : "  (outside the joint ranges)");
    if (pick)
      fmt::print("selected (inside the ranges, closest to --from): [{:.6f}]\n",
                 fmt::join(std::vector<double>(pick->data(), pick->data() + pick->size()), ", "));
    else
      fmt::print("selected: none inside the joint ranges\n");
  }
  return 0;
}

/// The results folder named by --out (`given`), or the command's default when --out was not given.
io::OutputFolder results_folder(const std::string& given, const std::string& fallback) {
  const std::string out = given.empty() ? fallback : given;
  return io::OutputFolder(out, given.empty() ? fmt::format("results folder {}", out) : "--out " + out);
}

int cmd_workspace(const std::string& robot_file, const io::ChainEnds& ends, std::uint64_t samples, std::uint64_t seed,
                  const std::string& out, bool json, bool quiet) {
  robot::Kinematics kin(load_robot_opt(robot_file, ends));
  io::OutputFolder folder(out, "--out " + out);
  robot::WorkspaceOptions o;
  o.samples = samples;
  o.seed = seed;
  const auto ws = robot::sample_workspace(kin, o);
  std::string csv = "# Monte Carlo workspace: end-effector origin: x, y, z [m]\nx,y,z\n";
  for (const auto& p : ws.points) csv += fmt::format("{},{},{}\n", p.x(), p.y(), p.z());
  folder.write("workspace.csv", csv);
  if (io::have_gnuplot()) {
    const std::string gp =
        "set datafile separator ','\nset terminal pngcairo size 1200,1000 noenhanced\nset output 'workspace.png'\n" +
        fmt::format("set title {}\n", io::gnuplot_string(fmt::format("{} workspace: {} random configurations (seed {})",
                                                                     kin.robot().name, samples, seed))) +
        "set xlabel 'x [m]'\nset ylabel 'y [m]'\nset zlabel 'z [m]'\nset view 60,30\nset ticslevel 0\n"
        "splot 'workspace.csv' using 1:2:3 with dots lc rgb '#1f77b4' notitle\n";
    if (!io::render_gnuplot(folder, "workspace.gp", gp, {"workspace.png"}, false) && !quiet)
      cli::say("armtraj: gnuplot failed: workspace.png not drawn; the CSV is written\n");
  } else if (!quiet) {
    fmt::print(stderr,
               "armtraj: gnuplot not found: workspace.png not drawn (install gnuplot-nox); the CSV is written\n");
  }
  folder.commit();
  const fs::path dir = folder.path();
  nlohmann::json j;
  j["samples"] = samples;
  j["seed"] = seed;
  j["bounds_m"] = {{"min", {ws.min.x(), ws.min.y(), ws.min.z()}}, {"max", {ws.max.x(), ws.max.y(), ws.max.z()}}};
  j["volume_m3"] = ws.volume_m3;
  j["volume_method"] = fmt::format("occupied {} m voxels", o.voxel);
  j["directory"] = dir.string();
  j["files"] = folder.files();
  if (json) {
    std::cout << dump(j) << '\n';
  } else {
    fmt::print("workspace of '{}': {} samples, seed {}\n", kin.robot().name, samples, seed);
    fmt::print("  x [{:.4f}, {:.4f}] m, y [{:.4f}, {:.4f}] m, z [{:.4f}, {:.4f}] m\n", ws.min.x(), ws.max.x(),
               ws.min.y(), ws.max.y(), ws.min.z(), ws.max.z());
    fmt::print("  volume ≈ {:.4g} m³ ({} occupied {} m voxels)\n", ws.volume_m3, ws.voxels, o.voxel);
    for (const auto& f : folder.files()) fmt::print("  wrote {}\n", (dir / f).string());
  }
  return 0;
}

/// The task file (or the built-in paper task), on the --robot arm when one is given.
plan::Task task_from(const std::string& file, const std::string& robot_file, const io::ChainEnds& ends) {
  plan::Task t = file.empty() ? plan::paper_task() : io::load_task(file);
  if (robot_file.empty() && !ends.empty()) throw io::InputError("--base/--tip: give the URDF with --robot");
  if (!robot_file.empty()) t = plan::with_robot(std::move(t), io::load_robot(robot_file, ends));
  return t;
}

int cmd_plan(const PlanArgs& a) {
  plan::Task t = task_from(a.task, a.robot_file, a.robot_ends);
  if (a.optimizer != "all") t.optimizers = {a.optimizer};
  if (!a.mode.empty()) t.mode = *util::from_string<plan::Mode>(a.mode);  // CLI11 checked the name
  if (!a.method.empty()) t.method = a.method;
  if (!a.wind_up.empty()) t.allow_wind_up = a.wind_up == "allow";
  if (!a.wind_up_starts.empty())
    t.wind_up_starts =
        static_cast<int>(cli::parse_count("--wind-up-starts", a.wind_up_starts, 0, plan::kMaxWindUpStarts));
  if (!a.jobs.empty())
    t.threads =
        static_cast<int>(cli::effective_jobs("--jobs", cli::parse_count("--jobs", a.jobs, 0, 1'000'000), a.quiet));
  if (!a.ros_period.empty()) t.ros_period = cli::ros_period("--ros-period", a.ros_period);
  if (!a.cell.empty()) t.cell = io::load_cell(a.cell, t.robot);
  if (!a.clearance.empty()) {
    if (!t.cell)
      throw io::InputError(fmt::format("--clearance {}: needs a cell (--cell FILE or the task key cell)", a.clearance));
    t.clearance = cli::parse_number("--clearance", a.clearance, 0.0, cell::kMaxClearance);
  }
  if (a.avoid) {
    if (!t.cell) throw io::InputError("--avoid: needs a cell (--cell FILE or the task key cell)");
    t.avoid = true;
  }
  io::WriteOptions wo;
  if (!t.outputs.empty()) wo.outputs = {t.outputs.begin(), t.outputs.end()};
  if (!a.outputs.empty()) {
    wo.outputs.clear();
    std::string item;
    std::istringstream list(a.outputs);
    while (std::getline(list, item, ',')) wo.outputs.insert(item);
    for (const auto& o : wo.outputs)
      if (!io::not_an_output(o).empty())
        throw io::InputError(fmt::format("--outputs '{}': '{}' is not an output, expected a comma-separated list of {}",
                                         a.outputs, o, fmt::join(io::output_names(), ", ")));
  }
  if (a.no_plots) wo.outputs.erase("plots");
  if (!a.seed.empty()) t.settings.seed = parse_count("--seed", a.seed, 0, std::uint64_t{1} << 62);
  io::OutputFolder folder = results_folder(a.out, cli::default_out(t.name));
  auto progress = [&](const std::string& s) {
    if (!a.quiet) cli::say("[armtraj] {}\n", s);
  };
  plan::PlanOutput po;
  try {
    po = plan::run_plan(t, progress);
  } catch (const io::InputError& e) {
    if (!a.task.empty() && std::string(e.what()).rfind(a.task, 0) != 0)
      throw io::InputError(fmt::format("{}: {}", a.task, e.what()));
    throw;
  }
  if (const auto m = missing_geometry(po.task.robot); !m.empty() && !a.quiet) cli::say("armtraj: warning: {}\n", m);
  progress(fmt::format("writing results to {}", folder.path().string()));
  const auto rep = io::write_plan(po, folder, wo);
  folder.commit();
  if (!a.quiet)
    for (const auto& n : rep.notes) cli::say("armtraj: {}\n", n);
  if (a.json) {
    std::cout << rep.summary;
    return 0;
  }
  if (!a.quiet) {
    print_table(po);
    fmt::print("\nwrote {} files to {}/\n", rep.files.size(), folder.path().string());
    for (const auto& f : rep.files) fmt::print("  {}\n", f);
    if (wo.outputs.count("html"))
      fmt::print("\nviewer: open {} in a browser (works offline)\n", (folder.path() / io::kViewerPage).string());
  }
  return 0;
}

/// armtraj view DIR: the viewer page of a results folder from its scene document, the folder's other files kept.
int cmd_view(const std::string& dir) {
  const std::string scene = io::read_viewer_scene(dir);
  const std::string page = io::viewer_page(scene, (std::filesystem::path(dir) / io::kViewerScene).string());
  io::OutputFolder folder(dir, "view " + dir);
  folder.keep_others();
  folder.write(io::kViewerPage, page);
  folder.commit();
  fmt::print("viewer: open {} in a browser (works offline)\n", (folder.path() / io::kViewerPage).string());
  return 0;
}

int cmd_experiment(const ExperimentArgs& a, bool merge) {
  auto progress = [&](const std::string& s) {
    if (!a.quiet) cli::say("[armtraj] {}\n", s);
  };
  io::OutputFolder folder = results_folder(a.out, "results/experiment");
  if (merge) {
    io::merge_experiment(a.merge_dirs, folder, !a.no_plots, progress);
    folder.commit();
    if (!a.quiet) fmt::print("merged {} shards into {}/report.md\n", a.merge_dirs.size(), folder.path().string());
    return 0;
  }
  experiment::Options o;
  o.seeds =
      parse_count("--seeds", a.seeds, 1, cli::kMaxSeeds, " (each seed runs every optimizer in every configuration)");
  o.jobs = cli::effective_jobs("--jobs", parse_count("--jobs", a.jobs, 0, 1'000'000), a.quiet);
  o.plots = !a.no_plots;
  o.task_file = a.task.empty() ? std::string() : fs::absolute(a.task).string();
  const auto slash = a.shard.find('/');
  if (slash == std::string::npos) throw io::InputError(fmt::format("--shard '{}': expected k/n, e.g. 1/4", a.shard));
  o.shard_count = parse_count("--shard", a.shard.substr(slash + 1), 1, cli::kMaxSeeds);
  o.shard_index = parse_count("--shard", a.shard.substr(0, slash), 1, o.shard_count);
  plan::Task t = task_from(a.task, a.robot_file, a.robot_ends);
  plan::solve_waypoints(t);  // Cartesian waypoints → joint waypoints once, before every run
  const auto start = std::chrono::steady_clock::now();
  const auto recs = io::run_experiment(t, o, folder, progress);
  folder.commit();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!a.quiet) {
    if (o.shard_count == 1)
      fmt::print("experiment: {} optimizer runs in {:.1f} s; report: {}/report.md\n", recs.size(), secs,
                 folder.path().string());
    else
      fmt::print(
          "experiment shard {}/{}: {} optimizer runs in {:.1f} s; merge the shards with `armtraj experiment merge "
          "DIR...`\n",
          o.shard_index, o.shard_count, recs.size(), secs);
  }
  return 0;
}

int cmd_study(const cli::Args& a) {
  plan::SmoothStudyOptions o;
  o.tasks = parse_count("--tasks", a.study_tasks, 1, cli::kMaxStudyTasks);
  o.seed = parse_count("--seed", a.study_seed, 0, std::uint64_t{1} << 62);
  o.jobs = cli::effective_jobs("--jobs", parse_count("--jobs", a.study_jobs, 0, 1'000'000), a.study_quiet);
  o.distribution = a.study_distribution == "paper" ? plan::StudyDistribution::Paper : plan::StudyDistribution::Wide;
  o.allow_wind_up = a.study_wind_up == "allow";
  if (!a.study_wind_up_starts.empty())
    o.wind_up_starts =
        static_cast<int>(parse_count("--wind-up-starts", a.study_wind_up_starts, 0, plan::kMaxWindUpStarts));
  o.reference = !a.study_no_reference;
  const bool quiet = a.study_quiet;
  io::OutputFolder folder = results_folder(a.study_out, "results/smooth_study");
  const auto rows = plan::smooth_study(o, [&](const std::string& s) {
    if (!quiet) cli::say("[armtraj] {}\n", s);
  });
  std::string f = fmt::format(
      "# random tasks of `armtraj study-smooth` ({} distribution, wind-up {}): cycles [s]; reference = 3-5-3 / "
      "N-waypoint optimum under the same limits; bound = bang-bang per joint; jerk_bound = with jerk and shared "
      "arrivals; runtime_ms = planning time of smooth\n",
      a.study_distribution, a.study_wind_up);
  f += "task,joints,waypoints,cycle,reference,bound,cycle_over_bound,cycle_over_reference,within_limits,stop_cycle,"
       "jerk_bound,cycle_over_jerk_bound,wind_up,runtime_ms\n";
  std::vector<double> rb, rr, rj, ms;
  std::size_t violations = 0, slower = 0, with_ref = 0, slower_than_stop = 0, wound = 0, below_bound = 0;
  for (const auto& r : rows) {
    f += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{:.3f}\n", r.task, r.joints, r.waypoints, r.cycle,
                     r.reference, r.bound, r.cycle / r.bound, r.cycle / r.reference, r.within_limits, r.stop_cycle,
                     r.jerk_bound, r.cycle / r.jerk_bound, r.wind_up, r.runtime_ms);
    rb.push_back(r.cycle / r.bound);
    rj.push_back(r.cycle / r.jerk_bound);
    if (r.waypoints <= 6) ms.push_back(r.runtime_ms);
    if (std::isfinite(r.reference)) {
      rr.push_back(r.cycle / r.reference);
      ++with_ref;
      slower += r.cycle > r.reference * (1 + 1e-9);
    }
    violations += !r.within_limits;
    slower_than_stop += r.cycle > r.stop_cycle * (1 + 1e-9);
    wound += r.wind_up > 1e-9;
    below_bound += r.cycle < r.jerk_bound * (1 - 1e-12);
  }
  auto q = [](const std::vector<double>& v, double p) { return util::quantile(v, p); };
  auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  nlohmann::json j = {
      {"tasks", o.tasks},
      {"seed", o.seed},
      {"distribution", a.study_distribution},
      {"wind_up", a.study_wind_up},
      {"wind_up_starts", o.wind_up_starts},
      {"violations", violations},
      {"slower_than_reference", slower},
      {"with_reference", with_ref},
      {"slower_than_stop", slower_than_stop},
      {"below_jerk_bound", below_bound},
      {"wind_up_tasks", wound},
      {"cycle_over_bound",
       {{"median", num(q(rb, 0.5))}, {"q1", num(q(rb, 0.25))}, {"q3", num(q(rb, 0.75))}, {"max", num(q(rb, 1.0))}}},
      {"cycle_over_jerk_bound", {{"median", num(q(rj, 0.5))}, {"max", num(q(rj, 1.0))}}},
      {"cycle_over_reference", {{"median", num(q(rr, 0.5))}, {"max", num(q(rr, 1.0))}}},
      {"runtime_ms_up_to_6_waypoints", {{"median", num(q(ms, 0.5))}, {"max", num(q(ms, 1.0))}}}};
  folder.write("smooth_study.csv", f);
  folder.write("summary.json", dump(j) + "\n");
  folder.commit();
  if (!quiet)
    fmt::print(
        "smooth study: {} random tasks ({}, wind-up {}); limit violations: {}; with wind-up: {}; slower than stop: {}; "
        "slower than the 3-5-3/N-waypoint reference: {} of {}; below the lower bound: {}\n"
        "cycle / bang-bang bound: median {:.3f} (quartiles {:.3f}-{:.3f}, max {:.3f}); cycle / bound with jerk and "
        "shared arrivals: median {:.3f}, max {:.3f}; cycle / reference: median {:.3f}, max {:.3f}; planning time "
        "(N <= 6): median {:.2f} ms\nwrote {}/smooth_study.csv and summary.json\n",
        o.tasks, a.study_distribution, a.study_wind_up, violations, wound, slower_than_stop, slower, with_ref,
        below_bound, q(rb, 0.5), q(rb, 0.25), q(rb, 0.75), q(rb, 1.0), q(rj, 0.5), q(rj, 1.0), q(rr, 0.5), q(rr, 1.0),
        q(ms, 0.5), folder.path().string());
  const bool wind_up_ok = o.allow_wind_up || wound == 0;
  return violations == 0 && slower == 0 && slower_than_stop == 0 && below_bound == 0 && wind_up_ok ? 0 : 1;
}

nlohmann::json counts_json(const plan::ReliabilityCounts& c) {
  return {{"tasks", c.tasks},
          {"planned", c.planned},
          {"input_errors", c.input_errors},
          {"input_error_kinds", c.input_error_kinds},
          {"internal_errors", c.internal_errors},
          {"non_finite", c.non_finite},
          {"violations", c.violations},
          {"samples_checked", c.samples_checked},
          {"smooth_tasks", c.smooth_tasks},
          {"per_joint_tasks", c.per_joint_tasks},
          {"defects", c.defects}};
}

plan::ReliabilityCounts counts_from(const nlohmann::json& j) {
  plan::ReliabilityCounts c;
  c.tasks = j.at("tasks").get<std::size_t>();
  c.planned = j.at("planned").get<std::size_t>();
  c.input_errors = j.at("input_errors").get<std::size_t>();
  c.input_error_kinds = j.at("input_error_kinds").get<std::map<std::string, std::size_t>>();
  c.internal_errors = j.at("internal_errors").get<std::size_t>();
  c.non_finite = j.at("non_finite").get<std::size_t>();
  c.violations = j.at("violations").get<std::size_t>();
  c.samples_checked = j.at("samples_checked").get<std::size_t>();
  c.smooth_tasks = j.at("smooth_tasks").get<std::size_t>();
  c.per_joint_tasks = j.at("per_joint_tasks").get<std::size_t>();
  c.defects = j.at("defects").get<std::vector<std::string>>();
  return c;
}

int report_counts(const plan::ReliabilityCounts& c, const std::string& what, const io::OutputFolder& folder,
                  bool quiet) {
  const std::size_t defects = c.internal_errors + c.non_finite + c.violations;
  if (!quiet) {
    fmt::print(
        "{}: {} random tasks, {} planned, {} rejected as input errors; {} internal errors, {} non-finite results, "
        "{} limit violations ({} control samples checked)\nwrote {}/study.json\n",
        what, c.tasks, c.planned, c.input_errors, c.internal_errors, c.non_finite, c.violations, c.samples_checked,
        folder.path().string());
    for (const auto& d : c.defects) fmt::print("  defect: {}\n", d);
  }
  return defects == 0 ? 0 : 1;
}

int cmd_reliability(const cli::StudyArgs& a, bool merge) {
  io::OutputFolder folder = results_folder(a.out, "results/study");
  if (merge) {
    plan::ReliabilityCounts total;
    std::set<std::size_t> shards;
    std::size_t count = 0, tasks = 0;
    std::string seed;
    for (const auto& d : a.merge_dirs) {
      const auto path = fs::path(d) / "study.json";
      std::ifstream f(path);
      if (!f) throw io::InputError(fmt::format("{}: no study.json (not a study shard folder)", d));
      try {
        const auto j = nlohmann::json::parse(f);
        const auto k = j.at("shard").at(0).get<std::size_t>(), n = j.at("shard").at(1).get<std::size_t>();
        const auto t = j.at("options").at("tasks").get<std::size_t>();
        const auto s = j.at("options").at("seed").dump() + j.at("options").at("smooth_share").dump();
        if (count && (n != count || t != tasks || s != seed))
          throw io::InputError(fmt::format("{}: shard {}/{} of another study (tasks, seed or smooth share differ)",
                                           path.string(), k, n));
        if (!shards.insert(k).second)
          throw io::InputError(fmt::format("{}: shard {}/{} given twice", path.string(), k, n));
        count = n;
        tasks = t;
        seed = s;
        total.add(counts_from(j.at("counts")));
      } catch (const nlohmann::json::exception& e) {
        throw io::InputError(
            fmt::format("{}: not a study.json written by armtraj study ({})", path.string(), e.what()));
      }
    }
    if (shards.size() != count)
      throw io::InputError(fmt::format("study merge: {} of {} shards given", shards.size(), count));
    folder.write("study.json", dump({{"program", "armtraj"},
                                     {"version", kVersion},
                                     {"shard", {1, 1}},
                                     {"merged_shards", count},
                                     {"options", {{"tasks", tasks}}},
                                     {"counts", counts_json(total)}}) +
                                   "\n");
    folder.commit();
    return report_counts(total, fmt::format("study (merged {} shards)", count), folder, a.quiet);
  }
  plan::ReliabilityOptions o;
  o.tasks = parse_count("--tasks", a.tasks, 1, cli::kMaxStudyTasks);
  o.seed = parse_count("--seed", a.seed, 0, std::uint64_t{1} << 62);
  std::tie(o.shard_index, o.shard_count) = cli::parse_shard("--shard", a.shard, cli::kMaxStudyTasks);
  o.jobs = cli::effective_jobs("--jobs", parse_count("--jobs", a.jobs, 0, 1'000'000), a.quiet);
  o.smooth_share = cli::parse_number("--smooth-share", a.smooth_share, 0, 1);
  const auto start = std::chrono::steady_clock::now();
  const auto c = plan::reliability_study(o, [&](const std::string& s) {
    if (!a.quiet) cli::say("[armtraj] {}\n", s);
  });
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  folder.write("study.json",
               dump({{"program", "armtraj"},
                     {"version", kVersion},
                     {"shard", {o.shard_index, o.shard_count}},
                     {"options", {{"tasks", o.tasks}, {"seed", o.seed}, {"smooth_share", o.smooth_share}}},
                     {"wall_seconds", secs},
                     {"counts", counts_json(c)}}) +
                   "\n");
  folder.commit();
  return report_counts(c, fmt::format("study shard {}/{} ({:.0f} s)", o.shard_index, o.shard_count, secs), folder,
                       a.quiet);
}

int run(int argc, char** argv) {
  CLI::App app{"armtraj — time-optimal smooth joint trajectories for industrial robot arms"};
  cli::Args args;
  const cli::Commands c = cli::define(app, args);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    cli::say("armtraj: error: {} (see --help)\n", one_line(e.what()));
    return 2;
  }
  cli::refuse_empty_values(app);
  cli::check_values(args, c);
  const auto& a = args;
  if (*c.fk) return cmd_fk(a.robot_file, a.robot_ends, a.qtext, a.json);
  if (*c.ik) return cmd_ik(a.robot_file, a.robot_ends, a.xyz, a.rpy, a.from, a.json);
  if (*c.workspace)
    return cmd_workspace(a.robot_file, a.robot_ends,
                         cli::parse_count("--samples", a.samples, 1, cli::kMaxWorkspaceSamples),
                         cli::parse_count("--seed", a.seed, 0, UINT64_MAX), a.out, a.json, a.quiet);
  if (*c.plan) return cmd_plan(a.plan);
  if (*c.view) return cmd_view(a.view_dir);
  if (*c.experiment) return cmd_experiment(a.experiment, static_cast<bool>(*c.merge));
  if (*c.reliability) return cmd_reliability(a.reliability, static_cast<bool>(*c.reliability_merge));
  if (*c.study) return cmd_study(a);
  return 2;
}

/// Standard output that could not be written (a full disk, a closed pipe) is an error of the run: exit 1.
bool stdout_failed() {
  std::cout.flush();
  return std::fflush(stdout) != 0 || std::ferror(stdout) != 0 || !std::cout;
}

int run_reporting(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const io::InputError& e) {
    cli::say("armtraj: error: {}\n", one_line(cli::with_flag(e.what(), e.field())));
  } catch (const std::invalid_argument& e) {
    cli::say("armtraj: error: {}\n", one_line(e.what()));
  } catch (const io::OutputError& e) {
    cli::say("armtraj: error: {}; the previous results are unchanged\n", one_line(e.what()));
    return 1;
  } catch (const std::bad_alloc&) {
    cli::say("armtraj: error: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    if (stdout_failed()) return 1;  // reported by main
    cli::say("armtraj: internal error: {}\n", one_line(e.what()));
    return 1;
  } catch (...) {
    cli::say("armtraj: internal error: unknown exception\n");
    return 1;
  }
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  io::install_signal_cleanup();
  const int code = run_reporting(argc, argv);
  if (stdout_failed()) {
    cli::say("armtraj: error: cannot write the standard output ({})\n", std::strerror(errno ? errno : EIO));
    return code == 0 ? 1 : code;
  }
  return code;
}
