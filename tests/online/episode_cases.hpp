#pragma once
// One random episode of the online generator (online/generator.hpp), shared by the test (10^4 episodes in
// `make test`) and the long run (`make soak`, 10^6 in shards). Episode i is drawn from seed i (wind-up allowed in
// every fourth): 1–6 joints with
// random limits (J = ∞ in 10 % of the joints), a random start state (outside the limits in 30 % of the joints:
// |v| up to 2V, |a| up to 2A), then 1–3 targets of 1–4 waypoints with a random end state (at rest in half of them),
// each set at a random cycle while the arm moves, the output passed back as the next input (as a controller does);
// after the first, half the targets are the previous one again (a re-plan request: the generator's warm start).
// An episode passes when, at 1 ms:
//  - no update errs, every number is finite;
//  - every re-plan starts from the state it was given (position, velocity, acceleration within 1e-9);
//  - consecutive setpoints are joined by a motion with |jerk| ≤ J: the Taylor remainders over one period stay within
//    J·dt²/2 (velocity) and J·dt³/6 (position), |Δa| ≤ J·dt, all + 1e-9 — a jump in any of them fails;
//  - every plan keeps every limit exactly (the exact peaks of its cubic pieces, 1e-9 relative) after its brake
//    phase, jerk included;
//  - every plan ends at its last waypoint with the end state asked for (or at rest, reported as relaxed).
// A target's cycles end early when its plan finishes (the held end state is where the next target starts).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "armtraj/online/generator.hpp"
#include "armtraj/trajectory/polynomial.hpp"

