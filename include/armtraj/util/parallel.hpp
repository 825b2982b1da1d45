#pragma once
/// @file parallel.hpp
/// The one worker pool: `jobs` threads taking items from a shared counter.
#include <cstddef>
#include <functional>

namespace armtraj::util {

/// Runs `worker` on `jobs` threads (at least one): the calling thread and jobs − 1 started ones, joined before it
/// returns (an exception from the calling thread's worker is rethrown after the joins). When the system refuses a
/// thread, the threads already started and the calling thread do the work, so callers whose workers take items from
/// a shared counter get the same results with any count.
void run_workers(unsigned jobs, const std::function<void()>& worker);

/// The threads the machine runs at once (std::thread::hardware_concurrency(), at least 1).
[[nodiscard]] unsigned cores();

/// Calls body(i) for i = 0..count−1 on up to `jobs` threads; after each item, done(d) with the number of
/// items finished so far (serialised; may be empty). The first exception stops the remaining items and is
/// rethrown here. Results written by body to slot i do not depend on `jobs`.
void parallel_for(std::size_t count, unsigned jobs, const std::function<void(std::size_t)>& body,
                  const std::function<void(std::size_t)>& done = {});

}  // namespace armtraj::util
