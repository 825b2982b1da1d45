#include "armtraj/plan/planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "armtraj/io/error.hpp"
#include "armtraj/plan/bound.hpp"
#include "armtraj/plan/smooth.hpp"
#include "armtraj/robot/kinematics.hpp"
#include "armtraj/trajectory/multipoint.hpp"

namespace armtraj::plan {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void fill_joint_reports(MethodResult& r, const std::vector<std::vector<double>>& durations) {
  const auto peaks = trajectory::exact_peaks(r.trajectory);
  r.joints.clear();
  for (std::size_t j = 0; j < durations.size(); ++j) {
    JointReport jr;
    jr.segment_times = durations[j];
    for (double x : durations[j]) jr.total_time += x;
    jr.peaks = peaks[j];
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

bool check_limits(const Task& t, const MethodResult& r) {
  std::vector<trajectory::Extrema> peaks;
  for (const auto& j : r.joints) peaks.push_back(j.peaks);
  return peaks_within(peaks, t.limits, 1e-9);
}
}  // namespace

std::vector<double> joint_path(const Task& task, std::size_t j) {
  std::vector<double> q;
  for (const auto& w : task.waypoints) q.push_back(w[j]);
  return q;
}

trajectory::TimeObjective time_objective(const Task& task, const std::vector<std::size_t>& joints,
                                         const std::vector<trajectory::JointLimits>& limits) {
  std::vector<std::vector<double>> W;
  std::vector<trajectory::JointLimits> L;
  for (std::size_t j = 0; j < task.joints(); ++j)
    if (joints.empty() || std::find(joints.begin(), joints.end(), j) != joints.end()) {
      W.push_back(joint_path(task, j));
      L.push_back(limits[j]);
    }
  return trajectory::TimeObjective(std::move(W), std::move(L));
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
  std::vector<trajectory::JointTrack> tracks;
  const std::size_t n = task.waypoints.size();
  for (std::size_t j = 0; j < task.joints(); ++j) {
    const auto q = joint_path(task, j);
    trajectory::JointTrack tr;
    for (std::size_t k = 0; k + 1 < n; ++k)
      tr.segments.push_back(trajectory::multipoint_segment(q.data(), durations[j].data(), n, k));
    tracks.push_back(std::move(tr));
  }
  return trajectory::Trajectory(std::move(tracks));
}

void check_sample_count(const Task& task, const trajectory::Trajectory& traj, const std::string& who) {
  const double n = std::floor(traj.duration() / task.control_period) + 2;
  if (!std::isfinite(traj.duration()) || n > static_cast<double>(task.max_samples))
    throw io::InputError(
        fmt::format("control_period: the {:.6g} s trajectory of {} at {} s per sample needs {:.3g} samples, more than "
                    "max_samples {} (raise the task key max_samples or the control_period)",
                    traj.duration(), who, task.control_period, n, task.max_samples));
}

double path_length(const robot::Robot& robot, const trajectory::Trajectory& traj, double period) {
  robot::Kinematics kin(robot);
  const auto samples = traj.sample(period);
  double len = 0;
  Eigen::Vector3d prev = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const robot::JointVector q =
        Eigen::Map<const Eigen::VectorXd>(samples[k].q.data(), static_cast<Eigen::Index>(samples[k].q.size()));
    const Eigen::Vector3d p = kin.forward(q).translation();
    if (k > 0) len += (p - prev).norm();
    prev = p;
  }
  return len;
}

PlanOutput run_plan(Task task, const Progress& progress) {
  auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  PlanOutput out;
  if (!task.cartesian.empty()) {
    out.ik_solutions = solve_waypoints(task);
  }
  try {
    task.validate();
  } catch (const std::invalid_argument& e) {
    throw io::InputError(e.what());
  }
  const std::size_t nj = task.joints();
  const double cycle_bound = physical_lower_bound(task).cycle;

  // Baseline: the unoptimized durations (all joints share them).
  if (!task.baseline_durations.empty()) {
    MethodResult b;
    b.optimizer = "baseline";
    b.method = to_string(Method::Spline353);
    b.mode = task.mode;
    std::vector<std::vector<double>> d(nj, task.baseline_durations);
    b.trajectory = build_trajectory(task, d);
    fill_joint_reports(b, d);
    b.within_limits = check_limits(task, b);
    b.optimum = b.gap = kNaN;
    b.lower_bound = cycle_bound;
    for (auto& j : b.joints) j.optimum = j.gap = kNaN;
    for (const auto& j : b.joints)
      if (!std::isfinite(j.peaks.v_abs) || !std::isfinite(j.peaks.a_abs) || !std::isfinite(j.peaks.j_abs))
        throw io::InputError("baseline_durations: the baseline trajectory is not finite; give longer durations");
    check_sample_count(task, b.trajectory, "baseline");
    b.path_length_mm = path_length(task.robot, b.trajectory, task.control_period);
    out.baseline = std::move(b);
  }

  if (task.method == Method::Smooth) {
    say("planning with the smooth method");
    auto r = plan_smooth(task);
    r.lower_bound = cycle_bound;
    if (!r.within_limits)
      throw std::runtime_error("internal: the smooth method returned a trajectory that fails the exact limit check");
    check_sample_count(task, r.trajectory, "smooth");
    r.path_length_mm = path_length(task.robot, r.trajectory, task.control_period);
    out.results.push_back(std::move(r));
    out.task = std::move(task);
    return out;
  }

  // Problems and their certificates: one shared problem, or one per joint. (No progress lines before
  // this point: input errors found here must be the only line on stderr.)
  std::vector<std::vector<std::size_t>> groups;
  if (task.mode == Mode::Synchronized) {
    std::vector<std::size_t> all(nj);
    for (std::size_t j = 0; j < nj; ++j) all[j] = j;
    groups.push_back(all);
  } else {
    for (std::size_t j = 0; j < nj; ++j) groups.push_back({j});
  }
  struct Group {
    trajectory::TimeObjective obj;
    optim::DurationBox box;
    optim::Certificate cert;
  };
  std::vector<Group> gs;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    auto obj = time_objective(task, groups[g], task.limits);
    auto box = optim::default_duration_box(obj, task.min_duration, task.max_duration);
    optim::CertifyOptions co;
    co.tolerance = task.certify_tolerance;
    co.max_seconds = task.waypoints.size() <= 4 ? 30.0 : 3.0;
    optim::Certificate cert;
    if (task.certify) cert = optim::certify_optimum(obj, box.lower, box.upper, co);
    if (cert.status == optim::Certificate::Status::Infeasible) {
      const std::string who =
          groups.size() == 1 ? std::string("the synchronized problem") : fmt::format("joint {}", g + 1);
      throw io::InputError(
          fmt::format("limits: no segment durations within [{}, {}] s satisfy the velocity, acceleration, jerk and "
                      "range limits of {}",
                      task.min_duration, task.max_duration, who));
    }
    out.certificates.push_back(cert);
    gs.push_back({std::move(obj), std::move(box), std::move(cert)});
  }

