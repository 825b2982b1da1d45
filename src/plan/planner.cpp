#include "armtraj/plan/planner.hpp"

#include "armtraj/cell/via_points.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "armtraj/error.hpp"
#include "armtraj/robot/kinematics.hpp"
#include "armtraj/scheme/spline353.hpp"
#include "armtraj/util/memory.hpp"
#include "optim/detail.hpp"

namespace armtraj::plan {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void fill_joint_reports(MethodResult& r, const std::vector<std::vector<double>>& durations, const Task& task) {
  const auto peaks = trajectory::exact_peaks(r.trajectory);
  r.joints.clear();
  for (std::size_t j = 0; j < durations.size(); ++j) {
    JointReport jr;
    jr.segment_times = durations[j];
    for (double x : durations[j]) jr.total_time += x;
    jr.peaks = peaks[j];
    jr.wind_up = trajectory::wind_up(r.trajectory.joint(j), joint_path(task, j), durations[j]);
    r.joints.push_back(jr);
  }
  r.total_time = r.trajectory.duration();
}

/// The certified interval [lower, upper] of one problem: the branch-and-bound's lower bound and the best
/// feasible total known (its own incumbent or any optimizer's result, whichever is smaller).
struct Interval {
  double lower = kNaN, upper = kNaN;
};

/// Fills optimum, optimum_lower/upper and gaps of every result from the certificates of its problems
/// (`groups[g]` lists the joints of problem g). The gap is measured to the lower end, so it is never
/// negative; "optimum" is named only when the interval is no wider than `tolerance`.
void attach_certificates(std::vector<MethodResult>& results, const std::vector<std::vector<std::size_t>>& groups,
                         const std::vector<optim::Certificate>& certs, double tolerance) {
  std::vector<Interval> iv(groups.size());
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto& c = certs[g];
    if (c.status != optim::Certificate::Status::Certified && c.status != optim::Certificate::Status::Budget) continue;
    iv[g] = {c.lower, c.upper};
    for (const auto& r : results) iv[g].upper = std::min(iv[g].upper, r.joints[groups[g].front()].total_time);
    iv[g].lower = std::min(iv[g].lower, iv[g].upper);
  }
  for (auto& r : results) {
    Interval cycle{0, 0};
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const bool closed = iv[g].upper - iv[g].lower <= tolerance;
      for (std::size_t j : groups[g]) {
        auto& jr = r.joints[j];
        jr.optimum_lower = iv[g].lower;
        jr.optimum_upper = iv[g].upper;
        jr.optimum = closed ? iv[g].upper : kNaN;
        jr.gap = std::isfinite(iv[g].lower) ? std::max(0.0, jr.total_time - iv[g].lower) : kNaN;
      }
      cycle.lower = std::max(cycle.lower, iv[g].lower);  // NaN stays NaN: no bound for the cycle
      cycle.upper = std::max(cycle.upper, iv[g].upper);
      if (!std::isfinite(iv[g].lower)) cycle = {kNaN, kNaN};
    }
    r.optimum_lower = cycle.lower;
    r.optimum_upper = cycle.upper;
    r.optimum = std::isfinite(cycle.lower) && cycle.upper - cycle.lower <= tolerance ? cycle.upper : kNaN;
    r.gap = std::isfinite(cycle.lower) ? std::max(0.0, r.total_time - cycle.lower) : kNaN;
  }
}

std::vector<trajectory::Extrema> peaks_of(const MethodResult& r) {
  std::vector<trajectory::Extrema> peaks;
  for (const auto& j : r.joints) peaks.push_back(j.peaks);
  return peaks;
}

bool check_limits(const std::vector<trajectory::JointLimits>& limits, const MethodResult& r) {
  return peaks_within(peaks_of(r), limits, 1e-9);
}
}  // namespace

std::vector<double> joint_path(const Task& task, std::size_t j) {
  std::vector<double> q;
  for (const auto& w : task.waypoints) q.push_back(w[j]);
  return q;
}

