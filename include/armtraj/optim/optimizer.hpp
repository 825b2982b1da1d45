#pragma once
/// @file optimizer.hpp
/// One interface for every metaheuristic (GKSO, PSO, I-PSO): settings with one seed, a run on a
/// Problem, and a Result with the convergence log.
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "armtraj/optim/problem.hpp"
#include "armtraj/util/names.hpp"

namespace armtraj::optim {

enum class Initialisation {
  Uniform,  ///< x ~ U(lower, upper)
  Chaotic,  ///< logistic map x ← 4x(1−x) per dimension, scaled to the box (paper's future work)
};

/// The ranges every front end accepts for the settings (task files, the CLI, Python): one place, one answer.
inline constexpr std::uint64_t kMaxSeed = std::uint64_t{1} << 62;
inline constexpr std::size_t kMinPopulation = 2, kMaxPopulation = 100'000;
inline constexpr std::size_t kMaxIterations = 1'000'000;
inline constexpr std::size_t kMaxEvaluations = 1'000'000'000;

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

/// One entry of the optimizer registry. The built-in ones are listed in src/optim/registry.cpp, one line
/// each; a program or test adds its own with add_optimizer() before planning. Task files, `--optimizer`,
/// the planner, the experiment and the benchmarks all read this list.
struct OptimizerInfo {
  std::string name;   ///< in task files, flags, result and file names: "gkso"
  std::string label;  ///< in tables and figures: "GKSO"
  std::function<std::unique_ptr<Optimizer>(const Settings&)> make;
  /// Objective evaluations per individual and iteration (PSO 1, GKSO about 2.5 on the paper task): sets the
  /// iteration count of equal-budget runs so that every optimizer ends at the budget.
  double evaluations_per_iteration = 1.0;
};

/// Every optimizer: the built-in ones, then those added (in the order added). A deque: adding one never moves the
/// entries, so pointers from find_optimizer stay valid.
const std::deque<OptimizerInfo>& optimizers();
/// Adds an optimizer to the registry. Not thread-safe: call before planning starts. Throws
/// std::invalid_argument when the name is empty, taken, or not of the characters [a-z0-9_-].
void add_optimizer(OptimizerInfo info);
/// The entry named `name`, or nullptr; valid for the life of the program.
const OptimizerInfo* find_optimizer(std::string_view name);
/// The optimizer named `name` with settings `s`; throws std::invalid_argument for unknown names.
std::unique_ptr<Optimizer> make_optimizer(const std::string& name, const Settings& s);
/// The registered names, in registry order.
std::vector<std::string> optimizer_names();
/// "gkso, pso or ipso" (every registered name), for messages.
std::string optimizer_list();

}  // namespace armtraj::optim

template <>
struct armtraj::util::EnumNames<armtraj::optim::Initialisation> {
  static constexpr std::string_view what = "an initialisation";
  static constexpr std::array<std::pair<optim::Initialisation, std::string_view>, 2> table{
      {{optim::Initialisation::Uniform, "uniform"}, {optim::Initialisation::Chaotic, "chaotic"}}};
};
