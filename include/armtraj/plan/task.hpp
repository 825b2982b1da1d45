#pragma once
/// @file task.hpp
/// A planning task: robot, waypoints, limits, optimizers and their settings (the problem, kept apart
/// from the algorithm and the result). The paper's sorting task is built in.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "armtraj/cell/cell.hpp"
#include "armtraj/optim/optimizer.hpp"
#include "armtraj/plan/lin_move.hpp"
#include "armtraj/robot/configuration.hpp"
#include "armtraj/robot/dynamics.hpp"
#include "armtraj/robot/robot.hpp"
#include "armtraj/trajectory/polynomial.hpp"

namespace armtraj::scheme {
struct Entry;
}

namespace armtraj::plan {

/// Task::wind_up_starts: the default and the most a task, flag or Python call may ask for.
inline constexpr int kDefaultWindUpStarts = 4, kMaxWindUpStarts = 64;

enum class Mode {
  Synchronized,  ///< one duration vector for all joints: every joint passes waypoint k at the same instant (default)
  PerJoint,      ///< the paper's mode: each joint its own durations; joints that arrive early hold
};

const char* to_string(Mode m);

/// A Cartesian waypoint: end-effector position [m] and fixed-axis roll-pitch-yaw [rad].
struct CartesianPose {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  /// The IK branch wanted (task key waypoints.cartesian[k].config, or waypoints.config for all): shoulder, elbow,
  /// wrist flags (robot/configuration.hpp); free flags are chosen by the clearance and the nearest-solution rule.
  robot::Configuration config = {};
};

/// How the motion into a waypoint moves (task key `move` on a waypoint).
enum class Move {
  Ptp,  ///< joint space (point to point, MoveJ; default)
  Lin,  ///< the tool centre point on the straight line from the previous waypoint's pose, orientation by slerp
};

/// What a motion program says about one waypoint (task keys stop, dwell, zone, move on a waypoint; Python the same).
struct WaypointSpec {
  bool stop = false;  ///< exact stop: every joint at v = a = 0
  double dwell = 0;   ///< rest at the waypoint for this long [s] (implies stop)
  /// Fly-by zone: pass within this distance of the waypoint instead of through it: rad (Euclidean over the joints) for
  /// a joint waypoint, m of the tool centre point for a Cartesian one. 0 = exactly (default).
  double zone = 0;
  Move move = Move::Ptp;  ///< the motion into this waypoint (the first waypoint's is unused)
  [[nodiscard]] bool stops() const { return stop || dwell > 0; }
};

/// Resource guards (bad input beyond them is an input error naming the limit).
inline constexpr std::size_t kMaxJoints = 32;
inline constexpr std::size_t kMaxWaypoints = 200;
inline constexpr double kMinDuration = 1e-6;  ///< shortest segment duration or search-box end [s]
inline constexpr double kMaxDuration = 1e4;   ///< longest segment duration or search-box end [s]
inline constexpr double kMinPeriod = 1e-6;    ///< shortest control period [s]
inline constexpr std::size_t kMaxSamplesCeiling = 100'000'000;

struct Task {
  std::string name = "task";
  robot::Robot robot;
  /// Joint-space waypoints, waypoints[k][j] [rad]. For Cartesian tasks filled by solve_waypoints().
  std::vector<std::vector<double>> waypoints;
  /// Cartesian waypoints (empty for joint-space tasks).
  std::vector<CartesianPose> cartesian;
  /// Configuration the first Cartesian waypoint's IK solution should be closest to (default: zeros).
  std::optional<std::vector<double>> ik_start;
  /// Per joint: range (from the robot) and velocity, acceleration, optional jerk limits.
  std::vector<trajectory::JointLimits> limits;
  /// Asymmetric limits, as Ruckig's min_velocity / min_acceleration (task keys limits.min_velocity,
  /// limits.min_acceleration; Python the same): per joint [min, max] [rad/s or m/s; rad/s² or m/s²], min < 0 < max;
  /// empty = symmetric. `limits` then holds the symmetric box inside, |q̇| ≤ min(max, −min) (set_min_limits),
  /// which every method plans in, so each result keeps both ends; the wider side is not exploited.
  std::vector<std::array<double, 2>> velocity_range, acceleration_range;
  std::vector<std::string> optimizers = {"gkso", "pso", "ipso"};
  optim::Settings settings;  ///< population, iterations, seed, init (seed drives every optimizer)
  Mode mode = Mode::Synchronized;
  /// The trajectory scheme, by its registry name (scheme/scheme.hpp): spline353, smooth, bspline, …
  std::string method = "spline353";
  double control_period = 0.001;  ///< [s] (the CSV files' samples)
  /// Time between the points of the ROS file [s] (controllers interpolate between them; task key ros_period,
  /// --ros-period); 0 = "knots": the trajectory's piece ends only (Trajectory::knots).
  double ros_period = 0.008;
  std::vector<double> baseline_durations;  ///< the unoptimized durations (paper: 3, 8, 3 s)
  double min_duration = 0.05;              ///< search box lower end where no bound follows [s]
  double max_duration = 10.0;              ///< search box upper end [s]
  double certify_tolerance = 1e-6;         ///< [s]
  /// Run the branch-and-bound certificate (task key certify); false skips it (no optimum, no gap).
  bool certify = true;
  /// The outputs `armtraj plan` writes (task key outputs; io/results.hpp: csv, ros, json, plots, html); empty = all.
  std::vector<std::string> outputs;
  /// Resource guard: at most this many control samples per written trajectory (task key max_samples).
  std::size_t max_samples = 1'000'000;
  /// Jerk limit [rad/s³] that jerk-limited schemes (smooth, bspline) apply to joints without one (task key
  /// smooth_jerk; built-in task: 20).
  std::optional<double> smooth_jerk;
  /// Smooth method: let a joint pass a waypoint where it reverses at speed, overshooting it within its range
  /// (task key wind_up: allow); the default forbids it (within a monotone run of its waypoints a joint never
  /// moves against the run's direction).
  bool allow_wind_up = false;
  /// Smooth method with wind-up allowed: searches from scattered states besides the one from the best motion without
  /// wind-up (task key wind_up_starts, 0 … 64). 0 is the fastest; each start adds about as much time again and makes
  /// a better local optimum likelier (docs/method.md §12.4).
  int wind_up_starts = kDefaultWindUpStarts;
  /// Smooth method with wind-up allowed: threads for those searches (0: one per core; CLI plan --jobs, Python
  /// plan(jobs=); no task key: it changes how fast a plan comes, not the plan — the same bytes with any number).
  int threads = 0;
  /// Per joint (velocity [rad/s], acceleration [rad/s²]) at the first / last waypoint (task keys start, end);
  /// empty = at rest. Only the smooth method plans from or to a moving state.
  std::vector<std::array<double, 2>> start_state, end_state;
  /// The robot's cell (task key cell, CLI --cell): when given, every result's clearance is certified against it and
  /// the robot's own bodies (cell/clearance.hpp), and Cartesian waypoints take a collision-free IK solution.
  std::optional<cell::Cell> cell;
  /// Distance every checked pair must keep over the whole motion [m] (task key clearance; needs a cell).
  double clearance = 0;
  /// When a result is not proven clear, insert collision-free via points found by OMPL between the two waypoints where
  /// it fails, re-plan and re-certify (task key avoid, CLI --avoid; needs a cell). Every waypoint given is still
  /// passed.
  bool avoid = false;
  /// The motion program, one entry per waypoint (empty: PTP through every waypoint exactly, as without a program).
  std::vector<WaypointSpec> program;
  /// Limits of the tool centre point on LIN moves (task key tcp_limits).
  TcpLimits tcp_limits;
  /// The body the tool holds (task key payload: mass [kg], com [m] and inertia about it [kg·m²] in the end-effector
  /// frame; Python the same); zero mass = none.
  robot::Inertial payload;
  /// The tool holds the payload from the instant the arm passes waypoint payload_from to the instant it passes
  /// payload_to (task keys payload.from_waypoint / to_waypoint, indices from 0: picked and placed); the bare tool
  /// outside that span. Default: the whole motion.
  std::size_t payload_from = 0;
  std::optional<std::size_t> payload_to;
  /// True when the payload is picked or placed during the motion (a model change at a waypoint).
  [[nodiscard]] bool payload_changes() const { return payload_from > 0 || payload_to.has_value(); }
  /// Whether the tool holds the payload just before (side −1) / just after (side +1) waypoint k.
  [[nodiscard]] bool holds_payload(std::size_t k, int side) const {
    return (side < 0 ? k > payload_from : k >= payload_from) &&
           (!payload_to || (side < 0 ? k <= *payload_to : k < *payload_to));
  }
  /// Gravitational acceleration in the base frame [m/s²] (task key gravity).
  Eigen::Vector3d gravity = robot::kStandardGravity;
  /// Per joint torque limit [N·m, or N for a prismatic joint] (task key limits.torque; Python the same); empty = the
  /// robot's max_torque (URDF effort). Checked on every result when the robot has mass properties.
  std::vector<double> torque_limits;
  /// A result whose certified torque exceeds a limit is slowed down uniformly until it is within (true, default;
  /// task key torque_policy: slow_down), or only reported (false; torque_policy: report).
  bool torque_slow_down = true;

