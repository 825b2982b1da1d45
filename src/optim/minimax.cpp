#include "armtraj/optim/minimax.hpp"

#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>

namespace armtraj::optim {

std::optional<MinimaxStep> minimax_step(std::span<const MinimaxRow> rows, std::size_t groups,
                                        std::span<const double> lower, std::span<const double> upper) {
  // Columns: d (the step), then T_k per group. Rows: −T_k + ∇f·d ≤ −f.
  const std::size_t n = lower.size();
  const int columns = static_cast<int>(n + groups);
  std::vector<double> col_lower(lower.begin(), lower.end()), col_upper(upper.begin(), upper.end());
  std::vector<double> objective(n, 0.0);
  std::vector<char> in_row(groups, 0);
  for (const auto& row : rows) in_row[row.group] = 1;
  for (std::size_t k = 0; k < groups; ++k) {
    col_lower.push_back(in_row[k] ? -COIN_DBL_MAX : 0.0);  // a group without rows lasts 0 in the model
    col_upper.push_back(in_row[k] ? COIN_DBL_MAX : 0.0);
    objective.push_back(1.0);
  }
  CoinPackedMatrix matrix(false, 0, 0);
  matrix.setDimensions(0, columns);
  std::vector<double> row_lower(rows.size(), -COIN_DBL_MAX), row_upper;
  std::vector<int> index;
  std::vector<double> value;
  for (const auto& row : rows) {
    index.assign(1, static_cast<int>(n + row.group));
    value.assign(1, -1.0);
    for (const auto& [i, g] : row.gradient) {
      index.push_back(static_cast<int>(i));
      value.push_back(g);
    }
    matrix.appendRow(static_cast<int>(index.size()), index.data(), value.data());
    row_upper.push_back(-row.value);
  }
  ClpSimplex lp;
  lp.setLogLevel(0);
  lp.loadProblem(matrix, col_lower.data(), col_upper.data(), objective.data(), row_lower.data(), row_upper.data());
  lp.dual();
  if (!lp.isProvenOptimal()) return std::nullopt;
  const double* x = lp.primalColumnSolution();
  MinimaxStep s;
  s.d.assign(x, x + n);
  for (std::size_t i = 0; i < n; ++i)  // Clp's bounds hold up to its tolerance: clip to the box given
    s.d[i] = s.d[i] < lower[i] ? lower[i] : (s.d[i] > upper[i] ? upper[i] : s.d[i]);
  s.model = lp.objectiveValue();
  return s;
}

}  // namespace armtraj::optim
