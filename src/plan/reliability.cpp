#include "armtraj/plan/reliability.hpp"

#include <atomic>
#include <cmath>
#include <mutex>
#include <numbers>
#include <random>

#include <fmt/format.h>

#include "armtraj/error.hpp"
#include "armtraj/plan/planner.hpp"
#include "armtraj/util/parallel.hpp"

namespace armtraj::plan {

void ReliabilityCounts::add(const ReliabilityCounts& o) {
  tasks += o.tasks;
  planned += o.planned;
  input_errors += o.input_errors;
  internal_errors += o.internal_errors;
  non_finite += o.non_finite;
  violations += o.violations;
  samples_checked += o.samples_checked;
  smooth_tasks += o.smooth_tasks;
  per_joint_tasks += o.per_joint_tasks;
  for (const auto& [k, v] : o.input_error_kinds) input_error_kinds[k] += v;
  for (const auto& d : o.defects)
    if (defects.size() < 100) defects.push_back(d);
}

Task random_reliability_task(std::uint64_t seed, double smooth_share) {
  constexpr double pi = std::numbers::pi;
  std::mt19937_64 g(seed);
  auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(g); };
  auto I = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(g); };
  Task t;
  t.name = fmt::format("reliability_{}", seed);
  const auto convention = I(0, 1) ? robot::DhConvention::Standard : robot::DhConvention::Modified;
  const int n = I(1, 7);
  std::vector<robot::Joint> joints;
  std::vector<robot::DhParameters> rows;
  for (int j = 0; j < n; ++j) {
    robot::Joint J;
    J.name = fmt::format("j{}", j + 1);
    J.type = I(0, 9) == 0 ? robot::JointType::Prismatic : robot::JointType::Revolute;
    robot::DhParameters dh;
    dh.alpha = std::array<double, 3>{0, pi / 2, -pi / 2}[static_cast<std::size_t>(I(0, 2))];
    dh.a = U(0, 400);
    dh.d = U(0, 300);
    const double half = J.type == robot::JointType::Revolute ? U(0.2, 2 * pi) : U(10, 500);
    const double mid = U(-0.5, 0.5) * half;
    J.lower = mid - half;
    J.upper = mid + half;
    J.max_velocity = J.type == robot::JointType::Revolute ? U(0.3, 3) : U(50, 500);
    J.max_acceleration = J.type == robot::JointType::Revolute ? U(0.3, 4) : U(50, 800);
    joints.push_back(J);
    rows.push_back(dh);
  }
  t.robot = robot::make_dh_robot(t.name, convention, std::move(joints), std::move(rows));
  const int waypoints = I(2, 12);
  for (int k = 0; k < waypoints; ++k) {
    std::vector<double> w;
    for (const auto& J : t.robot.joints)
      w.push_back(U(J.lower + 0.1 * (J.upper - J.lower), J.upper - 0.1 * (J.upper - J.lower)));
    t.waypoints.push_back(w);
  }
  if (I(0, 4) == 0)
    t.waypoints[static_cast<std::size_t>(I(1, waypoints - 1))] = t.waypoints.front();  // a repeated pose
  const bool jerk = I(0, 2) == 0;
  for (const auto& J : t.robot.joints) {
    trajectory::JointLimits l;
    l.lower = J.lower;
    l.upper = J.upper;
    l.max_velocity = J.max_velocity;
    l.max_acceleration = *J.max_acceleration;
    if (jerk) l.max_jerk = J.type == robot::JointType::Revolute ? U(2, 40) : U(200, 5000);
    t.limits.push_back(l);
  }
  t.optimizers = {std::array<const char*, 3>{"gkso", "pso", "ipso"}[static_cast<std::size_t>(I(0, 2))]};
  t.settings.population = 10;
  t.settings.iterations = 10;
  t.settings.seed = seed;
  t.mode = I(0, 1) ? Mode::Synchronized : Mode::PerJoint;
  const bool smooth = U(0, 1) < smooth_share;
  t.method = smooth ? "smooth" : I(0, 3) == 0 ? "bspline" : "spline353";
  if (smooth) {
    t.mode = Mode::Synchronized;
    t.smooth_jerk = U(5, 40);
  }
  t.control_period = 0.01;
  t.max_duration = 60;
  t.certify = false;
  if (I(0, 1)) t.baseline_durations.assign(static_cast<std::size_t>(waypoints - 1), U(0.2, 5));
  return t;
}

