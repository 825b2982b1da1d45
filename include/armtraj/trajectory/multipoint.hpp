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

/// The junction rule (the one implementation): velocity v and acceleration a the scheme assigns to waypoint k
/// (0 ≤ k < n) for durations t of any number type N — doubles here, intervals in the certificate
/// (optim/certify_general.cpp). `ops` supplies zero(), over(x, t) = x/t and over_sq(x, t) = x/t² for N (each
/// number type's own rounding: the double path is bit-for-bit the closed form).
template <class N, class Ops>
void junction_rule(const double* q, const N* t, std::size_t n, std::size_t k, N& v, N& a, const Ops& ops) {
  v = ops.zero();
  a = ops.zero();
  if (k == 0 || k + 1 >= n) return;  // rest at both ends
  if (k == 1) {                      // end of the cubic from rest (also N = 3's only interior junction)
    const double D = q[1] - q[0];
    v = ops.over(3 * D, t[0]);
    a = ops.over_sq(6 * D, t[0]);
    return;
  }
  if (k == n - 2) {  // start of the cubic to rest
    const double D = q[n - 1] - q[n - 2];
    v = ops.over(3 * D, t[n - 2]);
    a = ops.over_sq(-6 * D, t[n - 2]);
    return;
  }
  // between two quintics: the parabola through the neighbours (zero velocity where the motion reverses)
  const double D0 = q[k] - q[k - 1], D1 = q[k + 1] - q[k];
  const N s0 = ops.over(D0, t[k - 1]), s1 = ops.over(D1, t[k]);
  const N sum = t[k - 1] + t[k];
  if (D0 * D1 > 0) v = ops.over(t[k] * s0 + t[k - 1] * s1, sum);
  a = ops.over(2.0 * (s1 - s0), sum);
}

/// junction_rule on doubles.
void multipoint_junction_state(const double* q, const double* t, std::size_t n, std::size_t k, double& v, double& a);

}  // namespace armtraj::trajectory
