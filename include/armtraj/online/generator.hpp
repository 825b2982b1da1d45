#pragma once
/// @file generator.hpp
/// The online trajectory generator (docs/method.md §19): re-plans from the moving arm's current state inside one
/// control cycle and hands out the next setpoint every cycle.
///
/// Construct it once for a robot's joint limits and its control period; `set_target` (the remaining waypoints and
/// the end state) at any time; `update` every cycle. On the first update after a new target (or after
/// `request_replan`) it plans from the state it is given:
///  1. per joint, the brake of online/brake.hpp brings a state outside the limits (|q̇| > V, |q̈| > A, or bound to
///     leave the velocity band) back into them, time-optimally at the jerk limit;
///  2. a joint that cannot reach its first waypoint without moving against its direction (it moves away from it,
///     or too fast to stop before it) stops first, time-optimally — the fallback that never winds up (a moving end
///     state, e.g. a belt's velocity, may instead be reached with one reversal; `wind_up` allows it everywhere);
///  3. the waypoints are joined by the smooth scheme's synchronized, monotone, jerk-limited state-to-state
///     families (trajectory/jerk_profile.hpp): every segment k lasts the smallest duration every joint admits
///     (segment 0 counted from the plan's start, brake and stop included), and the waypoint velocities and
///     accelerations are found by a short deterministic pattern search from the stop baseline, an analytic first
///     guess and (warm start, the same target or its tail) the last plan's states, with a fixed budget of trial
///     moves (so its time is bounded, never the clock's).
/// Between re-plans the state given to `update` is not read: the generator follows its plan, as Ruckig does when
/// the output is passed back as the input. `update` allocates nothing, takes no lock and throws nothing; its answer
/// is always a setpoint within the limits after the brake, with jerk ≤ J, continuous across re-plans.
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "armtraj/trajectory/jerk_profile.hpp"
#include "armtraj/trajectory/trajectory.hpp"

namespace armtraj::online {

/// The magnitudes the generator plans with (beyond them the closed forms' products overflow): limits from
/// kMinLimit up to 1e6 (velocity), 1e9 (acceleration), 1e12 or ∞ (jerk); positions within ±kMaxPosition
/// [rad or m]; a current state within ±kMaxPosition, ±1e6 /s and ±1e9 /s².
inline constexpr double kMinLimit = 1e-6, kMaxPosition = 1e6;

/// The result of one `update` (as Ruckig's): the plan goes on, has reached its end, or the call was invalid.
enum class Status {
  Working,   ///< the setpoint is on the way
  Finished,  ///< the plan has ended: the setpoint continues the end state at zero jerk (at rest: holds still;
             ///< at a belt's velocity: moves with it) until the next target
  Error      ///< the given state had the wrong size, a non-finite or out-of-range number (see kMaxPosition), or no
             ///< target is set; the output is unchanged
};
std::string_view name(Status s);

struct GeneratorOptions {
  double period = 1e-3;           ///< control period [s]: `update` advances the plan by this much
  std::size_t max_waypoints = 8;  ///< capacity of `set_target` (storage is reserved for it at construction)
  /// Trial moves of the waypoint-state search per re-plan that build families (0: first guess); a move that cannot
  /// gain (the other joints' minimal durations leave no room) is rejected unbuilt and not counted.
  std::size_t max_evaluations = 20;
  /// Allow joints to move against their segment's direction (overshoot and come back, as Ruckig's profiles do):
  /// no stop first, no monotone passes. Off by default: the motion stays between the start and its waypoints,
  /// except into a moving end state (a velocity to match), where one reversal may be needed.
  bool wind_up = false;
  /// Also start the search from the previous plan's waypoint states where the remaining interior waypoints are the
  /// previous target's (or its tail: the arm has passed some), kept when faster than the first guess: repeated
  /// re-plans towards one target go on improving it instead of restarting within the budget.
  bool warm_start = true;
  /// Throws InputError naming the option.
  void validate() const;
};

/// Position [rad or m], velocity [/s] and acceleration [/s²] of every joint.
struct JointState {
  std::vector<double> q, v, a;
};

/// What the last re-plan did.
struct ReplanReport {
  double duration = 0;             ///< [s] of the plan from its start (brake and stop included)
  double brake = 0;                ///< [s] the longest brake (0: the start was within the limits)
  std::size_t braked = 0;          ///< joints whose start was outside the limits
  std::size_t stopped = 0;         ///< joints that stop before heading to the first waypoint
  std::size_t evaluations = 0;     ///< trial moves of the waypoint-state search
  bool end_state_relaxed = false;  ///< the end state could not be reached without wind-up: the plan ends at rest
  bool rebuilt = false;            ///< the searched waypoint states could not be built: the plan stops at each waypoint
  std::size_t cut_short = 0;       ///< families of the plan whose evaluation was cut short (JerkSegment::cut_short)
  bool warm_started = false;       ///< the search started from the previous plan's waypoint states
};

class Generator {
 public:
  /// One limit set per joint (velocity, acceleration, jerk; the range is not used: the motion stays between the
  /// start and its waypoints). Throws InputError naming the joint or option.
  explicit Generator(std::vector<trajectory::JointLimits> limits, GeneratorOptions options = {});

  [[nodiscard]] std::size_t joints() const { return limits_.size(); }
  [[nodiscard]] const GeneratorOptions& options() const { return options_; }
  /// A state of the right size (zeros), e.g. for `update`'s output: no allocation in the loop.
  [[nodiscard]] JointState make_state() const;

