#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "armtraj/optim/gkso.hpp"
#include "armtraj/optim/optimizer.hpp"
#include "armtraj/optim/pso.hpp"

namespace armtraj::optim {

namespace {
std::deque<OptimizerInfo>& registry() {
  // The built-in optimizers: a new one is its own file plus one line here.
  static std::deque<OptimizerInfo> r = {
      {"gkso", "GKSO", [](const Settings& s) { return std::make_unique<Gkso>(s); }, 2.5},
      {"pso", "PSO", [](const Settings& s) { return std::make_unique<Pso>(s); }, 1.0},
      {"ipso", "I-PSO", [](const Settings& s) { return std::make_unique<Pso>(s, PsoOptions::improved()); }, 1.0},
  };
  return r;
}
}  // namespace

const std::deque<OptimizerInfo>& optimizers() {
  return registry();
}

void add_optimizer(OptimizerInfo info) {
  util::check_new_entry("optimizer", info.name, find_optimizer(info.name) != nullptr, static_cast<bool>(info.make));
  if (info.label.empty()) info.label = info.name;
  registry().push_back(std::move(info));
}

const OptimizerInfo* find_optimizer(std::string_view name) {
  for (const auto& o : registry())
    if (o.name == name) return &o;
  return nullptr;
}

std::unique_ptr<Optimizer> make_optimizer(const std::string& name, const Settings& s) {
  if (const auto* o = find_optimizer(name)) return o->make(s);
  throw std::invalid_argument(fmt::format("unknown optimizer '{}', expected {}", name, optimizer_list()));
}

std::vector<std::string> optimizer_names() {
  std::vector<std::string> n;
  for (const auto& o : registry()) n.push_back(o.name);
  return n;
}

std::string optimizer_list() {
  return util::or_list(optimizer_names());
}

}  // namespace armtraj::optim
