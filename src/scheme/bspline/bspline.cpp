#include "armtraj/scheme/bspline.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "armtraj/trajectory/objective.hpp"

namespace armtraj::scheme {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

struct M2 {  // [a b; c d]; plain data, so the solver's arrays are not cleared on every evaluation
  double a, b, c, d;
};
struct V2 {
  double x, y;
};
M2 mul(const M2& p, const M2& q) {
  return {p.a * q.a + p.b * q.c, p.a * q.b + p.b * q.d, p.c * q.a + p.d * q.c, p.c * q.b + p.d * q.d};
}
V2 mul(const M2& p, const V2& v) {
  return {p.a * v.x + p.b * v.y, p.c * v.x + p.d * v.y};
}
bool invert(const M2& m, M2& out) {
  const double det = m.a * m.d - m.b * m.c;
  const double scale = std::max({std::abs(m.a * m.d), std::abs(m.b * m.c), 1e-300});
  if (!std::isfinite(det) || std::abs(det) <= 1e-14 * scale) return false;
  out = {m.d / det, -m.b / det, -m.c / det, m.a / det};
  return std::isfinite(out.a) && std::isfinite(out.b) && std::isfinite(out.c) && std::isfinite(out.d);
}

/// Jerk (row 1) and snap (row 2) continuity at interior knot k between the quintics of h_L = h[k−1] and
/// h_R = h[k] (docs/method.md eq. 10.3): A·x_{k−1} + B·x_k + C·x_{k+1} = r, x = (q̇, q̈). From the quintic's
/// end derivatives:
///   jerk(0) = 60Δ/T³ − (36v₀ + 24v₁)/T² − (9a₀ − 3a₁)/T,
///   jerk(T) = 60Δ/T³ − (24v₀ + 36v₁)/T² + (9a₁ − 3a₀)/T,
///   snap(0) = −360Δ/T⁴ + (192v₀ + 168v₁)/T³ + (36a₀ − 24a₁)/T²,
///   snap(T) = 360Δ/T⁴ − (168v₀ + 192v₁)/T³ + (36a₁ − 24a₀)/T².
struct Row {
  M2 A, B, C;
};
Row continuity(double hL, double hR) {
  const double L1 = 1 / hL, L2 = L1 * L1, L3 = L2 * L1, R1 = 1 / hR, R2 = R1 * R1, R3 = R2 * R1;
  return {{-24 * L2, -3 * L1, -168 * L3, -24 * L2},
          {36 * R2 - 36 * L2, 9 * L1 + 9 * R1, -192 * L3 - 192 * R3, 36 * L2 - 36 * R2},
          {24 * R2, -3 * R1, -168 * R3, 24 * R2}};
}
V2 rhs(double hL, double hR, double DL, double DR) {
  const double L3 = 1 / (hL * hL * hL), R3 = 1 / (hR * hR * hR);
  return {60 * DR * R3 - 60 * DL * L3, -360 * DL * L3 / hL - 360 * DR * R3 / hR};
}

/// The block-LU factors of the continuity system for knot intervals h (interior knots 1..n−2): per knot the
/// inverse of the reduced diagonal block and the multiplier of the forward sweep.
struct Factors {
  std::array<M2, BSpline::kMaxPoints> inv, mult, upper;
  bool factor(const double* h, std::size_t n) {
    M2 prev_inv{}, prev_upper{};
    for (std::size_t k = 1; k + 1 < n; ++k) {
      const Row r = continuity(h[k - 1], h[k]);
      M2 B = r.B;
      if (k > 1) {
        mult[k] = mul(r.A, prev_inv);
        const M2 lc = mul(mult[k], prev_upper);
        B = {B.a - lc.a, B.b - lc.b, B.c - lc.c, B.d - lc.d};
      }
      if (!invert(B, inv[k])) return false;
      upper[k] = r.C;
      prev_inv = inv[k];
      prev_upper = r.C;
    }
    return true;
  }
  /// Knot velocities and accelerations of waypoints q (v, a have n entries; zero at both ends).
  void solve(const double* q, const double* h, std::size_t n, double* v, double* a) const {
    std::array<V2, BSpline::kMaxPoints> y;
    for (std::size_t k = 1; k + 1 < n; ++k) {
      y[k] = rhs(h[k - 1], h[k], q[k] - q[k - 1], q[k + 1] - q[k]);
      if (k > 1) {
        const V2 m = mul(mult[k], y[k - 1]);
        y[k] = {y[k].x - m.x, y[k].y - m.y};
      }
    }
    v[0] = a[0] = v[n - 1] = a[n - 1] = 0;
    V2 next{0, 0};
    for (std::size_t k = n - 2; k >= 1; --k) {
      const V2 u = mul(upper[k], next);
      next = mul(inv[k], V2{y[k].x - u.x, y[k].y - u.y});
      v[k] = next.x;
      a[k] = next.y;
    }
  }
};

double segment_lower_bound(double delta, const trajectory::JointLimits& L, bool from_rest) {
  const double D = std::abs(delta);
  double t = D / L.max_velocity;  // mean speed ≤ the velocity limit
  if (from_rest) {                // one end at rest (q̇ = q̈ = 0): D ≤ A·t²/2 and D ≤ J·t³/6
    t = std::max(t, std::sqrt(2 * D / L.max_acceleration));
    if (std::isfinite(L.max_jerk)) t = std::max(t, std::cbrt(6 * D / L.max_jerk));
  }
  return t;
}
}  // namespace

