#include "armtraj/trajectory/multipoint.hpp"

namespace armtraj::trajectory {

void multipoint_junction_state(const double* q, const double* t, std::size_t n, std::size_t k, double& v, double& a) {
  v = a = 0;
  if (k == 0 || k + 1 >= n) return;  // rest at both ends
  if (n == 3) {                      // the only interior junction follows the cubic from rest
    const double D = q[1] - q[0];
    v = 3 * D / t[0];
    a = 6 * D / (t[0] * t[0]);
    return;
  }
  if (k == 1) {  // end of the cubic from rest
    const double D = q[1] - q[0];
    v = 3 * D / t[0];
    a = 6 * D / (t[0] * t[0]);
    return;
  }
  if (k == n - 2) {  // start of the cubic to rest
    const double D = q[n - 1] - q[n - 2];
    v = 3 * D / t[n - 2];
    a = -6 * D / (t[n - 2] * t[n - 2]);
    return;
  }
  const double h0 = t[k - 1], h1 = t[k];
  const double s0 = (q[k] - q[k - 1]) / h0, s1 = (q[k + 1] - q[k]) / h1;
  v = s0 * s1 > 0 ? (h1 * s0 + h0 * s1) / (h0 + h1) : 0.0;
  a = 2 * (s1 - s0) / (h0 + h1);
}

Segment multipoint_segment(const double* q, const double* t, std::size_t n, std::size_t k) {
  const double T = t[k];
  const bool first = k == 0, last = k + 2 == n;
  if (first && !last && n >= 3) {  // cubic from rest: q0 + Δ(τ/T)³
    Segment s;
    s.duration = T;
    s.c = {q[0], 0, 0, (q[1] - q[0]) / (T * T * T), 0, 0};
    return s;
  }
  if (last && !first && n >= 4) {  // cubic to rest: q_{n−1} − Δ(1 − τ/T)³
    const double D = q[n - 1] - q[n - 2];
    Segment s;
    s.duration = T;
    s.c = {q[n - 2], 3 * D / T, -3 * D / (T * T), D / (T * T * T), 0, 0};
    return s;
  }
  double v0, a0, v1, a1;
  multipoint_junction_state(q, t, n, k, v0, a0);
  multipoint_junction_state(q, t, n, k + 1, v1, a1);
  return quintic(q[k], q[k + 1], v0, v1, a0, a1, T);
}

}  // namespace armtraj::trajectory
