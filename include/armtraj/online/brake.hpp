#pragma once
/// @file brake.hpp
/// The pre-trajectory of one joint (docs/method.md §19.1): the time-optimal jerk-limited motion from any finite
/// state into the set its planner can start from, and the time-optimal stop.
///
/// A state (v, a) is *safe* under |q̇| ≤ V, |q̈| ≤ A, |jerk| ≤ J when |a| ≤ A, |v| ≤ V and the velocity the
/// joint reaches when its acceleration ramps to 0 at the jerk limit, v_e = v + a·|a|/(2J), is within ±V too: from
/// a safe state the velocity can always be kept inside the band. A start outside (after a limit change, a fault, a
/// hand-guided arm) is braked first, as Ruckig's pre-trajectory does: an acceleration beyond ±A ramps back at the
/// jerk limit; a velocity over the band (or bound to leave it) is reduced at the jerk limit, holding at ∓A, until
/// it is back at ±V (turning the jerk early when v_e would otherwise pass the band's other side). Each step is
/// forced (no other choice enters the set sooner), so the brake is time-optimal.
#include "armtraj/trajectory/jerk_profile.hpp"

namespace armtraj::online {

/// True when `s` is safe under `limits` (relative slack 1e-12 for rounding).
[[nodiscard]] bool safe(const trajectory::KinState& s, const trajectory::JointLimits& limits);

/// The brake from `s` into the safe set (no phases when `s` is already safe); at most 7 phases. `s` must be
/// finite and the limits valid.
[[nodiscard]] trajectory::Profile brake(const trajectory::KinState& s, const trajectory::JointLimits& limits);

/// The time-optimal stop from the safe state `s`: its velocity and acceleration to 0 at the jerk limit (eq. 12.1
/// with target (0, 0)); the position where it stops is free. At most 3 phases.
[[nodiscard]] trajectory::Profile stop(const trajectory::KinState& s, const trajectory::JointLimits& limits);

}  // namespace armtraj::online
