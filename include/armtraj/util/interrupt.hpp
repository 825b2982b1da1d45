#pragma once
/// @file interrupt.hpp
/// Cooperative interruption of long computations (Ctrl-C in Python): a front end requests it from another thread,
/// and the planner's loops stop at their next interruption point (an optimizer's batch of evaluations, a sweep of
/// the smooth search) by throwing Interrupted. One flag for the process: a request stops every plan in progress.
#include <stdexcept>

namespace armtraj::util {

/// Thrown at an interruption point after request_interrupt().
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

void request_interrupt() noexcept;
void clear_interrupt() noexcept;
[[nodiscard]] bool interrupt_requested() noexcept;
/// Throws Interrupted when an interruption was requested (one relaxed atomic load otherwise).
inline void interruption_point() {
  if (interrupt_requested()) throw Interrupted();
}

}  // namespace armtraj::util
