#include "armtraj/plan/velocity_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "armtraj/plan/bound.hpp"

namespace armtraj::plan {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

/// The time [s] from v0 over d to v1 that accelerates at A to the peak vp, decelerates at A, and cruises at V in
/// between where vp > V (eq. 11.2).
double peak_family_time(double vp, double d, double v0, double v1, double V, double A) {
  if (vp <= V) return (2 * vp - v0 - v1) / A;
  return (V - v0) / A + (V - v1) / A + (d - (2 * V * V - v0 * v0 - v1 * v1) / (2 * A)) / V;
}

/// The accelerate–(cruise)–decelerate time [s] from velocity v to rest over d, as a formula in (d, v) (eq. 11.3):
/// the least time where v ≤ √(2Ad); elsewhere a value below it. Rises with d; falls with v below √(2Ad), rises
/// above.
double peak_time(double d, double v, const RunLimits& L) {
  return peak_family_time(std::sqrt(std::max(0.0, L.A * d + v * v / 2)), d, v, 0, L.V, L.A);
}

/// The overshoot time [s] from v ≥ 0 to rest over d (decelerate past the end, come back) without the cruise at −V,
/// where v² ≥ 2Ad; v/A (the least time to stop at all) elsewhere. Rises with v, falls with d.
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
    best = std::min(best, peak_family_time(vp, dd, a0, a1, V, A));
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
  // Where v ≤ √(2Ad) ≤ √(2A·d2) the time is peak_time: it rises with d, over v it is least at √(2Ad) (or V).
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
/// A lower bound on the time from rest through the monotone runs L_1 … L_m (the rest end's first) to the waypoint,
/// arriving with a velocity in a cell [lo, hi] along the last run (docs/method.md §11.1). Between runs the joint is
/// at zero velocity somewhere beyond the reversal waypoint; the first run starts at rest. With a jerk limit and a
/// motion at least `ramp` long, the double integrator reaches the same states `lag` earlier, positions within
/// `shift` (eq. 11.4). The runs before the last are summed once; a cell costs one or two bounds of eq. 11.3.
class Approach {
 public:
  Approach(std::vector<double> runs, const RunLimits& R) : L_(std::move(runs)), R_(R) {
    const std::size_t m = L_.size();
    for (std::size_t i = 0; i + 1 < m; ++i) {  // bang-bang from stop to stop, the first run from rest
      before_ += rest_to_rest_time(L_[i], R.V, R.A);
      before_lagged_ += rest_to_rest_time(i == 0 ? std::max(0.0, L_[0] - R.shift) : L_[i], R.V, R.A);
    }
    // the lag needs the first run longer than its offset, and with a stop after it, longer than the ramp's reach
    lag_ = R.lag > 0 && m > 0 && L_[0] > (m == 1 ? R.shift : R.ramp_reach);
  }

  [[nodiscard]] double at(double lo, double hi) const {
    const std::size_t m = L_.size();
    if (m == 0) return (lo > 0 ? lo : (hi < 0 ? -hi : 0.0)) / R_.A;
    const double d = L_[m - 1];
    const double last = m == 1 ? to_rest_time_over(d, d, lo, hi, R_) : to_stop_time_over(d, lo, hi, R_);
    const double plain = before_ + last;
    if (!lag_ || plain < R_.ramp) return plain;
    const double lagged = m == 1 ? to_rest_time_over(d - R_.shift, d + R_.shift, lo, hi, R_) : before_lagged_ + last;
    return std::max(plain, R_.lag + lagged);
  }

 private:
  std::vector<double> L_;
  RunLimits R_;
  double before_ = 0, before_lagged_ = 0;
  bool lag_ = false;
};

/// One velocity cell of one joint at the waypoint: E and R bounded below on it.
struct Cell {
  double e, r;
  std::size_t joint;
};

/// The bound at interior waypoint k: min over the joints' velocities of max_j E_j + max_j R_j, each joint's
/// velocities in `cells` equal cells of [−V, V]. For the true velocities, with e* the largest E of their cells,
/// T ≥ e* + max_j (least R of joint j's cells with E ≤ e*); a sweep over all cells by rising E keeps each joint's
/// least R so far and takes the minimum of E + max_j of them once every joint has a cell.
double bound_at(const Task& task, const std::vector<RunLimits>& R, std::size_t k, int cells) {
  const auto& W = task.waypoints;
  const std::size_t nj = task.joints(), nc = static_cast<std::size_t>(std::max(cells, 1));
  std::vector<Cell> all;
  all.reserve(nj * nc);
  for (std::size_t j = 0; j < nj; ++j) {
    const auto before = monotone_runs(W, j, 0, k), after = monotone_runs(W, j, k, W.size() - 1);
    auto rest_first = after.length;  // R by time reversal: from rest at the end backwards to k
    std::reverse(rest_first.begin(), rest_first.end());
    const Approach E(before.length, R[j]), Rest(std::move(rest_first), R[j]);
    const bool flip_in = before.last < 0, flip_out = after.first < 0;  // velocities along the adjacent run
    for (std::size_t c = 0; c < nc; ++c) {
      const double va = R[j].V * (-1 + 2.0 * static_cast<double>(c) / static_cast<double>(nc));
      const double vb = R[j].V * (-1 + 2.0 * static_cast<double>(c + 1) / static_cast<double>(nc));
      all.push_back({flip_in ? E.at(-vb, -va) : E.at(va, vb), flip_out ? Rest.at(-vb, -va) : Rest.at(va, vb), j});
    }
  }
  std::sort(all.begin(), all.end(), [](const Cell& a, const Cell& b) { return a.e < b.e; });
  std::vector<double> least(nj, kInf);
  std::size_t present = 0;
  double best = kInf;
  for (const auto& c : all) {
    if (least[c.joint] == kInf) ++present;
    least[c.joint] = std::min(least[c.joint], c.r);
    if (present == nj) best = std::min(best, c.e + *std::max_element(least.begin(), least.end()));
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
