// The long run of the third-order state-to-state solver: cases [begin, begin + count) of
// tests/trajectory/jerk_profile_cases.hpp (the 10^5 of `make test` are cases 0 … 99,999). `make soak` runs
// 10^7 in shards, one per core. Prints the counts and the first failures; exits 1 on any failure.
#include <cstdint>
#include <cstdio>
#include <string>

#include "soak/shard.hpp"
#include "trajectory/jerk_profile_cases.hpp"

int main(int argc, char** argv) {
  std::uint64_t begin = 0, count = 0;
  if (!armtraj::test::read_shard(argc, argv, begin, count)) return 2;
  std::uint64_t failures = 0, no_motion = 0;
  for (std::uint64_t i = begin; i < begin + count; ++i) {
    const auto r = armtraj::test::jerk_profile_case(i);
    no_motion += r.no_motion;
    if (!r.ok && failures++ < 5) std::fprintf(stderr, "FAIL %s\n", r.failure.c_str());
  }
  std::printf("jerk_profile soak: cases %llu..%llu: %llu failures, %llu without a monotone motion (a clear status)\n",
              static_cast<unsigned long long>(begin), static_cast<unsigned long long>(begin + count - 1),
              static_cast<unsigned long long>(failures), static_cast<unsigned long long>(no_motion));
  return failures == 0 ? 0 : 1;
}