  /// The remaining waypoints (row-major: `waypoints.size() / joints()` rows of joints() positions, 1 to
  /// max_waypoints rows) and the velocity and acceleration at the last (empty: at rest). Takes effect at the next
  /// update. No allocation. Throws InputError naming the waypoint, joint and value.
  void set_target(std::span<const double> waypoints, std::span<const double> end_velocity = {},
                  std::span<const double> end_acceleration = {});
  /// Re-plan at the next update from the state it is given (the target unchanged).
  void request_replan() { pending_ = has_target_; }

  /// One control cycle: re-plans from (q, v, a) when a new target or a re-plan is pending, then advances the plan
  /// by one period and writes its state into `out` (sized by make_state()).
  Status update(std::span<const double> q, std::span<const double> v, std::span<const double> a,
                JointState& out) noexcept;
  Status update(const JointState& current, JointState& out) noexcept {
    return update(current.q, current.v, current.a, out);
  }

  /// The plan's state `t` seconds after its start (after its end: the end state continued at zero jerk); `out`
  /// sized by make_state().
  void at(double t, JointState& out) const;
  /// [s] since the current plan's start, and its duration.
  [[nodiscard]] double time() const { return t_; }
  [[nodiscard]] double duration() const { return duration_; }
  [[nodiscard]] const ReplanReport& report() const { return report_; }
  /// The current plan as a trajectory (allocates: for inspection and writers, not for the control loop).
  [[nodiscard]] trajectory::Trajectory trajectory() const;

 private:
  /// One constant-jerk piece of the plan: start time [s], start state, jerk.
  struct Piece {
    double t0 = 0, p = 0, v = 0, a = 0, jerk = 0;
  };
  enum class Pass : unsigned char { Through, Turn, Rest };

  void replan(std::span<const double> q, std::span<const double> v, std::span<const double> a);
  void prefix(std::size_t j, const trajectory::KinState& s);
  void passes();
  [[nodiscard]] trajectory::KinState state(std::size_t j, std::size_t k) const;
  [[nodiscard]] bool free_segment(std::size_t j, std::size_t k) const;
  [[nodiscard]] bool solve(std::size_t j, std::size_t k, std::optional<trajectory::JerkSegment>& out) const;
  [[nodiscard]] double sync(std::size_t k, std::size_t joint, const trajectory::JerkSegment* replaced,
                            double from = 0) const;
  [[nodiscard]] bool profile(std::size_t j, std::size_t k);
  [[nodiscard]] double evaluate_all(bool reuse_first = false);
  [[nodiscard]] double first_guess(double baseline);
  [[nodiscard]] double warm_guess(double current);
  [[nodiscard]] double keep_if_faster(double current);
  void remember();
  void search(bool resume);
  [[nodiscard]] bool can_gain(std::size_t j, std::size_t k) const;
  int try_move(std::size_t j, std::size_t k, double dv, double da);
  [[nodiscard]] bool build();
  void append(std::size_t j, const trajectory::Profile& p, double t);
  [[nodiscard]] std::size_t at_index(std::size_t j, std::size_t k) const { return j * (cap_ + 1) + k; }
  /// Joint j's family of segment k (solved), and the time [s] before it starts (segment 0: the pre-trajectory's).
  [[nodiscard]] const trajectory::JerkSegment& family(std::size_t j, std::size_t k) const {
    return *segments_[j * cap_ + k];
  }
  [[nodiscard]] double offset(std::size_t j, std::size_t k) const { return k == 0 ? offset_[j] : 0.0; }

  std::vector<trajectory::JointLimits> limits_;
  GeneratorOptions options_;
  std::size_t cap_ = 0;  // max_waypoints
  // target
  std::vector<double> waypoints_, end_v_, end_a_;
  std::size_t n_ = 0;  // rows of the target
  bool has_target_ = false, pending_ = false, relaxed_ = false;
  // per joint: the pre-trajectory (brake, stop), its duration and end state
  std::vector<trajectory::Profile> brake_, stop_;
  std::vector<double> offset_;
  std::vector<trajectory::KinState> start_;
  // per joint and point 0..n (0: the pre-trajectory's end): pass kind, direction, search coordinates
  std::vector<Pass> pass_;
  std::vector<double> dir_, xv_, xa_, saved_xv_, saved_xa_;
  // the last plan's target rows, passes and search coordinates (warm start)
  std::vector<double> warm_w_, warm_dir_, warm_xv_, warm_xa_;
  std::vector<Pass> warm_pass_;
  std::size_t warm_n_ = 0;
  int search_level_ = 0;  // where the last search ran out of budget: step level, sweep position
  std::size_t search_at_ = 0;
  // per joint and segment 0..n−1: the family; per segment: the synchronized duration [s]
  std::vector<std::optional<trajectory::JerkSegment>> segments_, spare_, trial_;
  std::vector<double> T_, spare_T_;
  std::vector<trajectory::Profile> profiles_;  // per joint and segment: the built profile
  std::size_t evaluations_ = 0;
  // the plan
  std::vector<Piece> pieces_;
  std::vector<std::size_t> count_;
  std::vector<trajectory::KinState> final_;
  double t_ = 0, duration_ = 0;
  ReplanReport report_;
};

}  // namespace armtraj::online
