#pragma once
/// @file planner.hpp
/// The end-to-end planner: from a Task to optimized, exactly verified trajectories, each with the
/// gap to the certified optimum (the algorithm; results are plain data).
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "armtraj/optim/certify.hpp"
#include "armtraj/plan/task.hpp"
#include "armtraj/trajectory/trajectory.hpp"

namespace armtraj::plan {

struct JointReport {
  std::vector<double> segment_times;  ///< [s], full precision
  double total_time = 0;              ///< Σ segment_times [s]
  /// Optimum of this joint's problem (per-joint) or of the shared one [s]: the upper end of the certified
  /// interval when it is no wider than the task's certify_tolerance; NaN otherwise.
  double optimum = std::numeric_limits<double>::quiet_NaN();
  double optimum_lower = std::numeric_limits<double>::quiet_NaN();  ///< certified: no feasible total below [s]
  double optimum_upper = std::numeric_limits<double>::quiet_NaN();  ///< best feasible total known [s]
  double gap = std::numeric_limits<double>::quiet_NaN();  ///< total_time − optimum_lower ≥ 0 [s]; NaN if unbounded
  trajectory::Extrema peaks;                              ///< exact peaks of the joint's trajectory
};

struct MethodResult {
  std::string optimizer;  ///< gkso | pso | ipso | baseline | smooth
  std::string method;     ///< spline353 | smooth
  Mode mode = Mode::Synchronized;
  std::vector<JointReport> joints;
  double total_time = 0;  ///< cycle time: when the last joint arrives [s]
  /// The optimal cycle is certified to lie in [optimum_lower, optimum_upper] [s] (NaN when no certificate
  /// applies). `optimum` is named (= optimum_upper) only when that interval is within certify_tolerance.
  double optimum = std::numeric_limits<double>::quiet_NaN();
  double optimum_lower = std::numeric_limits<double>::quiet_NaN();
  double optimum_upper = std::numeric_limits<double>::quiet_NaN();
  double gap = std::numeric_limits<double>::quiet_NaN();  ///< total_time − optimum_lower ≥ 0 [s]
  double lower_bound = 0;  ///< physical lower bound of the cycle (bang-bang, plan/bound.hpp) [s]
  /// Smooth method: the optimal 3-5-3 / N-waypoint cycle under the same limits it started from [s]
  /// (NaN for the other methods, whose own optimum is `optimum`).
  double reference = std::numeric_limits<double>::quiet_NaN();
  std::size_t evaluations = 0;
  double runtime_ms = 0;  ///< optimizer wall time [ms] (the only non-deterministic figure)
  /// Convergence: best value per iteration (one curve in synchronized mode, one per joint otherwise).
  std::vector<std::vector<double>> convergence;
  std::vector<std::vector<std::size_t>> convergence_evaluations;  ///< cumulative evaluations per iteration
  std::vector<double> first_iteration_best;                       ///< per curve: best after iteration 1 (paper Table 4)
  trajectory::Trajectory trajectory;
  bool within_limits = false;  ///< exact check of every segment of every joint
  double path_length_mm = 0;   ///< end-effector path length from FK at the control samples
};

struct PlanOutput {
  Task task;                              ///< as planned (Cartesian waypoints solved)
  std::vector<std::size_t> ik_solutions;  ///< per Cartesian waypoint: number of IK solutions
  MethodResult baseline;                  ///< the unoptimized durations
  std::vector<MethodResult> results;
  std::vector<optim::Certificate> certificates;  ///< one (synchronized) or one per joint
};

using Progress = std::function<void(const std::string&)>;

/// Plans every optimizer of the task (or the smooth method). Throws io::InputError when the task is
/// invalid or when no durations inside the search box satisfy the limits.
PlanOutput run_plan(Task task, const Progress& progress = {});

/// Joint j's positions at the waypoints, q_0..q_{N−1} [rad].
std::vector<double> joint_path(const Task& task, std::size_t j);
/// The time objective of the listed joints (all when empty) under the given per-joint limits.
trajectory::TimeObjective time_objective(const Task& task, const std::vector<std::size_t>& joints,
                                         const std::vector<trajectory::JointLimits>& limits);
/// True when every joint's exact peaks respect its limits (relative slack tol).
bool peaks_within(const std::vector<trajectory::Extrema>& peaks, const std::vector<trajectory::JointLimits>& limits,
                  double tol);

/// Builds the trajectory of the N-waypoint scheme; durations[j] are joint j's segment durations.
trajectory::Trajectory build_trajectory(const Task& task, const std::vector<std::vector<double>>& durations);

/// Throws io::InputError when sampling `traj` at the task's control period exceeds task.max_samples.
void check_sample_count(const Task& task, const trajectory::Trajectory& traj, const std::string& who);

/// End-effector path length [mm] from FK at the trajectory's control samples.
double path_length(const robot::Robot& robot, const trajectory::Trajectory& traj, double period);

}  // namespace armtraj::plan