namespace {
bool finite_result(const MethodResult& r) {
  if (!std::isfinite(r.total_time) || !std::isfinite(r.path_length_m)) return false;
  for (const auto& j : r.joints) {
    for (double x : j.segment_times)
      if (!std::isfinite(x)) return false;
    const auto& p = j.peaks;
    if (!std::isfinite(p.q_min) || !std::isfinite(p.q_max) || !std::isfinite(p.v_abs) || !std::isfinite(p.a_abs) ||
        !std::isfinite(p.j_abs))
      return false;
  }
  return true;
}

/// Every control sample within the limits (relative slack 1e-9); counts the samples.
bool samples_within(const MethodResult& r, const std::vector<trajectory::JointLimits>& L, double period,
                    std::size_t& count) {
  for (const auto& s : r.trajectory.sample(period)) {
    ++count;
    for (std::size_t j = 0; j < L.size(); ++j) {
      const double tol = 1e-9;
      if (!std::isfinite(s.q[j]) || !std::isfinite(s.qd[j]) || !std::isfinite(s.qdd[j])) return false;
      if (s.q[j] < L[j].lower - tol || s.q[j] > L[j].upper + tol || std::abs(s.qd[j]) > L[j].max_velocity * (1 + tol) ||
          std::abs(s.qdd[j]) > L[j].max_acceleration * (1 + tol))
        return false;
    }
  }
  return true;
}

void run_one(std::uint64_t i, const ReliabilityOptions& opt, ReliabilityCounts& c) {
  Task t = random_reliability_task(opt.seed + i, opt.smooth_share);
  ++c.tasks;
  c.smooth_tasks += t.method == "smooth";
  c.per_joint_tasks += t.mode == Mode::PerJoint;
  auto defect = [&](const std::string& what) {
    if (c.defects.size() < 100) c.defects.push_back(fmt::format("task {} (seed {}): {}", i, opt.seed + i, what));
  };
  try {
    const auto out = run_plan(t);
    ++c.planned;
    const auto& limits = out.limits;
    std::vector<const MethodResult*> all;
    for (const auto& r : out.results) all.push_back(&r);
    if (!out.task.baseline_durations.empty()) all.push_back(&out.baseline);
    for (const auto* r : all) {
      if (!finite_result(*r)) {
        ++c.non_finite;
        defect(fmt::format("{}: non-finite result", r->optimizer));
        continue;
      }
      std::size_t n = 0;
      const bool sampled = samples_within(*r, limits, out.task.control_period, n);
      c.samples_checked += n;
      if (r->optimizer == "baseline") {  // may violate, but then must say so
        if (!sampled && r->within_limits) {
          ++c.violations;
          defect("baseline: samples outside the limits but reported within");
        }
        continue;
      }
      if (!r->within_limits || !sampled) {
        ++c.violations;
        defect(fmt::format("{}: {}", r->optimizer,
                           r->within_limits ? "a sample outside the limits" : "exact check failed"));
      }
    }
  } catch (const InputError& e) {
    ++c.input_errors;
    const std::string m = e.what();
    ++c.input_error_kinds[m.substr(0, m.find(':'))];
  } catch (const std::exception& e) {
    ++c.internal_errors;
    defect(fmt::format("internal error: {}", e.what()));
  }
}
}  // namespace

ReliabilityCounts reliability_study(const ReliabilityOptions& opt,
                                    const std::function<void(const std::string&)>& progress) {
  std::vector<std::uint64_t> mine;
  for (std::uint64_t i = 0; i < opt.tasks; ++i)
    if (i % opt.shard_count == opt.shard_index - 1) mine.push_back(i);
  std::vector<ReliabilityCounts> per(mine.size());
  util::parallel_for(
      mine.size(), opt.jobs, [&](std::size_t k) { run_one(mine[k], opt, per[k]); },
      [&](std::size_t d) {
        if (progress && (d % 1000 == 0 || d == mine.size())) progress(fmt::format("{} / {} tasks", d, mine.size()));
      });
  ReliabilityCounts total;
  for (const auto& p : per) total.add(p);  // in task order: the same counts and defect list for any job count
  return total;
}

}  // namespace armtraj::plan