scheme::Input scheme_input(const Task& task, const std::vector<std::size_t>& joints,
                           const std::vector<trajectory::JointLimits>& limits) {
  scheme::Input in;
  for (std::size_t j = 0; j < task.joints(); ++j)
    if (joints.empty() || std::find(joints.begin(), joints.end(), j) != joints.end()) {
      in.waypoints.push_back(joint_path(task, j));
      in.limits.push_back(limits[j]);
    }
  in.min_duration = task.min_duration;
  in.max_duration = task.max_duration;
  in.allow_wind_up = task.allow_wind_up;
  in.wind_up_starts = task.wind_up_starts;
  in.threads = task.threads;
  for (std::size_t j = 0; j < task.joints(); ++j)
    if (joints.empty() || std::find(joints.begin(), joints.end(), j) != joints.end()) {
      if (!task.start_state.empty()) in.start.push_back(task.start_state[j]);
      if (!task.end_state.empty()) in.end.push_back(task.end_state[j]);
    }
  return in;
}

trajectory::TimeObjective time_objective(const Task& task, const std::vector<std::size_t>& joints,
                                         const std::vector<trajectory::JointLimits>& limits) {
  auto in = scheme_input(task, joints, limits);
  return trajectory::TimeObjective(std::move(in.waypoints), std::move(in.limits));
}

bool peaks_within(const std::vector<trajectory::Extrema>& peaks, const std::vector<trajectory::JointLimits>& limits,
                  double tol) {
  for (std::size_t j = 0; j < peaks.size(); ++j) {
    const auto& p = peaks[j];
    const auto& L = limits[j];
    // Written as "not within" so that a NaN peak fails the check.
    if (!(p.v_abs <= L.max_velocity * (1 + tol)) || !(p.a_abs <= L.max_acceleration * (1 + tol)) ||
        !(p.j_abs <= L.max_jerk * (1 + tol)) || !(p.q_min >= L.lower - tol) || !(p.q_max <= L.upper + tol))
      return false;
  }
  return true;
}

trajectory::Trajectory build_trajectory(const Task& task, const std::vector<std::vector<double>>& durations) {
  std::vector<std::vector<double>> W;
  for (std::size_t j = 0; j < task.joints(); ++j) W.push_back(joint_path(task, j));
  return scheme::build_multipoint(W, durations);
}

void check_sample_count(const Task& task, const trajectory::Trajectory& traj, const std::string& who) {
  const double n = std::floor(traj.duration() / task.control_period) + 2;
  if (!std::isfinite(traj.duration()) || n > static_cast<double>(task.max_samples))
    throw InputError(
        fmt::format("control_period: the {:.6g} s trajectory of {} at {} s per sample needs {:.3g} samples, more than "
                    "max_samples {} (raise the task key max_samples or the control_period)",
                    traj.duration(), who, task.control_period, n, task.max_samples));
  // Every result keeps its samples and is written as CSV, ROS and end-effector text: ≈ 96 B per sampled value
  // (measured: 1.03 GB peak for 1.77·10^6 samples of 6 joints and the tool position).
  constexpr double kBytesPerValue = 96;
  const double results = static_cast<double>(task.optimizers.size() + (task.baseline_durations.empty() ? 0 : 1));
  util::check_memory(n * static_cast<double>(task.joints() + 1) * kBytesPerValue * std::max(1.0, results),
                     "control_period",
                     fmt::format("sampling the {:.6g} s trajectory of {} every {} s ({:.3g} samples per result)",
                                 traj.duration(), who, task.control_period, n),
                     "raise the control_period");
}

namespace {
std::array<double, 3> tool_position(const robot::Kinematics& kin, const std::vector<double>& q) {
  const Eigen::Vector3d p =
      kin.forward(Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()))).translation();
  return {p.x(), p.y(), p.z()};
}
std::vector<std::array<double, 3>> tool_path(const robot::Robot& robot, const std::vector<trajectory::Sample>& s) {
  robot::Kinematics kin(robot);
  std::vector<std::array<double, 3>> path;
  path.reserve(s.size());
  for (const auto& x : s) path.push_back(tool_position(kin, x.q));
  return path;
}
double length(const std::vector<std::array<double, 3>>& path) {
  double len = 0;
  for (std::size_t k = 1; k < path.size(); ++k)
    len += (Eigen::Vector3d(path[k].data()) - Eigen::Vector3d(path[k - 1].data())).norm();
  return len;
}
}  // namespace

