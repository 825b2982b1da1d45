#pragma once
/// @file tables.hpp
/// The experiment's tables from its run records (paper Tables 4–7, Figs. 9 and 11, rank-sum tests, and the
/// other schemes on the same task), for any number of joints, waypoints and optimizers. Pure computation:
/// the CSV texts are returned, io/experiment_folder.hpp writes them.
#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "armtraj/experiment/runs.hpp"
#include "armtraj/optim/certify.hpp"
#include "armtraj/util/stats.hpp"

namespace armtraj::experiment {

/// Table 6 / Fig. 11: cycle time and end-effector path length after k iterations (medians, quartiles).
struct CycleRow {
  std::string mode, algorithm, limits;  ///< limits: "task" or "30pct"
  std::size_t iterations = 0;
  util::Summary cycle, path;  ///< [s], [m]
};

struct SignificanceRow {
  std::string mode, config, group, a, b;
  util::RankSum test;
  double median_a = 0, median_b = 0;
};

/// Another scheme planned on the same task (synchronized, the first optimizer where it needs one).
struct SchemeRow {
  std::string method, label;
  double cycle = 0;     ///< [s]; NaN when the scheme found no trajectory
  std::string outcome;  ///< "" or the reason it has no cycle
};

class Tables {
 public:
  /// Checks that the records cover every seed of every cell (InputError naming the cell otherwise), then
  /// computes every table. Certificates are run for the task's scheme when it has one.
  Tables(plan::Task task, std::vector<RunRecord> records, std::size_t seeds);
  Tables(const Tables&) = delete;
  Tables& operator=(const Tables&) = delete;

  [[nodiscard]] const plan::Task& task() const { return task_; }
  [[nodiscard]] std::size_t seeds() const { return seeds_; }
  [[nodiscard]] const std::vector<RunRecord>& records() const { return records_; }
  /// The optimizers of the records, in registry order.
  [[nodiscard]] const std::vector<std::string>& algorithms() const { return algorithms_; }
  [[nodiscard]] std::string label(const std::string& algorithm) const;
  [[nodiscard]] const std::vector<std::string>& modes() const { return modes_; }
  /// −1 (synchronized) or 0..joints−1 (per-joint).
  [[nodiscard]] std::vector<int> groups(const std::string& mode) const;
  [[nodiscard]] std::string group_name(int g) const;
  /// The records of one cell, by seed.
  [[nodiscard]] const std::vector<const RunRecord*>& runs(const std::string& mode, const std::string& config,
                                                          const std::string& algorithm, int group) const;
  [[nodiscard]] std::vector<double> finals(const std::string& mode, const std::string& config,
                                           const std::string& algorithm, int group) const;
  /// Fig. 9's band of one cell: per entry of the runs' curves (iteration, or 100 evaluations for "budget"), the
  /// median, quartiles and extremes of the best total time so far over the seeds [s].
  [[nodiscard]] std::vector<util::Summary> convergence(const std::string& mode, const std::string& config,
                                                       const std::string& algorithm, int group) const;
  /// Certified optimum of group g's problem (upper end of the interval) [s]; NaN without a certificate.
  [[nodiscard]] double optimum(int group) const;
  /// The slowest joint's certified optimum: the per-joint mode's optimal cycle [s] (NaN without certificates).
  [[nodiscard]] double per_joint_cycle_optimum() const;
  [[nodiscard]] int slowest_joint() const;
  [[nodiscard]] double bound() const { return bound_; }  ///< physical lower bound of the cycle [s]
  [[nodiscard]] const std::vector<CycleRow>& cycle_rows() const { return cycle_rows_; }
  [[nodiscard]] const CycleRow* cycle_row(const std::string& mode, const std::string& algorithm,
                                          const std::string& limits, std::size_t iterations) const;
  [[nodiscard]] const std::vector<SignificanceRow>& significance() const { return significance_; }
  [[nodiscard]] const std::vector<SchemeRow>& schemes() const { return schemes_; }
  /// (file name, CSV text) of every table, in a fixed order.
  [[nodiscard]] std::vector<std::pair<std::string, std::string>> csv_files() const;

 private:
  using Key = std::tuple<std::string, std::string, std::string, int>;
  void index();
  void certify();
  void cycles();
  void tests();
  void other_schemes();

  plan::Task task_;
  std::vector<RunRecord> records_;
  std::size_t seeds_;
  std::vector<std::string> algorithms_, modes_{"per-joint", "synchronized"};
  std::map<Key, std::vector<const RunRecord*>> by_;
  std::map<int, optim::Certificate> certificates_;
  double bound_ = 0;
  std::vector<CycleRow> cycle_rows_;
  std::vector<SignificanceRow> significance_;
  std::vector<SchemeRow> schemes_;
};

/// A CSV number: the shortest form that reads back to the same double, or empty when not finite.
std::string csv_number(double x);

}  // namespace armtraj::experiment
