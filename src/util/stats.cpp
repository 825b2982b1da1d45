#include "armtraj/util/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace armtraj::util {

namespace {
double sorted_quantile(const std::vector<double>& v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(pos));
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}
std::vector<double> sorted(std::span<const double> values) {
  std::vector<double> v(values.begin(), values.end());
  std::sort(v.begin(), v.end());
  return v;
}
}  // namespace

double quantile(std::span<const double> values, double q) {
  return sorted_quantile(sorted(values), q);
}

Summary summarize(std::span<const double> values) {
  const auto v = sorted(values);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {sorted_quantile(v, 0.5),     sorted_quantile(v, 0.25),   sorted_quantile(v, 0.75),
          v.empty() ? nan : v.front(), v.empty() ? nan : v.back(), v.size()};
}

RankSum wilcoxon_rank_sum(std::span<const double> a, std::span<const double> b) {
  RankSum r;
  const std::size_t n1 = a.size(), n2 = b.size();
  if (n1 == 0 || n2 == 0) return r;
  std::vector<std::pair<double, int>> all;
  for (double x : a) all.push_back({x, 0});
  for (double x : b) all.push_back({x, 1});
  std::sort(all.begin(), all.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  const double N = static_cast<double>(n1 + n2);
  double rank_a = 0, tie_term = 0;
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i;
    while (j < all.size() && all[j].first == all[i].first) ++j;
    const double avg = (static_cast<double>(i + 1) + static_cast<double>(j)) / 2;
    const double t = static_cast<double>(j - i);
    tie_term += t * t * t - t;
    for (std::size_t k = i; k < j; ++k)
      if (all[k].second == 0) rank_a += avg;
    i = j;
  }
  const double m1 = static_cast<double>(n1), m2 = static_cast<double>(n2);
  r.u = rank_a - m1 * (m1 + 1) / 2;
  const double mu = m1 * m2 / 2;
  const double var = m1 * m2 / 12 * ((N + 1) - tie_term / (N * (N - 1)));
  if (var <= 0) {
    r.z = 0;
    r.p = 1;
    return r;
  }
  const double diff = r.u - mu;
  r.z = (diff - (diff > 0 ? 0.5 : diff < 0 ? -0.5 : 0.0)) / std::sqrt(var);  // continuity correction
  r.p = std::erfc(std::abs(r.z) / std::sqrt(2.0));
  return r;
}

}  // namespace armtraj::util
