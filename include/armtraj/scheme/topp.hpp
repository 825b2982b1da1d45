#pragma once
/// @file topp.hpp
/// The topp scheme (docs/method.md §17): the time-optimal timing of one geometric path through the waypoints under
/// joint velocity, acceleration and torque limits, by reachability analysis (TOPP-RA: Pham & Pham 2018), certified on
/// the continuous result.
///
/// The path is, per joint, the natural C2 cubic spline through the waypoints over a parameter s whose knot spacing is
/// h_k = max_j |Δq_jk| / v_j (the shortest time segment k could take at the velocity limits, so s is time-like).
/// On a grid s_0 < … < s_N (every waypoint on a grid point) with x = ṡ² and u = s̈ constant on each stage, every
/// limit at a grid point is linear in (u, x) (eq. 17.1–17.3); a backward pass computes the controllable sets K_i of
/// x by a two-variable LP per stage, a forward pass takes the largest u that keeps x_{i+1} in K_{i+1} (eq. 17.4).
/// Each stage becomes, per joint, the quintic matching position, velocity and acceleration at its ends. TOPP-RA
/// stops there (its limits hold at the grid points only); here the result is then checked exactly against the joint
/// boxes and by Input::model.violations (the torque certificate), the stages where a limit fails between grid points
/// are tightened and re-solved, and what still fails is slowed down uniformly (eq. 16.8): never a violation.
/// No jerk limit (the acceleration jumps at grid points): a task with one is refused (use smooth).
#include <array>
#include <cstddef>
#include <vector>

#include "armtraj/scheme/scheme.hpp"

namespace armtraj::scheme {

struct ToppOptions {
  std::size_t stages = 1000;  ///< grid stages over the whole path (at least kMinStagesPerSegment per segment)
  int rounds = 16;            ///< re-solves with the failing stages tightened
  double tighten = 0.97;      ///< factor on a stage's limits per round where the torque certificate fails
  double margin = 1e-4;       ///< the limits are planned with at the grid points, 1 − margin of themselves
  /// The torque limits further: 1 − torque_margin of themselves, so that the interval certificate proves them with
  /// short boxes (at 1e-4 it bisects ~9 times along every torque-limited arc; the cycle grows ~0.05 %).
  double torque_margin = 1e-3;
};

/// Each waypoint segment gets at least this many grid stages.
inline constexpr std::size_t kMinStagesPerSegment = 4;

/// A solution on the grid: the path parameter s_i at each grid point, x_i = ṡ² there and u_i = s̈ on stage i
/// (s in the path's units: seconds at the velocity limits).
struct ToppProfile {
  std::vector<double> s, x, u;
  std::vector<std::size_t> waypoint_points;  ///< the grid point of each waypoint
  double duration = 0;                       ///< Σ over stages of 2Δs / (√x_i + √x_{i+1}) [s]
};

class Topp final : public Scheme {
 public:
  /// Throws InputError when two consecutive waypoints coincide, a joint has a jerk limit, the path leaves a joint's
  /// range, or a boundary state is given; std::invalid_argument on bad limits.
  explicit Topp(Input input, ToppOptions options = {});
  /// Plans; throws InputError when no timing of the path satisfies the limits (a pose the motors cannot hold).
  [[nodiscard]] Solved solve(const SolveContext& context) const override;
  /// The time-optimal grid profile with the limits of stage i (at both its grid points) scaled by scale[i] (empty:
  /// all 1).
  [[nodiscard]] ToppProfile profile(const std::vector<double>& scale = {}) const;
  /// The path at s ∈ [0, path_end()]: q, dq/ds, d²q/ds² per joint of the group (arrays of joints() entries).
  void path(double s, double* q, double* qs, double* qss) const;
  [[nodiscard]] double path_end() const { return knots_.back(); }
  /// The grid points s_0 … s_N.
  [[nodiscard]] const std::vector<double>& grid() const { return grid_; }

 private:
  struct Row;  // α u + β x ≤ γ at one grid point
  void check_range() const;
  /// Grid point i's rows as the start (side 0) or the end (side 1) of a stage: they differ at a waypoint where the
  /// payload changes.
  [[nodiscard]] std::vector<Row> rows(std::size_t i, int side, double scale, double& x_max) const;
  [[nodiscard]] std::vector<Row> stage_rows(std::size_t i, double scale, double& x_max) const;
  [[nodiscard]] trajectory::Trajectory timed(const ToppProfile& p, std::vector<double>& durations) const;
  /// Per stage, by how much (≥ 1) its trajectory exceeds a limit between the grid points (1: within).
  [[nodiscard]] std::vector<double> excess(const ToppProfile& p, const trajectory::Trajectory& t,
                                           const std::vector<double>& durations) const;

  Input input_;
  ToppOptions options_;
  std::vector<double> knots_;                 ///< s at each waypoint
  std::vector<std::vector<double>> second_;   ///< per joint, d²q/ds² at each knot (natural spline)
  std::vector<double> grid_;                  ///< s_i
  std::vector<std::size_t> waypoint_points_;  ///< grid index of each waypoint
  std::vector<double> q_, qs_, qss_;          ///< per grid point × joint
  /// Torque coefficients a, b, c (eq. 17.2) per grid point × joint, under the model of the stage starting there
  /// ([0]) and of the stage ending there ([1]).
  std::array<std::vector<double>, 2> ta_, tb_, tc_;
};

}  // namespace armtraj::scheme