  [[nodiscard]] std::size_t joints() const { return robot.dof(); }
  /// Per joint the torque limit in force [N·m or N]: torque_limits, else the robot's max_torque; +∞ where none.
  [[nodiscard]] std::vector<double> torque_limit() const;
  /// True when every result's torque is certified: the robot has mass properties.
  [[nodiscard]] bool checks_torque() const { return robot.has_dynamics(); }
  /// True when a waypoint stops, dwells, flies by or is reached by a LIN move.
  [[nodiscard]] bool has_program() const;
  /// The program entry of waypoint k (the default when the task has none).
  [[nodiscard]] WaypointSpec spec(std::size_t k) const { return k < program.size() ? program[k] : WaypointSpec{}; }
  /// The task key of waypoint k ("waypoints.joint[k]" or "waypoints.cartesian[k]").
  [[nodiscard]] std::string waypoint_key(std::size_t k) const;
  /// True when start_state or end_state has a non-zero velocity or acceleration (`which`: 0 start, 1 end, 2 either).
  [[nodiscard]] bool moving_ends(int which = 2) const;
  /// Throws InputError naming the task field and the value.
  void validate() const;

 private:
  void check() const;  // the checks of validate(), throwing std::invalid_argument
  void check_program(const scheme::Entry& entry) const;
  /// Between waypoints a and b: joint-space Euclidean distance [rad], or TCP distance of Cartesian ones [m].
  [[nodiscard]] double waypoint_distance(std::size_t a, std::size_t b) const;
};

/// Planning limits per joint: the robot's ranges with the given velocity, acceleration and jerk limits (one value
/// per joint; jerk +∞ = none). The one place where task limits are assembled (task files, Python, built-in task).
std::vector<trajectory::JointLimits> joint_limits(const robot::Robot& robot, const std::vector<double>& velocity,
                                                  const std::vector<double>& acceleration,
                                                  const std::vector<double>& jerk);

/// Applies asymmetric lower limits (empty = none): records [min, max] per joint in task.velocity_range /
/// acceleration_range and narrows task.limits to the symmetric box inside them. Throws InputError naming
/// limits.min_velocity / limits.min_acceleration for a wrong count or a min that is not < 0.
void set_min_limits(Task& task, const std::vector<double>& min_velocity, const std::vector<double>& min_acceleration);

/// The limits the task's scheme plans under: task.limits, with smooth_jerk for joints without a jerk limit
/// when the scheme is jerk-limited.
std::vector<trajectory::JointLimits> effective_limits(const Task& task);

/// The paper's task: Table 3 waypoints A–D (joint 5 at C = 0.35 rad), |q̇| ≤ 1.5 rad/s,
/// |q̈| ≤ 2 rad/s² for every joint, Table 2 ranges, GKSO/PSO/I-PSO with population 50 × 50
/// iterations, seed 1, synchronized mode, 1 ms control period, baseline 3, 8, 3 s.
/// Jerk-limited schemes (smooth, bspline) use |jerk| ≤ 20 rad/s³ (smooth_jerk).
Task paper_task();

/// The task on another robot with the same number of joints: ranges from `robot`, the task's velocity,
/// acceleration and jerk limits kept. Throws InputError (field "robot") when the joint counts differ.
Task with_robot(Task task, robot::Robot robot);

/// Fills task.waypoints from task.cartesian by analytic IK (numeric IK when the arm has no closed
/// form), picking per waypoint the in-range solution closest to the previous one. Returns per
/// waypoint the number of solutions found. Throws io::InputError naming an unreachable waypoint.
std::vector<std::size_t> solve_waypoints(Task& task);

}  // namespace armtraj::plan

template <>
struct armtraj::util::EnumNames<armtraj::plan::Move> {
  static constexpr std::string_view what = "a move";
  static constexpr std::array<std::pair<plan::Move, std::string_view>, 2> table{
      {{plan::Move::Ptp, "ptp"}, {plan::Move::Lin, "lin"}}};
};

template <>
struct armtraj::util::EnumNames<armtraj::plan::Mode> {
  static constexpr std::string_view what = "a mode";
  static constexpr std::array<std::pair<plan::Mode, std::string_view>, 2> table{
      {{plan::Mode::Synchronized, "synchronized"}, {plan::Mode::PerJoint, "per-joint"}}};
};
