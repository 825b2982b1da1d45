#pragma once
/// @file torque.hpp
/// The torque constraint on a built trajectory (docs/method.md §16.4): per joint the peak |τ| at samples and a
/// certified bound of |τ| over the whole continuous motion, by interval Newton–Euler over boxes of the trajectory's
/// states, bisected where a box's bound crosses a limit. Units: N·m (revolute), N (prismatic), s.
#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "armtraj/robot/dynamics.hpp"
#include "armtraj/trajectory/trajectory.hpp"

namespace armtraj::plan {

/// From time `from` [s] on, the arm moves with `dynamics` (its payload): a part picked or placed changes it.
struct TorquePhase {
  double from = 0;
  const robot::Dynamics* dynamics = nullptr;
};

/// At most this many violation spans are kept in a TorqueReport (the rest merge into the last).
inline constexpr std::size_t kMaxSpans = 4096;

struct JointTorque {
  double limit = std::numeric_limits<double>::infinity();  ///< [N·m or N]; +∞ = none
  double peak = 0;                                         ///< largest |τ| at the samples [N·m or N]
  double peak_time = 0;                                    ///< when [s]
  double bound = 0;  ///< certified: |τ| ≤ bound over the whole motion [N·m or N]
};

struct TorqueReport {
  std::vector<JointTorque> joints;
  /// Certified: every joint's bound ≤ its limit.
  bool within = true;
  /// Empty when within; else the worst joint: "joint2: |tau| 13.1 N m > limit 12 N m at t = 1.234 s" (a sample over
  /// its limit), or "... not proven within ..." (no sample over, but no box small enough to prove it).
  std::string violation;
  /// The time spans [s] of the samples and boxes over a limit or not proven within (merged where they touch, at most
  /// kMaxSpans): where a scheme re-times (topp).
  std::vector<std::array<double, 2>> spans;
  std::size_t boxes = 0;   ///< interval evaluations made
  double sample_step = 0;  ///< the spacing of the samples and of the first boxes [s]
};

/// Options of certify_torque.
struct TorqueOptions {
  double step = 2e-3;              ///< box length before bisection [s]; the samples are its ends
  int max_depth = 12;              ///< bisections of one box at most (2 ms / 4096 ≈ 0.5 µs)
  std::vector<std::string> names;  ///< joint names for the violation message (default "joint k")
  std::vector<bool> prismatic;     ///< per joint: force in N rather than torque in N·m (default: all revolute)
};

/// Certifies |τ_j(t)| ≤ limits[j] over t ∈ [0, traj.duration()] (limits: one per joint, +∞ = none);
/// phases sorted by `from`, the first from 0. Throws std::invalid_argument for a wrong count or no phase.
TorqueReport certify_torque(const std::vector<TorquePhase>& phases, const trajectory::Trajectory& traj,
                            const std::vector<double>& limits, const TorqueOptions& options = {});

/// A uniform slow-down that brings a trajectory within its torque limits: the factor and the certificate after it.
struct TorqueSlowDown {
  double factor = 1;  ///< k ≥ 1: the motion runs k times slower (1: within as it was)
  TorqueReport report;
};

/// The smallest k in [1, max_factor] (to 1e-3 relative) at which traj.scaled_in_time(k) is certified within the
/// limits (the phases' starts scaled with it), eq. 16.8; report.within is false when even max_factor is not enough
/// (a pose the motors cannot hold however slowly it is passed).
TorqueSlowDown slow_down_for_torque(const std::vector<TorquePhase>& phases, const trajectory::Trajectory& traj,
                                    const std::vector<double>& limits, const TorqueOptions& options = {},
                                    double max_factor = 20);

/// τ at each of the samples' states (Plan.torques, the CSV's torque columns) under the phases [N·m or N].
std::vector<std::vector<double>> sample_torques(const std::vector<TorquePhase>& phases,
                                                const std::vector<trajectory::Sample>& samples);

}  // namespace armtraj::plan
