// Certified optimum for the N-waypoint scheme with 5 ≤ N ≤ 9 (4 to 8 durations): the same
// branch-and-bound as certify.cpp, with witness bounds from interval arithmetic with interval
// gradients (forward-mode differentiation on intervals) instead of the 3-5-3 monomials.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>

#include "armtraj/optim/certify.hpp"
#include "armtraj/trajectory/multipoint.hpp"
#include "certify_detail.hpp"
#include "detail.hpp"

namespace armtraj::optim::detail {

namespace {

constexpr std::size_t kMaxDim = 8;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct IA {
  double lo = 0, hi = 0;
};
IA operator+(IA a, IA b) {
  return {a.lo + b.lo, a.hi + b.hi};
}
IA operator-(IA a, IA b) {
  return {a.lo - b.hi, a.hi - b.lo};
}
IA operator*(IA a, IA b) {
  const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return {std::min({p[0], p[1], p[2], p[3]}), std::max({p[0], p[1], p[2], p[3]})};
}
IA operator*(double s, IA a) {
  return s >= 0 ? IA{s * a.lo, s * a.hi} : IA{s * a.hi, s * a.lo};
}
IA recip(IA a) {  // a > 0 (durations)
  if (a.lo <= 0) return {-kInf, kInf};
  return {1 / a.hi, 1 / a.lo};
}

/// Value range and gradient ranges over a box (forward mode on intervals); g[k] for k < n, zero beyond.
struct ID {
  IA v;
  std::array<IA, kMaxDim> g{};
  std::size_t n = 0;
};

ID constant(double c) {
  return {{c, c}, {}, 0};
}
ID operator+(const ID& a, const ID& b) {
  ID r{a.v + b.v, {}, std::max(a.n, b.n)};
  for (std::size_t k = 0; k < r.n; ++k) r.g[k] = a.g[k] + b.g[k];
  return r;
}
ID operator-(const ID& a, const ID& b) {
  ID r{a.v - b.v, {}, std::max(a.n, b.n)};
  for (std::size_t k = 0; k < r.n; ++k) r.g[k] = a.g[k] - b.g[k];
  return r;
}
ID operator*(const ID& a, const ID& b) {
  ID r{a.v * b.v, {}, std::max(a.n, b.n)};
  for (std::size_t k = 0; k < r.n; ++k) r.g[k] = a.g[k] * b.v + a.v * b.g[k];
  return r;
}
ID operator*(double s, const ID& a) {
  ID r{s * a.v, {}, a.n};
  for (std::size_t k = 0; k < r.n; ++k) r.g[k] = s * a.g[k];
  return r;
}
ID operator*(const ID& a, double s) {
  return s * a;
}
ID recip(const ID& a) {  // (1/a)' = −a'/a²
  const IA inv = recip(a.v);
  ID r{inv, {}, a.n};
  const IA m2 = inv * inv;
  for (std::size_t k = 0; k < r.n; ++k) r.g[k] = -1.0 * (a.g[k] * m2);
  return r;
}

double recip(double a) {
  return 1 / a;
}

template <class N>
N make_const(double c);
template <>
double make_const<double>(double c) {
  return c;
}
template <>
ID make_const<ID>(double c) {
  return constant(c);
}

/// The junction rule (trajectory/multipoint.hpp) on a generic number type: x/t as x·(1/t).
template <class N>
struct GenericOps {
  [[nodiscard]] N zero() const { return make_const<N>(0); }
  template <class X>
  [[nodiscard]] N over(const X& x, const N& t) const {
    return x * recip(t);
  }
  [[nodiscard]] N over_sq(double x, const N& t) const {
    const N it = recip(t);
    return x * (it * it);
  }
};
template <class N>
void junction(const double* q, const N* t, std::size_t n, std::size_t k, N& v, N& a) {
  trajectory::junction_rule(q, t, n, k, v, a, GenericOps<N>{});
}

/// d-th time derivative at normalised time s of quintic segment k (1 ≤ k ≤ n − 3).
template <class N>
N witness(const double* q, const N* t, std::size_t n, std::size_t k, double s, int d) {
  N v0, a0, v1, a1;
  junction(q, t, n, k, v0, a0);
  junction(q, t, n, k + 1, v1, a1);
  const auto H = hermite_basis(s, d);  // H5, H1, H2, H4, H3
  const N& T = t[k];
  const N iT = recip(T);
  N p = make_const<N>(1);  // T^{−d}
  for (int i = 0; i < d; ++i) p = p * iT;
  const double H0 = d == 0 ? 1 - H[0] : -H[0];
  const N pos = make_const<N>(q[k] * H0 + q[k + 1] * H[0]);
  return pos * p + (v0 * H[1] + v1 * H[3]) * (T * p) + (a0 * H[2] + a1 * H[4]) * (T * T * p);
}

}  // namespace

Certificate certify_general(const trajectory::TimeObjective& obj, const std::vector<double>& lower,
                            const std::vector<double>& upper, const CertifyOptions& opt,
                            const std::vector<double>& hint) {
  const std::size_t n = obj.waypoints(), D = obj.dimension();
  const double m = opt.rounding_margin;

  auto infeasible = [&](SearchBox& b) {
    for (std::size_t j = 0; j < obj.joints(); ++j) {
      const auto& L = obj.limits()[j];
      const double* q = obj.joint_waypoints(j);
      auto cubic_bad = [&](double Dq, double u) {
        Dq = std::abs(Dq);
        return 3 * Dq > L.max_velocity * (1 + m) * u || 6 * Dq > L.max_acceleration * (1 + m) * u * u ||
               6 * Dq > L.max_jerk * (1 + m) * u * u * u;
      };
      if (cubic_bad(q[1] - q[0], b.hi[0]) || cubic_bad(q[n - 1] - q[n - 2], b.hi[D - 1])) return true;
    }
    std::array<double, kMaxDim> c{};
    std::array<ID, kMaxDim> tv{};
    for (std::size_t k = 0; k < D; ++k) {
      c[k] = 0.5 * (b.lo[k] + b.hi[k]);
      tv[k] = ID{{b.lo[k], b.hi[k]}, {}, D};
      tv[k].g[k] = {1, 1};
    }
    double best_lb = b.lb;
    for (std::size_t j = 0; j < obj.joints(); ++j) {
      const auto& L = obj.limits()[j];
      const double* q = obj.joint_waypoints(j);
      const int ord = std::isfinite(L.max_jerk) ? 4 : 3;
      const double lim_hi[4] = {L.upper, L.max_velocity, L.max_acceleration, L.max_jerk};
      const double lim_lo[4] = {L.lower, -L.max_velocity, -L.max_acceleration, -L.max_jerk};
      const double span = std::isfinite(L.upper - L.lower) ? L.upper - L.lower : 0.0;
      for (std::size_t k = 1; k + 2 < n; ++k) {  // the quintic segments
        const auto seg = trajectory::multipoint_segment(q, c.data(), n, k);
        double ws[12];
        int nw = 0;
        ws[nw++] = 0;
        ws[nw++] = 1;
        nw += trajectory::critical_times(seg, ws + nw);
        for (int i = 2; i < nw; ++i) ws[i] /= seg.duration;
        for (int w = 0; w < nw; ++w)
          for (int d = 0; d < ord; ++d) {
            if (d == 0 && span == 0) continue;
            const double gc = witness<double>(q, c.data(), n, k, ws[w], d);
            // only constraints near a limit can prove infeasibility or raise the bound
            if (d > 0 && std::abs(gc) < 0.3 * lim_hi[d]) continue;
            if (d == 0 && gc < lim_hi[0] - 0.3 * span && gc > lim_lo[0] + 0.3 * span) continue;
            const ID g = witness<ID>(q, tv.data(), n, k, ws[w], d);
            const double slack = d == 0 ? m * span + 1e-12 : m * lim_hi[d];
            if (g.v.lo > lim_hi[d] + slack || g.v.hi < lim_lo[d] - slack) return true;
            for (int side = 0; side < 2; ++side) {
              if (side == 0 && g.v.hi <= lim_hi[d] + slack) continue;
              if (side == 1 && g.v.lo >= lim_lo[d] - slack) continue;
              const double sg = side == 0 ? 1.0 : -1.0;
              const double beta = (side == 0 ? lim_hi[d] + slack : -(lim_lo[d] - slack)) - sg * gc;
              double gl[kMaxDim], gh[kMaxDim];
              for (std::size_t a = 0; a < D; ++a) {
                gl[a] = side == 0 ? g.g[a].lo : -g.g[a].hi;
                gh[a] = side == 0 ? g.g[a].hi : -g.g[a].lo;
              }
              const double lbc = cell_knapsack_bound(D, b.lo.data(), b.hi.data(), c.data(), gl, gh, beta);
              if (!std::isfinite(lbc)) return true;
              best_lb = std::max(best_lb, lbc);
            }
          }
      }
    }
    b.lb = best_lb;
    return false;
  };

  return branch_and_bound(obj, lower, upper, opt, hint, infeasible);
}

}  // namespace armtraj::optim::detail