BSpline::BSpline(const Input& in) : limits_(in.limits), points_(in.points()) {
  (void)trajectory::TimeObjective(in.waypoints, in.limits);  // validates waypoints and limits
  if (points_ > kMaxPoints)
    throw std::invalid_argument(fmt::format("bspline: {} waypoints, expected at most {}", points_, kMaxPoints));
  for (const auto& w : in.waypoints) q_.insert(q_.end(), w.begin(), w.end());
  for (std::size_t k = 0; k + 1 < points_; ++k) {
    double lb = in.min_duration;
    for (std::size_t j = 0; j < limits_.size(); ++j) {
      const double* q = &q_[j * points_];
      lb = std::max(lb, segment_lower_bound(q[k + 1] - q[k], limits_[j], k == 0 || k + 2 == points_));
    }
    lower_.push_back(lb);
    upper_.push_back(std::max(in.max_duration, 2 * lb));
  }
  problem_.validate();
}

bool BSpline::knot_states(std::size_t j, const double* h, double* v, double* a) const {
  Factors f;
  if (!f.factor(h, points_)) return false;
  f.solve(&q_[j * points_], h, points_, v, a);
  return true;
}

double BSpline::time(const double* h) const {
  const std::size_t n = points_;
  double total = 0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    if (!(h[k] > 0) || !std::isfinite(h[k])) return kInf;
    total += h[k];
  }
  Factors f;
  if (!f.factor(h, n)) return kInf;
  std::array<double, kMaxPoints> v, a;
  for (std::size_t j = 0; j < limits_.size(); ++j) {
    const double* q = &q_[j * n];
    f.solve(q, h, n, v.data(), a.data());
    for (std::size_t k = 0; k + 1 < n; ++k)
      if (!trajectory::within_limits(trajectory::quintic(q[k], q[k + 1], v[k], v[k + 1], a[k], a[k + 1], h[k]),
                                     limits_[j]))
        return kInf;
  }
  return total;
}

void BSpline::Objective::evaluate(const double* x, std::size_t count, double* f) const {
  const std::size_t d = dimension();
  for (std::size_t i = 0; i < count; ++i) f[i] = s_.time(x + i * d);
}

trajectory::Trajectory BSpline::build(const double* h) const {
  const std::size_t n = points_;
  std::vector<trajectory::JointTrack> tracks(limits_.size());
  Factors f;
  if (f.factor(h, n)) {
    std::vector<double> v(n), a(n);
    for (std::size_t j = 0; j < limits_.size(); ++j) {
      const double* q = &q_[j * n];
      f.solve(q, h, n, v.data(), a.data());
      for (std::size_t k = 0; k + 1 < n; ++k)
        tracks[j].segments.push_back(trajectory::quintic(q[k], q[k + 1], v[k], v[k + 1], a[k], a[k + 1], h[k]));
    }
  }
  return trajectory::Trajectory(std::move(tracks));
}

}  // namespace armtraj::scheme