double path_length(const robot::Robot& robot, const trajectory::Trajectory& traj, double period) {
  return length(tool_path(robot, traj.sample(period)));
}

std::vector<const MethodResult*> PlanOutput::all_results() const {
  std::vector<const MethodResult*> all;
  if (!task.baseline_durations.empty()) all.push_back(&baseline);
  for (const auto& r : results) all.push_back(&r);
  return all;
}

namespace {
/// The cycle bound, samples, end-effector path and its length: what the writers and the tables need of a result.
/// When the part is held [s]: from the earliest joint passing waypoint `from` to the latest passing `to` (one instant
/// each in synchronized mode).
std::array<double, 2> held_span(const MethodResult& r, std::size_t from, std::size_t to) {
  std::array<double, 2> span{std::numeric_limits<double>::infinity(), 0};
  for (const auto& j : r.joints) {
    double t = 0;
    for (std::size_t k = 0; k < j.segment_times.size() && k < to; ++k) {
      if (k == from) span[0] = std::min(span[0], t);
      t += j.segment_times[k];
    }
    if (from == 0) span[0] = 0;
    span[1] = std::max(span[1], t);
  }
  return span;
}

/// The dynamics models of a task: with the payload (`held`) and without (`bare`, the tool alone).
struct TaskModels {
  robot::Kinematics kin;
  robot::Dynamics held, bare;
  explicit TaskModels(const Task& task)
      : kin(task.robot), held(kin, task.gravity, task.payload), bare(kin, task.gravity) {}
};

/// The models the arm moves with over a motion that passes the waypoints after `durations` [s] (synchronized: one
/// instant per waypoint): the payload from the instant it passes payload_from to the instant it passes payload_to.
std::vector<TorquePhase> torque_phases(const Task& task, const std::vector<double>& durations, const TaskModels& m) {
  if (!task.payload_changes()) return {{0.0, &m.held}};
  const auto pass = [&](std::size_t k) {
    double t = 0;
    for (std::size_t i = 0; i < k && i < durations.size(); ++i) t += durations[i];
    return t;
  };
  std::vector<TorquePhase> p;
  if (task.payload_from == 0)
    p.push_back({0.0, &m.held});
  else
    p.push_back({0.0, &m.bare}), p.push_back({pass(task.payload_from), &m.held});
  if (task.payload_to) p.push_back({pass(*task.payload_to), &m.bare});
  return p;
}

/// The scheme's view of the same models: the payload's changes at waypoints.
void set_scheme_models(const Task& task, const TaskModels& m, scheme::Model& model) {
  model.dynamics = task.payload_from == 0 ? &m.held : &m.bare;
  if (task.payload_from > 0) model.changes.push_back({task.payload_from, &m.held});
  if (task.payload_to) model.changes.push_back({*task.payload_to, &m.bare});
  model.torque_limits = task.torque_limit();
}

TorqueOptions torque_options(const Task& task) {
  TorqueOptions o;
  for (const auto& j : task.robot.joints) o.names.push_back(j.name), o.prismatic.push_back(!j.rotates());
  return o;
}

/// The torque certificate (§16.4); with torque_policy slow_down a violating result (without a motion program, whose
/// instants the program certificate fixed) is slowed down uniformly until it is certified within (eq. 16.8).
void certify_torques(const Task& task, const TaskModels& models, MethodResult& r) {
  const auto phases = torque_phases(task, r.joints.front().segment_times, models);
  const TorqueOptions o = torque_options(task);
  r.torque = certify_torque(phases, r.trajectory, task.torque_limit(), o);
  if (!r.torque->within && task.torque_slow_down && !r.program) {
    auto slow = slow_down_for_torque(phases, r.trajectory, task.torque_limit(), o);
    if (slow.report.within) {
      r.torque_slowdown = slow.factor;
      r.torque = std::move(slow.report);
      r.trajectory = r.trajectory.scaled_in_time(slow.factor);
      std::vector<std::vector<double>> durations;
      for (const auto& j : r.joints) {
        durations.push_back(j.segment_times);
        for (auto& d : durations.back()) d *= slow.factor;
      }
      fill_joint_reports(r, durations, task);  // slower: every box limit still holds
      r.optimum = kNaN;
    }
  }
  r.within_limits = r.within_limits && r.torque->within;
}

/// With a cell (`model`), the clearance certificate too: a result not proven free is not within limits.
void finish(const Task& task, const PlanOutput& out, MethodResult& r, const std::string& who,
            const cell::CollisionModel* model) {
  r.lower_bound = out.bound.cycle;
  std::optional<TaskModels> models;
  if (task.checks_torque()) {
    models.emplace(task);
    certify_torques(task, *models, r);
  }
  check_sample_count(task, r.trajectory, who);
  r.samples = r.trajectory.sample(task.control_period);
  r.tool_path = tool_path(task.robot, r.samples);
  r.path_length_m = length(r.tool_path);
  if (r.torque) r.torques = sample_torques(torque_phases(task, r.joints.front().segment_times, *models), r.samples);
  if (!model) return;
  cell::ClearanceOptions o;
  o.clearance = task.clearance;
  if (const auto& part = task.cell->part) o.held = held_span(r, part->from, part->to);
  r.clearance = cell::certify_clearance(*model, r.trajectory, o);
  r.within_limits = r.within_limits && r.clearance->free();
}

MethodResult plan_baseline(const Task& task, const std::vector<trajectory::JointLimits>& limits) {
  MethodResult b;
  b.optimizer = "baseline";
  b.method = "spline353";
  b.mode = task.mode;
  std::vector<std::vector<double>> d(task.joints(), task.baseline_durations);
  b.trajectory = build_trajectory(task, d);
  fill_joint_reports(b, d, task);
  b.within_limits = check_limits(limits, b);
  b.optimum = b.gap = kNaN;
  for (auto& j : b.joints) j.optimum = j.gap = kNaN;
  for (const auto& j : b.joints)
    if (!std::isfinite(j.peaks.v_abs) || !std::isfinite(j.peaks.a_abs) || !std::isfinite(j.peaks.j_abs))
      throw InputError("baseline_durations: the baseline trajectory is not finite; give longer durations",
                       "baseline_durations");
  return b;
}

/// One synchronized result named after a scheme with its own solver, from what it solved; it must pass the exact limit
/// check.
MethodResult own_result(const Task& task, const scheme::Entry& entry, const std::vector<trajectory::JointLimits>& L,
                        scheme::Solved solved) {
  MethodResult r;
  r.optimizer = entry.name;
  r.method = entry.name;
  r.mode = Mode::Synchronized;
  r.trajectory = std::move(solved.trajectory);
  fill_joint_reports(r, std::vector<std::vector<double>>(task.joints(), solved.durations), task);
  r.optimum = r.gap = kNaN;
  r.reference = solved.reference;
  r.evaluations = solved.evaluations;
  r.within_limits = check_limits(L, r);
  if (!r.within_limits)
    throw std::runtime_error(
        fmt::format("internal: the {} method returned a trajectory that fails the exact limit check", entry.name));
  return r;
}

/// A scheme with its own solver through every waypoint.
MethodResult plan_own(const Task& task, const scheme::Entry& entry, const std::vector<trajectory::JointLimits>& L) {
  optim::detail::Stopwatch clock;
  auto in = scheme_input(task, {}, L);
  // The model a scheme may plan with: the dynamics, the torque limits, and the torque certificate (§16.4) as the
  // check of what it planned.
  std::optional<TaskModels> models;
  const TorqueOptions options = torque_options(task);
  if (task.checks_torque()) {
    models.emplace(task);
    set_scheme_models(task, *models, in.model);
    in.model.violations = [&](const trajectory::Trajectory& t, const std::vector<double>& durations) {
      return certify_torque(torque_phases(task, durations, *models), t, in.model.torque_limits, options).spans;
    };
  }
  auto r = own_result(task, entry, L, entry.make(in)->solve({task.settings, task.certify_tolerance}));
  r.runtime_ms = clock.ms();
  return r;
}

/// A motion program planned by a scheme with its own solver, certified (plan/program.hpp).
MethodResult plan_own_program(const Task& task, const scheme::Entry& entry,
                              const std::vector<trajectory::JointLimits>& L, const LinMoves& lin) {
  optim::detail::Stopwatch clock;
  auto r = own_result(task, entry, L, plan_program(task, entry, L, lin));
  const std::vector<double> durations = r.joints.front().segment_times;
  r.program = certify_program(task, r.trajectory, durations, lin);
  if (std::any_of(task.program.begin(), task.program.end(), [](const WaypointSpec& w) { return w.zone > 0; }))
    r.program->exact_cycle = plan_program(task, entry, L, lin, false).trajectory.duration();
  r.runtime_ms = clock.ms();
  r.within_limits = r.program->within;
  return r;
}

/// The problems of a scheme searched by optimizers: one shared problem, or one per joint.
std::vector<std::vector<std::size_t>> groups_of(const Task& task) {
  std::vector<std::vector<std::size_t>> groups;
  const std::size_t nj = task.joints();
  if (task.mode == Mode::Synchronized) {
    std::vector<std::size_t> all(nj);
    for (std::size_t j = 0; j < nj; ++j) all[j] = j;
    groups.push_back(all);
  } else {
    for (std::size_t j = 0; j < nj; ++j) groups.push_back({j});
  }
  return groups;
}

optim::Certificate certify_group(const Task& task, const scheme::Scheme& s, std::size_t g, std::size_t groups,
                                 std::size_t joints) {
  optim::CertifyOptions co;
  co.tolerance = task.certify_tolerance;
  // A box budget, never a wall-clock limit, ends the search: the same input gives the same certificate on any
  // machine load. 2–4 waypoints certify within a few thousand boxes; 5–9 use the interval-gradient bounds at
  // about 40,000 boxes/s for one joint (a box costs about the group's joint count), so 150,000 boxes per joint
  // of the group keep a plan within seconds (status "budget", bounds still valid).
  co.max_boxes = task.waypoints.size() <= 4 ? 2'000'000 : 150'000 / std::max<std::size_t>(1, joints);
  optim::Certificate cert;
  if (task.certify && s.certifiable()) cert = s.certify(co);
  if (cert.status == optim::Certificate::Status::Infeasible) {
    const std::string who = groups == 1 ? std::string("the synchronized problem") : fmt::format("joint {}", g + 1);
    throw InputError(
        fmt::format("limits: no segment durations within [{}, {}] s satisfy the velocity, acceleration, jerk and "
                    "range limits of {}",
                    task.min_duration, task.max_duration, who),
        "limits");
  }
  return cert;
}

/// One optimizer over every problem of the task's scheme.
MethodResult optimize(const Task& task, const std::string& name, const std::vector<std::vector<std::size_t>>& groups,
                      const std::vector<std::unique_ptr<scheme::Scheme>>& schemes,
                      const std::vector<trajectory::JointLimits>& limits) {
  MethodResult r;
  r.optimizer = name;
  r.method = task.method;
  r.mode = task.mode;
  std::vector<std::vector<double>> durations(task.joints());
  std::vector<trajectory::JointTrack> tracks(task.joints());
  for (std::size_t g = 0; g < schemes.size(); ++g) {
    const auto res = optim::make_optimizer(name, task.settings)->run(*schemes[g]->problem());
    if (!std::isfinite(res.best_f))
      throw InputError(fmt::format("limits: {} found no durations within [{}, {}] s that satisfy the limits{}", name,
                                   task.min_duration, task.max_duration,
                                   schemes.size() > 1 ? fmt::format(" of joint {}", g + 1) : std::string()),
                       "limits");
    r.evaluations += res.evaluations;
    r.runtime_ms += res.wall_ms;
    r.convergence.push_back(res.best_per_iteration);
    r.convergence_evaluations.push_back(res.evaluations_per_iteration);
    r.first_iteration_best.push_back(res.best_per_iteration.empty() ? res.best_f : res.best_per_iteration.front());
    const auto d = schemes[g]->durations(res.best_x.data());
    const auto traj = schemes[g]->build(res.best_x.data());
    for (std::size_t i = 0; i < groups[g].size(); ++i) {
      durations[groups[g][i]] = d;
      tracks[groups[g][i]] = traj.joint(i);
    }
  }
  r.trajectory = trajectory::Trajectory(std::move(tracks));
  fill_joint_reports(r, durations, task);
  r.within_limits = check_limits(limits, r);
  if (!r.within_limits)
    throw std::runtime_error(fmt::format("internal: {} returned durations that fail the exact limit check", name));
  return r;
}
}  // namespace

