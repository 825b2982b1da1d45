#pragma once
// One random case of the third-order state-to-state solver (trajectory/jerk_profile.hpp), shared by the test
// (10^5 cases in `make test`) and the long run (`make soak`, 10^7 cases in shards). Case i is drawn from seed i:
// random limits (J = ∞ in 10 %), distance, boundary states within the limits (of the motion's sign in monotone
// mode, 80 %), then the fastest profile (outside monotone mode and with no range it must
// exist unless a state is doomed); half the non-monotone cases also have a position range and profiles of three longer
// durations. A case passes when every profile reaches the target state within 1e-8, keeps every limit within 1e-12
// relative on the exact peaks of its cubic pieces, lasts what was asked within 1e-12 relative, stays between the end
// positions in monotone mode, and when a duration is refused exactly where the family's duration intervals say so.
// Refusals are checked against what is known without the solver: between two rests every duration from the minimum
// on exists (time scaling), and in monotone mode "no motion" is wrong when the free family's fastest member is itself
// monotone or the ends are two rests.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include <fmt/format.h>

#include "armtraj/trajectory/jerk_profile.hpp"

namespace armtraj::test {

struct JerkCaseResult {
  bool ok = true;
  bool no_motion = false;  ///< the family has no member (a clear status, not a failure)
  std::string failure;
};

inline trajectory::JointLimits limits(double V, double A, double J,
                                      double lower = -std::numeric_limits<double>::infinity(),
                                      double upper = std::numeric_limits<double>::infinity()) {
  trajectory::JointLimits lim;
  lim.max_velocity = V;
  lim.max_acceleration = A;
  lim.max_jerk = J;
  lim.lower = lower;
  lim.upper = upper;
  return lim;
}

/// A random boundary state at position p: at rest in 20 % of the draws, else a velocity in the motion's direction s
/// (monotone) or of either sign; an acceleration in 70 % (jerk-limited only).
inline trajectory::KinState random_state(std::mt19937_64& g, double p, double V, double A, double J, bool monotone,
                                         double s) {
  std::uniform_real_distribution<double> u(0, 1);
  trajectory::KinState st{p, 0, 0};
  if (u(g) >= 0.2) st.v = monotone ? s * V * u(g) : V * (2 * u(g) - 1);
  if (u(g) >= 0.3 && std::isfinite(J)) st.a = A * (2 * u(g) - 1);
  return st;
}

inline std::string check_profile(const trajectory::Profile& p, const trajectory::KinState& to,
                                 const trajectory::JointLimits& lim, bool monotone, double duration) {
  std::vector<trajectory::Segment> segs;
  p.append_segments(segs);
  const double V = lim.max_velocity, A = lim.max_acceleration, J = lim.max_jerk;
  // chain the cubic pieces (independent of the solver's own integration)
  double q = p.start.p, v = p.start.v, a = p.start.a, T = 0;
  const double lo = std::min(p.start.p, to.p) - 1e-9, hi = std::max(p.start.p, to.p) + 1e-9;
  for (const auto& s : segs) {
    if (std::abs(s.position(0) - q) > 1e-12 * (1 + std::abs(q))) return "position jump between phases";
    if (std::abs(s.velocity(0) - v) > 1e-12 * (1 + V)) return "velocity jump between phases";
    if (std::isfinite(J) && std::abs(s.acceleration(0) - a) > 1e-12 * (1 + A)) return "acceleration jump";
    if (!trajectory::within_limits(s, lim, 1e-12)) return "a limit exceeded (velocity, acceleration, jerk or range)";
    if (monotone) {
      const auto e = trajectory::extrema(s);
      if (e.q_min < lo || e.q_max > hi) return fmt::format("left [{}, {}]: [{}, {}]", lo, hi, e.q_min, e.q_max);
    }
    q = s.position(s.duration);
    v = s.velocity(s.duration);
    a = s.acceleration(s.duration);
    T += s.duration;
  }
  if (std::abs(q - to.p) > 1e-8) return fmt::format("ends at p = {} instead of {}", q, to.p);
  if (std::abs(v - to.v) > 1e-8) return fmt::format("ends at v = {} instead of {}", v, to.v);
  if (std::isfinite(J) && !segs.empty() && std::abs(a - to.a) > 1e-8)
    return fmt::format("ends at a = {} instead of {}", a, to.a);
  if (std::abs(T - duration) > 1e-12 * std::max(1.0, duration))
    return fmt::format("lasts {} instead of {}", T, duration);
  return {};
}

/// Whether the velocity of `p` keeps the sign `dir` with a margin: ≥ 0 at the profile's two ends, ≥ 1e-6·V
/// inside (401 samples per cubic piece). A member that comes within 1e-6·V of 0 inside lies on the family's
/// boundary; it is not taken as proof that a monotone motion exists.
inline bool keeps_sign(const trajectory::Profile& p, double dir, double V) {
  std::vector<trajectory::Segment> segs;
  p.append_segments(segs);
  for (std::size_t k = 0; k < segs.size(); ++k)
    for (int i = 0; i <= 400; ++i) {
      const bool end = (k == 0 && i == 0) || (k + 1 == segs.size() && i == 400);
      if (dir * segs[k].velocity(segs[k].duration * i / 400.0) < (end ? 0 : 1e-6 * V)) return false;
    }
  return true;
}

inline JerkCaseResult jerk_profile_case(std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const double V = 0.1 + 4.9 * u(g), A = 0.1 + 9.9 * u(g);
  const double J = u(g) < 0.1 ? std::numeric_limits<double>::infinity() : 0.5 + 99.5 * u(g);
  const double D = u(g) < 0.05 ? 0.0 : 6 * u(g) - 3;
  const bool monotone = u(g) < 0.8;
  const double s = D < 0 ? -1 : 1;
  const auto state = [&](double p) { return random_state(g, p, V, A, J, monotone, s); };
  const double p0 = 4 * u(g) - 2;
  const auto from = state(p0), to = state(p0 + D);
  // outside monotone mode, half the cases have a position range a little wider than the end positions
  auto lim = limits(V, A, J);
  if (!monotone && u(g) < 0.5) {
    lim.lower = std::min(from.p, to.p) - u(g);
    lim.upper = std::max(from.p, to.p) + u(g);
  }
  const std::string what =
      fmt::format("case {}: V {} A {} J {} range [{}, {}] monotone {} from ({}, {}, {}) to ({}, {}, {})", seed, V, A, J,
                  lim.lower, lim.upper, monotone, from.p, from.v, from.a, to.p, to.v, to.a);
  JerkCaseResult r;
  const trajectory::JerkSegment seg(from, to, lim, monotone);
  if (seg.status() == trajectory::ProfileStatus::NoMotion) {
    r.no_motion = true;
    // Outside monotone mode the family joins every pair of states that are not doomed: a start whose
    // acceleration, ramped to 0 at the jerk limit, carries the velocity past V (or a target reached that way).
    const auto doomed = [&](const trajectory::KinState& st, double dir) {
      return std::isfinite(J) && std::abs(st.v + dir * st.a * std::abs(st.a) / (2 * J)) > V;
    };
    if (!monotone && !std::isfinite(lim.lower) && !doomed(from, 1) && !doomed(to, -1)) {
      r.ok = false;
      r.failure = what + ": no motion found for states that are not doomed";
    }
    // In monotone mode a second algorithm answers: when the free family's fastest member happens to be monotone
    // (its velocity keeps the sign of the motion and it stays between the end positions), a monotone motion exists and
    // "none" is wrong; so is "none" between two rests at different positions (an S-curve always joins them).
    if (monotone && seg.status() == trajectory::ProfileStatus::NoMotion) {
      const trajectory::JerkSegment free(from, to, lim, false);
      const bool rests = from.v == 0 && from.a == 0 && to.v == 0 && to.a == 0 && D != 0;
      // a velocity of 0 at an end with the acceleration pointing backwards is a reversal however short
      const bool ends_forward = (from.v != 0 || s * from.a >= 0) && (to.v != 0 || s * to.a <= 0);
      const bool free_monotone = free.status() == trajectory::ProfileStatus::Ok && keeps_sign(free.fastest(), s, V);
      if (rests || (D != 0 && ends_forward && free_monotone &&
                    check_profile(free.fastest(), to, lim, true, free.min_duration()).empty())) {
        r.ok = false;
        r.failure = what + (rests ? ": no monotone motion between two rests"
                                  : ": no monotone motion, but the free family's fastest member is monotone");
      }
    }
    return r;
  }
  if (seg.status() != trajectory::ProfileStatus::Ok) {
    r.ok = false;
    r.failure = what + ": status " + std::string(trajectory::name(seg.status()));
    return r;
  }
  const double tmin = seg.min_duration();
  const bool rest_to_rest = from.v == 0 && from.a == 0 && to.v == 0 && to.a == 0;
  std::string f = check_profile(seg.fastest(), to, lim, monotone, tmin);
  const double stretch[3] = {0, 0.5 * u(g), 5 * u(g)};
  for (int i = 0; i < 3 && f.empty(); ++i) {
    const double T = tmin * (1 + stretch[i]) + (i == 2 ? u(g) : 0.0);
    trajectory::ProfileStatus st{};
    const auto p = seg.with_duration(T, &st);
    if (st == trajectory::ProfileStatus::Ok)
      f = check_profile(p, to, lim, monotone, T);
    else if (seg.admits(T))
      f = fmt::format("duration {} admitted but refused: {}", T, trajectory::name(st));
    else if (rest_to_rest && !std::isfinite(lim.lower))  // time scaling slows any rest-to-rest motion: never refused
      f = fmt::format("duration {} refused between two rests: {}", T, trajectory::name(st));
    if (!f.empty()) f = fmt::format("duration {} (min {}): {}", T, tmin, f);
  }
  if (!f.empty()) {
    r.ok = false;
    r.failure = what + ": " + f;
  }
  return r;
}

}  // namespace armtraj::test
