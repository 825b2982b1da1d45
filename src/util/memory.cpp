#include "armtraj/util/memory.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>

#include <fmt/format.h>

#include "armtraj/error.hpp"

namespace armtraj::util {

std::uint64_t memory_budget() {
  const long pages = ::sysconf(_SC_AVPHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  std::uint64_t b = pages > 0 && page > 0 ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page) / 2
                                          : std::uint64_t{1} << 30;
  for (const int which : {RLIMIT_AS, RLIMIT_DATA}) {
    rlimit rl{};
    if (::getrlimit(which, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY) b = std::min<std::uint64_t>(b, rl.rlim_cur / 2);
  }
  return b;
}

void check_memory(double bytes, const std::string& field, const std::string& what, const std::string& remedy) {
  const double budget = static_cast<double>(memory_budget());
  if (bytes <= budget) return;  // NaN is refused too
  throw InputError(fmt::format("{}: {} needs about {:.3g} GB of memory, more than the {:.3g} GB this machine can "
                               "spare ({})",
                               field, what, bytes / 1e9, budget / 1e9, remedy),
                   field);
}

}  // namespace armtraj::util
