#include "armtraj/plan/bound.hpp"

#include "armtraj/plan/velocity_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "armtraj/scheme/scheme.hpp"
#include "armtraj/trajectory/scurve.hpp"

namespace armtraj::plan {

double rest_to_rest_time(double D, double v, double a) {
  return trajectory::rest_to_rest_time(D, v, a, std::numeric_limits<double>::infinity());
}

namespace {
/// Per joint: the monotone runs of the waypoints; each run is bounded by the bang-bang time (the joint stops
/// where its motion reverses, with any acceleration), and a joint whose waypoints form one run — at rest with
/// zero acceleration at both ends — by the third-order time when `jerk` is set.
LowerBound runs_bound(const Task& task, const std::vector<trajectory::JointLimits>& limits, bool jerk) {
  LowerBound lb;
  for (std::size_t j = 0; j < task.joints(); ++j) {
    const double v = limits[j].max_velocity, a = limits[j].max_acceleration;
    const auto runs = monotone_runs(task.waypoints, j, 0, task.waypoints.size() - 1).length;
    double total = 0;
    for (const double run : runs) {
      total += runs.size() == 1 && jerk ? trajectory::rest_to_rest_time(run, v, a, limits[j].max_jerk)
                                        : rest_to_rest_time(run, v, a);
    }
    lb.joint.push_back(total);
    lb.cycle = std::max(lb.cycle, total);
  }
  return lb;
}

/// The greedy profile from rest: jerk +J until q̈ = A_p = min(A, √(JV)), hold, then −J so that q̇ reaches V
/// exactly as q̈ reaches 0, then cruise at V. Every admissible motion from rest has
/// q̈(t) ≤ min(A, J t, √(2J(V − q̇))) (it must still be able to stop accelerating before exceeding V), so its
/// velocity — and its displacement — never exceed this profile's at any instant. Returns that largest displacement
/// after time t [rad or m].
double greedy_displacement(double t, double V, double A, double J) {
  if (!std::isfinite(J)) {
    const double t1 = V / A;
    return t <= t1 ? A * t * t / 2 : V * V / (2 * A) + V * (t - t1);
  }
  const double ap = std::min(A, std::sqrt(J * V)), tj = ap / J, t2 = std::max(0.0, (V - ap * ap / J) / ap);
  const double v1 = J * tj * tj / 2, x1 = J * tj * tj * tj / 6;
  if (t <= tj) return J * t * t * t / 6;
  if (t <= tj + t2) {
    const double u = t - tj;
    return x1 + v1 * u + ap * u * u / 2;
  }
  const double v2 = v1 + ap * t2, x2 = x1 + v1 * t2 + ap * t2 * t2 / 2;
  const double u = std::min(t - tj - t2, tj);
  const double x3 = x2 + v2 * u + ap * u * u / 2 - J * u * u * u / 6;
  return x3 + V * std::max(0.0, t - 2 * tj - t2);
}

}  // namespace

/// The largest t whose greedy displacement is still below d, by bisection (so rounding only lowers the bound).
double rest_to_reach_time(double d, const trajectory::JointLimits& L) {
  if (!(d > 0)) return 0.0;
  const double V = L.max_velocity, A = L.max_acceleration, J = L.max_jerk;
  double lo = 0, hi = d / V + V / A + (std::isfinite(J) ? 2 * A / J : 0.0) + 1.0;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (greedy_displacement(mid, V, A, J) < d ? lo : hi) = mid;
  }
  return lo;
}

namespace {
/// Synchronized arrivals (docs/method.md §11): every joint passes waypoint k at the same time t_k. From rest at
/// waypoint 0, t_k ≥ rest_to_reach_time of every joint's displacement to waypoint k, and
/// t_m − t_i ≥ |Δq_j| / v_j between any two waypoints; symmetrically (time reversal) towards the rest at the end.
/// The earliest arrivals E_k and the shortest remainders R_k follow by a longest-path recursion; the cycle is at
/// least max_k E_k + R_k.
double synchronized_bound(const Task& task, const std::vector<trajectory::JointLimits>& limits) {
  const auto& W = task.waypoints;
  const std::size_t n = W.size(), nj = task.joints();
  const auto reach = [&](std::size_t a, std::size_t b) {  // from rest at waypoint a to waypoint b, worst joint
    double t = 0;
    for (std::size_t j = 0; j < nj; ++j) t = std::max(t, rest_to_reach_time(std::abs(W[b][j] - W[a][j]), limits[j]));
    return t;
  };
  const auto cruise = [&](std::size_t a, std::size_t b) {
    double t = 0;
    for (std::size_t j = 0; j < nj; ++j) t = std::max(t, std::abs(W[b][j] - W[a][j]) / limits[j].max_velocity);
    return t;
  };
  std::vector<double> E(n, 0.0), R(n, 0.0);
  for (std::size_t k = 1; k < n; ++k) {
    E[k] = reach(0, k);
    for (std::size_t i = 1; i < k; ++i) E[k] = std::max(E[k], E[i] + cruise(i, k));
  }
  for (std::size_t k = n - 1; k-- > 0;) {
    R[k] = reach(n - 1, k);
    for (std::size_t m = k + 1; m + 1 < n; ++m) R[k] = std::max(R[k], R[m] + cruise(k, m));
  }
  double T = 0;
  for (std::size_t k = 0; k < n; ++k) T = std::max(T, E[k] + R[k]);
  return T;
}
}  // namespace

