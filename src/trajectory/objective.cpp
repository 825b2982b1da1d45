#include "armtraj/trajectory/objective.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "armtraj/trajectory/multipoint.hpp"
#include "armtraj/trajectory/spline353.hpp"

namespace armtraj::trajectory {

TimeObjective::TimeObjective(std::vector<std::vector<double>> waypoints, std::vector<JointLimits> limits,
                             Infeasible mode, double penalty_weight)
    : limits_(std::move(limits)),
      n_(waypoints.empty() ? 0 : waypoints.front().size()),
      mode_(mode),
      rho_(penalty_weight) {
  if (waypoints.empty()) throw std::invalid_argument("time objective: no joints");
  if (waypoints.size() != limits_.size())
    throw std::invalid_argument(
        fmt::format("time objective: {} waypoint rows but {} joint limits", waypoints.size(), limits_.size()));
  if (n_ < 2) throw std::invalid_argument(fmt::format("time objective: {} waypoints, expected at least 2", n_));
  for (std::size_t j = 0; j < waypoints.size(); ++j) {
    if (waypoints[j].size() != n_) throw std::invalid_argument("time objective: joints have different waypoint counts");
    validate_waypoints(waypoints[j].data(), n_);
    try {
      limits_[j].validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("joint {} limits: {}", j + 1, e.what()));
    }
    q_.insert(q_.end(), waypoints[j].begin(), waypoints[j].end());
  }
  if (!(penalty_weight > 0)) throw std::invalid_argument("time objective: penalty weight must be > 0");
}

double rest_cubic_min_duration(double delta, const JointLimits& lim) {
  const double D = std::abs(delta);
  double t = std::max(3 * D / lim.max_velocity, std::sqrt(6 * D / lim.max_acceleration));
  if (std::isfinite(lim.max_jerk)) t = std::max(t, std::cbrt(6 * D / lim.max_jerk));
  return t;
}

std::vector<double> TimeObjective::duration_lower_bounds() const {
  std::vector<double> lb(n_ - 1, 0.0);
  if (n_ < 3) return lb;
  for (std::size_t j = 0; j < joints(); ++j) {
    const double* q = joint_waypoints(j);
    lb[0] = std::max(lb[0], rest_cubic_min_duration(q[1] - q[0], limits_[j]));
    if (n_ >= 4) lb[n_ - 2] = std::max(lb[n_ - 2], rest_cubic_min_duration(q[n_ - 1] - q[n_ - 2], limits_[j]));
  }
  return lb;
}

bool TimeObjective::feasible(const double* t, double tol) const {
  for (std::size_t k = 0; k + 1 < n_; ++k)
    if (!(t[k] > 0) || !std::isfinite(t[k])) return false;
  return limits_hold(t, tol);
}

bool TimeObjective::limits_hold(const double* t, double tol) const {
  for (std::size_t j = 0; j < joints(); ++j) {
    const double* q = joint_waypoints(j);
    const JointLimits& L = limits_[j];
    for (std::size_t k = 0; k + 1 < n_; ++k) {
      const bool rest_cubic = n_ >= 3 && (k == 0 || (n_ >= 4 && k + 2 == n_));
      if (rest_cubic) {  // closed form: peaks at the junction end (problem-structure note 1)
        const double D = std::abs(k == 0 ? q[1] - q[0] : q[n_ - 1] - q[n_ - 2]), T = t[k];
        if (3 * D > L.max_velocity * (1 + tol) * T || 6 * D > L.max_acceleration * (1 + tol) * T * T ||
            6 * D > L.max_jerk * (1 + tol) * T * T * T)
          return false;
        const double lo = std::min(q[k], q[k + 1]), hi = std::max(q[k], q[k + 1]);
        if (lo < L.lower - tol || hi > L.upper + tol) return false;
        continue;
      }
      if (!within_limits(multipoint_segment(q, t, n_, k), L, tol)) return false;
    }
  }
  return true;
}

double TimeObjective::violation(const double* t) const {
  double v = 0;
  for (std::size_t j = 0; j < joints(); ++j) {
    const double* q = joint_waypoints(j);
    const JointLimits& L = limits_[j];
    const double span = std::isfinite(L.upper - L.lower) && L.upper > L.lower ? L.upper - L.lower : 1.0;
    for (std::size_t k = 0; k + 1 < n_; ++k) {
      const Extrema e = extrema(multipoint_segment(q, t, n_, k));
      v += std::max(0.0, e.v_abs / L.max_velocity - 1) + std::max(0.0, e.a_abs / L.max_acceleration - 1);
      if (std::isfinite(L.max_jerk)) v += std::max(0.0, e.j_abs / L.max_jerk - 1);
      v += std::max(0.0, (e.q_max - L.upper) / span) + std::max(0.0, (L.lower - e.q_min) / span);
    }
  }
  return v;
}

double TimeObjective::operator()(const double* t) const {
  double total = 0;
  for (std::size_t k = 0; k + 1 < n_; ++k) {
    if (!(t[k] > 0) || !std::isfinite(t[k])) return std::numeric_limits<double>::infinity();
    total += t[k];
  }
  if (limits_hold(t, 0.0)) return total;
  if (mode_ == Infeasible::Infinity) return std::numeric_limits<double>::infinity();
  return total + rho_ * violation(t);
}

}  // namespace armtraj::trajectory
