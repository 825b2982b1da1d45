#pragma once
// Optimality of the state-to-state solver (trajectory/jerk_profile.hpp) against a brute force over its family's
// parameter, shared by the test (10^4 pairs in `make test`) and the long run (`make soak`, 10^5).
//
// The brute force scans the peak velocity vp of family A (velocity change to (vp, 0), cruise, velocity change to
// the target state) on a dense grid of 4,001 values over [0, V] (monotone) or [−V, V] (free), each member built and
// checked here from its phases (exact cubic integration, the velocity's extremes at the phases' ends and vertices),
// independently of the solver's grid, refinement and root finding. A member is valid when its velocity stays in
// the band (and keeps the motion's sign in monotone mode) and its cruise is ≥ 0; its duration is
// t(vp) + (D − d(vp))/vp. Checked: the solver's minimal duration is ≤ the brute force's best (1e-9 relative: the
// solver is at least as fast as any member the grid finds, so it misses no faster member), the solver's "no
// motion" only where the grid finds no valid member either, and where the brute force's best is the cruise at
// ±V (an exact member, the family's fastest: the duration falls as |vp| grows, docs/method.md §12.1) the two agree
// within 1e-9 relative unless the solver found a faster one-sign member; and a duration the solver refuses does not
// lie strictly between the durations of two neighbouring valid grid members (continuity in vp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "armtraj/trajectory/jerk_profile.hpp"
#include "trajectory/jerk_profile_cases.hpp"

