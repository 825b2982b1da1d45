#pragma once
/// @file planner.hpp
/// The end-to-end planner: from a Task to optimized, exactly verified trajectories, each with the
/// gap to the certified optimum (the algorithm; results are plain data). The planner asks the scheme
/// registry (scheme/scheme.hpp) for the task's method and the optimizer registry for its optimizers; it does
/// no I/O: PlanOutput holds everything a writer needs (io/writers.hpp).
#include <array>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "armtraj/cell/clearance.hpp"
#include "armtraj/optim/certify.hpp"
#include "armtraj/plan/bound.hpp"
#include "armtraj/plan/program.hpp"
#include "armtraj/plan/task.hpp"
#include "armtraj/plan/torque.hpp"
#include "armtraj/scheme/scheme.hpp"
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
  double wind_up = 0;  ///< largest motion against a monotone run of its waypoints (trajectory::wind_up) [rad]
};

struct MethodResult {
  std::string optimizer;  ///< an optimizer's name, "baseline", or the name of a scheme with its own solver
  std::string method;     ///< the scheme's registry name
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
  /// Schemes with their own solver: the figure they measure themselves against (smooth: the cycle of the `stop`
  /// baseline, stopping at every waypoint, under the same limits) [s]; NaN otherwise.
  double reference = std::numeric_limits<double>::quiet_NaN();
  std::size_t evaluations = 0;
  double runtime_ms = 0;  ///< optimizer wall time [ms] (the only non-deterministic figure)
  /// Convergence: best value per iteration (one curve in synchronized mode, one per joint otherwise).
  std::vector<std::vector<double>> convergence;
  std::vector<std::vector<std::size_t>> convergence_evaluations;  ///< cumulative evaluations per iteration
  std::vector<double> first_iteration_best;                       ///< per curve: best after iteration 1 (paper Table 4)
  trajectory::Trajectory trajectory;
  /// Every limit holds (exact check of every segment of every joint) and, when the task has a cell, the clearance is
  /// proven (clearance->free()).
  bool within_limits = false;
  /// The clearance certificate against the task's cell (none without a cell).
  std::optional<cell::ClearanceReport> clearance;
  /// A motion program's certificate (tasks with stops, dwells, zones or LIN moves): per waypoint the pass instant and
  /// deviation, per LIN move its line deviation and peak TCP speed; within_limits includes program->within.
  std::optional<ProgramReport> program;
  /// The torque certificate (robots with mass properties): peaks, certified bounds, limits; within_limits includes
  /// torque->within.
  std::optional<TorqueReport> torque;
  /// The uniform slow-down applied to bring the method's trajectory within its torque limits (1: none needed; task
  /// key torque_policy); the trajectory, durations and peaks are those after it.
  double torque_slowdown = 1;
  /// τ at each control sample [N·m or N] (robots with mass properties; empty otherwise).
  std::vector<std::vector<double>> torques;
  double path_length_m = 0;                      ///< end-effector path length from FK at the control samples [m]
  std::vector<trajectory::Sample> samples;       ///< the trajectory at the task's control period
  std::vector<std::array<double, 3>> tool_path;  ///< end-effector origin at each sample [m]
};

struct PlanOutput {
  Task task;                              ///< as planned (Cartesian waypoints solved)
  std::vector<std::size_t> ik_solutions;  ///< per Cartesian waypoint: number of IK solutions
  MethodResult baseline;                  ///< the unoptimized durations (empty when the task has none)
  std::vector<MethodResult> results;
  std::vector<optim::Certificate> certificates;  ///< one (synchronized) or one per joint
  std::vector<trajectory::JointLimits> limits;   ///< the limits planned under (effective_limits)
  LowerBound bound;                              ///< physical lower bound of the cycle (bang-bang)
  LowerBound jerk_bound;                         ///< jerk-aware lower bound under the effective limits (plan/bound.hpp)
  std::vector<std::array<double, 3>> tool_waypoints;  ///< end-effector origin at each waypoint [m]
  /// With a cell: the pairs checked and the robot's self pairs left out, with the reason (collision_model.hpp).
  std::size_t clearance_pairs = 0;
  std::vector<cell::ExcludedPair> excluded_pairs;
  /// Indices into task.waypoints of the waypoints the user gave (all of them unless `avoid` inserted via points).
  std::vector<std::size_t> user_waypoints;
  /// avoid: re-planning rounds run, and why the last one stopped ("clear", "no path", "rounds").
  std::size_t avoid_rounds = 0;
  std::string avoid_status;
  /// Every result, the baseline first when there is one.
  [[nodiscard]] std::vector<const MethodResult*> all_results() const;
};

using Progress = std::function<void(const std::string&)>;

/// Re-planning rounds of `avoid` at most.
inline constexpr std::size_t kAvoidRounds = 6;

/// Plans the task's scheme with every optimizer of the task (or once, by the scheme's own solver); with task.avoid,
/// goes around what a result collides with (kAvoidRounds at most). Throws InputError when the task is invalid or when
/// no durations inside the search box satisfy the limits.
PlanOutput run_plan(Task task, const Progress& progress = {});

/// Joint j's positions at the waypoints, q_0..q_{N−1} [rad].
std::vector<double> joint_path(const Task& task, std::size_t j);
/// What a scheme plans for the listed joints (all when empty) under the given per-joint limits.
scheme::Input scheme_input(const Task& task, const std::vector<std::size_t>& joints,
                           const std::vector<trajectory::JointLimits>& limits);
/// The 3-5-3 / N-waypoint time objective of the listed joints (all when empty) under the given limits.
trajectory::TimeObjective time_objective(const Task& task, const std::vector<std::size_t>& joints,
                                         const std::vector<trajectory::JointLimits>& limits);
/// True when every joint's exact peaks respect its limits (relative slack tol).
bool peaks_within(const std::vector<trajectory::Extrema>& peaks, const std::vector<trajectory::JointLimits>& limits,
                  double tol);

/// Builds the trajectory of the N-waypoint (3-5-3) scheme; durations[j] are joint j's segment durations.
trajectory::Trajectory build_trajectory(const Task& task, const std::vector<std::vector<double>>& durations);

/// Throws InputError when sampling `traj` at the task's control period exceeds task.max_samples.
void check_sample_count(const Task& task, const trajectory::Trajectory& traj, const std::string& who);

/// End-effector path length [m] from FK at the trajectory's control samples.
double path_length(const robot::Robot& robot, const trajectory::Trajectory& traj, double period);

}  // namespace armtraj::plan
