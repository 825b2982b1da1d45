#pragma once
/// @file trajectory.hpp
/// A multi-joint piecewise-polynomial trajectory: evaluation at any time, sampling at a control
/// period, and holding the final position after a joint arrives (the paper's per-joint mode).
#include <utility>
#include <vector>

#include "armtraj/trajectory/polynomial.hpp"

namespace armtraj::trajectory {

/// The consecutive segments of one joint. After the last one the joint holds its final position.
struct JointTrack {
  std::vector<Segment> segments;
  [[nodiscard]] double duration() const;
  /// Position, velocity, acceleration at time t [s] (t < 0 → start state, t ≥ duration → hold).
  void at(double t, double& q, double& qd, double& qdd) const;
  /// The `order`-th time derivative (0 position … 3 jerk) at time t [s], as at(): the start state before 0, the
  /// held final position after the end (its derivatives 0). At a segment boundary the earlier segment's value.
  [[nodiscard]] double derivative(double t, int order) const;
};

struct Sample {
  double t = 0;                    ///< [s]
  std::vector<double> q, qd, qdd;  ///< per joint [rad], [rad/s], [rad/s²]
};

class Trajectory {
 public:
  Trajectory() = default;
  explicit Trajectory(std::vector<JointTrack> joints);

  [[nodiscard]] std::size_t joints() const { return joints_.size(); }
  [[nodiscard]] const JointTrack& joint(std::size_t j) const { return joints_[j]; }
  /// The time the last joint arrives [s].
  [[nodiscard]] double duration() const { return duration_; }
  [[nodiscard]] Sample at(double t) const;
  /// Joint j's `order`-th derivative (0 … 3) at t [s] (JointTrack::derivative).
  [[nodiscard]] double derivative(std::size_t j, double t, int order) const;
  /// Samples at t = 0, Δ, 2Δ, … and exactly at duration() (appended when not on the grid).
  /// Throws std::invalid_argument for a non-positive or NaN period.
  [[nodiscard]] std::vector<Sample> sample(double period) const;
  /// The ends of every polynomial piece of every joint, 0 and duration() included, sorted, without repeats
  /// (closer than 1e-12 s): a cubic Hermite interpolation through the states there is exact for cubic pieces.
  [[nodiscard]] std::vector<double> knots() const;
  /// The same motion k times slower (k > 0): q_k(t) = q(t/k), each coefficient c_i divided by k^i and each duration
  /// multiplied by k, so velocities shrink by k, accelerations by k², jerks by k³.
  [[nodiscard]] Trajectory scaled_in_time(double k) const;

  /// Joint j's segment at t and the time into it [s], by binary search over its segment ends (as JointTrack::at; at
  /// a boundary the earlier segment); nullptr after the last segment, where the joint holds its final position.
  [[nodiscard]] std::pair<const Segment*, double> locate(std::size_t j, double t) const;

 private:
  std::vector<JointTrack> joints_;
  std::vector<std::vector<double>> ends_;  ///< per joint, the cumulative end of each segment [s]
  double duration_ = 0;
};

/// Per joint, the exact peaks over all segments (Extrema merged).
std::vector<Extrema> exact_peaks(const Trajectory& traj);

/// Wind-up of one joint [rad or m]: its largest motion against the direction of a monotone run of its waypoints —
/// over the time from a run's first to its last waypoint, max over t1 < t2 of s·(q(t1) − q(t2)), s the run's
/// direction (runs split where the waypoints reverse; repeated values do not split them). `waypoints[k]` is the
/// joint's k-th waypoint, `segment_times[k]` the time from waypoint k to k+1 [s]. Exact: q is monotone between the
/// segments' ends and critical times, where it is evaluated. 0 for a joint that never moves backwards.
double wind_up(const JointTrack& track, const std::vector<double>& waypoints, const std::vector<double>& segment_times);

}  // namespace armtraj::trajectory
