// The long run of the torque study (tests/plan/torque_study.hpp): tasks [begin, begin + count), every registered
// method. `make soak` runs 1,000 tasks in shards, one per core. Prints per method the results within their limits,
// those slowed down for torque, those flagged and the tasks refused, and the first failures; exits 1 on any failure.
#include <cstdint>
#include <cstdio>
#include <string>

#include "plan/torque_study.hpp"
#include "soak/shard.hpp"

int main(int argc, char** argv) try {
  std::uint64_t begin = 0, count = 0;
  if (!armtraj::test::read_shard(argc, argv, begin, count)) return 2;
  const auto study = armtraj::test::torque_study(static_cast<std::size_t>(begin), static_cast<std::size_t>(count));
  for (const auto& [name, m] : study.methods)
    std::printf(
        "torque soak: tasks %zu..%zu %-10s within %zu (slowed %zu), flagged %zu, refused %zu, mean cycle %.4f s\n",
        static_cast<std::size_t>(begin), static_cast<std::size_t>(begin + count - 1), name.c_str(), m.within, m.slowed,
        m.flagged, m.refused, m.within ? m.cycle / static_cast<double>(m.within) : 0.0);
  std::printf("torque soak: %zu dense samples, %zu failures\n", study.samples, study.failures.size());
  for (std::size_t k = 0; k < study.failures.size() && k < 5; ++k)
    std::fprintf(stderr, "FAIL %s\n", study.failures[k].c_str());
  return study.failures.empty() ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "torque soak: %s\n", e.what());
  return 1;
}
