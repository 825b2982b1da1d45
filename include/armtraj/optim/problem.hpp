#pragma once
/// @file problem.hpp
/// A box-bounded minimisation problem (pagmo's model): dimension, bounds, and a batch objective
/// that may return +∞. One virtual call evaluates a whole batch, never one per point.
#include <cstddef>
#include <functional>
#include <vector>

#include "armtraj/trajectory/objective.hpp"

namespace armtraj::optim {

class Problem {
 public:
  virtual ~Problem() = default;
  [[nodiscard]] virtual std::size_t dimension() const = 0;
  [[nodiscard]] virtual const std::vector<double>& lower() const = 0;
  [[nodiscard]] virtual const std::vector<double>& upper() const = 0;
  /// f[i] = objective(x + i·dimension()) for i < count; x is row-major count × dimension.
  virtual void evaluate(const double* x, std::size_t count, double* f) const = 0;
  /// Throws std::invalid_argument for NaN bounds or lower ≥ upper (naming the index).
  void validate() const;
};

/// Problem over a callable (tests, classic functions). The callable is inlined into the batch loop.
template <class F>
class FunctionProblem final : public Problem {
 public:
  FunctionProblem(F f, std::vector<double> lower, std::vector<double> upper)
      : f_(std::move(f)), lo_(std::move(lower)), hi_(std::move(upper)) {
    validate();
  }
  [[nodiscard]] std::size_t dimension() const override { return lo_.size(); }
  [[nodiscard]] const std::vector<double>& lower() const override { return lo_; }
  [[nodiscard]] const std::vector<double>& upper() const override { return hi_; }
  void evaluate(const double* x, std::size_t count, double* f) const override {
    for (std::size_t i = 0; i < count; ++i) f[i] = f_(x + i * lo_.size());
  }

 private:
  F f_;
  std::vector<double> lo_, hi_;
};

/// The segment-duration problem: minimise Σ t over a box, objective = trajectory::TimeObjective.
class TimeProblem final : public Problem {
 public:
  TimeProblem(trajectory::TimeObjective objective, std::vector<double> lower, std::vector<double> upper);
  [[nodiscard]] std::size_t dimension() const override { return obj_.dimension(); }
  [[nodiscard]] const std::vector<double>& lower() const override { return lo_; }
  [[nodiscard]] const std::vector<double>& upper() const override { return hi_; }
  void evaluate(const double* x, std::size_t count, double* f) const override;
  [[nodiscard]] const trajectory::TimeObjective& objective() const { return obj_; }

 private:
  trajectory::TimeObjective obj_;
  std::vector<double> lo_, hi_;
};

/// Default search box for the durations (docs/method.md §5): lower = the bound implied by the end
/// cubics (problem-structure note 2) or `min_duration`, upper = `max_duration` (10 s, which holds
/// the paper's 3, 8, 3 s start and every optimum of its task).
struct DurationBox {
  std::vector<double> lower, upper;
};
DurationBox default_duration_box(const trajectory::TimeObjective& obj, double min_duration = 0.05,
                                 double max_duration = 10.0);

}  // namespace armtraj::optim
