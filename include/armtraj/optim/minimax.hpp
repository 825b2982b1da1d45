#pragma once
/// @file minimax.hpp
/// Sequential linear programming for a sum of maxima: minimise F(x) = Σ_k max_{i ∈ G_k} f_i(x) over a box, the
/// functions given by their values and gradients at the current point (docs/method.md §12.4). The smooth scheme's
/// cycle with wind-up allowed is such a sum: segment k lasts as long as its slowest joint, so T_k = max_j t_jk.
///
/// Each iteration linearises the functions near their group's maximum and solves the linear program
///   min Σ_k T_k  s.t.  f_i + ∇f_i·d ≤ T_{k(i)},  lower ≤ d ≤ upper  (the trust region within the box)
/// with COIN-OR Clp; the step is kept when F falls by at least `accept` of what the model predicts, and the trust
/// region grows (by 2, a step that kept ≥ `expand` of the prediction) or shrinks (by 4, a step refused). Unlike a
/// pattern search that moves one coordinate at a time, a step moves every function that holds a maximum at once —
/// where two joints hold a segment, neither can shorten it alone.
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace armtraj::optim {

/// One linearised function of group `group`: f(x + d) ≈ value + Σ gradient[i].second · d[gradient[i].first].
struct MinimaxRow {
  std::size_t group = 0;
  double value = 0;
  std::vector<std::pair<std::size_t, double>> gradient;  ///< (variable, ∂f/∂x) pairs; absent variables: 0
};

struct MinimaxStep {
  std::vector<double> d;  ///< the step
  double model = 0;       ///< Σ_k T_k of the linear model at the step
};

/// The linear program's solution for rows over `groups` groups and lower ≤ d ≤ upper (equal sizes, lower ≤ 0 ≤
/// upper). Every group needs a row (its maximum): a group without rows lasts 0 in the model. Empty when Clp reports
/// no optimum.
std::optional<MinimaxStep> minimax_step(std::span<const MinimaxRow> rows, std::size_t groups,
                                        std::span<const double> lower, std::span<const double> upper);

struct TrustRegionOptions {
  int max_iterations = 40;   ///< linear programs solved at most
  double radius = 0.05;      ///< first trust-region half-width (units of the variables)
  double min_radius = 1e-9;  ///< stop below this half-width
  /// Stop when the model predicts a gain below this share of |F|: a smaller region cannot predict more (the rows are
  /// linearised again only after a kept step), so shrinking would only solve programs that end the same way.
  double min_gain = 1e-9;
  double max_radius = 0.5;
  /// After `checkpoint` programs (0: never), stop when F is still above `checkpoint_value`: a start that has not caught
  /// up with a better point found elsewhere by then is given up (the smooth scheme's scattered starts).
  int checkpoint = 0;
  double checkpoint_value = std::numeric_limits<double>::infinity();
  double accept = 0.1;   ///< keep a step that gains ≥ this share of the predicted gain
  double expand = 0.75;  ///< and grow the region after one that gains ≥ this share
};

struct TrustRegionResult {
  int iterations = 0;  ///< linear programs solved
  int accepted = 0;    ///< steps kept
  double value = 0;    ///< F at the end (never above F at the start)
};

/// The trust-region loop over a `Model` that holds the current point:
/// - `double value()`: F at the current point (+∞ allowed at a trial point, never at the start);
/// - `std::size_t variables()`, `std::size_t groups()`;
/// - `void linearize(std::vector<MinimaxRow>&)`: the rows at the current point (cleared by the model);
/// - `void room(std::vector<double>& lower, std::vector<double>& upper)`: per variable the step the box allows
///   (lower ≤ 0 ≤ upper; 0 for a variable that must not move);
/// - `void move(std::span<const double> d)`: moves the current point by d, remembering the previous one;
/// - `void undo()`: back to the point before the last move.
template <class Model>
TrustRegionResult minimize_sum_of_maxima(Model& model, const TrustRegionOptions& opt = {}) {
  TrustRegionResult r;
  r.value = model.value();
  double radius = opt.radius;
  std::vector<MinimaxRow> rows;
  std::vector<double> lower(model.variables()), upper(model.variables());
  bool moved = true;  // the rows are linearised again only where the point has moved
  while (r.iterations < opt.max_iterations && radius >= opt.min_radius) {
    if (r.iterations == opt.checkpoint && opt.checkpoint > 0 && r.value > opt.checkpoint_value) break;
    if (moved) model.linearize(rows);
    moved = false;
    model.room(lower, upper);
    for (std::size_t i = 0; i < lower.size(); ++i) {
      lower[i] = lower[i] < -radius ? -radius : lower[i];
      upper[i] = upper[i] > radius ? radius : upper[i];
    }
    ++r.iterations;
    const auto step = minimax_step(rows, model.groups(), lower, upper);
    const double predicted = step ? r.value - step->model : 0;
    if (!(predicted > opt.min_gain * std::abs(r.value))) break;  // converged: no gain the model can see
    model.move(step->d);
    const double now = model.value(), gained = r.value - now;
    if (gained >= opt.accept * predicted) {
      r.value = now;
      ++r.accepted;
      moved = true;
      if (gained >= opt.expand * predicted) radius = radius * 2 > opt.max_radius ? opt.max_radius : radius * 2;
    } else {
      model.undo();
      radius *= 0.25;
    }
  }
  return r;
}

}  // namespace armtraj::optim
