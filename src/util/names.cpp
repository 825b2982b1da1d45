#include "armtraj/util/names.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace armtraj::util {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0u : 1u)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string or_list(const std::vector<std::string>& n) {
  std::string s;
  for (std::size_t i = 0; i < n.size(); ++i) s.append(i == 0 ? "" : i + 1 == n.size() ? " or " : ", ").append(n[i]);
  return s;
}

void check_new_entry(std::string_view kind, const std::string& name, bool taken, bool has_factory) {
  const bool plain = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
  const std::string who = std::string(kind) + " '" + name + "'";
  if (!plain) throw std::invalid_argument(who + ": expected a name of [a-z0-9_-]+");
  if (taken) throw std::invalid_argument(who + " is already registered");
  if (!has_factory) throw std::invalid_argument(who + ": no factory");
}

}  // namespace armtraj::util
