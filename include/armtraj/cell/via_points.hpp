#pragma once
/// @file via_points.hpp
/// Going around: collision-free via points between two configurations, found by OMPL (Debian's libompl-dev) with
/// RRT-Connect in joint space and shortcut simplification. Deterministic: one seed, an iteration budget (never a
/// wall-clock one).
#include <cstdint>
#include <optional>
#include <vector>

#include "armtraj/cell/collision_model.hpp"

namespace armtraj::cell {

struct ViaOptions {
  double clearance = 0;  ///< every state keeps this distance plus `margin` [m]
  /// Extra distance the path keeps [m] (lowered to what the two ends have, so they stay valid): room for the smooth
  /// trajectory through the via points to deviate from the straight joint-space lines between them.
  double margin = 0.02;
  double resolution = 0.005;       ///< motion checking step, fraction of the joint-space extent (OMPL's)
  std::size_t iterations = 20000;  ///< planner iterations before giving up
  std::uint64_t seed = 1;
};

/// The intermediate configurations of a collision-free joint-space path from `from` to `to` (neither included; empty
/// when the straight line is already clear at OMPL's resolution). nullopt when none is found within the budget.
std::optional<std::vector<robot::JointVector>> find_via_points(const CollisionModel& model,
                                                               const robot::JointVector& from,
                                                               const robot::JointVector& to, const ViaOptions& options);

}  // namespace armtraj::cell
