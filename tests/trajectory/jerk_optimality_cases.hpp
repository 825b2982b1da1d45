#pragma once
// Optimality of the state-to-state solver (trajectory/jerk_profile.hpp) against a brute force over its family's
// parameter and a second one over the bang-bang profiles that shares none of its families
// (brute_force_bang_bang), shared by the test (10^4 pairs in `make test`) and the long run (`make soak`, 10^5).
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
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "armtraj/trajectory/jerk_profile.hpp"
#include "trajectory/jerk_profile_cases.hpp"

namespace armtraj::test {

struct OptimalityResult {
  bool ok = true;
  bool no_motion = false;    ///< neither found a member
  bool exact = false;        ///< the brute force's best is exact (the cruise at ±V)
  int refusals = 0;          ///< durations the solver refused (each checked against the grid)
  unsigned cut_short = 0;    ///< the solver's JerkSegment::cut_short() bits
  int bang_bang_faster = 0;  ///< the bang-bang brute force found a profile faster than every member of family A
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

/// True when the profile's acceleration keeps one sign between its ends (a member of family B or B′).
inline bool keeps_one_sign(const trajectory::Profile& p) {
  bool pos = false, neg = false;
  for (std::size_t i = 0; i < p.count; ++i) {
    const auto& ph = p.phases[i];
    for (const double a : {ph.a, ph.a + ph.jerk * ph.duration}) {
      pos = pos || a > 1e-12;
      neg = neg || a < -1e-12;
    }
  }
  return !(pos && neg);
}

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

namespace detail {
/// The no-cruise bang-bang profile (mirrored): the acceleration ramps at ±J from a0 to e1, holds there for h1, ramps
/// to e2, holds for h2, ramps to a1.
inline Integrator bang_bang(double v0, double a0, double e1, double h1, double e2, double h2, double a1, double J) {
  Integrator m;
  m.v = m.lo = m.hi = v0;
  m.a = a0;
  const auto ramp = [&](double to) { m.phase(std::abs(to - m.a) / J, to >= m.a ? J : -J); };
  ramp(e1);
  m.a = e1;  // the ramp's end, exact
  m.phase(h1, 0);
  ramp(e2);
  m.a = e2;
  m.phase(h2, 0);
  ramp(a1);
  return m;
}
}  // namespace detail

/// The fastest no-cruise profile of the time-optimal structure (+∞ if none is found), found without the solver's
/// families: by Pontryagin's principle a time-optimal jerk-limited motion without a velocity arc has its jerk at ±J
/// with at most two switches, holding the acceleration where it reaches ±A, so the acceleration ramps
/// a0 → e1 → e2 → a1 with a hold h1 at e1 only if |e1| = A and h2 at e2 only if |e2| = A. Four cases, each
/// scanned over one parameter on a grid of 1,001 values: no hold (e1 scanned; e2 from the velocity equation,
/// quadratic for an e2 beyond both e1 and a1), a hold at e1 = ±A (e2 scanned; h1 from the velocity equation), at
/// e2 = ±A (e1 scanned) and at both (h1 scanned); where the distance error changes sign between grid values,
/// bisection (80 steps). A root counts when its profile ends within 1e-9 of the target's velocity and distance and
/// its velocity keeps within ±V (and the motion's sign in monotone mode). Jerk-limited only.
inline double brute_force_bang_bang(const trajectory::KinState& from, const trajectory::KinState& to, double V,
                                    double A, double J, bool monotone) {
  const double sg = to.p < from.p ? -1.0 : 1.0, D = sg * (to.p - from.p);
  const double v0 = sg * from.v, a0 = sg * from.a, v1 = sg * to.v, a1 = sg * to.a;
  double best = std::numeric_limits<double>::infinity();
  // A case: x ↦ the profile of parameter x, or none where the other unknown has no admissible value.
  const auto scan = [&](double x0, double x1, const auto& at) {
    constexpr int kGrid = 1000;
    std::optional<detail::Integrator> prev;
    double xp = x0;
    for (int i = 0; i <= kGrid; ++i) {
      const double x = x0 + (x1 - x0) * i / kGrid;
      const auto m = at(x);
      if (prev && m && (prev->d - D) * (m->d - D) <= 0) {
        double lo = xp, hi = x, flo = prev->d - D;
        for (int k = 0; k < 80; ++k) {
          const double mid = 0.5 * (lo + hi);
          const auto mm = at(mid);
          if (!mm) break;
          if ((mm->d - D) * flo <= 0) {
            hi = mid;
          } else {
            lo = mid;
            flo = mm->d - D;
          }
        }
        for (const double r : {lo, hi})
          if (const auto f = at(r)) {
            const double tol = 1e-12 * V;
            const bool ok = std::abs(f->v - v1) <= 1e-9 * V && std::abs(f->d - D) <= 1e-9 * std::max(1.0, D) &&
                            f->hi <= V + tol && f->lo >= -V - tol && (!monotone || f->lo >= -tol);
            if (ok) best = std::min(best, f->t);
          }
      }
      prev = m;
      xp = x;
    }
  };
  using Opt = std::optional<detail::Integrator>;
  const auto holds = [&](double e1, double h1, double e2, double h2) -> Opt {
    if (!(h1 >= 0) || !(h2 >= 0) || std::abs(e1) > A || std::abs(e2) > A) return std::nullopt;
    return detail::bang_bang(v0, a0, e1, h1, e2, h2, a1, J);
  };
  const auto v_end = [&](double e1, double h1, double e2) { return detail::bang_bang(v0, a0, e1, h1, e2, 0, a1, J).v; };
  for (const double s : {1.0, -1.0}) {
    // no hold: e2 a maximum beyond e1 and a1 (s = 1) or a minimum (s = −1), from the velocity equation
    scan(-A, A, [&](double e1) -> Opt {
      const double C = v0 - v1 + std::abs(e1 - a0) * (a0 + e1) / (2 * J);
      const double e2sq = (-s * 2 * J * C + e1 * e1 + a1 * a1) / 2;
      if (!(e2sq >= 0)) return std::nullopt;
      const double e2 = s * std::sqrt(e2sq);
      if (s * (e2 - e1) < 0 || s * (e2 - a1) < 0) return std::nullopt;
      return holds(e1, 0, e2, 0);
    });
    const double E = s * A;
    scan(-A, A, [&](double e2) { return holds(E, (v1 - v_end(E, 0, e2)) / E, e2, 0); });  // a hold at e1 = ±A
    scan(-A, A, [&](double e1) { return holds(e1, 0, E, (v1 - v_end(e1, 0, E)) / E); });  // a hold at e2 = ±A
    scan(0, 4 * V / A, [&](double h1) { return holds(E, h1, -E, (v1 - v_end(E, h1, -E)) / -E); });  // at both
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
  if (std::isfinite(J)) {
    const double bb = brute_force_bang_bang(from, to, V, A, J, monotone);
    if (T > bb * (1 + 1e-9))
      return fail(fmt::format("minimal duration {} s, a bang-bang profile of {} s exists", T, bb));
    r.bang_bang_faster += bb < bf * (1 - 1e-9);
  }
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
    if (!keeps_one_sign(seg.fastest()) && std::isfinite(J))
      return fail(fmt::format("minimal duration {} s below the exact {} s of the cruise at V", T, bf));
  }
  return r;
}

}  // namespace armtraj::test
