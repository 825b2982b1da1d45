#include "armtraj/scheme/scheme.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace armtraj::scheme {

Entries& builtin_schemes();  // src/scheme/registry.cpp

optim::Certificate Scheme::certify(const optim::CertifyOptions&) const {
  return {};
}

std::vector<double> Scheme::durations(const double*) const {
  throw std::logic_error("this scheme plans by solve(); it has no decision vector");
}

trajectory::Trajectory Scheme::build(const double*) const {
  throw std::logic_error("this scheme plans by solve(); it has no decision vector");
}

Solved Scheme::solve(const SolveContext&) const {
  throw std::logic_error("this scheme is searched by the task's optimizers; it has no solver of its own");
}

const Entries& schemes() {
  return builtin_schemes();
}

const Entry* find_scheme(std::string_view name) {
  for (const auto& e : builtin_schemes())
    if (e.name == name) return &e;
  return nullptr;
}

void add_scheme(Entry entry) {
  util::check_new_entry("scheme", entry.name, find_scheme(entry.name) != nullptr, static_cast<bool>(entry.make));
  if (entry.label.empty()) entry.label = entry.name;
  builtin_schemes().push_back(std::move(entry));
}

std::string scheme_list() {
  std::vector<std::string> names;
  for (const auto& e : schemes()) names.push_back(e.name);
  return util::or_list(names);
}

}  // namespace armtraj::scheme