  for (const auto& name : task.optimizers) {
    say(fmt::format("optimizing with {} ({} × {}, seed {})", name, task.settings.population, task.settings.iterations,
                    task.settings.seed));
    MethodResult r;
    r.optimizer = name;
    r.method = to_string(Method::Spline353);
    r.mode = task.mode;
    r.lower_bound = cycle_bound;
    std::vector<std::vector<double>> durations(nj);
    for (std::size_t g = 0; g < gs.size(); ++g) {
      optim::TimeProblem p(gs[g].obj, gs[g].box.lower, gs[g].box.upper);
      const auto res = optim::make_optimizer(name, task.settings)->run(p);
      if (!std::isfinite(res.best_f))
        throw io::InputError(fmt::format("limits: {} found no durations within [{}, {}] s that satisfy the limits{}",
                                         name, task.min_duration, task.max_duration,
                                         gs.size() > 1 ? fmt::format(" of joint {}", g + 1) : std::string()));
      r.evaluations += res.evaluations;
      r.runtime_ms += res.wall_ms;
      r.convergence.push_back(res.best_per_iteration);
      r.convergence_evaluations.push_back(res.evaluations_per_iteration);
      r.first_iteration_best.push_back(res.best_per_iteration.empty() ? res.best_f : res.best_per_iteration.front());
      for (std::size_t j : groups[g]) durations[j] = res.best_x;
    }
    r.trajectory = build_trajectory(task, durations);
    fill_joint_reports(r, durations);
    r.within_limits = check_limits(task, r);
    if (!r.within_limits)
      throw std::runtime_error(fmt::format("internal: {} returned durations that fail the exact limit check", name));
    check_sample_count(task, r.trajectory, name);
    r.path_length_mm = path_length(task.robot, r.trajectory, task.control_period);
    out.results.push_back(std::move(r));
  }
  attach_certificates(out.results, groups, out.certificates, task.certify_tolerance);
  out.task = std::move(task);
  return out;
}

}  // namespace armtraj::plan
