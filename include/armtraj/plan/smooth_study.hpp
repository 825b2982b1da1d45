#pragma once
/// @file smooth_study.hpp
/// The smooth scheme on random tasks (4–8 waypoints uniform in 80 % of each joint's range,
/// |q̇| ≤ U(0.5, 3), |q̈| ≤ U(0.5, 4) per joint, jerk U(5, 40) rad/s³), task i drawn from seed + i:
/// violations, cycle against the 3-5-3 reference, the stop baseline and both lower bounds, wind-up
/// (`armtraj study-smooth`).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "armtraj/plan/task.hpp"
#include "armtraj/scheme/smooth.hpp"

namespace armtraj::plan {

struct SmoothStudyOptions {
  std::size_t tasks = 1000;
  std::uint64_t seed = 1;
  unsigned jobs = 1;
  scheme::SmoothOptions smooth{80, 300, 2, 1};
};
struct SmoothStudyRow {
  std::size_t task = 0, waypoints = 0;
  double cycle = 0, reference = 0, bound = 0, runtime_ms = 0;
  bool within_limits = false;
  double stop_cycle = 0;  ///< the `stop` baseline's cycle [s]
  double jerk_bound = 0;  ///< lower bound with jerk and shared arrival times (plan/bound.hpp) [s]
  double wind_up = 0;     ///< largest wind-up over the joints (trajectory::wind_up) [rad]
};
/// Task i of the study.
Task random_smooth_task(std::uint64_t seed);
std::vector<SmoothStudyRow> smooth_study(const SmoothStudyOptions& opt,
                                         const std::function<void(const std::string&)>& progress = {});

}  // namespace armtraj::plan
