#include "armtraj/util/parallel.hpp"

#include <algorithm>
#include <system_error>
#include <thread>
#include <vector>

namespace armtraj::util {

void run_workers(unsigned jobs, const std::function<void()>& worker) {
  std::vector<std::thread> pool;
  for (unsigned k = 0; k < std::max(1u, jobs); ++k) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {
      break;  // the system has no more threads for us: run with those we have
    }
  }
  if (pool.empty()) worker();
  for (auto& th : pool) th.join();
}

}  // namespace armtraj::util
