// The long run of the online generator: episodes [begin, begin + count) of tests/online/episode_cases.hpp (the
// 10^4 of `make test` are episodes 0 … 9,999). `make soak` runs 10^6 in shards, one per core. Prints the counts and
// the first failures; exits 1 on any failure.
#include <cstdint>
#include <cstdio>

#include "online/episode_cases.hpp"
#include "soak/shard.hpp"

int main(int argc, char** argv) {
  std::uint64_t begin = 0, count = 0;
  if (!armtraj::test::read_shard(argc, argv, begin, count)) return 2;
  std::uint64_t failures = 0, replans = 0, braked = 0, stopped = 0, relaxed = 0, warm = 0;
  for (std::uint64_t i = begin; i < begin + count; ++i) {
    const auto r = armtraj::test::online_episode(i);
    replans += r.replans;
    braked += r.braked;
    stopped += r.stopped;
    relaxed += r.relaxed;
    warm += r.warm;
    if (!r.ok && failures++ < 5) std::fprintf(stderr, "FAIL %s\n", r.failure.c_str());
  }
  std::printf(
      "online soak: episodes %llu..%llu: %llu failures; %llu re-plans, %llu joints braked, %llu stopped "
      "first, %llu end states relaxed to rest, %llu warm starts\n",
      static_cast<unsigned long long>(begin), static_cast<unsigned long long>(begin + count - 1),
      static_cast<unsigned long long>(failures), static_cast<unsigned long long>(replans),
      static_cast<unsigned long long>(braked), static_cast<unsigned long long>(stopped),
      static_cast<unsigned long long>(relaxed), static_cast<unsigned long long>(warm));
  return failures == 0 ? 0 : 1;
}
