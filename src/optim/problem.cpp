#include "armtraj/optim/problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "armtraj/util/interrupt.hpp"

namespace armtraj::optim {

void Problem::validate() const {
  const auto& lo = lower();
  const auto& hi = upper();
  if (dimension() == 0) throw std::invalid_argument("problem dimension is 0, expected >= 1");
  if (lo.size() != dimension() || hi.size() != dimension())
    throw std::invalid_argument(
        fmt::format("bounds have {} and {} entries, expected {}", lo.size(), hi.size(), dimension()));
  for (std::size_t i = 0; i < dimension(); ++i) {
    if (!std::isfinite(lo[i]) || !std::isfinite(hi[i]))
      throw std::invalid_argument(fmt::format("bound {} is [{}, {}], expected finite numbers", i, lo[i], hi[i]));
    if (!(lo[i] < hi[i]))
      throw std::invalid_argument(
          fmt::format("bound {}: lower {} >= upper {}, expected lower < upper", i, lo[i], hi[i]));
    if (!std::isfinite(hi[i] - lo[i]))  // the search moves by fractions of the width: it must be a number
      throw std::invalid_argument(
          fmt::format("bound {} is [{}, {}]: its width overflows a double, expected upper - lower < {:g}", i, lo[i],
                      hi[i], std::numeric_limits<double>::max()));
  }
}

TimeProblem::TimeProblem(trajectory::TimeObjective objective, std::vector<double> lower, std::vector<double> upper)
    : obj_(std::move(objective)), lo_(std::move(lower)), hi_(std::move(upper)) {
  validate();
  for (std::size_t i = 0; i < lo_.size(); ++i)
    if (lo_[i] <= 0)
      throw std::invalid_argument(fmt::format("duration bound {} lower is {}, expected > 0 [s]", i, lo_[i]));
}

void TimeProblem::evaluate(const double* x, std::size_t count, double* f) const {
  util::interruption_point();  // once per batch
  const std::size_t d = dimension();
  for (std::size_t i = 0; i < count; ++i) f[i] = obj_(x + i * d);
}

DurationBox default_duration_box(const trajectory::TimeObjective& obj, double min_duration, double max_duration) {
  DurationBox b;
  const auto lb = obj.duration_lower_bounds();
  for (double l : lb) {
    b.lower.push_back(std::max(min_duration, l));
    b.upper.push_back(std::max(max_duration, 2 * std::max(min_duration, l)));
  }
  return b;
}

}  // namespace armtraj::optim
