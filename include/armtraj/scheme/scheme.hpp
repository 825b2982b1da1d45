#pragma once
/// @file scheme.hpp
/// A trajectory scheme: a family of trajectories through waypoints, parameterised by decision variables
/// (docs/method.md §3–§4, §9–§10). A scheme instance is made for one group of joints that pass every
/// waypoint together (all joints in synchronized mode, one joint in per-joint mode). It gives its decision
/// problem — search box, duration lower bounds, and the time objective Σt (+∞ when a limit is violated),
/// evaluated in batches without allocation — builds the trajectory of a decision vector, and says whether
/// a certificate of the family's optimum applies. Schemes with an algorithm of their own (no metaheuristic)
/// plan through solve().
///
/// The registry lists every scheme by name; task files (`method:`), the CLI (`--method`), the planner, the
/// experiment and the benchmarks read it. A new scheme is one source file plus one line in
/// src/scheme/registry.cpp (or add_scheme() at run time).
#include <array>
#include <deque>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "armtraj/optim/certify.hpp"
#include "armtraj/optim/optimizer.hpp"
#include "armtraj/robot/dynamics.hpp"
#include "armtraj/trajectory/trajectory.hpp"

namespace armtraj::scheme {

/// A time span [from, to] [s].
using Span = std::array<double, 2>;

/// The robot a scheme may plan with (read-only, built once per task; docs/architecture.md "the model a scheme may
/// see"): its dynamics and torque limits for a scheme that plans with them (topp), and the certificate of the task's
/// constraints beyond the joint boxes for a scheme that repairs what fails between its grid points.
struct Model {
  /// From the first waypoint on (nullptr: no mass properties; torque is not planned with).
  const robot::Dynamics* dynamics = nullptr;
  /// From waypoint `waypoint` on, the arm moves with `dynamics` (a payload picked or placed there); sorted.
  struct Change {
    std::size_t waypoint = 0;
    const robot::Dynamics* dynamics = nullptr;
  };
  std::vector<Change> changes;
  std::vector<double> torque_limits;  ///< per joint of the group [N·m or N], +∞ = none (empty: none)
  /// The time spans of `trajectory` (passing the waypoints after `durations` [s]) where a constraint of the task
  /// (torque) is violated or not proven; empty when every one is certified. Unset: the task has none.
  std::function<std::vector<Span>(const trajectory::Trajectory&, const std::vector<double>& durations)> violations;
  /// The model of segment k (from waypoint k to k + 1).
  [[nodiscard]] const robot::Dynamics* segment(std::size_t k) const {
    const robot::Dynamics* d = dynamics;
    for (const auto& c : changes)
      if (c.waypoint <= k) d = c.dynamics;
    return d;
  }
};

/// What a scheme plans: one group of joints through N ≥ 2 waypoints, at rest at both ends unless start/end say.
struct Input {
  std::vector<std::vector<double>> waypoints;   ///< waypoints[j][k]: joint j of the group at waypoint k [rad]
  std::vector<trajectory::JointLimits> limits;  ///< per joint of the group
  double min_duration = 0.05;                   ///< search-box lower end where no bound follows [s]
  double max_duration = 10.0;                   ///< search-box upper end [s]
  /// Per joint of the group (velocity, acceleration) at the first / last waypoint; empty: at rest. Only schemes
  /// that plan state to state (smooth) take them; the others reject a non-empty one.
  std::vector<std::array<double, 2>> start, end;
  /// Smooth: let joints pass a waypoint where they reverse at speed and overshoot it (wind-up), within their ranges.
  bool allow_wind_up = false;
  /// Smooth with wind-up allowed: searches from scattered states (seeded) besides the one from the best motion without
  /// wind-up (plan::scheme_input copies the task's; 4 as plan::kDefaultWindUpStarts).
  int wind_up_starts = 4;
  /// Smooth with wind-up allowed: threads for those searches (0: one per core; 1: the calling thread alone). Only the
  /// time depends on it: each search depends on its start alone (SmoothOptions::threads).
  int threads = 0;
  /// Per waypoint (empty: none): a fly-by zone, pass within this Euclidean joint-space distance of the waypoint [rad]
  /// instead of through it (0: exactly; the ends are always passed exactly). Schemes that do not use zones pass
  /// exactly, which keeps them.
  std::vector<double> zones;
  /// The robot's dynamics and the certificate of further constraints (empty for schemes planned without them).
  Model model;
  [[nodiscard]] double zone(std::size_t k) const { return k < zones.size() ? zones[k] : 0.0; }
  [[nodiscard]] std::size_t joints() const { return limits.size(); }
  [[nodiscard]] std::size_t points() const { return waypoints.empty() ? 0 : waypoints.front().size(); }
};

/// Settings of a scheme that plans by its own algorithm.
struct SolveContext {
  optim::Settings settings;         ///< seed and budget of any inner metaheuristic
  double certify_tolerance = 1e-6;  ///< [s], for certificates the scheme runs internally
};

/// What solve() returns.
struct Solved {
  trajectory::Trajectory trajectory;
  std::vector<double> durations;  ///< segment durations, shared by every joint of the group [s]
  std::size_t evaluations = 0;    ///< objective evaluations spent
  /// A figure the scheme measures itself against (smooth: the `stop` baseline's cycle) [s]; NaN if none.
  double reference = std::numeric_limits<double>::quiet_NaN();
};

class Scheme {
 public:
  virtual ~Scheme() = default;
  /// The decision problem the task's optimizers search; nullptr (the default) for a scheme that plans by solve().
  [[nodiscard]] virtual const optim::Problem* problem() const { return nullptr; }
  /// Segment durations [s] that decision vector x (problem()->dimension() entries) gives every joint.
  /// Schemes searched by optimizers override it (with build()); the default throws std::logic_error.
  [[nodiscard]] virtual std::vector<double> durations(const double* x) const;
  /// The trajectory of every joint of the group for decision vector x (default: std::logic_error).
  [[nodiscard]] virtual trajectory::Trajectory build(const double* x) const;
  /// True when certify() bounds the family's optimum.
  [[nodiscard]] virtual bool certifiable() const { return false; }
  /// The certified optimum of the family over the search box (status Unsupported when not certifiable).
  [[nodiscard]] virtual optim::Certificate certify(const optim::CertifyOptions& options) const;
  /// Plans by the scheme's own algorithm; throws std::logic_error for schemes searched by optimizers.
  [[nodiscard]] virtual Solved solve(const SolveContext& context) const;
};

/// One entry of the registry.
struct Entry {
  std::string name;                ///< `method:` / `--method` value and summary.json "method": "spline353"
  std::string label;               ///< for tables and messages: "3-5-3 / N-waypoint"
  std::string summary;             ///< one line for --help and docs
  bool own_solver = false;         ///< plans by Scheme::solve (one result, named after the scheme)
  bool synchronized_only = false;  ///< every joint shares one timing (per-joint mode does not apply)
  bool jerk_limited = false;       ///< applies the task's default jerk to joints without a jerk limit
  std::function<std::unique_ptr<Scheme>(Input)> make;
  bool moving_ends = false;  ///< plans from and to moving states (Input::start, Input::end)
  bool no_wind_up = false;   ///< never moves a joint against a run of its waypoints unless Input::allow_wind_up
  /// Plans motion programs (plan/program.hpp): the planner splits them at exact stops and LIN moves into pieces the
  /// scheme plans rest to rest (schemes searched by optimizers over the whole task cannot).
  bool programs = false;
  bool zones = false;  ///< flies by within Input::zones (shortens the cycle; others pass exactly)
};

/// The registry's storage: a deque, so adding a scheme never moves the entries (pointers from find_scheme stay valid).
using Entries = std::deque<Entry>;
/// Every scheme: the built-in ones, then those added (in the order added).
const Entries& schemes();
/// The entry named `name`, or nullptr; valid for the life of the program.
const Entry* find_scheme(std::string_view name);
/// Adds a scheme. Not thread-safe: call before planning. Throws std::invalid_argument when the name is
/// empty, taken, or not of [a-z0-9_-], or when there is no factory.
void add_scheme(Entry entry);
/// "spline353, smooth or bspline", for messages.
std::string scheme_list();

}  // namespace armtraj::scheme
