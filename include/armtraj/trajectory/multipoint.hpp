#pragma once
/// @file multipoint.hpp
/// The N-waypoint generalisation of 3-5-3 (docs/method.md §4): segment 1 is a cubic from rest,
/// segment N−1 a cubic to rest, the ones between are quintics. Junction states next to a cubic are
/// dictated by it (as in 3-5-3); a junction between two quintics gets the velocity and acceleration
/// of the parabola through its two neighbours (zero velocity where the motion reverses). Special
/// cases: N = 2 is one rest-to-rest quintic; N = 3 a cubic from rest then a quintic to rest; N = 4
/// is exactly 3-5-3. The only decision variables are the N−1 durations.
#include <cstddef>

#include "armtraj/trajectory/polynomial.hpp"

namespace armtraj::trajectory {

/// Segment k (0-based, 0 ≤ k < n−1) of the scheme for waypoints q[0..n) and durations t[0..n−1).
/// No allocation; O(1).
Segment multipoint_segment(const double* q, const double* t, std::size_t n, std::size_t k);

/// Velocity and acceleration the scheme assigns to waypoint k (0 ≤ k < n).
void multipoint_junction_state(const double* q, const double* t, std::size_t n, std::size_t k, double& v, double& a);

}  // namespace armtraj::trajectory
