#pragma once
// The command line of a soak program: BEGIN COUNT, the shard of cases it runs (`make soak` starts one per core).
#include <cstdint>
#include <cstdio>
#include <string>

namespace armtraj::test {

/// Reads BEGIN and COUNT from argv; false (after one line on stderr) when they are missing or not integers ≥ 0.
inline bool read_shard(int argc, char** argv, std::uint64_t& begin, std::uint64_t& count) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s BEGIN COUNT\n", argv[0]);
    return false;
  }
  try {
    begin = std::stoull(argv[1]);
    count = std::stoull(argv[2]);
  } catch (const std::exception&) {
    std::fprintf(stderr, "BEGIN and COUNT: expected non-negative integers, got '%s' '%s'\n", argv[1], argv[2]);
    return false;
  }
  return true;
}

}  // namespace armtraj::test
