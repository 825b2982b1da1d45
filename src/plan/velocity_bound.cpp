#include "armtraj/plan/velocity_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "armtraj/plan/bound.hpp"

namespace armtraj::plan {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

/// The accelerate–(cruise)–decelerate time from velocity v to rest over d, as a formula in (d, v) (eq. 11.3): the
/// least time where v ≤ √(2Ad); elsewhere a value below it. Rises with d; falls with v below √(2Ad), rises above.
double peak_time(double d, double v, const RunLimits& L) {
  const double vp = std::sqrt(std::max(0.0, L.A * d + v * v / 2));
  if (vp <= L.V) return (2 * vp - v) / L.A;
  return (L.V - v) / L.A + L.V / L.A + (d - (2 * L.V * L.V - v * v) / (2 * L.A)) / L.V;
}

/// The overshoot time from v ≥ 0 to rest over d (decelerate past the end, come back) without the cruise at −V, where
/// v² ≥ 2Ad; v/A (the least time to stop at all) elsewhere. Rises with v, falls with d.
double overshoot_time(double d, double v, const RunLimits& L) {
  return (v + 2 * std::sqrt(std::max(0.0, v * v / 2 - L.A * d))) / L.A;
}
}  // namespace

double double_integrator_time(double d, double v0, double v1, double V, double A) {
  double best = kInf;
  for (const double s : {1.0, -1.0}) {  // s = 1: +A to a peak, then −A; s = −1: its mirror image
    const double dd = s * d, a0 = s * v0, a1 = s * v1;
    const double q =
        A * dd + (a0 * a0 + a1 * a1) / 2;  // the peak velocity squared: the distance is (2vp² − a0² − a1²)/2A
    if (q < 0) continue;
    const double r = std::sqrt(q), hi = std::max(a0, a1), slack = 1e-12 * (std::abs(hi) + V);
    double vp = 0;
    if (-r >= hi - slack) {
      vp = std::max(-r, hi);
    } else if (r >= hi - slack) {
      vp = std::max(r, hi);
    } else {
      continue;
    }
    const double t = vp <= V ? (2 * vp - a0 - a1) / A
                             : (V - a0) / A + (V - a1) / A + (dd - (2 * V * V - a0 * a0 - a1 * a1) / (2 * A)) / V;
    best = std::min(best, t);
  }
  return best;
}

RunLimits run_limits(const trajectory::JointLimits& l) {
  RunLimits L;
  L.V = l.max_velocity;
  L.A = l.max_acceleration;
  const double J = l.max_jerk;
  if (std::isfinite(J) && L.A * L.A / (2 * J) <= L.V) {  // the ramp's velocities stay within V (eq. 11.4)
    L.lag = L.A / (2 * J);
    L.shift = L.A * L.A * L.A / (24 * J * J);
    L.ramp = L.A / J;
    L.ramp_reach = L.A * L.A * L.A / (6 * J * J);
  }
  return L;
}

double to_rest_time_over(double d1, double d2, double va, double vb, const RunLimits& L) {
  const double s1 = std::sqrt(2 * L.A * d1), s2 = std::sqrt(2 * L.A * d2);
  // Where v ≤ √(2Ad) ≤ √(2A·d2) the time is peak_time, which rises with d and over v is least at √(2Ad) (or V).
  const double below = va <= s2 ? peak_time(d1, std::clamp(std::min(L.V, s1), va, std::min(vb, s2)), L) : kInf;
  if (vb <= s1) return below;
  // Where v > √(2Ad) ≥ √(2A·d1): at least v/A > √(2A·d1)/A, and the overshoot time at (d2, max(va, 0)).
  const double above = std::max(overshoot_time(d2, std::max(va, 0.0), L), s1 / L.A);
  return std::min(below, above);
}

double to_stop_time_over(double d, double va, double vb, const RunLimits& L) {
  const double v = std::clamp(std::min(L.V, std::sqrt(2 * L.A * d)), va, vb);
  return v > 0 && v * v >= 2 * L.A * d ? v / L.A : peak_time(d, v, L);
}

MonotoneRuns monotone_runs(const std::vector<std::vector<double>>& waypoints, std::size_t j, std::size_t a,
                           std::size_t b) {
  MonotoneRuns runs;
  for (std::size_t k = a; k < b; ++k) {
    const double d = waypoints[k + 1][j] - waypoints[k][j];
    const int s = d > 0 ? 1 : (d < 0 ? -1 : 0);
    if (s == 0) continue;
    if (s != runs.last) runs.length.push_back(0);
    if (runs.first == 0) runs.first = s;
    runs.last = s;
    runs.length.back() += std::abs(d);
  }
  return runs;
}

