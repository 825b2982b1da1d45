#pragma once
/// @file optimizer.hpp
/// One interface for every metaheuristic (GKSO, PSO, I-PSO): settings with one seed, a run on a
/// Problem, and a Result with the convergence log.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "armtraj/optim/problem.hpp"

namespace armtraj::optim {

enum class Initialisation {
  Uniform,  ///< x ~ U(lower, upper)
  Chaotic,  ///< logistic map x ← 4x(1−x) per dimension, scaled to the box (paper's future work)
};

struct Settings {
  std::size_t population = 50;  ///< ≥ 2
  std::size_t iterations = 50;  ///< ≥ 1
  /// Stop after this many objective evaluations (equal-budget runs); none = iterations decide.
  std::optional<std::size_t> max_evaluations;
  std::uint64_t seed = 1;  ///< the only source of randomness: same seed → bit-identical Result
  Initialisation init = Initialisation::Uniform;
  /// Throws std::invalid_argument naming the setting and its valid range.
  void validate() const;
};

struct Result {
  std::string algorithm;
  std::vector<double> best_x;
  double best_f = 0;
  std::size_t evaluations = 0;
  std::size_t iterations = 0;
  double wall_ms = 0;                                  ///< wall-clock time of the run [ms]
  std::vector<double> best_per_iteration;              ///< best value after iteration k (k = 1..iterations)
  std::vector<std::size_t> evaluations_per_iteration;  ///< cumulative evaluations after iteration k
  double best_after_initialisation = 0;                ///< best of the initial population
  std::vector<double> best_per_evaluation;             ///< best value after each evaluation
};

class Optimizer {
 public:
  explicit Optimizer(Settings s) : settings_(s) { settings_.validate(); }
  virtual ~Optimizer() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  [[nodiscard]] virtual Result run(const Problem& problem) const = 0;
  [[nodiscard]] const Settings& settings() const { return settings_; }

 protected:
  Settings settings_;
};

/// "gkso", "pso", "ipso" → an optimizer; throws std::invalid_argument for other names.
std::unique_ptr<Optimizer> make_optimizer(const std::string& name, const Settings& s);
const std::vector<std::string>& optimizer_names();

}  // namespace armtraj::optim