namespace {
/// A moving start or end: each joint at least covers its path at its velocity limit.
LowerBound path_bound(const Task& task, const std::vector<trajectory::JointLimits>& limits) {
  LowerBound lb;
  for (std::size_t j = 0; j < task.joints(); ++j) {
    double path = 0;
    for (std::size_t k = 0; k + 1 < task.waypoints.size(); ++k)
      path += std::abs(task.waypoints[k + 1][j] - task.waypoints[k][j]);
    lb.joint.push_back(path / limits[j].max_velocity);
    lb.cycle = std::max(lb.cycle, lb.joint.back());
  }
  return lb;
}

/// The bang-bang time [s] over D [rad or m] with `rests` ends (0, 1 or 2) at zero velocity and any acceleration:
/// 2√(D/a) or D/v + v/a between two, √(2D/a) or D/v + v/(2a) from or to one, D/v otherwise.
double bang_bang_floor(double D, int rests, double v, double a) {
  if (rests == 2) return rest_to_rest_time(D, v, a);
  if (rests == 1) return D <= v * v / (2 * a) ? std::sqrt(2 * D / a) : D / v + v / (2 * a);
  return D / v;
}

/// Without wind-up (docs/method.md §12.5) a joint is at rest in velocity at the ends, where it reverses and next to
/// a segment it does not move in. Segment k lasts at least, for every joint, the bang-bang time over its distance D
/// with those ends (bang_bang_floor); an end of the task is at rest with zero acceleration too, so with a jerk limit
/// each such end adds the lag A/(2J) over D shortened by A³/(24J²) (eq. 11.4) once the segment lasts a ramp A/J per
/// end. The cycle is at least the sum over segments.
double segment_floors(const Task& task, const std::vector<trajectory::JointLimits>& limits) {
  const auto& W = task.waypoints;
  const std::size_t n = W.size();
  const auto at_rest = [&](std::size_t j, std::size_t k) {
    if (k == 0 || k + 1 == n) return true;
    const double si = W[k][j] - W[k - 1][j], so = W[k + 1][j] - W[k][j];
    return si == 0 || so == 0 || (si > 0) != (so > 0);
  };
  std::vector<RunLimits> R;
  for (const auto& l : limits) R.push_back(run_limits(l));
  double cycle = 0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    double T = 0;
    const int ends = static_cast<int>(k == 0) + static_cast<int>(k + 2 == n);  // ends of the task in this segment
    for (std::size_t j = 0; j < task.joints(); ++j) {
      const double D = std::abs(W[k + 1][j] - W[k][j]), v = limits[j].max_velocity, a = limits[j].max_acceleration;
      const int rests = static_cast<int>(at_rest(j, k)) + static_cast<int>(at_rest(j, k + 1));
      double t = bang_bang_floor(D, rests, v, a);
      if (R[j].lag > 0 && t >= ends * R[j].ramp && D > ends * R[j].shift)
        t = std::max(t, ends * R[j].lag + bang_bang_floor(D - ends * R[j].shift, rests, v, a));
      T = std::max(T, t);
    }
    cycle += T;
  }
  return cycle;
}
}  // namespace

LowerBound physical_lower_bound(const Task& task) {
  LowerBound lb = task.moving_ends() ? path_bound(task, task.limits) : runs_bound(task, task.limits, false);
  lb.kind = task.moving_ends() ? "path length over the velocity limit, per joint" : "bang-bang per joint";
  return lb;
}

LowerBound jerk_aware_lower_bound(const Task& task) {
  const auto limits = effective_limits(task);
  if (task.moving_ends()) {
    LowerBound lb = path_bound(task, limits);
    lb.kind = "path length over the velocity limit, per joint (moving start or end)";
    return lb;
  }
  LowerBound lb = runs_bound(task, limits, true);
  const bool jerk = std::any_of(limits.begin(), limits.end(), [](const auto& l) { return std::isfinite(l.max_jerk); });
  lb.kind = jerk ? "bang-bang per joint with its jerk limit" : "bang-bang per joint (no jerk limit)";
  if (task.mode == Mode::Synchronized) {
    lb.cycle = std::max({lb.cycle, synchronized_bound(task, limits), waypoint_velocity_bound(task, limits)});
    lb.kind += ", shared arrival times and waypoint velocities";
  }
  const auto* s = scheme::find_scheme(task.method);
  if (task.mode == Mode::Synchronized && s && s->no_wind_up && !task.allow_wind_up) {
    lb.cycle = std::max(lb.cycle, segment_floors(task, limits));
    lb.kind += ", rest where a joint reverses (no wind-up)";
  }
  return lb;
}

}  // namespace armtraj::plan
