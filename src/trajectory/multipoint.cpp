#include "armtraj/trajectory/multipoint.hpp"

namespace armtraj::trajectory {

namespace {
struct DoubleOps {
  [[nodiscard]] double zero() const { return 0.0; }
  [[nodiscard]] double over(double x, double t) const { return x / t; }
  [[nodiscard]] double over_sq(double x, double t) const { return x / (t * t); }
};
}  // namespace

void multipoint_junction_state(const double* q, const double* t, std::size_t n, std::size_t k, double& v, double& a) {
  junction_rule(q, t, n, k, v, a, DoubleOps{});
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
