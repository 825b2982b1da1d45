#pragma once
/// @file pso.hpp
/// Particle swarm optimisation (paper Section 5.3): the basic PSO with the paper's settings
/// (w = 0.9, c1 = c2 = 2) and the improved I-PSO with a linearly decreasing inertia weight and
/// dynamic nonlinear learning factors.
#include "armtraj/optim/optimizer.hpp"

namespace armtraj::optim {

struct PsoOptions {
  double w_start = 0.9, w_end = 0.9;    ///< inertia weight, linear: w(k) = w_start + (w_end − w_start)·k/K
  double c1_start = 2.0, c1_end = 2.0;  ///< cognitive factor (see `nonlinear`)
  double c2_start = 2.0, c2_end = 2.0;  ///< social factor
  /// Learning factors follow c(k) = c_start + (c_end − c_start)·sin(πk/(2K)) instead of staying constant
  /// (a sinusoidal form of the time-varying coefficients of Ratnaweera et al. 2004).
  bool nonlinear = false;
  double velocity_clamp = 0.2;  ///< |v_d| ≤ velocity_clamp·(ub_d − lb_d)
  std::string label = "pso";

  /// I-PSO: w 0.9 → 0.4, c1 2.5 → 0.5, c2 0.5 → 2.5, nonlinear.
  static PsoOptions improved();
};

/// Synchronous global-best PSO: v ← w v + c1 r1∘(p_i − x) + c2 r2∘(g − x), v clamped, x ← x + v;
/// a coordinate leaving the box is set to the bound and its velocity to 0 (absorbing walls).
/// Velocities start at 0. One batch evaluation per iteration.
class Pso final : public Optimizer {
 public:
  explicit Pso(Settings s, PsoOptions o = {});
  [[nodiscard]] std::string name() const override { return opt_.label; }
  [[nodiscard]] Result run(const Problem& problem) const override;

 private:
  PsoOptions opt_;
};

}  // namespace armtraj::optim
