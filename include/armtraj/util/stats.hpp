#pragma once
/// @file stats.hpp
/// The one statistics helper: quantiles by linear interpolation between order statistics (type 7 of
/// Hyndman & Fan, the default of R and numpy). Infinite values take part as the largest or smallest.
#include <span>
#include <vector>

namespace armtraj::util {

/// q-quantile (0 ≤ q ≤ 1) of the values; NaN when there are none.
double quantile(std::span<const double> values, double q);
inline double median(std::span<const double> values) {
  return quantile(values, 0.5);
}

/// Median, quartiles and extremes of one sample.
struct Summary {
  double median, q1, q3, min, max;
  std::size_t count;
};
Summary summarize(std::span<const double> values);

}  // namespace armtraj::util

namespace armtraj::util {

/// Two-sided Wilcoxon rank-sum (Mann–Whitney) test, normal approximation with tie and continuity corrections.
struct RankSum {
  double u = 0, z = 0, p = 1;
};
RankSum wilcoxon_rank_sum(std::span<const double> a, std::span<const double> b);

}  // namespace armtraj::util
