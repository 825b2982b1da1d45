#include "armtraj/plan/smooth_study.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <fmt/format.h>

#include "armtraj/optim/gkso.hpp"
#include "armtraj/plan/bound.hpp"
#include "armtraj/plan/planner.hpp"
#include "armtraj/scheme/spline353.hpp"
#include "armtraj/scheme/stop.hpp"
#include "armtraj/util/parallel.hpp"
#include "optim/detail.hpp"

namespace armtraj::plan {

namespace {
/// An arm of n revolute joints (DH: alternating twists, 0.1 m links) with random ranges; only its ranges matter.
robot::Robot random_arm(std::size_t n, std::mt19937_64& g) {
  std::uniform_real_distribution<double> lo(-3, -0.5), hi(0.5, 3);
  std::vector<robot::Joint> joints;
  std::vector<robot::DhParameters> rows;
  for (std::size_t i = 0; i < n; ++i) {
    robot::Joint j;
    j.name = fmt::format("j{}", i + 1);
    j.lower = lo(g);
    j.upper = hi(g);
    j.max_velocity = 1;
    j.max_acceleration = 1.0;
    joints.push_back(j);
    rows.push_back({i % 2 ? std::numbers::pi / 2 : 0.0, 100, 0, 0});
  }
  return robot::make_dh_robot(fmt::format("random_{}", n), robot::DhConvention::Standard, std::move(joints),
                              std::move(rows));
}

/// The 3-5-3 / N-waypoint optimum of the task's smooth limits: certified for N ≤ 4, GKSO's best beyond (NaN if none).
double reference_353(const Task& t, const std::vector<trajectory::JointLimits>& limits) {
  const scheme::Spline353 s(scheme_input(t, {}, limits));
  if (t.waypoints.size() <= 4) {
    optim::CertifyOptions co;
    co.tolerance = t.certify_tolerance;
    const auto c = s.certify(co);
    if (c.status == optim::Certificate::Status::Certified || c.status == optim::Certificate::Status::Budget)
      return c.upper;
    return std::numeric_limits<double>::quiet_NaN();
  }
  optim::Settings st = t.settings;
  st.iterations = std::max<std::size_t>(st.iterations, 200);
  const auto r = optim::Gkso(st).run(s.time_problem());
  return std::isfinite(r.best_f) ? r.best_f : std::numeric_limits<double>::quiet_NaN();
}
}  // namespace

Task random_smooth_task(std::uint64_t seed, StudyDistribution distribution) {
  std::mt19937_64 g(seed);
  const auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(g); };
  const auto I = [&](std::size_t a, std::size_t b) { return std::uniform_int_distribution<std::size_t>(a, b)(g); };
  Task t = paper_task();
  t.name = fmt::format("random_{}", seed);
  const bool wide = distribution == StudyDistribution::Wide;
  if (wide) t.robot = random_arm(I(1, 7), g);
  const std::size_t n = wide ? I(2, 12) : I(3, 6);
  t.waypoints.clear();
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<double> w;
    for (const auto& j : t.robot.joints) w.push_back(U(0.8 * j.lower, 0.8 * j.upper));
    t.waypoints.push_back(w);
  }
  std::vector<double> v, a, jerk;
  for (std::size_t j = 0; j < t.robot.dof(); ++j) {
    v.push_back(wide ? U(0.5, 3) : U(0.5, 2));
    a.push_back(wide ? U(0.5, 4) : U(0.5, 3));
    jerk.push_back(U(5, 40));
  }
  t.limits = joint_limits(t.robot, v, a, jerk);
  t.baseline_durations.assign(n - 1, 1.0);
  t.max_duration = 30;
  t.method = "smooth";
  return t;
}

std::vector<SmoothStudyRow> smooth_study(const SmoothStudyOptions& opt,
                                         const std::function<void(const std::string&)>& progress) {
  std::vector<SmoothStudyRow> rows(opt.tasks);
  scheme::SmoothOptions smooth = opt.smooth;
  if (opt.jobs != 1 && smooth.threads == 0) smooth.threads = 1;  // the tasks share the cores: one thread each
  util::parallel_for(
      opt.tasks, opt.jobs,
      [&](std::size_t i) {
        Task t = random_smooth_task(opt.seed + i, opt.distribution);
        t.allow_wind_up = opt.allow_wind_up;
        t.wind_up_starts = opt.wind_up_starts;
        const auto limits = effective_limits(t);
        optim::detail::Stopwatch clock;
        const scheme::Smooth s(scheme_input(t, {}, limits), smooth);
        const auto r = s.solve({t.settings, t.certify_tolerance});
        const double ms = clock.ms();
        const auto peaks = trajectory::exact_peaks(r.trajectory);
        const auto stop = scheme::Stop(scheme_input(t, {}, limits)).solve({t.settings, t.certify_tolerance});
        double wind_up = 0;
        for (std::size_t j = 0; j < t.joints(); ++j)
          wind_up = std::max(wind_up, trajectory::wind_up(r.trajectory.joint(j), joint_path(t, j), r.durations));
        SmoothStudyRow row;
        row.task = i;
        row.waypoints = t.waypoints.size();
        row.joints = t.joints();
        row.cycle = r.trajectory.duration();
        row.reference = opt.reference ? reference_353(t, limits) : std::numeric_limits<double>::quiet_NaN();
        row.bound = physical_lower_bound(t).cycle;
        row.runtime_ms = ms;
        row.within_limits = peaks_within(peaks, limits, 0.0);
        row.stop_cycle = stop.trajectory.duration();
        row.jerk_bound = jerk_aware_lower_bound(t).cycle;
        row.wind_up = wind_up;
        rows[i] = row;
      },
      [&](std::size_t d) {
        if (progress && (d % 50 == 0 || d == opt.tasks)) progress(fmt::format("{} / {} tasks", d, opt.tasks));
      });
  return rows;
}

}  // namespace armtraj::plan