namespace {
/// A lower bound on the time from rest through the monotone runs `L` (the rest end's first) to the waypoint, arriving
/// with a velocity in [lo, hi] along the last run (docs/method.md §11.1). Between runs the joint is at zero velocity
/// somewhere beyond the reversal waypoint; the first run starts at rest. With a jerk limit and a motion at least
/// `ramp` long, the double integrator reaches the same states `lag` earlier, positions within `shift` (eq. 11.4).
double approach_time(const std::vector<double>& L, double lo, double hi, const RunLimits& R) {
  const std::size_t m = L.size();
  if (m == 0) return (lo > 0 ? lo : (hi < 0 ? -hi : 0.0)) / R.A;
  const auto runs_before_last = [&](double first) {  // bang-bang from stop to stop, the first run `first` long
    double t = 0;
    for (std::size_t i = 0; i + 1 < m; ++i) t += rest_to_rest_time(i == 0 ? first : L[i], R.V, R.A);
    return t;
  };
  const double last = m == 1 ? to_rest_time_over(L[0], L[0], lo, hi, R) : to_stop_time_over(L[m - 1], lo, hi, R);
  const double plain = runs_before_last(L[0]) + last;
  if (!(R.lag > 0) || plain < R.ramp) return plain;
  double lagged = 0;
  if (m == 1) {
    if (L[0] <= R.shift) return plain;
    lagged = to_rest_time_over(L[0] - R.shift, L[0] + R.shift, lo, hi, R);
  } else {
    if (L[0] <= R.ramp_reach) return plain;  // the first stop could fall inside the ramp
    lagged = runs_before_last(L[0] - R.shift) + last;
  }
  return std::max(plain, R.lag + lagged);
}

/// The bound at interior waypoint k: min over the joints' velocities of max_j E_j + max_j R_j, each joint's
/// velocities in `cells` equal cells of [−V, V] with E and R bounded below on each cell.
double bound_at(const Task& task, const std::vector<RunLimits>& R, std::size_t k, int cells) {
  const auto& W = task.waypoints;
  const std::size_t nj = task.joints(), nc = static_cast<std::size_t>(cells);
  std::vector<std::vector<std::pair<double, double>>> er(nj);  // per joint: (E, R) per cell, sorted by E
  double e_low = 0;
  for (std::size_t j = 0; j < nj; ++j) {
    const auto before = monotone_runs(W, j, 0, k), after = monotone_runs(W, j, k, W.size() - 1);
    auto rest_first = after.length;
    std::reverse(rest_first.begin(), rest_first.end());
    const int s_in = before.last != 0 ? before.last : 1, s_out = after.first != 0 ? after.first : 1;
    for (std::size_t c = 0; c < nc; ++c) {
      const double va = R[j].V * (-1 + 2.0 * static_cast<double>(c) / static_cast<double>(nc));
      const double vb = R[j].V * (-1 + 2.0 * static_cast<double>(c + 1) / static_cast<double>(nc));
      const double e =
          s_in > 0 ? approach_time(before.length, va, vb, R[j]) : approach_time(before.length, -vb, -va, R[j]);
      const double r = s_out > 0 ? approach_time(rest_first, va, vb, R[j]) : approach_time(rest_first, -vb, -va, R[j]);
      er[j].emplace_back(e, r);
    }
    std::sort(er[j].begin(), er[j].end());
    for (std::size_t c = 1; c < nc; ++c) er[j][c].second = std::min(er[j][c].second, er[j][c - 1].second);
    e_low = std::max(e_low, er[j].front().first);
  }
  double best = kInf;
  for (const auto& cells_j : er) {
    for (const auto& cell : cells_j) {
      const double e = cell.first;
      if (e < e_low) continue;
      double g = 0;  // max over the joints of the least R among cells with E ≤ e
      for (const auto& other : er) {
        const auto it = std::upper_bound(other.begin(), other.end(), std::make_pair(e, kInf));
        g = std::max(g, std::prev(it)->second);
      }
      best = std::min(best, e + g);
    }
  }
  return best;
}
}  // namespace

double waypoint_velocity_bound(const Task& task, const std::vector<trajectory::JointLimits>& limits, int cells) {
  std::vector<RunLimits> R;
  for (const auto& l : limits) R.push_back(run_limits(l));
  double T = 0;
  for (std::size_t k = 1; k + 1 < task.waypoints.size(); ++k) T = std::max(T, bound_at(task, R, k, cells));
  return T;
}

}  // namespace armtraj::plan