namespace {
/// One plan of the task; `solved`: its Cartesian waypoints are already in task.waypoints.
PlanOutput plan_once(Task task, const Progress& progress, bool solved) {
  auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  PlanOutput out;
  if (!task.cartesian.empty() && !solved) out.ik_solutions = solve_waypoints(task);
  task.validate();
  const auto& entry = *scheme::find_scheme(task.method);
  out.limits = effective_limits(task);
  LinMoves lin;
  if (task.has_program()) {
    task.baseline_durations.clear();  // the 3-5-3 baseline passes every waypoint at speed: no program
    lin = plan_lin_moves(task, out.limits);
  }
  out.bound = physical_lower_bound(task);
  out.jerk_bound = jerk_aware_lower_bound(task);
  if (std::any_of(task.program.begin(), task.program.end(), [](const WaypointSpec& w) { return w.zone > 0; })) {
    // The bounds assume every waypoint passed exactly; fly-by zones move the pass points.
    out.bound = {std::vector<double>(task.joints(), 0.0), 0.0, "none (fly-by zones move the pass points)"};
    out.jerk_bound = out.bound;
  }
  {
    robot::Kinematics kin(task.robot);
    for (const auto& w : task.waypoints) out.tool_waypoints.push_back(tool_position(kin, w));
  }
  std::optional<cell::CollisionModel> model;
  if (task.cell) {
    model.emplace(task.robot, *task.cell, task.settings.seed);
    out.clearance_pairs = model->pairs().size();
    out.excluded_pairs = model->excluded();
  }
  const cell::CollisionModel* cell_model = model ? &*model : nullptr;
  if (!task.baseline_durations.empty()) {
    out.baseline = plan_baseline(task, out.limits);
    finish(task, out, out.baseline, "baseline", cell_model);
  }

  if (entry.own_solver) {
    say(fmt::format("planning with the {} method", entry.name));
    auto r = task.has_program() ? plan_own_program(task, entry, out.limits, lin) : plan_own(task, entry, out.limits);
    finish(task, out, r, entry.name, cell_model);
    out.results.push_back(std::move(r));
    out.task = std::move(task);
    return out;
  }

  // Problems and their certificates. (No progress lines before this point: input errors found here must be
  // the only line on stderr.)
  const auto groups = groups_of(task);
  std::vector<std::unique_ptr<scheme::Scheme>> schemes;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    schemes.push_back(entry.make(scheme_input(task, groups[g], out.limits)));
    out.certificates.push_back(certify_group(task, *schemes.back(), g, groups.size(), groups[g].size()));
  }
  for (const auto& name : task.optimizers) {
    say(fmt::format("optimizing with {} ({} × {}, seed {})", name, task.settings.population, task.settings.iterations,
                    task.settings.seed));
    auto r = optimize(task, name, groups, schemes, out.limits);
    finish(task, out, r, name, cell_model);
    out.results.push_back(std::move(r));
  }
  attach_certificates(out.results, groups, out.certificates, task.certify_tolerance);
  out.task = std::move(task);
  return out;
}

