#pragma once
/// @file bound.hpp
/// The physical lower bound on the cycle time (docs/method.md §8): each joint alone, rest-to-rest
/// through its waypoints with bang-bang acceleration under |q̇| ≤ v, |q̈| ≤ a, stopping only where its
/// motion reverses. No trajectory that respects the velocity and acceleration limits, smooth or not,
/// can be faster; jerk limits and synchronisation only add time.
#include <vector>

#include "armtraj/plan/task.hpp"

namespace armtraj::plan {

struct LowerBound {
  std::vector<double> joint;  ///< per joint [s]
  double cycle = 0;           ///< max over joints [s]
};

/// Minimum rest-to-rest time over distance D: D/v + v/a when D ≥ v²/a, else 2√(D/a).
double rest_to_rest_time(double distance, double v, double a);

LowerBound physical_lower_bound(const Task& task);

/// The same under the limits the task's scheme plans with (effective_limits), jerk-aware: a joint whose
/// waypoints form one monotone run starts and ends at rest with zero acceleration, so its time is at least the
/// third-order rest-to-rest time (trajectory/scurve.hpp); other joints keep the bang-bang bound of their runs.
/// No trajectory within those limits is faster (docs/method.md §11). Paper task, jerk 20: 2.830 s (joint 1).
LowerBound jerk_aware_lower_bound(const Task& task);

}  // namespace armtraj::plan
