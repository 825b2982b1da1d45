#pragma once
/// @file spline353.hpp
/// The "3-5-3" joint trajectory through four waypoints (paper Section 3.3, eq. 9–12): a cubic from
/// rest, a quintic, and a cubic to rest, with position, velocity and acceleration continuous at the
/// two interior waypoints. 14 coefficients, 14 conditions (errata item 3).
#include <array>

#include "armtraj/trajectory/polynomial.hpp"

namespace armtraj::trajectory {

using Waypoints4 = std::array<double, 4>;  ///< q0, q1, q2, q3 [rad]
using Durations3 = std::array<double, 3>;  ///< t1, t2, t3 [s]

/// Closed form (docs/method.md §3): segment 1 is q0 + Δ1(τ/t1)³, segment 3 its mirror
/// q3 − Δ3(1 − τ/t3)³, and the quintic joins their end states:
/// q̇(t1) = 3Δ1/t1, q̈(t1) = 6Δ1/t1², q̇ at q2 = 3Δ3/t3, q̈ at q2 = −6Δ3/t3².
/// Throws std::invalid_argument for non-positive/NaN durations or NaN waypoints.
std::array<Segment, 3> spline353(const Waypoints4& q, const Durations3& t);

/// The same 14 coefficients from the paper's linear system M·A = Q (eq. 10–12, rebuilt row by row
/// from the 14 conditions and solved with Eigen's LU). Independent check of the closed form.
std::array<Segment, 3> spline353_linear_system(const Waypoints4& q, const Durations3& t);

/// Throws std::invalid_argument naming the first bad duration (must be finite and > 0).
void validate_durations(const double* t, std::size_t n);
/// Throws std::invalid_argument naming the first NaN/inf waypoint.
void validate_waypoints(const double* q, std::size_t n);

}  // namespace armtraj::trajectory