/// The segment (waypoint k to k + 1) holding time t of result r.
std::size_t segment_at(const MethodResult& r, double t) {
  const auto& times = r.joints.front().segment_times;
  double end = 0;
  for (std::size_t k = 0; k < times.size(); ++k)
    if (t <= (end += times[k])) return k;
  return times.size() - 1;
}

/// Inserts `via` after waypoint k (its baseline duration split evenly); updates the user waypoints' indices.
void insert_via(Task& task, std::vector<std::size_t>& user, std::size_t k, const std::vector<robot::JointVector>& via) {
  std::vector<std::vector<double>> rows;
  for (const auto& q : via) rows.emplace_back(q.data(), q.data() + q.size());
  task.waypoints.insert(task.waypoints.begin() + static_cast<std::ptrdiff_t>(k + 1), rows.begin(), rows.end());
  if (k < task.baseline_durations.size()) {
    const double part = task.baseline_durations[k] / static_cast<double>(via.size() + 1);
    task.baseline_durations[k] = part;
    task.baseline_durations.insert(task.baseline_durations.begin() + static_cast<std::ptrdiff_t>(k + 1), via.size(),
                                   part);
  }
  if (!task.program.empty())
    task.program.insert(task.program.begin() + static_cast<std::ptrdiff_t>(k + 1), via.size(), WaypointSpec{});
  if (!task.cartesian.empty()) {  // a via's pose (kept beside its joints, so the indices stay aligned)
    const robot::Kinematics kin(task.robot);
    std::vector<CartesianPose> poses;
    for (const auto& q : via) {
      const auto f = kin.forward(q);
      poses.push_back({f.translation(), robot::matrix_to_rpy(f.linear()), {}});
    }
    task.cartesian.insert(task.cartesian.begin() + static_cast<std::ptrdiff_t>(k + 1), poses.begin(), poses.end());
  }
  for (auto& u : user)
    if (u > k) u += via.size();
  if (task.cell && task.cell->part) {  // the part stays held between the same waypoints
    if (task.cell->part->from > k) task.cell->part->from += via.size();
    if (task.cell->part->to > k) task.cell->part->to += via.size();
  }
}
}  // namespace

