#pragma once
/// @file smooth.hpp
/// The smooth scheme (docs/method.md §9): synchronized quintic segments through N ≥ 2 waypoints whose
/// interior velocities and accelerations are decision variables, optimised with the durations under
/// position, velocity, acceleration and jerk limits, rest at both ends, every limit verified exactly.
///
/// Time scaling reduces the problem: write the trajectory in normalised time σ = t/T with segment
/// fractions r (Σr = 1) and normalised interior states w = q̇·T, α = q̈·T². The path's σ-derivative
/// peaks V, A, J (exact, from roots) do not depend on T, and q̇ = q'/T, q̈ = q''/T², jerk = q'''/T³, so
/// the shortest T for a shape is the closed form T = max_j max(V_j/v_j, √(A_j/a_j), ∛(J_j/j_j)).
/// For fixed r the joints decouple; each joint's states are refined by Nelder–Mead on its T_j, and r by
/// an outer Nelder–Mead on max_j T_j. The search starts from the optimal 3-5-3 / N-waypoint timing of
/// the same task (a member of the quintic family), so the result is never slower than it.
#include "armtraj/scheme/scheme.hpp"

namespace armtraj::scheme {

struct SmoothOptions {
  int outer_evaluations = 160;  ///< Nelder–Mead evaluations over the segment fractions
  int inner_evaluations = 500;  ///< Nelder–Mead evaluations per joint per outer evaluation
  int polish_rounds = 3;        ///< alternations of inner and outer refinement per family
  int refinements = 1;          ///< times every piece is split in two (richer C2 family) after the first pass
};

class Smooth final : public Scheme {
 public:
  /// Throws std::invalid_argument on bad waypoints or limits.
  explicit Smooth(Input input, SmoothOptions options = {});
  /// Plans; Solved::reference is the 3-5-3 / N-waypoint optimum (certified for N ≤ 4) it started from.
  /// Throws InputError when no trajectory stays within the position ranges.
  [[nodiscard]] Solved solve(const SolveContext& context) const override;

 private:
  Input input_;
  SmoothOptions options_;
};

}  // namespace armtraj::scheme
