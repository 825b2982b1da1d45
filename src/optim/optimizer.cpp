#include "armtraj/optim/optimizer.hpp"

#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "armtraj/util/memory.hpp"
#include "detail.hpp"

namespace armtraj::optim {

void Settings::validate() const {
  if (population < kMinPopulation || population > kMaxPopulation)
    throw std::invalid_argument(
        fmt::format("setting 'population' is {}, expected {} to {}", population, kMinPopulation, kMaxPopulation));
  if (iterations < 1 || iterations > kMaxIterations)
    throw std::invalid_argument(
        fmt::format("setting 'iterations' is {}, expected 1 to {}", iterations, kMaxIterations));
  if (max_evaluations && *max_evaluations > kMaxEvaluations)
    throw std::invalid_argument(
        fmt::format("setting 'max_evaluations' is {}, expected at most {}", *max_evaluations, kMaxEvaluations));
  if (max_evaluations && *max_evaluations < population)
    throw std::invalid_argument(
        fmt::format("setting 'max_evaluations' is {}, expected >= population ({})", *max_evaluations, population));
}

namespace detail {
std::vector<double> initial_population(const Problem& p, const Settings& s, Rng& rng) {
  const std::size_t D = p.dimension(), N = s.population;
  const auto& lo = p.lower();
  const auto& hi = p.upper();
  if (D != 0 && N > std::numeric_limits<std::size_t>::max() / D / sizeof(double))
    throw std::invalid_argument(fmt::format("population {} × dimension {} overflows", N, D));
  util::check_memory(static_cast<double>(N) * static_cast<double>(D) * 8 * 4, "population",
                     fmt::format("a population of {} in {} dimensions", N, D), "choose a smaller population");
  std::vector<double> X(N * D);
  if (s.init == Initialisation::Uniform) {
    for (std::size_t i = 0; i < N; ++i)
      for (std::size_t d = 0; d < D; ++d) X[i * D + d] = rng.uniform(lo[d], hi[d]);
    return X;
  }
  // Logistic map per dimension from a random start away from its fixed points and period-2 orbit.
  for (std::size_t d = 0; d < D; ++d) {
    double z = rng.uniform(0.05, 0.95);
    while (std::abs(z - 0.75) < 1e-3 || std::abs(z - 0.5) < 1e-3) z = rng.uniform(0.05, 0.95);
    for (std::size_t i = 0; i < N; ++i) {
      z = 4 * z * (1 - z);
      if (z <= 0 || z >= 1) z = rng.uniform(0.05, 0.95);
      X[i * D + d] = lo[d] + z * (hi[d] - lo[d]);
    }
  }
  return X;
}
}  // namespace detail

}  // namespace armtraj::optim