PlanOutput run_plan(Task task, const Progress& progress) {
  PlanOutput out = plan_once(std::move(task), progress, false);
  for (std::size_t k = 0; k < out.task.waypoints.size(); ++k) out.user_waypoints.push_back(k);
  if (!out.task.avoid) return out;
  const auto ik = out.ik_solutions;
  const cell::CollisionModel model(out.task.robot, *out.task.cell, out.task.settings.seed);
  out.avoid_status = "clear";
  while (true) {
    const auto bad = std::find_if(out.results.begin(), out.results.end(),
                                  [](const MethodResult& r) { return r.clearance && !r.clearance->free(); });
    if (bad == out.results.end()) break;
    if (out.avoid_rounds == kAvoidRounds) {
      out.avoid_status = "rounds";
      break;
    }
    const std::size_t k = segment_at(*bad, bad->clearance->time);
    if (out.task.spec(k + 1).move == Move::Lin) {  // a LIN move keeps its line: no via points on it
      out.avoid_status = "lin move";
      break;
    }
    const auto& w = out.task.waypoints;
    const robot::JointVector a = Eigen::Map<const Eigen::VectorXd>(w[k].data(), static_cast<Eigen::Index>(w[k].size()));
    const robot::JointVector b =
        Eigen::Map<const Eigen::VectorXd>(w[k + 1].data(), static_cast<Eigen::Index>(w[k + 1].size()));
    cell::ViaOptions vo;
    vo.clearance = out.task.clearance;
    vo.margin = 0.02 * std::pow(1.5, static_cast<double>(out.avoid_rounds));
    vo.seed = out.task.settings.seed + out.avoid_rounds;
    auto via = cell::find_via_points(model, a, b, vo);
    if (!via) {
      out.avoid_status = "no path";
      break;
    }
    if (via->empty()) via->push_back(0.5 * (a + b));  // the straight line is clear: make the motion follow it
    if (progress)
      progress(fmt::format("{}: {} between waypoints {} and {} at {:.4g} s; re-planning through {} via point(s)",
                           bad->optimizer, util::name_of(bad->clearance->status), k, k + 1, bad->clearance->time,
                           via->size()));
    Task next = out.task;
    auto user = out.user_waypoints;
    insert_via(next, user, k, *via);
    const std::size_t rounds = out.avoid_rounds + 1;
    out = plan_once(std::move(next), progress, true);
    out.user_waypoints = std::move(user);
    out.ik_solutions = ik;
    out.avoid_rounds = rounds;
    out.avoid_status = "clear";
  }
  return out;
}

}  // namespace armtraj::plan
