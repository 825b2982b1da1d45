#pragma once
/// @file scurve.hpp
/// The time-optimal third-order rest-to-rest motion of one joint (docs/method.md §11): over a distance D
/// with |q̇| ≤ V, |q̈| ≤ A, |jerk| ≤ J (J = +∞: the second-order bang-bang profile), from rest
/// (q̇ = q̈ = 0) to rest.
/// The profile has up to seven constant-jerk phases: +J, 0, −J (accelerate to the peak velocity), cruise,
/// −J, 0, +J. Longer durations T ≥ T_min are reached by time scaling (q̇/s, q̈/s², jerk/s³ with s = T/T_min),
/// which keeps every limit.
#include <vector>

#include "armtraj/trajectory/polynomial.hpp"

namespace armtraj::trajectory {

/// Minimal rest-to-rest time [s] over distance |D| under the limits (0 when D = 0). Closed form:
/// peak acceleration a = min(A, √(vJ)), acceleration time T_a(v) = v/A + A/J (v ≥ A²/J) or 2√(v/J);
/// T = D/V + T_a(V) when D ≥ V·T_a(V), else 2·T_a(v) with the peak velocity v solving v·T_a(v) = D.
double rest_to_rest_time(double distance, double max_velocity, double max_acceleration, double max_jerk);

/// The rest-to-rest motion from q0 to q0 + D lasting exactly `duration` ≥ rest_to_rest_time(D, …) [s], as
/// cubic segments (one per phase; a single constant segment when D = 0). Throws std::invalid_argument when the
/// duration is shorter than the minimal time (relative slack 1e-12).
std::vector<Segment> rest_to_rest(double q0, double distance, double duration, double max_velocity,
                                  double max_acceleration, double max_jerk);

}  // namespace armtraj::trajectory
