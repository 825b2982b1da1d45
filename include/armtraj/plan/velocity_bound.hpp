#pragma once
/// @file velocity_bound.hpp
/// A lower bound on the synchronized cycle that couples the joints through their velocities at a shared waypoint
/// (docs/method.md §11.1). At waypoint k every joint j passes at the same time t_k with some velocity v_j: the time
/// before is at least max_j E_j(v_j), the time after at least max_j R_j(v_j), so the cycle is at least the minimum
/// over the velocities of the sum. E_j and R_j are bounds of the double integrator (|q̇| ≤ V, |q̈| ≤ A) over the
/// joint's monotone runs, raised by A/(2J) at an end at rest when the jerk is limited (a motion starting from
/// q̈ = 0 lags a double integrator by that much, eq. 11.4). Valid with or without wind-up.
#include <vector>

#include "armtraj/plan/task.hpp"

namespace armtraj::plan {

/// The least time [s] a double integrator with |q̇| ≤ V [rad/s or m/s] and |q̈| ≤ A needs to move by d [rad or m]
/// from velocity v0 to velocity v1 (|v0|, |v1| ≤ V): accelerate to a peak, cruise at ±V if it is reached, decelerate
/// — or the mirror image (eq. 11.2). Returns +∞ if neither family reaches the end state.
double double_integrator_time(double d, double v0, double v1, double V, double A);

/// The double integrator's limits of one joint, and the shift a jerk limit J adds at an end at rest.
struct RunLimits {
  double V = 0;           ///< velocity limit [rad/s or m/s]
  double A = 0;           ///< acceleration limit [rad/s² or m/s²]
  double lag = 0;         ///< A/(2J): time a jerk-limited start from q̈ = 0 lags the double integrator [s]
  double shift = 0;       ///< A³/(24J²): the largest position offset that lag leaves (eq. 11.4) [rad or m]
  double ramp = 0;        ///< A/J: the lag holds for motions at least this long [s]
  double ramp_reach = 0;  ///< A³/(6J²): the farthest a motion from rest gets within `ramp` [rad or m]
};

RunLimits run_limits(const trajectory::JointLimits& L);

/// Joint j's waypoints a..b split where its motion reverses: the lengths of the monotone runs [rad or m] in order,
/// and the signs of the first and the last run (0 where the joint does not move).
struct MonotoneRuns {
  std::vector<double> length;
  int first = 0;
  int last = 0;
};

MonotoneRuns monotone_runs(const std::vector<std::vector<double>>& waypoints, std::size_t j, std::size_t a,
                           std::size_t b);

/// Over every end velocity in [va, vb] and every distance in [d1, d2] (0 < d1 ≤ d2): a lower bound [s] on the
/// least time from velocity v to rest over exactly that distance (eq. 11.3; by time reversal also from rest to velocity
/// v). Uses that the time falls with v and rises with the distance below v = √(2Ad) and the reverse above.
double to_rest_time_over(double d1, double d2, double va, double vb, const RunLimits& L);

/// Over every velocity in [va, vb]: the least time [s] from v to zero velocity at least d ≥ 0 further on (or from
/// zero velocity to v over at least d), which is unimodal in v with its minimum at min(V, √(2Ad)).
double to_stop_time_over(double d, double va, double vb, const RunLimits& L);

/// The bound of the header over every interior waypoint, for a task at rest at both ends under `limits` (one per
/// joint) [s]. `cells` velocity cells per joint resolve the minimum over the velocities (each cell bounded below
/// exactly, so fewer cells only weaken the bound).
double waypoint_velocity_bound(const Task& task, const std::vector<trajectory::JointLimits>& limits, int cells = 512);

}  // namespace armtraj::plan
