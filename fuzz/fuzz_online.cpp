// libFuzzer harness of the online generator: the input's bytes are read as doubles (any bit pattern: NaN, ±∞,
// subnormals, huge values) for the limits, the start state, the targets and the cycles at which they change.
// Bad limits and targets must be refused with InputError; with valid ones every update answers working or
// finished with finite setpoints (error only for a non-finite state), never a crash, a hang or another exception.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

#include "armtraj/error.hpp"
#include "armtraj/online/generator.hpp"

namespace {
struct Reader {
  const std::uint8_t* data;
  std::size_t size, at = 0;
  double next() {
    double d = 0;
    if (at + sizeof d <= size) std::memcpy(&d, data + at, sizeof d);
    at += sizeof d;
    return d;
  }
  std::uint8_t byte() { return at < size ? data[at++] : 0; }
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace armtraj;
  Reader in{data, size};
  const std::size_t nj = 1 + in.byte() % 6;
  std::vector<trajectory::JointLimits> limits(nj);
  for (auto& l : limits) {
    l.max_velocity = in.next();
    l.max_acceleration = in.next();
    l.max_jerk = in.next();
  }
  online::GeneratorOptions opt;
  opt.max_waypoints = 4;
  opt.wind_up = in.byte() & 1;
  std::optional<online::Generator> gen;
  try {
    gen.emplace(limits, opt);
  } catch (const InputError&) {
    return 0;
  }
  auto state = gen->make_state(), out = gen->make_state();
  for (std::size_t j = 0; j < nj; ++j) {
    state.q[j] = in.next();
    state.v[j] = in.next();
    state.a[j] = in.next();
  }
  // a state update must answer (online::kMaxPosition); a brake from an extreme start may itself lead beyond
  const auto plannable = [&](const online::JointState& x) {
    for (std::size_t j = 0; j < nj; ++j)
      if (!(std::abs(x.q[j]) <= online::kMaxPosition) || !(std::abs(x.v[j]) <= 1e6) || !(std::abs(x.a[j]) <= 1e9))
        return false;
    return true;
  };
  for (int target = 0; target < 3 && in.at < size; ++target) {
    const std::size_t rows = 1 + in.byte() % 4;
    std::vector<double> w(rows * nj), ev(nj), ea(nj);
    for (auto& x : w) x = in.next();
    for (std::size_t j = 0; j < nj; ++j) {
      ev[j] = in.next();
      ea[j] = in.next();
    }
    try {
      gen->set_target(w, ev, ea);
    } catch (const InputError&) {
      try {
        gen->set_target(w);  // the end state refused: at rest
      } catch (const InputError&) {
        continue;
      }
    }
    const int cycles = 1 + in.byte() % 64;
    for (int c = 0; c < cycles; ++c) {
      const auto status = gen->update(state, out);
      if (status == online::Status::Error) {
        if (plannable(state)) __builtin_trap();  // a plannable state of the right size must get an answer
        return 0;
      }
      for (std::size_t j = 0; j < nj; ++j)
        if (!std::isfinite(out.q[j]) || !std::isfinite(out.v[j]) || !std::isfinite(out.a[j])) __builtin_trap();
      std::swap(state, out);
    }
  }
  return 0;
}
