#include "armtraj/util/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace armtraj::util {

void run_workers(unsigned jobs, const std::function<void()>& worker) {
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < std::max(1u, jobs); ++k) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {
      break;  // the system has no more threads for us: run with those we have
    }
  }
  std::exception_ptr error;
  try {
    worker();  // the calling thread is one of the workers
  } catch (...) {
    error = std::current_exception();
  }
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

unsigned cores() {
  return std::max(1u, std::thread::hardware_concurrency());
}

void parallel_for(std::size_t count, unsigned jobs, const std::function<void(std::size_t)>& body,
                  const std::function<void(std::size_t)>& done) {
  std::atomic<std::size_t> next{0}, finished{0};
  std::mutex mu;
  std::exception_ptr error;
  run_workers(jobs, [&] {
    try {
      for (std::size_t i = next++; i < count; i = next++) {
        body(i);
        const std::size_t d = ++finished;
        if (done) {
          std::lock_guard<std::mutex> lk(mu);
          done(d);
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> lk(mu);
      if (!error) error = std::current_exception();
      next = count;
    }
  });
  if (error) std::rethrow_exception(error);
}

}  // namespace armtraj::util
