#pragma once
/// @file lin_move.hpp
/// A LIN move (docs/method.md §15.2): the tool centre point (the end-effector origin) on the straight line from the
/// start pose to the target, its orientation by slerp, from rest to rest. The path X(s), s ∈ [0, 1], is followed in
/// joint space by Newton steps from the start configuration (no branch change on the way); its derivatives
/// q′(s) = J⁻¹X′ and q″(s) = −J⁻¹J̇q′ (X″ = 0 on a line with slerp) bound the joints' motion, and
/// s(t) is the time-optimal jerk-limited rest-to-rest profile under path limits that keep every joint limit and the TCP
/// limits.
/// The joint trajectory is the quintic Hermite interpolant of (q, q̇, q̈) at knots ≤ kLinKnot apart (and at the
/// profile's switch times), re-planned slower until the exact limit check of every piece passes.
#include <string>
#include <vector>

#include "armtraj/robot/kinematics.hpp"
#include "armtraj/trajectory/trajectory.hpp"

namespace armtraj::plan {

/// Limits of the tool centre point on LIN moves (task key tcp_limits; Python the same).
struct TcpLimits {
  double velocity = 0.25;           ///< [m/s]
  double acceleration = 1.2;        ///< [m/s²]
  double jerk = 12;                 ///< [m/s³]
  double angular_velocity = 1.5;    ///< of the orientation [rad/s]
  double angular_acceleration = 6;  ///< [rad/s²]
  double angular_jerk = 60;         ///< [rad/s³]
  /// Throws InputError naming tcp_limits.<field> when a value is not finite and > 0.
  void validate() const;
};

inline constexpr double kLinKnot = 0.008;  ///< longest knot interval of a LIN move's joint trajectory [s]

/// A planned LIN move.
struct LinMove {
  trajectory::Trajectory trajectory;  ///< every joint, from rest at the start to rest at the target
  double length = 0;                  ///< of the line [m]
  double angle = 0;                   ///< of the orientation change [rad]
  /// Rest to rest under the TCP limits alone (a lower bound of any LIN move along this line) [s].
  double lower_bound = 0;
  double peak_speed = 0;    ///< planned peak TCP speed (path speed × length) [m/s]
  std::size_t knots = 0;    ///< knot intervals of the joint trajectory
  std::vector<double> end;  ///< the joint configuration reached at the target (the start's branch) [rad]
};

/// Lever arms ρ_j of the tool centre point about each joint [m per rad; 1 for a prismatic joint]: the chain's offsets
/// beyond joint j and the tool (and prismatic travels), so that the TCP moves at most Σ_j ρ_j·|Δq_j| in any pose.
std::vector<double> tcp_levers(const robot::Robot& robot);

/// Plans the LIN move from configuration q0 to the pose `target` under the joint limits and TCP limits. Throws
/// InputError naming `field` when the line leaves the reach, meets a singularity, or a joint leaves its range.
LinMove plan_lin(const robot::Kinematics& kin, const std::vector<double>& q0, const robot::Frame& target,
                 const std::vector<trajectory::JointLimits>& limits, const TcpLimits& tcp, const std::string& field);

/// Where a LIN move's trajectory departs from its line, certified (§15.3).
struct LinDeviation {
  double position = 0;          ///< largest distance of the TCP from the line [m] (samples + the bound between them)
  double orientation = 0;       ///< largest angle from the slerp orientation at the nearest line point [rad]
  double peak_speed = 0;        ///< largest TCP speed [m/s] (samples + the bound between them)
  double sampled_position = 0;  ///< the samples' largest distance alone [m]
  std::size_t samples = 0;
};

/// Certifies a LIN move's trajectory (every joint's pieces sharing their ends, as plan_lin builds them) against the
/// line from the pose `from` to `to`: samples close enough that the between-sample bounds h²/8·Ā of a distance and
/// h/2·Ā of the speed (Ā: TCP acceleration bound from the joints' exact speed and acceleration peaks and lever arms,
/// eq. 15.4) stay below `resolution` [m, rad] and `speed_resolution` [m/s].
LinDeviation lin_deviation(const robot::Kinematics& kin, const trajectory::Trajectory& traj, const robot::Frame& from,
                           const robot::Frame& to, double resolution = 2.5e-7, double speed_resolution = 1e-3);

}  // namespace armtraj::plan
