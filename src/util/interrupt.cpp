#include "armtraj/util/interrupt.hpp"

#include <atomic>

namespace armtraj::util {

namespace {
std::atomic<bool>& flag() {
  static std::atomic<bool> f{false};
  return f;
}
}  // namespace

void request_interrupt() noexcept {
  flag().store(true);
}
void clear_interrupt() noexcept {
  flag().store(false);
}
bool interrupt_requested() noexcept {
  return flag().load(std::memory_order_relaxed);
}

}  // namespace armtraj::util
