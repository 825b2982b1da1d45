#pragma once
/// @file smooth.hpp
/// The smooth scheme (docs/method.md §12): synchronized, jerk-limited, near time-optimal motion through N ≥ 2
/// waypoints with free waypoint velocities and accelerations, every limit verified exactly, no wind-up.
///
/// Each joint moves between consecutive waypoint states by the third-order state-to-state family of
/// trajectory/jerk_profile.hpp (in monotone mode: the joint never moves against the direction of its segment, so
/// it cannot wind up and stays between its waypoints, hence inside its range). For given waypoint states, segment
/// k lasts the smallest duration every joint's family admits at or above the slowest joint's minimum (exact
/// synchronization; durations a joint cannot take are skipped). The waypoint states are found by a deterministic
/// pattern search on Σ durations: it starts at rest at every waypoint (the `stop` baseline, so the result is never
/// slower than stopping) and tries, per waypoint and joint, velocity and acceleration steps from half their range
/// down to 2^-levels of it, keeping every step that shortens the two segments around the waypoint. Results depend
/// on the input and the evaluation budget only, never on the clock. With no jerk limit the accelerations are free
/// to jump and only the velocities are searched (the acceleration-limited problem).
///
/// With wind-up allowed the cycle Σ_k max_j t_jk is a sum of maxima: from the best motion without wind-up and from
/// `starts` scattered states (independent of each other: on SmoothOptions::threads threads), a coarse pattern search is
/// followed by a descent by linear programs over every joint's states at once (optim/minimax: where two joints hold a
/// segment neither can shorten it alone), and the best is polished by the pattern search's fine steps. Its velocity
/// coordinate is relative to the room V − a²/(2J) the acceleration leaves, so every point of the search box is a
/// state a jerk-limited motion can pass.
#include <cstddef>

#include "armtraj/scheme/scheme.hpp"

namespace armtraj::scheme {

struct SmoothOptions {
  int levels = 12;              ///< step sizes 2^-1 … 2^-levels of each state's range
  int sweeps = 6;               ///< at most this many sweeps over the waypoints per step size
  int coarse_levels = 3;        ///< wind-up allowed: pattern-search step sizes before each descent
  int descent_iterations = 80;  ///< wind-up allowed: linear programs per descent (optim/minimax)
  int polish_level = 6;         ///< wind-up allowed: the best is polished by steps 2^-polish_level …
  /// Wind-up allowed: a scattered start whose descent is still longer than the descended best motion without wind-up
  /// after this many linear programs is given up (0: every start descends in full; docs/method.md §12.4).
  int start_checkpoint = 5;
  /// Wind-up allowed: threads for the searches (0: one per core; at most one per search; 1: the calling thread
  /// alone): the first descent beside the scattered starts' coarse phases, then their descents (docs/method.md §12.4).
  /// Each search depends only on its start, so the result is the same bytes with any number.
  int threads = 0;
  std::size_t max_evaluations = 400000;  ///< trial moves per search run (each re-solves ≤ 2 segments of one joint)
  /// Wind-up allowed: segment families kept for reuse by the search (0: none). A family is a pure function of its
  /// joint, segment, two states and mode (docs/method.md §12.4), so reuse changes no result, only the time: the
  /// search tries most states again within a few hundred families (sweeps repeat the moves of joints whose
  /// neighbours did not move). Without wind-up none are kept (they repeat too rarely to pay for the slots). A slot
  /// holds 15 KB: a plan run once per process (the CLI) pays for first touching them, a loop of plans does not
  /// (docs/method.md §12.4).
  std::size_t segment_cache = 512;
};

class Smooth final : public Scheme {
 public:
  /// Throws std::invalid_argument on bad waypoints, limits or boundary states.
  explicit Smooth(Input input, SmoothOptions options = {});
  /// Plans. Throws InputError when a boundary state cannot be joined to its neighbouring waypoint.
  [[nodiscard]] Solved solve(const SolveContext& context) const override;

 private:
  Input input_;
  SmoothOptions options_;
};

}  // namespace armtraj::scheme
