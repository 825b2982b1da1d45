#pragma once
/// @file program.hpp
/// Motion programs (docs/method.md §15): per waypoint an exact stop, a dwell or a fly-by zone, per move PTP or LIN.
/// The program is split at every stop, dwell and LIN move into pieces: chains of PTP moves, which the task's scheme
/// plans from rest to rest (flying by within their zones), and LIN moves (plan/lin_move.hpp); dwells are rests
/// between them. Every result is then certified: each zone kept (the distance at the pass instant), each LIN move on
/// its line, each stop at rest.
#include <limits>
#include <optional>
#include <vector>

#include "armtraj/plan/lin_move.hpp"
#include "armtraj/plan/task.hpp"
#include "armtraj/scheme/scheme.hpp"

namespace armtraj::plan {

inline constexpr double kLinTolerance =
    1e-6;  ///< largest certified distance from a LIN move's line [m] and angle [rad]

/// The LIN moves of a task: [k] the move into waypoint k (none for PTP moves).
using LinMoves = std::vector<std::optional<LinMove>>;

/// Plans every LIN move of the task in order, from the configuration the previous move ends in; a LIN target takes
/// the configuration the line reaches (the start's branch), written into task.waypoints. Throws InputError naming the
/// waypoint's move when a line cannot be followed.
LinMoves plan_lin_moves(Task& task, const std::vector<trajectory::JointLimits>& limits);

/// Plans the program with the task's scheme (which must plan programs, scheme::Entry::programs) and the planned LIN
/// moves. `zones`: false plans every waypoint exactly (the comparison without zones). The result's durations: per
/// segment k (waypoint k to k + 1) from the arrival at k (its dwell included) to the arrival at k + 1 [s]; its
/// reference: Σ of the pieces' references (smooth: stopping at every waypoint), LIN moves and dwells [s], NaN if none.
scheme::Solved plan_program(const Task& task, const scheme::Entry& entry,
                            const std::vector<trajectory::JointLimits>& limits, const LinMoves& lin, bool zones = true);

/// One waypoint of a program result.
struct WaypointPass {
  double time = 0;        ///< arrival or pass instant [s]
  double deviation = 0;   ///< distance from the waypoint there: rad (joints, Euclidean) or m (TCP) — an upper bound
                          ///< of the closest approach
  double zone = 0;        ///< allowed [rad or m]
  bool stop = false;      ///< an exact stop (stop or dwell)
  double dwell = 0;       ///< [s]
  double rest_speed = 0;  ///< largest |q̇| of any joint over the stop and dwell [rad/s] (stops only)
  double rest_acceleration = 0;  ///< largest |q̈| of any joint over the stop and dwell [rad/s²] (stops only)
};

/// One LIN move of a program result.
struct LinReport {
  std::size_t to = 0;      ///< the waypoint it moves into
  double start = 0;        ///< [s]
  double duration = 0;     ///< [s]
  double length = 0;       ///< [m]
  double angle = 0;        ///< orientation change [rad]
  double lower_bound = 0;  ///< rest to rest under the TCP limits alone [s]
  LinDeviation deviation;  ///< certified distance from the line, orientation error, peak TCP speed
};

struct ProgramReport {
  std::vector<WaypointPass> waypoints;
  std::vector<LinReport> lin;
  /// The cycle of the same program with every zone 0, by the same method [s] (NaN when the program has no zone).
  double exact_cycle = std::numeric_limits<double>::quiet_NaN();
  /// Every zone kept, every stop at rest (to 1e-12), every LIN move within kLinTolerance of its line and within
  /// the TCP speed limit.
  bool within = true;
  std::string violation;  ///< the first failed check, for messages ("" when within)
};

/// Certifies a program result (`durations` as plan_program's).
ProgramReport certify_program(const Task& task, const trajectory::Trajectory& traj,
                              const std::vector<double>& durations, const LinMoves& lin);

}  // namespace armtraj::plan