namespace armtraj::test {

struct EpisodeResult {
  bool ok = true;
  std::string failure;
  std::size_t replans = 0, braked = 0, stopped = 0, relaxed = 0, warm = 0;
};

/// The exact checks of one freshly made plan started from `from`: start state, limits after the brake, end state.
inline std::string check_plan(const online::Generator& g, const online::JointState& from,
                              const std::vector<trajectory::JointLimits>& L, const std::vector<double>& last,
                              const std::vector<double>& ev, const std::vector<double>& ea) {
  auto s = g.make_state();
  g.at(0, s);
  for (std::size_t j = 0; j < g.joints(); ++j) {
    const bool jerk_limited = std::isfinite(L[j].max_jerk);
    if (std::abs(s.q[j] - from.q[j]) > 1e-9 || std::abs(s.v[j] - from.v[j]) > 1e-9 ||
        (jerk_limited && std::abs(s.a[j] - from.a[j]) > 1e-9))
      return fmt::format("joint {}: the plan does not start at the given state", j);
  }
  g.at(g.duration(), s);
  const bool relaxed = g.report().end_state_relaxed;
  for (std::size_t j = 0; j < g.joints(); ++j) {
    const double v = relaxed ? 0.0 : ev[j], a = relaxed || !std::isfinite(L[j].max_jerk) ? 0.0 : ea[j];
    if (std::abs(s.q[j] - last[j]) > 1e-9 || std::abs(s.v[j] - v) > 1e-9 || std::abs(s.a[j] - a) > 1e-9)
      return fmt::format("joint {}: the plan ends at ({}, {}, {}), not at ({}, {}, {})", j, s.q[j], s.v[j], s.a[j],
                         last[j], v, a);
  }
  const auto traj = g.trajectory();
  const double brake = g.report().brake;
  for (std::size_t j = 0; j < g.joints(); ++j) {
    auto lim = L[j];
    lim.lower = -std::numeric_limits<double>::infinity();
    lim.upper = std::numeric_limits<double>::infinity();
    double t = 0;
    for (const auto& seg : traj.joint(j).segments) {
      if (std::isfinite(lim.max_jerk) && std::abs(6 * seg.c[3]) > lim.max_jerk * (1 + 1e-9))
        return fmt::format("joint {}: jerk {} over {} at {} s", j, 6 * seg.c[3], lim.max_jerk, t);
      if (t >= brake - 1e-12 && !trajectory::within_limits(seg, lim, 1e-9))
        return fmt::format("joint {}: a limit exceeded after the brake, in the piece at {} s", j, t);
      t += seg.duration;
    }
  }
  return {};
}

inline EpisodeResult online_episode(std::uint64_t seed) {
  EpisodeResult r;
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const auto pm = [&](double x) { return x * (2 * u(g) - 1); };
  const std::size_t nj = 1 + g() % 6;
  std::vector<trajectory::JointLimits> L(nj);
  for (auto& l : L) {
    l.max_velocity = 0.5 + 2.5 * u(g);
    l.max_acceleration = 1 + 9 * u(g);
    l.max_jerk = u(g) < 0.1 ? std::numeric_limits<double>::infinity() : 5 + 95 * u(g);
  }
  online::GeneratorOptions opt;
  opt.max_waypoints = 4;
  opt.wind_up = seed % 4 == 3;
  online::Generator gen(L, opt);
  auto in = gen.make_state(), out = gen.make_state();
  for (std::size_t j = 0; j < nj; ++j) {
    const bool outside = u(g) < 0.3;
    in.q[j] = pm(2);
    in.v[j] = pm(outside ? 2 * L[j].max_velocity : L[j].max_velocity);
    in.a[j] = std::isfinite(L[j].max_jerk) ? pm(outside ? 2 * L[j].max_acceleration : L[j].max_acceleration) : 0;
  }
  const int targets = 1 + static_cast<int>(g() % 3);
  const double dt = opt.period;
  std::vector<double> w, ev(nj), ea(nj), last(nj);
  const auto fail = [&](const std::string& what) {
    r.ok = false;
    r.failure = fmt::format("episode {}: {}", seed, what);
    return r;
  };
  for (int target = 0; target < targets; ++target) {
    if (target > 0 && u(g) < 0.5) {
      gen.request_replan();  // the same target from where the arm is now
    } else {
      const std::size_t rows = 1 + g() % 4;
      w.assign(rows * nj, 0);
      for (auto& x : w) x = pm(2);
      const bool rest = u(g) < 0.5;
      for (std::size_t j = 0; j < nj; ++j) {
        ev[j] = rest ? 0 : pm(L[j].max_velocity);
        ea[j] = rest ? 0 : pm(0.5 * L[j].max_acceleration);
        last[j] = w[(rows - 1) * nj + j];
      }
      gen.set_target(w, ev, ea);
    }
    const int cycles = target + 1 == targets ? 3000 : 1 + static_cast<int>(g() % 400);
    for (int c = 0; c < cycles; ++c) {
      const auto status = gen.update(in, out);
      if (status == online::Status::Error) return fail(fmt::format("update erred at cycle {}", c));
      if (c == 0) {
        ++r.replans;
        r.braked += gen.report().braked;
        r.stopped += gen.report().stopped;
        r.relaxed += gen.report().end_state_relaxed;
        r.warm += gen.report().warm_started;
        if (!std::isfinite(gen.duration())) return fail("a plan of infinite duration");
        if (const auto e = check_plan(gen, in, L, last, ev, ea); !e.empty())
          return fail(fmt::format("target {}: {}", target, e));
      }
      for (std::size_t j = 0; j < nj; ++j) {
        if (!std::isfinite(out.q[j]) || !std::isfinite(out.v[j]) || !std::isfinite(out.a[j]))
          return fail("a setpoint is not finite");
        const double J = L[j].max_jerk;
        if (!std::isfinite(J)) continue;
        const double dv = out.v[j] - in.v[j] - in.a[j] * dt;
        const double dq = out.q[j] - in.q[j] - in.v[j] * dt - in.a[j] * dt * dt / 2;
        if (std::abs(out.a[j] - in.a[j]) > J * dt * (1 + 1e-9) + 1e-9 || std::abs(dv) > J * dt * dt / 2 + 1e-9 ||
            std::abs(dq) > J * dt * dt * dt / 6 + 1e-9)
          return fail(fmt::format("target {} cycle {} joint {}: a jump between setpoints", target, c, j));
      }
      std::swap(in, out);
      if (status == online::Status::Finished) break;
    }
  }
  return r;
}

}  // namespace armtraj::test
