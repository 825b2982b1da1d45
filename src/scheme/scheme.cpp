#include "armtraj/scheme/scheme.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace armtraj::scheme {

std::vector<Entry>& builtin_schemes();  // src/scheme/registry.cpp

optim::Certificate Scheme::certify(const optim::CertifyOptions&) const {
  return {};
}

Solved Scheme::solve(const SolveContext&) const {
  throw std::logic_error("this scheme is searched by the task's optimizers; it has no solver of its own");
}

const std::vector<Entry>& schemes() {
  return builtin_schemes();
}

const Entry* find_scheme(std::string_view name) {
  for (const auto& e : builtin_schemes())
    if (e.name == name) return &e;
  return nullptr;
}

void add_scheme(Entry entry) {
  const bool plain = !entry.name.empty() && std::all_of(entry.name.begin(), entry.name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
  if (!plain) throw std::invalid_argument(fmt::format("scheme name '{}': expected [a-z0-9_-]+", entry.name));
  if (find_scheme(entry.name))
    throw std::invalid_argument(fmt::format("scheme '{}' is already registered", entry.name));
  if (!entry.make) throw std::invalid_argument(fmt::format("scheme '{}': no factory", entry.name));
  if (entry.label.empty()) entry.label = entry.name;
  builtin_schemes().push_back(std::move(entry));
}

std::string scheme_list() {
  const auto& s = schemes();
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) out += (i == 0 ? "" : i + 1 == s.size() ? " or " : ", ") + s[i].name;
  return out;
}

}  // namespace armtraj::scheme
