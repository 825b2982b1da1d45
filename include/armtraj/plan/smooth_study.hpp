#pragma once
/// @file smooth_study.hpp
/// The smooth scheme on random tasks (`armtraj study-smooth`), task i drawn from seed + i, in one of two
/// distributions:
///  - wide: 1–7 joints with ranges U(−3, −0.5)…U(0.5, 3) rad, 2–12 waypoints uniform in 80 % of each range,
///    per joint |q̇| ≤ U(0.5, 3), |q̈| ≤ U(0.5, 4), |jerk| ≤ U(5, 40);
///  - paper: the paper arm, 3–6 waypoints uniform in 80 % of its ranges, per joint |q̇| ≤ U(0.5, 2),
///    |q̈| ≤ U(0.5, 3), |jerk| ≤ U(5, 40).
/// Per task: limit violations on the exact peaks, wind-up, the `stop` baseline, the 3-5-3 / N-waypoint optimum
/// (certified for N ≤ 4, GKSO's best beyond), both lower bounds (plan/bound.hpp) and the planning time.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "armtraj/plan/task.hpp"
#include "armtraj/scheme/smooth.hpp"

namespace armtraj::plan {

enum class StudyDistribution { Wide, Paper };

struct SmoothStudyOptions {
  std::size_t tasks = 1000;
  std::uint64_t seed = 1;
  unsigned jobs = 1;
  StudyDistribution distribution = StudyDistribution::Wide;
  bool allow_wind_up = false;
  int wind_up_starts = kDefaultWindUpStarts;  ///< Task::wind_up_starts of every task
  bool reference = true;                      ///< also compute the 3-5-3 / N-waypoint optimum of every task
  scheme::SmoothOptions smooth;
};
struct SmoothStudyRow {
  std::size_t task = 0, waypoints = 0, joints = 0;
  double cycle = 0;       ///< smooth [s]
  double reference = 0;   ///< 3-5-3 / N-waypoint optimum [s] (NaN if not computed or none found)
  double bound = 0;       ///< bang-bang bound, per joint (plan/bound.hpp physical_lower_bound) [s]
  double runtime_ms = 0;  ///< planning time of the smooth scheme (a measurement: varies with the machine's load)
  bool within_limits = false;
  double stop_cycle = 0;  ///< the `stop` baseline's cycle [s]
  double jerk_bound = 0;  ///< lower bound with jerk and shared arrival times (plan/bound.hpp) [s]
  double wind_up = 0;     ///< largest wind-up over the joints (trajectory::wind_up) [rad]
};
/// Task i of the study.
Task random_smooth_task(std::uint64_t seed, StudyDistribution distribution = StudyDistribution::Wide);
std::vector<SmoothStudyRow> smooth_study(const SmoothStudyOptions& opt,
                                         const std::function<void(const std::string&)>& progress = {});

}  // namespace armtraj::plan
