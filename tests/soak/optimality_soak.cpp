// The long run of the state-to-state solver's optimality against the brute force: cases [begin, begin + count)
// of tests/trajectory/jerk_optimality_cases.hpp (the 10^4 of `make test` are cases 0 … 9,999). `make soak` runs
// 10^6 in shards, one per core. Prints the counts and the first failures; exits 1 on any failure.
#include <cstdint>
#include <cstdio>

#include "soak/shard.hpp"
#include "trajectory/jerk_optimality_cases.hpp"

int main(int argc, char** argv) {
  std::uint64_t begin = 0, count = 0;
  if (!armtraj::test::read_shard(argc, argv, begin, count)) return 2;
  std::uint64_t failures = 0, exact = 0, none = 0, refusals = 0, slots = 0, depth = 0;
  for (std::uint64_t i = begin; i < begin + count; ++i) {
    const auto r = armtraj::test::jerk_optimality_case(i);
    exact += r.exact;
    none += r.no_motion;
    refusals += static_cast<std::uint64_t>(r.refusals);
    slots += (r.cut_short & armtraj::trajectory::JerkSegment::kSlotsFull) != 0;
    depth += (r.cut_short & armtraj::trajectory::JerkSegment::kDepthLimit) != 0;
    if (!r.ok && failures++ < 5) std::fprintf(stderr, "FAIL %s\n", r.failure.c_str());
  }
  std::printf(
      "optimality soak: cases %llu..%llu: %llu failures; %llu exact comparisons, %llu without a member, %llu "
      "refused durations checked; cut short: %llu with full slots, %llu at the refinement depth\n",
      static_cast<unsigned long long>(begin), static_cast<unsigned long long>(begin + count - 1),
      static_cast<unsigned long long>(failures), static_cast<unsigned long long>(exact),
      static_cast<unsigned long long>(none), static_cast<unsigned long long>(refusals),
      static_cast<unsigned long long>(slots), static_cast<unsigned long long>(depth));
  return failures == 0 ? 0 : 1;
}
