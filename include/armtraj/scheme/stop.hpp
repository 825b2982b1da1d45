#pragma once
/// @file stop.hpp
/// The `stop` scheme (docs/method.md §11): every joint stops at every waypoint. Each segment is the time-optimal
/// third-order rest-to-rest motion (trajectory/scurve.hpp) of its slowest joint; the other joints take the same
/// duration by time scaling. It is the baseline that shows what passing waypoints at speed buys, and needs no
/// search: the result is the optimum of its family.
#include "armtraj/scheme/scheme.hpp"

namespace armtraj::scheme {

class Stop final : public Scheme {
 public:
  /// Throws std::invalid_argument on bad waypoints or limits.
  explicit Stop(Input input);
  /// Segment k lasts max_j rest_to_rest_time(|Δ_jk|) (at least 1e-9 s when no joint moves).
  [[nodiscard]] Solved solve(const SolveContext& context) const override;

 private:
  Input input_;
};

}  // namespace armtraj::scheme
