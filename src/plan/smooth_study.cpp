#include "armtraj/plan/smooth_study.hpp"

#include "armtraj/scheme/stop.hpp"

#include <random>

#include <fmt/format.h>

#include "armtraj/plan/bound.hpp"
#include "armtraj/plan/planner.hpp"
#include "armtraj/util/parallel.hpp"
#include "optim/detail.hpp"

namespace armtraj::plan {

Task random_smooth_task(std::uint64_t seed) {
  std::mt19937_64 g(seed);
  Task t = paper_task();
  t.name = fmt::format("random_{}", seed);
  const auto n = std::uniform_int_distribution<std::size_t>(4, 8)(g);
  t.waypoints.clear();
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<double> w;
    for (const auto& j : t.robot.joints)
      w.push_back(std::uniform_real_distribution<double>(0.8 * j.lower, 0.8 * j.upper)(g));
    t.waypoints.push_back(w);
  }
  for (auto& l : t.limits) {
    l.max_velocity = std::uniform_real_distribution<double>(0.5, 3)(g);
    l.max_acceleration = std::uniform_real_distribution<double>(0.5, 4)(g);
  }
  t.smooth_jerk = std::uniform_real_distribution<double>(5, 40)(g);
  t.baseline_durations.clear();
  t.max_duration = 30;
  t.method = "smooth";
  return t;
}

std::vector<SmoothStudyRow> smooth_study(const SmoothStudyOptions& opt,
                                         const std::function<void(const std::string&)>& progress) {
  std::vector<SmoothStudyRow> rows(opt.tasks);
  util::parallel_for(
      opt.tasks, opt.jobs,
      [&](std::size_t i) {
        const Task t = random_smooth_task(opt.seed + i);
        const auto limits = effective_limits(t);
        optim::detail::Stopwatch clock;
        const scheme::Smooth s(scheme_input(t, {}, limits), opt.smooth);
        const auto r = s.solve({t.settings, t.certify_tolerance});
        const double ms = clock.ms();
        const auto peaks = trajectory::exact_peaks(r.trajectory);
        const auto stop = scheme::Stop(scheme_input(t, {}, limits)).solve({t.settings, t.certify_tolerance});
        double wind_up = 0;
        for (std::size_t j = 0; j < t.joints(); ++j)
          wind_up = std::max(wind_up, trajectory::wind_up(r.trajectory.joint(j), joint_path(t, j), r.durations));
        rows[i] = {i,
                   t.waypoints.size(),
                   r.trajectory.duration(),
                   r.reference,
                   physical_lower_bound(t).cycle,
                   ms,
                   peaks_within(peaks, limits, 0.0),
                   stop.trajectory.duration(),
                   jerk_aware_lower_bound(t).cycle,
                   wind_up};
      },
      [&](std::size_t d) {
        if (progress && (d % 50 == 0 || d == opt.tasks)) progress(fmt::format("{} / {} tasks", d, opt.tasks));
      });
  return rows;
}

}  // namespace armtraj::plan
