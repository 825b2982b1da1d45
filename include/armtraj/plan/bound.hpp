#pragma once
/// @file bound.hpp
/// The physical lower bound on the cycle time (docs/method.md §8): each joint alone, rest-to-rest
/// through its waypoints with bang-bang acceleration under |q̇| ≤ v, |q̈| ≤ a, stopping only where its
/// motion reverses. No trajectory that respects the velocity and acceleration limits, smooth or not,
/// can be faster; jerk limits and synchronisation only add time.
#include <string>
#include <vector>

#include "armtraj/plan/task.hpp"

namespace armtraj::plan {

struct LowerBound {
  std::vector<double> joint;  ///< per joint [s]
  double cycle = 0;           ///< max over joints [s]
  /// What the bound accounts for, in words (the CLI's bound line and summary.json's `kind`), e.g. "bang-bang per
  /// joint, jerk, shared arrival times, rest where a joint reverses (no wind-up)".
  std::string kind;
};

/// Minimum rest-to-rest time over distance D: D/v + v/a when D ≥ v²/a, else 2√(D/a).
double rest_to_rest_time(double distance, double v, double a);

LowerBound physical_lower_bound(const Task& task);

/// A lower bound on the time [s] a joint starting at rest (q̇ = q̈ = 0) needs to first be `distance` away, in any
/// state, under L's velocity, acceleration and (possibly infinite) jerk limits: the inverse of the largest
/// displacement any admissible motion can reach in a given time (docs/method.md §11). For distances past the
/// acceleration phase it is D/V + (V/A + A/J)/2 — half the acceleration time of the rest-to-rest profile.
double rest_to_reach_time(double distance, const trajectory::JointLimits& L);

/// The same under the limits the task's scheme plans with (effective_limits), jerk-aware: a joint whose
/// waypoints form one monotone run starts and ends at rest with zero acceleration, so its time is at least the
/// third-order rest-to-rest time (trajectory/scurve.hpp); other joints keep the bang-bang bound of their runs
/// (`joint`). In synchronized mode the cycle also accounts for the shared arrival times: at least the earliest
/// arrival at some waypoint plus the shortest remainder from it, each over the worst joint (docs/method.md §11), and
/// for the velocities the joints share there (plan/velocity_bound.hpp, §11.1).
/// For schemes that never wind up (smooth unless wind_up: allow, stop) also the sum over segments of the slowest
/// joint's bang-bang time with the ends where it must be at rest, plus the jerk lag at the task's ends (segment_floors,
/// docs/method.md §12.5, §11.1). With a moving start or end both bounds fall back to each joint's path length over
/// its velocity limit.
/// No trajectory within those limits (and of that kind) is faster.
LowerBound jerk_aware_lower_bound(const Task& task);

}  // namespace armtraj::plan