namespace armtraj::test {

struct OptimalityResult {
  bool ok = true;
  bool no_motion = false;  ///< neither found a member
  bool exact = false;      ///< the brute force's best is exact (the cruise at ±V)
  int refusals = 0;        ///< durations the solver refused (each checked against the grid)
  unsigned cut_short = 0;  ///< the solver's JerkSegment::cut_short() bits
  std::string failure;
};

namespace detail {
/// One constant-jerk phase integrated from (v, a) over h; tracks the distance, time and velocity extremes.
struct Integrator {
  double d = 0, t = 0, v = 0, a = 0, lo = 0, hi = 0;
  void phase(double h, double j) {
    if (!(h > 0)) return;
    if (j != 0) {
      const double tz = -a / j;  // the velocity's vertex
      if (tz > 0 && tz < h) {
        const double vz = v + a * tz + j * tz * tz / 2;
        lo = std::min(lo, vz);
        hi = std::max(hi, vz);
      }
    }
    d += v * h + a * h * h / 2 + j * h * h * h / 6;
    v += a * h + j * h * h / 2;
    a += j * h;
    t += h;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  /// The time-optimal change to (vt, at) under A, J: ramp at ±J to the peak b, hold at ±A when b would pass it.
  void change(double vt, double at, double A, double J) {
    if (!std::isfinite(J)) {  // the acceleration jumps: one phase at ±A
      const double dv = vt - v;
      a = dv < 0 ? -A : A;
      phase(std::abs(dv) / A, 0);
      a = at;
      return;
    }
    const double ramp = (a + at) * std::abs(at - a) / (2 * J);  // the velocity change of a direct ramp a → at
    const double s = vt - v >= ramp ? 1.0 : -1.0;
    const double b0 = s * a, bt = s * at, w = s * (vt - v);
    double b = std::sqrt(std::max(0.0, J * w + (b0 * b0 + bt * bt) / 2)), hold = 0;
    if (b > A) {
      b = A;
      hold = std::max(0.0, (w - (2 * A * A - b0 * b0 - bt * bt) / (2 * J)) / A);
    }
    phase(std::max(0.0, (b - b0) / J), s * J);
    phase(hold, 0);
    phase(std::max(0.0, (b - bt) / J), -s * J);
  }
};
}  // namespace detail

/// The brute force's best duration of family A (+∞ if no grid member is valid); `exact` when it is the ±V cruise.
/// `durations` (if given) receives every grid member's duration in vp order (NaN where the member is not valid).
inline double brute_force_family_a(const trajectory::KinState& from, const trajectory::KinState& to, double V, double A,
                                   double J, bool monotone, bool& exact, std::vector<double>* durations = nullptr) {
  const double sg = to.p < from.p ? -1.0 : 1.0, D = sg * (to.p - from.p);
  constexpr int kGrid = 4000;
  double best = std::numeric_limits<double>::infinity();
  exact = false;
  for (int i = monotone ? 0 : -kGrid; i <= kGrid; ++i) {
    const double vp = V * i / kGrid;
    detail::Integrator m;
    m.v = m.lo = m.hi = sg * from.v;
    m.a = sg * from.a;
    m.change(vp, 0, A, J);
    m.change(sg * to.v, sg * to.a, A, J);
    const double tol = 1e-12 * V;
    double T = std::numeric_limits<double>::quiet_NaN();
    const double scale = 1e-13 * std::max({1.0, D, std::abs(m.d)});
    if (m.hi > V + tol || m.lo < -V - tol || (monotone && m.lo < -tol)) {
    } else if (vp > 0 && m.d <= D + scale) {
      T = m.t + std::max(0.0, D - m.d) / vp;
    } else if (vp < 0 && m.d >= D - scale) {
      T = m.t + std::max(0.0, m.d - D) / -vp;
    } else if (vp == 0 && std::abs(m.d - D) <= scale) {
      T = m.t;
    }
    if (durations) durations->push_back(T);
    if (std::isnan(T)) continue;
    if (T < best) {
      best = T;
      exact = std::abs(vp) == V && std::abs(m.d - D) > scale;
    }
  }
  return best;
}

inline OptimalityResult jerk_optimality_case(std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const double V = 0.1 + 4.9 * u(g), A = 0.1 + 9.9 * u(g);
  const double J = u(g) < 0.1 ? std::numeric_limits<double>::infinity() : 0.5 + 99.5 * u(g);
  const double D = 6 * u(g) - 3;
  const bool monotone = u(g) < 0.5;
  const double s = D < 0 ? -1 : 1;
  const auto state = [&](double p) { return random_state(g, p, V, A, J, monotone, s); };
  const double p0 = 4 * u(g) - 2;
  const auto from = state(p0), to = state(p0 + D);
  const trajectory::JerkSegment seg(from, to, limits(V, A, J), monotone);
  OptimalityResult r;
  r.cut_short = seg.cut_short();
  bool exact = false;
  std::vector<double> durations;
  const double bf = brute_force_family_a(from, to, V, A, J, monotone, exact, &durations);
  const auto fail = [&](const std::string& why) {
    r.ok = false;
    r.failure = fmt::format("case {}: V {} A {} J {} monotone {} from ({}, {}, {}) to ({}, {}, {}): {}", seed, V, A, J,
                            monotone, from.p, from.v, from.a, to.p, to.v, to.a, why);
    return r;
  };
  if (seg.status() == trajectory::ProfileStatus::NoMotion) {
    r.no_motion = true;
    if (std::isfinite(bf)) return fail(fmt::format("no motion, but the brute force finds one of {} s", bf));
    return r;
  }
  if (seg.status() != trajectory::ProfileStatus::Ok) return fail(std::string(trajectory::name(seg.status())));
  const double T = seg.min_duration();
  if (T > bf * (1 + 1e-9)) return fail(fmt::format("minimal duration {} s, the brute force finds {} s", T, bf));
  r.exact = exact;
  // Refused durations: between two neighbouring valid grid members the duration is continuous in vp, so every
  // duration between theirs is a member's; the solver must admit it (up to 1e-9 relative at the ends).
  for (int k = 0; k < 4; ++k) {
    const double want = T * (1 + 2 * u(g));
    if (seg.admits(want)) continue;
    ++r.refusals;
    for (std::size_t i = 0; i + 1 < durations.size(); ++i) {
      const double lo = std::min(durations[i], durations[i + 1]), hi = std::max(durations[i], durations[i + 1]);
      if (want > lo * (1 + 1e-9) && want < hi * (1 - 1e-9))
        return fail(fmt::format("duration {} s refused, but members of {} s and {} s lie on both sides", want,
                                durations[i], durations[i + 1]));
    }
  }
  if (exact && T < bf * (1 - 1e-9)) {
    // faster than the family's fastest cruise member: only a one-sign member (family B) may be; check it is one
    const auto p = seg.fastest();
    if (p.departure + 1 != p.count && std::isfinite(J))
      return fail(fmt::format("minimal duration {} s below the exact {} s of the cruise at V", T, bf));
  }
  return r;
}

}  // namespace armtraj::test
