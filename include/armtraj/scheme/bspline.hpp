#pragma once
/// @file bspline.hpp
/// The non-uniform quintic B-spline scheme (paper Section 5.3, "non-uniform B-spline optimization at the
/// connection points"; docs/method.md §10): through N ≥ 2 waypoints, a quintic spline with simple knots at
/// the waypoint times — C4, so jerk is continuous inside the motion — at rest (q̇ = q̈ = 0) at both ends.
/// The decision variables are the N−1 knot intervals h_k; the spline is the unique complete quintic
/// interpolant for them. Every limit (range, velocity, acceleration, jerk) is checked exactly, segment by
/// segment, from the roots of the derivative polynomials.
///
/// The spline is computed in Hermite form: segment k is the quintic with end states (q, q̇, q̈) at knots k
/// and k+1, and the unknown interior states x_k = (q̇_k, q̈_k) follow from jerk and snap continuity at each
/// interior knot — a block-tridiagonal 2×2 system (eq. 10.3), solved in O(N) without allocation. (In the
/// B-spline basis this is the collocation system of the N+4 coefficients; tests check the two agree.)
#include "armtraj/scheme/scheme.hpp"

namespace armtraj::scheme {

class BSpline final : public Scheme {
 public:
  static constexpr std::size_t kMaxPoints = 256;  ///< waypoints per instance (the solver works on the stack)

  /// Throws std::invalid_argument on bad waypoints or limits, or more than kMaxPoints waypoints.
  explicit BSpline(const Input& input);
  BSpline(const BSpline&) = delete;  // problem_ refers to this object
  BSpline& operator=(const BSpline&) = delete;
  [[nodiscard]] const optim::Problem* problem() const override { return &problem_; }
  [[nodiscard]] std::vector<double> durations(const double* x) const override { return {x, x + points_ - 1}; }
  /// The spline for knot intervals x [s]; joints whose system is singular get an empty track.
  [[nodiscard]] trajectory::Trajectory build(const double* x) const override;

  /// Interior states (q̇_k, q̈_k), k = 0..N−1 (zero at both ends), of joint j for knot intervals h.
  /// Returns false when the continuity system is singular for h.
  bool knot_states(std::size_t j, const double* h, double* v, double* a) const;

 private:
  class Objective final : public optim::Problem {
   public:
    explicit Objective(const BSpline& s) : s_(s) {}
    [[nodiscard]] std::size_t dimension() const override { return s_.points_ - 1; }
    [[nodiscard]] const std::vector<double>& lower() const override { return s_.lower_; }
    [[nodiscard]] const std::vector<double>& upper() const override { return s_.upper_; }
    void evaluate(const double* x, std::size_t count, double* f) const override;

   private:
    const BSpline& s_;
  };
  /// Σh when every segment of every joint is within its limits, else +∞. No allocation.
  [[nodiscard]] double time(const double* h) const;

  std::vector<double> q_;  ///< joint-major, points_ per joint
  std::vector<trajectory::JointLimits> limits_;
  std::size_t points_ = 0;
  std::vector<double> lower_, upper_;
  Objective problem_{*this};
};

}  // namespace armtraj::scheme
