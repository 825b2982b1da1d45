#pragma once
/// @file spline353.hpp
/// The 3-5-3 family and its N-waypoint generalisation (docs/method.md §3–§4; trajectory/multipoint.hpp) as a
/// scheme: the decision variables are the N−1 segment durations, the search box comes from the end-cubic
/// bounds (problem-structure note 2), and the branch-and-bound certificate (optim/certify.hpp) applies for
/// 2–9 waypoints.
#include "armtraj/optim/problem.hpp"
#include "armtraj/scheme/scheme.hpp"

namespace armtraj::scheme {

class Spline353 final : public Scheme {
 public:
  /// Throws std::invalid_argument on bad waypoints or limits (trajectory::TimeObjective).
  explicit Spline353(const Input& input);
  [[nodiscard]] const optim::Problem* problem() const override { return &problem_; }
  [[nodiscard]] std::vector<double> durations(const double* x) const override;
  [[nodiscard]] trajectory::Trajectory build(const double* x) const override;
  [[nodiscard]] bool certifiable() const override { return true; }
  [[nodiscard]] optim::Certificate certify(const optim::CertifyOptions& options) const override;
  [[nodiscard]] const optim::TimeProblem& time_problem() const { return problem_; }

 private:
  optim::TimeProblem problem_;
};

/// The N-waypoint trajectory of every joint of the group for per-joint durations d[j] (segment k of joint j
/// lasts d[j][k] seconds): the baseline and the per-joint mode build with this.
trajectory::Trajectory build_multipoint(const std::vector<std::vector<double>>& waypoints,
                                        const std::vector<std::vector<double>>& durations);

}  // namespace armtraj::scheme
