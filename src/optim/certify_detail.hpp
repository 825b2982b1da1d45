#pragma once
// Internal pieces shared by the two certifiers (certify.cpp: 2-4 waypoints with monomial bounds;
// certify_general.cpp: 5-9 waypoints with interval gradients). Not installed.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <queue>
#include <vector>

#include "armtraj/optim/certify.hpp"
#include "detail.hpp"

namespace armtraj::optim::detail {

/// d-th derivative (w.r.t. s) of the quintic Hermite basis functions, in the order H5, H1, H2, H4, H3
/// (H0 = 1 − H5; p(s) = P0 H0 + V0 H1 + A0 H2 + A1 H3 + V1 H4 + P1 H5 on [0, 1]).
std::array<double, 5> hermite_basis(double s, int d);

/// Lower bound of Σx over the box [lo, hi] (dimension D) subject to the first-order relaxation
/// Σ_k φ_k(x_k − c_k) ≤ β, φ_k(y) = gh_k·y for y < 0 and gl_k·y for y ≥ 0 (mean-value theorem with
/// the derivative ranges [gl_k, gh_k]). Exact per cell around c (a fractional knapsack); +∞ when no
/// cell is feasible.
double cell_knapsack_bound(std::size_t D, const double* lo, const double* hi, const double* c, const double* gl,
                           const double* gh, double beta);

/// A box of durations (up to 8) with its lower bound on Σt.
struct SearchBox {
  std::array<double, 8> lo{}, hi{};
  double lb = 0;
  bool operator<(const SearchBox& o) const { return lb > o.lb; }  // min-heap on lb
};

/// Best-first branch-and-bound on Σt shared by both certifiers. `infeasible(box)` returns true when
/// the box holds no feasible point, and may raise box.lb to a valid lower bound. Upper bounds come
/// only from points that pass obj.feasible(): the lowest corner of a box, and the box centre pulled
/// down the diagonal −(1, …, 1) by bisection to a boundary point. Boxes are split across their widest
/// side. Stops when the best open bound is within the tolerance of UB, or at the budget.
template <class Infeasible>
Certificate branch_and_bound(const trajectory::TimeObjective& obj, const std::vector<double>& lower,
                             const std::vector<double>& upper, const CertifyOptions& opt,
                             const std::vector<double>& hint, Infeasible&& infeasible) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Stopwatch clock;
  const std::size_t D = obj.dimension();
  Certificate cert;
  double ub = inf;
  std::vector<double> best(D);
  auto offer = [&](const double* x) {
    double s = 0;
    for (std::size_t k = 0; k < D; ++k) s += x[k];
    if (s < ub && obj.feasible(x)) {
      ub = s;
      std::copy_n(x, D, best.begin());
      return true;
    }
    return false;
  };
  if (hint.size() == D) offer(hint.data());
  std::priority_queue<SearchBox> pq;
  SearchBox root;
  for (std::size_t k = 0; k < D; ++k) {
    root.lo[k] = lower[k];
    root.hi[k] = upper[k];
    root.lb += lower[k];
  }
  pq.push(root);
  double lower_bound = root.lb, closed_floor = inf;  // closed_floor: lowest bound of boxes closed by their bound
  while (!pq.empty()) {
    SearchBox b = pq.top();
    lower_bound = b.lb;
    if (b.lb >= ub - opt.tolerance) break;
    pq.pop();
    if (++cert.boxes > opt.max_boxes || ((cert.boxes & 255u) == 0 && clock.ms() > 1000 * opt.max_seconds)) {
      cert.status = Certificate::Status::Budget;
      break;
    }
    if (infeasible(b)) continue;
    if (b.lb >= ub - opt.tolerance) {
      closed_floor = std::min(closed_floor, b.lb);
      continue;
    }
    if (offer(b.lo.data())) continue;  // the lowest corner is feasible: it is the box's minimum
    std::array<double, 8> c{};
    double cs = 0;
    for (std::size_t k = 0; k < D; ++k) {
      c[k] = 0.5 * (b.lo[k] + b.hi[k]);
      cs += c[k];
    }
    if (cs < ub && obj.feasible(c.data())) {
      double ok = 0, bad = inf;
      for (std::size_t k = 0; k < D; ++k) bad = std::min(bad, c[k] - lower[k]);
      std::array<double, 8> x{};
      for (int it = 0; it < 40; ++it) {
        const double lam = 0.5 * (ok + bad);
        for (std::size_t k = 0; k < D; ++k) x[k] = c[k] - lam;
        if (obj.feasible(x.data()))
          ok = lam;
        else
          bad = lam;
      }
      for (std::size_t k = 0; k < D; ++k) x[k] = c[k] - ok;
      offer(x.data());
    }
    std::size_t w = 0;
    for (std::size_t k = 1; k < D; ++k)
      if (b.hi[k] - b.lo[k] > b.hi[w] - b.lo[w]) w = k;
    const double mid = 0.5 * (b.lo[w] + b.hi[w]);
    SearchBox a = b, z = b;
    a.hi[w] = mid;
    z.lo[w] = mid;
    double zs = 0;
    for (std::size_t k = 0; k < D; ++k) zs += z.lo[k];
    z.lb = std::max(b.lb, zs);
    pq.push(a);
    pq.push(z);
  }
  if (pq.empty()) lower_bound = ub;  // every box resolved
  lower_bound = std::min(lower_bound, closed_floor);
  if (cert.status != Certificate::Status::Budget)
    cert.status = std::isfinite(ub) ? Certificate::Status::Certified : Certificate::Status::Infeasible;
  cert.x = std::isfinite(ub) ? best : std::vector<double>{};
  cert.upper = ub;
  cert.lower = std::min(lower_bound, ub);
  cert.wall_ms = clock.ms();
  return cert;
}

Certificate certify_general(const trajectory::TimeObjective& obj, const std::vector<double>& lower,
                            const std::vector<double>& upper, const CertifyOptions& opt,
                            const std::vector<double>& hint);

}  // namespace armtraj::optim::detail
