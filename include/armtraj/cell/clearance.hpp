#pragma once
/// @file clearance.hpp
/// The clearance certificate of a trajectory: a proof that every checked pair stays at least `clearance` apart over
/// the whole continuous motion, by conservative advancement (docs/method.md §14) — never "free" unless proven.
#include <array>
#include <cstddef>
#include <limits>
#include <string>

#include "armtraj/cell/collision_model.hpp"
#include "armtraj/trajectory/trajectory.hpp"

namespace armtraj::cell {

enum class ClearanceStatus {
  Free,       ///< proven: every pair ≥ clearance over [0, duration]
  TooClose,   ///< a pair is closer than the clearance (but apart) at `time`
  Colliding,  ///< a pair touches or overlaps at `time`
  Unproven,   ///< no violation found, but the advancement stalled (a pair grazes the clearance)
};

struct ClearanceOptions {
  double clearance = 0;  ///< required distance between every checked pair [m]
  /// Each step proves d ≥ clearance + keep·(d(t) − clearance) over its interval: 0 proves the clearance alone, in
  /// the fewest steps; larger values prove more (the certified bound) in more steps.
  double keep = 0.25;
  /// Below this advancement step [s] the certificate gives up on the pair (status Unproven).
  double min_step = 1e-9;
  std::size_t max_queries = 20'000'000;  ///< distance queries in all, then Unproven
  /// The span the part is held [s] (Cell::part: from passing its pick waypoint to passing its place waypoint); pairs
  /// with the part are checked over it alone.
  std::array<double, 2> held = {0, 0};
  /// Pairs whose bounding spheres are this much farther apart than the clearance advance on that bound alone [m].
  double far = 0.05;
};

struct ClearanceReport {
  ClearanceStatus status = ClearanceStatus::Free;
  double clearance = 0;  ///< what was required [m]
  /// Free: distance ≥ certified over the whole motion for every checked pair (≥ clearance) [m]; else NaN.
  double certified = std::numeric_limits<double>::quiet_NaN();
  /// The smallest distance evaluated (the motion's true minimum is at most this) [m], between `a` and `b` at `time`
  /// [s]; for a violation, the violating distance and its instant. +∞ when no pair is checked.
  double min_distance = std::numeric_limits<double>::infinity();
  std::string a, b;
  double time = 0;
  std::size_t pairs = 0;          ///< pairs checked
  std::size_t queries = 0;        ///< FCL distance queries
  std::size_t bound_queries = 0;  ///< bounding-sphere queries
  [[nodiscard]] bool free() const { return status == ClearanceStatus::Free; }
};

/// Certifies `traj` (joint positions of the model's robot, at rest before 0 and after its duration) against `model`.
ClearanceReport certify_clearance(const CollisionModel& model, const trajectory::Trajectory& traj,
                                  const ClearanceOptions& options = {});

}  // namespace armtraj::cell

template <>
struct armtraj::util::EnumNames<armtraj::cell::ClearanceStatus> {
  static constexpr std::string_view what = "a clearance status";
  static constexpr std::array<std::pair<cell::ClearanceStatus, std::string_view>, 4> table{
      {{cell::ClearanceStatus::Free, "free"},
       {cell::ClearanceStatus::TooClose, "too_close"},
       {cell::ClearanceStatus::Colliding, "colliding"},
       {cell::ClearanceStatus::Unproven, "unproven"}}};
};
