#pragma once
/// @file memory.hpp
/// Memory guards: a request whose size is known before allocating is compared with what the machine can spare,
/// and refused with an InputError naming the field and the estimate instead of exhausting the machine.
#include <cstdint>
#include <string>

namespace armtraj::util {

/// Bytes this process may allocate [B]: half of the free physical memory (sysconf(_SC_AVPHYS_PAGES)), capped by
/// its RLIMIT_AS and RLIMIT_DATA limits when set.
std::uint64_t memory_budget();

/// Throws InputError "<field>: <what> needs about X GB of memory, more than the Y GB this machine can spare
/// (<remedy>)" when `bytes` (an estimate, a double so that it cannot wrap) exceeds memory_budget().
void check_memory(double bytes, const std::string& field, const std::string& what, const std::string& remedy);

}  // namespace armtraj::util
