#pragma once
// Internal helpers shared by the metaheuristics: a portable RNG wrapper and a budgeted, logging
// batch evaluator. Not installed.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "armtraj/optim/optimizer.hpp"

namespace armtraj::optim::detail {

/// std::mt19937_64 with portable uniform draws (53-bit mantissa), so results are identical across
/// standard libraries.
struct Rng {
  explicit Rng(std::uint64_t seed) : g(seed) {}
  double uniform() { return static_cast<double>(g() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  std::size_t index(std::size_t n) { return static_cast<std::size_t>(uniform() * static_cast<double>(n)) % n; }
  bool coin() { return uniform() < 0.5; }
  std::mt19937_64 g;
};

/// Evaluates batches within the evaluation budget and logs the best value after every evaluation.
class Evaluator {
 public:
  Evaluator(const Problem& p, const Settings& s, Result& r)
      : p_(p), budget_(s.max_evaluations.value_or(std::numeric_limits<std::size_t>::max())), r_(r) {}
  /// Evaluates the first min(count, remaining budget) points; the rest get +∞ (not evaluated).
  void operator()(const double* x, std::size_t count, double* f) {
    const std::size_t n = std::min(count, budget_ - r_.evaluations);
    if (n > 0) p_.evaluate(x, n, f);
    for (std::size_t i = n; i < count; ++i) f[i] = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      if (f[i] < best_) best_ = f[i];
      r_.best_per_evaluation.push_back(best_);
    }
    r_.evaluations += n;
  }
  [[nodiscard]] bool exhausted() const { return r_.evaluations >= budget_; }

 private:
  const Problem& p_;
  std::size_t budget_;
  Result& r_;
  double best_ = std::numeric_limits<double>::infinity();
};

/// Initial population, row-major N × D.
std::vector<double> initial_population(const Problem& p, const Settings& s, Rng& rng);

inline double clamp(double x, double lo, double hi) {
  return x < lo ? lo : (x > hi ? hi : x);
}

struct Stopwatch {
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  [[nodiscard]] double ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
};

}  // namespace armtraj::optim::detail
