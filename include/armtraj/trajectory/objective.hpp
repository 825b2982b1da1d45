#pragma once
/// @file objective.hpp
/// The time objective of paper Section 5.1 (eq. 28, sum over t1..t3 — errata item 4):
/// f(t) = Σ t_k when every limit of every joint holds on every segment (verified exactly), +∞
/// otherwise; or, as an option, Σ t_k + ρ·Σ relative violations (a smooth penalty).
#include <cstddef>
#include <limits>
#include <vector>

#include "armtraj/trajectory/polynomial.hpp"

namespace armtraj::trajectory {

enum class Infeasible {
  Infinity,  ///< the paper's choice: +∞
  Penalty,   ///< Σ t + ρ·Σ_k max(0, peak_k/limit_k − 1) over |q̇|, |q̈|, |jerk| and range excess
};

/// Time objective for a set of joints sharing one duration vector (synchronized mode; a single joint
/// is the per-joint mode). Waypoints per joint, N ≥ 2, segments by the multipoint scheme (3-5-3 for N = 4).
/// Evaluation allocates nothing.
class TimeObjective {
 public:
  /// waypoints[j][k]: joint j at waypoint k. Throws std::invalid_argument on NaN waypoints, bad
  /// limits, mismatched sizes or N < 2.
  TimeObjective(std::vector<std::vector<double>> waypoints, std::vector<JointLimits> limits,
                Infeasible mode = Infeasible::Infinity, double penalty_weight = 100.0);

  [[nodiscard]] std::size_t dimension() const { return n_ - 1; }  ///< number of durations
  [[nodiscard]] std::size_t joints() const { return limits_.size(); }
  [[nodiscard]] std::size_t waypoints() const { return n_; }
  [[nodiscard]] const std::vector<JointLimits>& limits() const { return limits_; }
  [[nodiscard]] const double* joint_waypoints(std::size_t j) const { return &q_[j * n_]; }

  /// f(t): see the class comment. t has dimension() entries [s]; non-positive entries give +∞.
  [[nodiscard]] double operator()(const double* t) const;
  /// True when every segment of every joint is within limits (relative slack tol).
  [[nodiscard]] bool feasible(const double* t, double tol = 0.0) const;
  /// Lower bounds on each duration implied by the end cubics and limits (problem-structure note 2);
  /// 0 where none follows.
  [[nodiscard]] std::vector<double> duration_lower_bounds() const;

 private:
  [[nodiscard]] double violation(const double* t) const;
  /// The limit checks of feasible(), for durations already known to be finite and > 0.
  [[nodiscard]] bool limits_hold(const double* t, double tol) const;
  std::vector<double> q_;  // joint-major, n_ per joint
  std::vector<JointLimits> limits_;
  std::size_t n_;
  Infeasible mode_;
  double rho_;
};

/// End-cubic bound for one segment from rest over Δ: max(3|Δ|/v, √(6|Δ|/a), ∛(6|Δ|/j)).
double rest_cubic_min_duration(double delta, const JointLimits& lim);

}  // namespace armtraj::trajectory
