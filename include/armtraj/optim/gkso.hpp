#pragma once
/// @file gkso.hpp
/// Genghis Khan shark optimizer (Hu et al. 2023, the paper's ref. 24; paper Section 4, eq. 13–27),
/// following the authors' published code where the paper's text differs (errata items 12–19).
#include "armtraj/optim/optimizer.hpp"

namespace armtraj::optim {

struct GksoOptions {
  double m = 1.5;         ///< eq. 15: s = m·I^r
  double beta_min = 0.2;  ///< eq. 23
  double beta_max = 1.2;  ///< eq. 23 (published code 1.2; paper text 1.0)
  double omega0 = 0.1;    ///< eq. 19: ω ← 1 − 2ω⁴ from ω0
  /// Paper-text variant: p = 2(1 − (t/T)⁴ + |ω|((t/T)⁴ − (t/T)³)) (eq. 18 as printed) and β_max = 1.
  bool paper_text = false;
};

/// One iteration, for each individual i (X_best fixed during the iteration, greedy selection after
/// every stage; at most 4 evaluations per individual):
///  1. hunting (eq. 13):  X' = X_i + (lb + r·(ub − lb))/iter, one scalar r, clamped;
///  2. moving (eq. 14–16): s = m·I_i^r; X'_1 = s(X_best − X_1), X'_i = (s(X_best − X_i) + X'_{i−1})/2;
///     candidates outside the box are discarded (not evaluated);
///  3. foraging (eq. 17–19): X' = X_best + r⃗∘(X_best − X_i) + λp²(X_best − X_i), λ = ±1, clamped;
///  4. self-protection (eq. 20–27): for about half of the individuals (rand < 0.5), built on the
///     stage-3 candidate; the others keep their stage-3 result without a second evaluation.
/// +∞ fitness: I_i in s = m·I_i^r is replaced by the worst finite fitness of the population (1 if
/// none), so positions stay finite. Negative fitness uses Re((−|I|)^r) = |I|^r cos πr, as the code.
/// Each stage evaluates its candidates as one batch against the positions at the start of the stage.
class Gkso final : public Optimizer {
 public:
  explicit Gkso(Settings s, GksoOptions o = {});
  [[nodiscard]] std::string name() const override { return "gkso"; }
  [[nodiscard]] Result run(const Problem& problem) const override;

 private:
  GksoOptions opt_;
};

}  // namespace armtraj::optim
