#pragma once
/// @file parallel.hpp
/// The one worker pool: `jobs` threads running the same work-stealing loop.
#include <functional>

namespace armtraj::util {

/// Runs `worker` on `jobs` threads (at least one) and joins them. When the system refuses a thread, the
/// threads already started — or the calling thread, if none started — do the work, so callers whose
/// workers take items from a shared counter get the same results with any count.
void run_workers(unsigned jobs, const std::function<void()>& worker);

}  // namespace armtraj::util
