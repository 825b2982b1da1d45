// The worker pool (util/parallel): the calling thread is one of the workers, every worker runs, and an exception of
// the calling thread's worker is rethrown only after the other threads have ended.
#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "armtraj/util/parallel.hpp"

using namespace armtraj;

TEST(RunWorkers, TheCallingThreadIsOneOfTheWorkers) {
  for (const unsigned jobs : {1u, 2u, 3u, 5u}) {
    std::mutex mu;
    std::set<std::thread::id> ids;
    std::atomic<unsigned> arrived{0};
    util::run_workers(jobs, [&] {
      {
        const std::lock_guard<std::mutex> lock(mu);
        ids.insert(std::this_thread::get_id());
      }
      // every worker waits for the others: with fewer threads than workers this would never end
      ++arrived;
      while (arrived.load() < jobs) std::this_thread::yield();
    });
    EXPECT_EQ(ids.size(), jobs) << jobs << " workers";
    EXPECT_EQ(ids.count(std::this_thread::get_id()), 1U) << jobs << " workers";
  }
}

TEST(RunWorkers, TheCallingThreadsExceptionComesAfterTheOthersHaveEnded) {
  const auto caller = std::this_thread::get_id();
  std::atomic<int> ended{0};
  EXPECT_THROW(util::run_workers(3,
                                 [&] {
                                   if (std::this_thread::get_id() == caller) throw std::runtime_error("caller");
                                   std::this_thread::sleep_for(std::chrono::milliseconds(20));
                                   ++ended;
                                 }),
               std::runtime_error);
  EXPECT_EQ(ended.load(), 2);
}

TEST(ParallelFor, EveryItemOnceWithAnyNumberOfJobs) {
  for (const unsigned jobs : {1u, 2u, 4u}) {
    std::vector<std::atomic<int>> seen(200);
    util::parallel_for(seen.size(), jobs, [&](std::size_t i) { ++seen[i]; });
    for (std::size_t i = 0; i < seen.size(); ++i)
      ASSERT_EQ(seen[i].load(), 1) << "item " << i << ", " << jobs << " jobs";
  }
}
