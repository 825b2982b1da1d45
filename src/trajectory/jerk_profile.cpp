#include "armtraj/trajectory/jerk_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace armtraj::trajectory {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kLinear = 24;     // vp = V·i/24, i = 1..24
constexpr std::size_t kGeometric = 20;  // vp = V/24 · 2^−k, k = 1..20 (durations ~10⁶× the cruise time at V)
/// 2^−k, k = 0..kGeometric (exact).
constexpr auto kHalves = [] {
  std::array<double, kGeometric + 1> h{};
  h[0] = 1;
  for (std::size_t k = 1; k <= kGeometric; ++k) h[k] = h[k - 1] / 2;
  return h;
}();

/// Appends a phase unless it is empty (an infinite jerk only ever comes with a zero duration).
void push(Profile& p, double duration, double jerk, double a) {
  if (duration > 0) p.phases[p.count++] = {duration, std::isfinite(jerk) ? jerk : 0.0, a};
}

/// One pass over the profile: its duration, end position, and velocity extremes (at phase ends and where a
/// constant-jerk phase's acceleration crosses 0).
void sweep(const Profile& p, double& T, double& q_end, double& lo, double& hi) {
  double q = p.start.p, v = p.start.v;
  T = 0;
  lo = hi = v;
  for (std::size_t i = 0; i < p.count; ++i) {
    const auto& ph = p.phases[i];
    const double h = ph.duration;
    if (ph.jerk != 0) {
      const double tz = -ph.a / ph.jerk;
      if (tz > 0 && tz < h) {
        const double vz = v + ph.a * tz + ph.jerk * tz * tz / 2;
        lo = std::min(lo, vz);
        hi = std::max(hi, vz);
      }
    }
    q += v * h + ph.a * h * h / 2 + ph.jerk * h * h * h / 6;
    v += ph.a * h + ph.jerk * h * h / 2;
    T += h;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  q_end = q;
}

/// A no-cruise member's duration t [s], distance d and velocity band [lo, hi], integrated phase by phase in
/// mirrored coordinates without storing the phases (the members' hot path; build() stores the same phases).
struct Sweep {
  double t = 0, d = 0, v = 0, lo = 0, hi = 0;
};

/// Integrates one constant-jerk phase of `h` seconds, jerk `j`, starting acceleration `a`; the velocity's extreme
/// inside it lies where the acceleration crosses 0, |a|/J after its start (`inv_j` = 1/J).
inline void advance(Sweep& s, double h, double j, double a, double inv_j) {
  if (!(h > 0)) return;
  if (j != 0 && (a > 0) != (j > 0) && a != 0) {
    const double tz = std::abs(a) * inv_j;
    if (tz < h) {
      const double vz = s.v + a * tz + j * tz * tz / 2;
      s.lo = std::min(s.lo, vz);
      s.hi = std::max(s.hi, vz);
    }
  }
  s.d += s.v * h + a * h * h / 2 + j * h * h * h / 6;
  s.v += a * h + j * h * h / 2;
  s.t += h;
  s.lo = std::min(s.lo, s.v);
  s.hi = std::max(s.hi, s.v);
}

/// The ≤ 3 phases (duration h [s], jerk j, starting acceleration a) of the time-optimal velocity change
/// (v0, a0) → (vt, at) under A, J (eq. 12.1; `inv_a` = 1/A, `inv_j` = 1/J, 0 for J = ∞). The one computation
/// behind both the built profiles and the swept members, so that a member's (t, d) are its built profile's: near a
/// kink (a direct ramp) two formulas could pick different branches.
struct Change {
  int n = 0;
  std::array<double, 3> h{}, j{}, a{};
};

/// A velocity change's direction (+1: the acceleration first rises), its peak acceleration b ≤ A [rad/s²] and
/// whether the ramps alone would pass A (then it holds at A), for (v0, a0) → (vt, at) under A, J (`inv_j` = 1/J;
/// J = ∞: b = A). `dir` = ±1 imposes the direction (the slope bounds of a cell, on one side of a kink); 0 takes the
/// time-optimal one. velocity_change() and the slope bounds share it.
struct Peak {
  double dir = 1, b = 0;
  bool over = false;
};
inline Peak peak(double v0, double a0, double vt, double at, double A, double J, double inv_j, double dir = 0) {
  const double dv = vt - v0;
  if (!std::isfinite(J)) return {dir != 0 ? dir : (dv < 0 ? -1.0 : 1.0), A, false};
  if (dir == 0) dir = dv >= (a0 + at) * std::abs(at - a0) * (0.5 * inv_j) ? 1.0 : -1.0;
  const double b = std::sqrt(std::max(0.0, J * dir * dv + (a0 * a0 + at * at) / 2));
  return {dir, std::min(A, b), b > A};
}

inline Change velocity_change(double v0, double a0, double vt, double at, double A, double J, double inv_a,
                              double inv_j) {
  Change c;
  const double dv = vt - v0;
  if (!std::isfinite(J)) {
    c.n = 1;
    c.h[0] = std::abs(dv) * inv_a;
    c.a[0] = dv < 0 ? -A : A;
    return c;
  }
  const Peak pk = peak(v0, a0, vt, at, A, J, inv_j);
  const double dir = pk.dir, b = pk.b, b0 = dir * a0, bt = dir * at, w = dir * dv;
  const double hold = pk.over ? std::max(0.0, (w - (2 * A * A - b0 * b0 - bt * bt) * (0.5 * inv_j)) * inv_a) : 0.0;
  c.n = 3;
  c.h = {std::max(0.0, (b - b0) * inv_j), hold, std::max(0.0, (b - bt) * inv_j)};
  c.j = {dir * J, 0, -dir * J};
  c.a = {a0, dir * b, dir * b};
  return c;
}

/// d′ on peaks between x0 and x1 from the directions and the peaks at the two ends (each peak is monotone in vp
/// between kinks): the interval product vp·t′ plus (b1 + b2)/(2J). 0·∞ (a peak of 0 at vp = 0) counts as 0: the
/// other end's products carry the unbounded side.
std::array<double, 2> slope_range(double x0, double x1, double s1, double s2, const std::array<double, 4>& b,
                                  double inv_j) {
  const auto term = [](double s, double p, double q) {  // s/b for b between p and q
    const double u = 1 / std::max(p, q), w = 1 / std::min(p, q);
    return s > 0 ? std::array<double, 2>{u, w} : std::array<double, 2>{-w, -u};
  };
  const auto t1 = term(s1, b[0], b[1]), t2 = term(s2, b[2], b[3]);
  const double tl = t1[0] + t2[0], th = t1[1] + t2[1];
  double lo = kInf, hi = -kInf;
  for (const double x : {x0, x1})
    for (const double t : {tl, th}) {
      const double p = x == 0 ? 0.0 : x * t;
      lo = std::min(lo, p);
      hi = std::max(hi, p);
    }
  lo += (std::min(b[0], b[1]) + std::min(b[2], b[3])) * (0.5 * inv_j);
  hi += (std::max(b[0], b[1]) + std::max(b[2], b[3])) * (0.5 * inv_j);
  if (std::isnan(lo)) lo = -kInf;
  if (std::isnan(hi)) hi = kInf;
  return {lo, hi};
}

/// The largest value on [0, h] of a function with values ya, yb at the ends and slope within [lo, hi]: the top of
/// min(ya + hi·x, yb − lo·(h − x)).
double top(double ya, double yb, double h, double lo, double hi) {
  if (!(hi > 0)) return ya;
  if (!(lo < 0)) return yb;
  if (!std::isfinite(hi) && !std::isfinite(lo)) return kInf;
  if (!std::isfinite(hi)) return yb - lo * h;
  if (!std::isfinite(lo)) return ya + hi * h;
  return ya + hi * std::clamp((yb - ya - lo * h) / (hi - lo), 0.0, h);
}

/// The phases of velocity_change() integrated into `s`.
inline void advance_change(Sweep& s, double v0, double a0, double vt, double at, double A, double J, double inv_a,
                           double inv_j) {
  const Change c = velocity_change(v0, a0, vt, at, A, J, inv_a, inv_j);
  for (int k = 0; k < c.n; ++k) advance(s, c.h[k], c.j[k], c.a[k], inv_j);
}

/// A bracket [lo, hi] of members (parameter `vp`) around a root of f, with f at both ends; `hit` = −1 or +1 when
/// the end on that side is a member with |f| ≤ the tolerance.
template <class M>
struct Bracket {
  M lo, hi;
  double flo = 0, fhi = 0;
  int hit = 0;
};

/// The Illinois method (false position, halving the weight of an end that stays; the midpoint where the false
/// position leaves the bracket) on f between members lo and hi whose f have opposite signs, `at(x)` evaluating the
/// member of parameter x: at most `iterations` steps while the bracket is wider than `width`, ending early at a
/// member with |f| ≤ `tol`.
template <class M, class At, class F>
Bracket<M> illinois(M lo, M hi, const At& at, const F& f, double tol, int iterations, double width) {
  Bracket<M> b{lo, hi, f(lo), f(hi)};
  if (std::abs(b.flo) <= tol || std::abs(b.fhi) <= tol) return b;
  double wlo = b.flo, whi = b.fhi;  // the Illinois weights
  int side = 0;
  for (int it = 0; it < iterations && b.hi.vp - b.lo.vp > width; ++it) {
    const double x = (b.lo.vp * whi - b.hi.vp * wlo) / (whi - wlo);
    const M m = at(x > b.lo.vp && x < b.hi.vp ? x : 0.5 * (b.lo.vp + b.hi.vp));
    if (m.vp <= b.lo.vp || m.vp >= b.hi.vp) break;
    const double fm = f(m);
    if ((fm < 0) == (b.flo < 0)) {
      b.lo = m;
      b.flo = wlo = fm;
      if (side == -1) whi /= 2;
      side = -1;
    } else {
      b.hi = m;
      b.fhi = whi = fm;
      if (side == 1) wlo /= 2;
      side = 1;
    }
    if (std::abs(fm) <= tol) {
      b.hit = side;
      break;
    }
  }
  return b;
}

/// Appends the phases of a velocity change, mapped to real coordinates by `s` = ±1.
void append_change(Profile& p, double s, const Change& c) {
  for (int k = 0; k < c.n; ++k) push(p, c.h[k], s * c.j[k], s * c.a[k]);
}

/// Position extremes of phases [first, last) of `p`, integrated from state (q, v) at the start of phase `first`
/// (at phase ends and where a phase's velocity crosses 0: roots of v + a·t + j·t²/2).
void position_range(const Profile& p, std::size_t first, std::size_t last, double q, double v, double& lo, double& hi) {
  lo = std::min(lo, q);
  hi = std::max(hi, q);
  for (std::size_t i = first; i < last; ++i) {
    const auto& ph = p.phases[i];
    const double h = ph.duration;
    const auto at = [&](double t) { return q + v * t + ph.a * t * t / 2 + ph.jerk * t * t * t / 6; };
    double roots[2];
    int n = 0;
    if (ph.jerk == 0) {
      if (ph.a != 0) roots[n++] = -v / ph.a;
    } else {
      const double disc = ph.a * ph.a - 2 * ph.jerk * v;
      if (disc >= 0) {
        const double r = std::sqrt(disc);
        roots[n++] = (-ph.a - r) / ph.jerk;
        roots[n++] = (-ph.a + r) / ph.jerk;
      }
    }
    for (int r = 0; r < n; ++r)
      if (roots[r] > 0 && roots[r] < h) {
        lo = std::min(lo, at(roots[r]));
        hi = std::max(hi, at(roots[r]));
      }
    q = at(h);
    v += ph.a * h + ph.jerk * h * h / 2;
    lo = std::min(lo, q);
    hi = std::max(hi, q);
  }
}

/// A polynomial c[0] + c[1]·x + … + c[4]·x⁴ (coefficients of the powers 0 … 4).
using Quartic = std::array<double, 5>;

double horner(const Quartic& c, double x) {
  return (((c[4] * x + c[3]) * x + c[2]) * x + c[1]) * x + c[0];
}

/// Candidates for the turning acceleration x of family B's members that reach the target (docs/method.md
/// §12.1, "Families B and B′ in closed form"), for one orientation of the problem: the velocity change
/// (v0, a0) → (vm, x) whose acceleration first rises (dir = +1), then the ramp x → a1 rising at J (x ≤ a1),
/// vm = v1 − (a1² − x²)/(2J). Its no-cruise distance is, without a hold (peak b = √R(x) ≤ A),
///   d(x) = (p(x) + q(x)·√R(x))/J²,
///   p = −x³ + (a1² − 2J·v1)·x + (a0³ − a1³)/3 − J·(a0·v0 − a1·v1),
///   q = x² + J·(v0 + v1) − (a0² + a1²)/2,  R = x² + J·(v1 − v0) + (a0² − a1²)/2,
/// and with a hold at A (R(x) ≥ A²) the quartic
///   d(x) = (x⁴ − 2A·x³ + (A² + 2J·v1 − a1²)·x² + 2A·(a1² − 2J·v1)·x + c)/(2A·J²),
///   c = A²·J·(v0 + v1) − A²·(a0² + a1²)/2 − 2A·J·(a0·v0 − a1·v1) + 2A·(a0³ − a1³)/3
///       − J²·(v0² − v1²) + J·(a0²·v0 − a1²·v1) − (a0⁴ − a1⁴)/4.
/// d = D without a hold is, squared, the quartic (J²D − p)² − q²·R = 0 (its x⁶ and x⁵ terms cancel). Every
/// root of either quartic in [−A, a1] is a candidate, and so is every critical point where d touches D without
/// crossing; each is polished by Newton steps on d (at most 30) and kept when |d − D| ≤ kCandidate. The other
/// orientations — the change falling first (all signs flipped), family B′ (time reversed) — are the same
/// function of transformed states (add_one_sign()). A change whose direction and final ramp run the same way
/// merges with the ramp: its x is not a turning point, d does not depend on it, and the profile is the direct
/// change to (v1, a1) (x = a1).
using Candidates = boost::container::static_vector<double, 16>;
void one_sign_candidates(double v0, double a0, double v1, double a1, double D, double A, double J, Candidates& out) {
  // [rad], relative to max(1, |D|): a polished root far looser than the member's 1e-11
  constexpr double kCandidate = 1e-9;
  // A critical point is polished only where d comes within 1e-6·max(1, |D|) [rad] of D: a touch of D there is a
  // double root of the quartic, at the critical point.
  const double kTouch = 1e-6 * std::max(1.0, std::abs(D));
  const double J2 = J * J, tol = kCandidate * std::max(1.0, std::abs(D));
  const double p1 = a1 * a1 - 2 * J * v1, p0 = (a0 * a0 * a0 - a1 * a1 * a1) / 3 - J * (a0 * v0 - a1 * v1);
  const double q0 = J * (v0 + v1) - (a0 * a0 + a1 * a1) / 2, r0 = J * (v1 - v0) + (a0 * a0 - a1 * a1) / 2;
  const double e0 = p0 - J2 * D;  // p − J²D = −x³ + p1·x + e0
  // (J²D − p)² − q²R = (−x³ + p1·x + e0)² − (x² + q0)²·(x² + r0)
  const Quartic g = {e0 * e0 - q0 * q0 * r0, 2 * p1 * e0, p1 * p1 - 2 * q0 * r0 - q0 * q0, -2 * e0,
                     -2 * p1 - r0 - 2 * q0};
  const auto f_triangle = [&](double x, double& slope) {
    const double b = std::sqrt(std::max(0.0, x * x + r0)), q = x * x + q0;
    slope = (-3 * x * x + p1 + 2 * x * b + (b > 0 ? q * x / b : 0.0)) / J2;
    return (-x * x * x + p1 * x + p0 + q * b) / J2 - D;
  };
  const double c = A * A * J * (v0 + v1) - A * A * (a0 * a0 + a1 * a1) / 2 - 2 * A * J * (a0 * v0 - a1 * v1) +
                   2 * A * (a0 * a0 * a0 - a1 * a1 * a1) / 3 - J2 * (v0 * v0 - v1 * v1) +
                   J * (a0 * a0 * v0 - a1 * a1 * v1) - (a0 * a0 * a0 * a0 - a1 * a1 * a1 * a1) / 4;
  const double k = 2 * A * J2;
  const Quartic h = {c - k * D, 2 * A * p1, A * A - p1, -2 * A, 1};  // k·(d − D) with the hold
  const auto f_hold = [&](double x, double& slope) {
    slope = (4 * x * x * x + 3 * h[3] * x * x + 2 * h[2] * x + h[1]) / k;
    return horner(h, x) / k;
  };
  const auto polish = [&](double x, const auto& f, bool touch) {
    double slope = 0;
    if (touch && !(std::abs(f(x, slope)) <= kTouch)) return;
    for (int it = 0; it < 30; ++it) {  // quadratic at a simple root; linear near a fold, where two roots merge
      const double e = f(x, slope);
      if (std::abs(e) <= 1e-15 * std::max(1.0, std::abs(D)) || !(std::abs(slope) > 0)) break;
      const double next = std::clamp(x - e / slope, -A, a1);
      if (next == x) break;
      x = next;
    }
    if (std::abs(f(x, slope)) <= tol && out.size() < out.capacity()) out.push_back(x);
  };
  // Each quartic where its branch holds: the triangle where R ≤ A² (|x| ≤ s), the hold where R ≥ A²
  // (|x| ≥ s), s = √(A² − r0) [rad/s²], widened by 1e-9·A (the two agree at R = A²); the roots to 1e-10
  // relative, for the candidates are polished on d itself.
  constexpr double kRoot = 1e-10;
  const double s = std::sqrt(std::max(0.0, A * A - r0)), margin = 1e-9 * A;
  const auto search = [&](const Quartic& p, double lo, double hi, const auto& f) {
    if (!(hi > lo)) return;
    double roots[4], touches[3];
    int nt = 0;
    const int nr = real_roots(p, 4, lo, hi, roots, touches, &nt, kRoot);
    for (int i = 0; i < nr; ++i) polish(roots[i], f, false);
    for (int i = 0; i < nt; ++i) polish(touches[i], f, true);
  };
  if (A * A - r0 < 0) {  // R > A² throughout: the hold
    search(h, -A, a1, f_hold);
    return;
  }
  search(g, std::max(-A, -s - margin), std::min(a1, s + margin), f_triangle);
  search(h, -A, std::min(a1, -s + margin), f_hold);
  search(h, std::max(-A, s - margin), a1, f_hold);
}
}  // namespace

std::string_view name(ProfileStatus s) {
  switch (s) {
    case ProfileStatus::Ok:
      return "ok";
    case ProfileStatus::InvalidLimits:
      return "invalid limits";
    case ProfileStatus::InvalidState:
      return "boundary state outside the limits";
    case ProfileStatus::NoMotion:
      return "no motion of the family joins the states";
    case ProfileStatus::DurationBlocked:
      return "duration not reachable by the family";
  }
  return "unknown";
}

double Profile::duration() const {
  double T = 0;
  for (std::size_t i = 0; i < count; ++i) T += phases[i].duration;
  return T;
}

KinState Profile::after(std::size_t n) const {
  KinState s = start;
  for (std::size_t i = 0; i < std::min(n, count); ++i) {
    const auto& ph = phases[i];
    const double h = ph.duration;
    s.p += s.v * h + ph.a * h * h / 2 + ph.jerk * h * h * h / 6;
    s.v += ph.a * h + ph.jerk * h * h / 2;
    s.a = ph.a + ph.jerk * h;
  }
  return s;
}

void Profile::append_segments(std::vector<Segment>& out) const {
  KinState s = start;
  for (std::size_t i = 0; i < count; ++i) {
    const auto& ph = phases[i];
    Segment seg;
    seg.duration = ph.duration;
    seg.c = {s.p, s.v, ph.a / 2, ph.jerk / 6, 0, 0};
    out.push_back(seg);
    const double h = ph.duration;
    s.p += s.v * h + ph.a * h * h / 2 + ph.jerk * h * h * h / 6;
    s.v += ph.a * h + ph.jerk * h * h / 2;
  }
}

JerkSegment::JerkSegment(const KinState& from, const KinState& to, const JointLimits& lim, bool monotone)
    : JerkSegment(from, to, lim, monotone, Unevaluated{}) {
  if (status_ == ProfileStatus::Ok && !rest_to_rest()) evaluate();
}

JerkSegment::JerkSegment(const KinState& from, const KinState& to, const JointLimits& lim, bool monotone, Unevaluated)
    : from_(from),
      to_(to),
      V_(lim.max_velocity),
      A_(lim.max_acceleration),
      J_(lim.max_jerk),
      lower_(lim.lower),
      upper_(lim.upper),
      monotone_(monotone),
      t_min_(kInf) {
  const double V = V_, A = A_, J = J_;
  if (!(V > 0) || !(A > 0) || !(J > 0) || !std::isfinite(V) || !std::isfinite(A) || !(lower_ <= upper_)) {
    status_ = ProfileStatus::InvalidLimits;
    return;
  }
  const auto bad = [&](const KinState& s) {
    return !std::isfinite(s.p) || !std::isfinite(s.v) || !std::isfinite(s.a) || std::abs(s.v) > V * (1 + 1e-12) ||
           std::abs(s.a) > A * (1 + 1e-12);
  };
  if (bad(from) || bad(to) || (!monotone && (from.p < lower_ || from.p > upper_ || to.p < lower_ || to.p > upper_))) {
    status_ = ProfileStatus::InvalidState;
    return;
  }
  sign_ = to.p < from.p ? -1.0 : 1.0;
  D_ = sign_ * (to.p - from.p);
  v0_ = sign_ * from.v;
  a0_ = sign_ * from.a;
  v1_ = sign_ * to.v;
  a1_ = sign_ * to.a;
  inv_a_ = 1 / A_;
  inv_j_ = 1 / J_;
  ranged_ = std::isfinite(lower_) || std::isfinite(upper_);
  // A range out of every valid member's reach (member_reach()) cannot bind: the family is the range-free one (its
  // sparser grid and refinement, docs/method.md §19.4).
  if (ranged_ && !monotone_) {
    const double reach = member_reach(lim);
    ranged_ = std::min(from.p, to.p) - reach < lower_ || std::max(from.p, to.p) + reach > upper_;
  }
  // Monotone mode: a boundary velocity against the direction leaves every member's velocity band (each member
  // starts at v0 and ends at v1, up to the integration's rounding), so no member is evaluated.
  if (monotone_ && (v0_ < -1e-12 * V_ || v1_ < -2e-12 * V_)) {
    status_ = ProfileStatus::NoMotion;
    return;
  }
}

/// Rest to rest (v0 = a0 = v1 = a1 = 0, D > 0) in closed form (docs/method.md §12.1). The no-cruise distance
/// d(vp) = vp·t_c(vp) grows with the peak velocity; t_c, the velocity change 0 → vp, is 2·√(vp/J), or
/// vp/A + A/J with a hold at A once vp > A²/J, or vp/A for J = ∞, so d = D at vp = (D²J/4)^(1/3),
/// A/2·(√(A²/J² + 4D/A) − A/J) or √(D·A). The fastest member has the largest valid peak,
/// vp* = min(V, that root), and the durations are [T(vp*), ∞): T(vp) = t_c(vp) + D/vp is continuous in vp
/// and unbounded as vp falls to 0. Family B adds only durations inside that interval. False (the grid
/// decides) when rounding leaves the member at vp* invalid.
bool JerkSegment::rest_to_rest() {
  if (!(D_ > 0) || v0_ != 0 || a0_ != 0 || v1_ != 0 || a1_ != 0) return false;
  double vp = 0;
  if (!std::isfinite(J_)) {
    vp = std::sqrt(D_ * A_);
  } else {
    vp = std::cbrt(D_ * D_ * J_ / 4);  // d = 2·vp·√(vp/J) = D without a hold (peak √(J·vp) ≤ A)
    if (vp > A_ * A_ * inv_j_) vp = A_ / 2 * (std::sqrt(A_ * A_ * inv_j_ * inv_j_ + 4 * D_ * inv_a_) - A_ * inv_j_);
  }
  const Member m = member(std::min(V_, vp));
  if (!(m.vp > 0) || !m.valid || !std::isfinite(m.T)) return false;
  members_.assign(1, m);
  best_ = 0;
  t_min_ = m.T;
  intervals_.assign(1, {m.T, kInf});
  rest_ = true;
  return true;
}

/// The slope at one peak: the cell bounds' arithmetic (slope_range()) on the degenerate cell [vp, vp].
NoCruiseSlope no_cruise_slope(double v0, double a0, double vp, double v1, double a1, double A, double J) {
  const Peak dep = peak(v0, a0, vp, 0, A, J, 1 / J), arr = peak(vp, 0, v1, a1, A, J, 1 / J);
  NoCruiseSlope s;
  s.dt = dep.dir / dep.b - arr.dir / arr.b;
  s.dd = slope_range(vp, vp, dep.dir, -arr.dir, {dep.b, dep.b, arr.b, arr.b}, 1 / J)[0];
  return s;
}

std::array<double, 2> JerkSegment::slope_bounds(double x0, double x1) const {
  const double xm = 0.5 * (x0 + x1);
  const double s1 = peak(v0_, a0_, xm, 0, A_, J_, inv_j_).dir, s2 = -peak(xm, 0, v1_, a1_, A_, J_, inv_j_).dir;
  const std::array<double, 4> b = {
      peak(v0_, a0_, x0, 0, A_, J_, inv_j_, s1).b, peak(v0_, a0_, x1, 0, A_, J_, inv_j_, s1).b,
      peak(x0, 0, v1_, a1_, A_, J_, inv_j_, -s2).b, peak(x1, 0, v1_, a1_, A_, J_, inv_j_, -s2).b};
  return slope_range(x0, x1, s1, s2, b, inv_j_);
}

void append_velocity_change(Profile& p, double s, double v0, double a0, double vt, double at, double A, double J) {
  append_change(p, s, velocity_change(v0, a0, vt, at, A, J, 1 / A, 1 / J));
}

void JerkSegment::change(Profile& p, double v0, double a0, double vt, double at) const {
  append_change(p, sign_, velocity_change(v0, a0, vt, at, A_, J_, inv_a_, inv_j_));
}

/// Family A, the member of peak velocity vp (mirrored) with a cruise of `cruise` seconds, in real coordinates:
/// velocity change (v0, a0) → (vp, 0), cruise, velocity change (vp, 0) → (v1, a1).
Profile JerkSegment::build(double vp, double cruise) const {
  Profile p;
  p.start = from_;
  change(p, v0_, a0_, vp, 0);
  p.departure = p.count;
  push(p, cruise, 0, 0);
  change(p, vp, 0, v1_, a1_);
  return p;
}

/// Family B, the one-sign member whose acceleration turns at am (mirrored) without passing 0 in between: velocity
/// change (v0, a0) → (vm, am), then one ramp am → a1 at the jerk limit (vm = v1 − (am + a1)·|a1 − am|/(2J)).
/// Family B′ (`ramp_first`), its time reverse: one ramp a0 → am, then the velocity change (vm, am) → (v1, a1)
/// (vm = v0 + (a0 + am)·|am − a0|/(2J)); its hold at ±A comes at the second extreme of the acceleration.
Profile JerkSegment::build_one_sign(double am, bool ramp_first, double hold) const {
  const double s = sign_;
  Profile p;
  p.start = from_;
  if (ramp_first) {  // as member_one_sign()
    const double r = std::abs(am - a0_) * inv_j_;
    push(p, r, s * (am >= a0_ ? J_ : -J_), s * a0_);
    push(p, hold, 0, s * am);
    p.departure = p.count;
    change(p, v0_ + (a0_ + am) * r * 0.5 + am * hold, am, v1_, a1_);
    return p;
  }
  const double r = std::abs(a1_ - am) * inv_j_;
  change(p, v0_, a0_, v1_ - (am + a1_) * r * 0.5 - am * hold, am);  // as member_one_sign()
  p.departure = p.count;
  push(p, hold, 0, s * am);
  push(p, r, s * (a1_ >= am ? J_ : -J_), s * am);
  return p;
}

/// Duration, distance and shape check of a member's no-cruise profile.
void JerkSegment::shape(const Profile& p, Member& m) const {
  double lo = 0, hi = 0, q_end = 0;
  sweep(p, m.t, q_end, lo, hi);
  m.d = sign_ * (q_end - from_.p);
  lo *= sign_;
  hi *= sign_;
  if (sign_ < 0) std::swap(lo, hi);
  const double tol = 1e-12 * V_;
  m.shape_ok = hi <= V_ + tol && lo >= -V_ - tol && (!monotone_ || lo >= -tol);
  // A profile whose velocity keeps the sign of D moves monotonically between the two (in-range) end positions.
  if (m.shape_ok && !monotone_ && lo < -tol && ranged_) {
    // The departure runs from the start; the arrival ends at the target whatever the cruise, so its positions are
    // those of the no-cruise profile shifted by the distance the cruise covers, (D − d) in mirrored coordinates.
    double qlo = kInf, qhi = -kInf;
    position_range(p, 0, p.departure, from_.p, from_.v, qlo, qhi);
    const KinState mid = p.after(p.departure);
    position_range(p, p.departure, p.count, mid.p + sign_ * (D_ - m.d), mid.v, qlo, qhi);
    const double ptol = 1e-12 * std::max(1.0, std::abs(lower_) + std::abs(upper_));
    m.shape_ok = qlo >= lower_ - ptol && qhi <= upper_ + ptol;
  }
}

double member_reach(const JointLimits& limits) {
  const double V = limits.max_velocity, A = limits.max_acceleration, J = limits.max_jerk;
  return V * (V / (2 * A) + (std::isfinite(J) ? 4 * A / J : 0.0)) * (1 + 1e-9);
}

/// True when no member of no-cruise time `t` [s] can leave the position range: each position lies within V·t of the
/// start (departure) or of the target (arrival), or between the two (the cruise). A sufficient test: shape() decides
/// the rest.
bool JerkSegment::clear_of_range(double t) const {
  if (!ranged_) return true;
  const double r = V_ * t;
  return from_.p - r >= lower_ && from_.p + r <= upper_ && to_.p - r >= lower_ && to_.p + r <= upper_;
}

/// A swept member's duration, distance and shape: its velocity band (and sign in monotone mode); outside monotone
/// mode a member whose velocity changes sign and that could reach the position range's ends is built by `rebuild`
/// and its positions checked (shape()).
template <class Rebuild>
void JerkSegment::band(double t, double d, double lo, double hi, Member& m, const Rebuild& rebuild) const {
  m.t = t;
  m.d = d;
  const double tol = 1e-12 * V_;
  m.shape_ok = hi <= V_ + tol && lo >= -V_ - tol && (!monotone_ || lo >= -tol);
  if (m.shape_ok && !monotone_ && lo < -tol && !clear_of_range(t)) shape(rebuild(), m);
}

JerkSegment::Member JerkSegment::member(double vp) const {
  Member m;
  m.vp = vp;
  Sweep s;
  s.v = s.lo = s.hi = v0_;
  advance_change(s, v0_, a0_, vp, 0, A_, J_, inv_a_, inv_j_);
  advance_change(s, vp, 0, v1_, a1_, A_, J_, inv_a_, inv_j_);
  band(s.t, s.d, s.lo, s.hi, m, [&] { return build(vp, 0); });
  const double scale = 1e-13 * std::max({1.0, D_, std::abs(m.d)});
  if (vp > 0) {
    m.T = m.t + std::max(0.0, D_ - m.d) / vp;
    m.valid = m.shape_ok && m.d <= D_ + scale;
  } else if (vp < 0) {
    m.T = m.t + std::max(0.0, m.d - D_) / -vp;
    m.valid = m.shape_ok && m.d >= D_ - scale;
  } else {  // vp = 0: stopping and waiting covers d only
    m.T = std::abs(m.d - D_) <= scale ? m.t : kInf;
    m.valid = m.shape_ok;
  }
  return m;
}

JerkSegment::Member JerkSegment::member_one_sign(double am, bool ramp_first, double hold) const {
  Member m;
  m.vp = am;
  m.one_sign = true;
  m.ramp_first = ramp_first;
  m.hold = hold;
  Sweep s;
  s.v = s.lo = s.hi = v0_;
  if (ramp_first) {  // the phases of build_one_sign()
    const double r = std::abs(am - a0_) * inv_j_;
    advance(s, r, am >= a0_ ? J_ : -J_, a0_, inv_j_);
    advance(s, hold, 0, am, inv_j_);
    advance_change(s, v0_ + (a0_ + am) * r * 0.5 + am * hold, am, v1_, a1_, A_, J_, inv_a_, inv_j_);
  } else {
    const double r = std::abs(a1_ - am) * inv_j_;
    advance_change(s, v0_, a0_, v1_ - (am + a1_) * r * 0.5 - am * hold, am, A_, J_, inv_a_, inv_j_);
    advance(s, hold, 0, am, inv_j_);
    advance(s, r, a1_ >= am ? J_ : -J_, am, inv_j_);
  }
  band(s.t, s.d, s.lo, s.hi, m, [&] { return build_one_sign(am, ramp_first, hold); });
  m.T = m.t;
  m.valid = m.shape_ok && std::abs(m.d - D_) <= 1e-11 * std::max(1.0, D_);
  return m;
}

/// The member of the one-sign family (B′ when `ramp_first`) with `hold` seconds at am whose am solves d(am) = D
/// nearest `near`: a bracket grown from A/512 by doubling on both sides, then the Illinois method (not valid when
/// none is found).
JerkSegment::Member JerkSegment::hold_root(double near, double hold, bool ramp_first) const {
  const Member c = member_one_sign(near, ramp_first, hold);
  if (std::abs(c.d - D_) <= 1e-13 * std::max(1.0, D_)) return c;
  for (double step = A_ / 512; step < 4 * A_; step *= 2)
    for (const double sg : {-1.0, 1.0}) {
      const double x = std::clamp(near + sg * step, -A_, A_);
      if (x == near) continue;
      const Member m = member_one_sign(x, ramp_first, hold);
      if (!straddles(c, m)) continue;
      return member_one_sign(sg < 0 ? root(m, c) : root(c, m), ramp_first, hold);
    }
  return {};  // not valid
}

/// The parameter in (lo.vp, hi.vp) where the no-cruise distance equals D (Illinois method), returned on the side
/// whose member is valid (family A: the cruise that completes D is ≥ 0).
double JerkSegment::root(Member lo, Member hi) const {
  const auto at = [&](double x) { return lo.one_sign ? member_one_sign(x, lo.ramp_first, lo.hold) : member(x); };
  const auto b = illinois(
      lo, hi, at, [&](const Member& m) { return m.d - D_; }, 0.0, 100, 1e-15 * V_);
  if (b.hit != 0) return (b.hit < 0 ? b.lo : b.hi).vp;
  if (lo.one_sign) return std::abs(b.lo.d - D_) <= std::abs(b.hi.d - D_) ? b.lo.vp : b.hi.vp;
  return member(b.lo.vp).valid ? b.lo.vp : b.hi.vp;
}

/// True when d − D changes sign strictly between a and b (a member at a root, |d − D| ≤ 1e-13·D, does not).
bool JerkSegment::crosses(const Member& a, const Member& b) const {
  return a.shape_ok && b.shape_ok && straddles(a, b);
}

bool JerkSegment::straddles(const Member& a, const Member& b) const {
  const double tol = 1e-13 * std::max(1.0, D_), fa = a.d - D_, fb = b.d - D_;
  return (fa < -tol && fb > tol) || (fa > tol && fb < -tol);
}

/// Inserts the members strictly between grid neighbours a and b that the duration intervals need: the root of
/// d(vp) = D where the cruise changes sign, and, where d(vp) may cross D in between — by the bounds of d′ on the
/// cell (slope_bounds(), docs/method.md §19.4), a bulge past D between valid members or a dip below it between
/// others — the midpoint, recursively.
void JerkSegment::refine(const Member& a, const Member& b, int depth) {
  if (members_.size() + 4 > kMembers) {  // the member slots are full: the rest of the cell is not looked at
    cut_short_ |= kSlotsFull;
    return;
  }
  if (depth > 12) {  // a cell of 2^-13 grid spacing: narrower features are not resolved
    cut_short_ |= kDepthLimit;
    return;
  }
  if (crosses(a, b)) {  // the root, and what lies on either side of it (a bulge may touch the valid side)
    const Member r = member(root(a, b));
    // A root at an end of the cell: the crossing is that end's own rounding (where d is steep, neighbouring
    // floats' d differ by more than the 1e-13 of straddles()), nothing lies between.
    if (!(r.vp > a.vp && r.vp < b.vp)) return;
    refine(a, r, depth + 1);
    if (members_.size() < kMembers) members_.push_back(r);
    refine(r, b, depth + 1);
    return;
  }
  if (a.vp >= rising_from_ || !(b.vp > a.vp)) return;  // d increases here (or no cell): no valid stretch inside
  if (!a.shape_ok || !b.shape_ok) return;
  // A member of vp > 0 is valid below D (the cruise covers the rest), one of vp < 0 above it (0 is a grid member).
  // Nothing to find inside when d provably stays on the side of D its ends are on: below D between two valid
  // members of vp > 0 or two others of vp < 0, above it otherwise.
  const double tol = 1e-13 * std::max(1.0, D_), h = b.vp - a.vp;
  const auto [lo, hi] = slope_bounds(a.vp, b.vp);
  const bool below = (a.vp + b.vp > 0) == (a.valid && b.valid);
  if (below ? top(a.d, b.d, h, lo, hi) <= D_ + tol : -top(-a.d, -b.d, h, -hi, -lo) >= D_ - tol) return;
  const Member mid = member(0.5 * (a.vp + b.vp));
  refine(a, mid, depth + 1);
  if (members_.size() < kMembers) members_.push_back(mid);
  refine(mid, b, depth + 1);
}

/// Family B (B′ when `ramp_first`): its members that reach the target, from the roots of the closed forms of
/// one_sign_candidates() in two orientations — B's change rising first (the states as they are) or falling first
/// (every sign flipped, am = −x); B′ as B of the reversed problem from (v1, −a1) to (v0, −a0) (am = −x),
/// rising or falling — and the direct change (am = a1); a candidate counts when its member, swept, is valid
/// (within the limits, |d − D| ≤ 1e-11·max(1, D)).
void JerkSegment::add_one_sign(bool ramp_first) {
  boost::container::static_vector<double, 2 * 16 + 1> am;  // two orientations' candidates, the direct change
  for (const double s : {1.0, -1.0}) {
    Candidates x;
    if (ramp_first)
      one_sign_candidates(s * v1_, -s * a1_, s * v0_, -s * a0_, s * D_, A_, J_, x);
    else
      one_sign_candidates(s * v0_, s * a0_, s * v1_, s * a1_, s * D_, A_, J_, x);
    for (const double c : x)
      if (am.size() < am.capacity()) am.push_back(ramp_first ? -s * c : s * c);
  }
  if (!ramp_first && am.size() < am.capacity()) am.push_back(a1_);
  std::sort(am.begin(), am.end());
  // Candidates within 1e-12·A of each other are one root (found in two orientations, or the two sides of a fold):
  // the member closest to d = D stands for them.
  for (std::size_t i = 0; i < am.size();) {
    Member best;
    std::size_t k = i;
    for (; k < am.size() && am[k] - am[i] <= 1e-12 * A_; ++k) {
      const Member r = member_one_sign(am[k], ramp_first);
      if (r.valid && (!best.valid || std::abs(r.d - D_) < std::abs(best.d - D_))) best = r;
    }
    i = k;
    if (!best.valid) continue;
    // The closed forms round differently from the sweep: two secant steps on the swept d bring the member to the
    // sweep's own root (hold tracks start from it, and their first step compares durations to the last digits).
    for (int it = 0; it < 2 && best.d != D_; ++it) {
      const Member n = member_one_sign(best.vp + 1e-9 * A_, ramp_first);
      if (n.d == best.d) break;
      const Member r = member_one_sign(best.vp - (best.d - D_) * (n.vp - best.vp) / (n.d - best.d), ramp_first);
      if (!r.valid || !(std::abs(r.d - D_) < std::abs(best.d - D_))) break;
      best = r;
    }
    if (one_sign_.size() == one_sign_.capacity()) {
      cut_short_ |= kSlotsFull;
      break;
    }
    one_sign_.push_back(best);
  }
}

/// Orders the one-sign members by duration, fastest first, and keeps one of each duration (1e-12 relative): a profile
/// whose hold is at neither extreme is both a member of B and of B′, and the first kTracks members are the ones
/// traced. Each adds its duration as an interval of its own.
void JerkSegment::settle_one_sign() {
  // std::sort, not stable_sort (which allocates a buffer): the order is total, so deterministic.
  std::sort(one_sign_.begin(), one_sign_.end(), [](const Member& a, const Member& b) {
    return a.T != b.T ? a.T < b.T : (a.ramp_first != b.ramp_first ? b.ramp_first : a.vp < b.vp);
  });
  std::size_t w = 0;
  for (std::size_t i = 0; i < one_sign_.size(); ++i)
    if (w == 0 || one_sign_[i].T - one_sign_[w - 1].T > 1e-12 * one_sign_[i].T) one_sign_[w++] = one_sign_[i];
  one_sign_.resize(w);
  for (const Member& m : one_sign_) add_interval(m.T, m.T);
  if (!one_sign_.empty() && one_sign_[0].T < t_min_) {
    t_min_ = one_sign_[0].T;
    best_ = 0;
    best_one_sign_ = true;
  }
}

/// Extends one-sign member i (B or B′, isolated) by a hold of h seconds at its free extreme am, h = 4^-k·T for
/// k = 9 … 0 (T the member's duration): am re-solved from d = D near the previous one (hold_root()). Along such a
/// branch the duration is continuous in h, so every duration between two consecutive members is some hold's; the
/// track stops at the first hold without a valid member or with a duration below the minimal one
/// (docs/method.md §12.1).
void JerkSegment::extend_one_sign(std::size_t i, std::size_t merged) const {
  Track& tr = tracks_[i];
  tr.m.clear();
  // Durations family A takes already need no track: a member inside one of A's intervals is skipped, and a track
  // ends where it enters one (the first `merged` intervals, merged before any track: the one-sign points alone have
  // lower = upper).
  const auto covered = [&](double T) {
    for (std::size_t k = 0; k < merged; ++k)
      if (intervals_[k][0] < intervals_[k][1] && T >= intervals_[k][0] && T <= intervals_[k][1]) return true;
    return false;
  };
  Member prev = one_sign_[i];
  if (covered(prev.T)) return;
  tr.m.push_back(prev);
  for (std::size_t k = kHolds - 1; k < kHolds; --k) {
    const Member m = hold_root(prev.vp, one_sign_[i].T * std::ldexp(1.0, -2 * static_cast<int>(k)), prev.ramp_first);
    if (!m.valid || !(m.T >= t_min_) || std::abs(m.T - prev.T) > kHoldStep * one_sign_[i].T) break;
    // One branch between the two: the member of the middle hold lies between them in am and in duration (a root
    // that jumps to another branch where two roots merge — a fold — fails this and ends the track; so does a step
    // in duration of more than kHoldStep of the member's, where the branch bends too fast to follow).
    const Member mid = hold_root(0.5 * (prev.vp + m.vp), 0.5 * (prev.hold + m.hold), prev.ramp_first);
    const auto between = [](double x, double a, double b) { return x >= std::min(a, b) && x <= std::max(a, b); };
    if (!mid.valid || !between(mid.vp, prev.vp, m.vp) || !between(mid.T, prev.T, m.T)) break;
    add_interval(std::min(prev.T, m.T), std::max(prev.T, m.T));
    tr.m.push_back(m);
    prev = m;
    if (covered(m.T)) break;
  }
}

/// Traces the one-sign members' tracks if that is still pending, and merges their durations into the intervals.
void JerkSegment::traced() const {
  if (!tracks_pending_) return;
  tracks_pending_ = false;
  const std::size_t before = intervals_.size();
  for (std::size_t i = 0; i < one_sign_.size() && i < kTracks; ++i) extend_one_sign(i, before);
  if (intervals_.size() != before) merge_intervals();
}

/// True when a pending track may hold a duration in [lo, hi]: one of its durations lies within kHolds·kHoldStep of
/// its member's, above it.
bool JerkSegment::may_trace(double lo, double hi) const {
  if (!tracks_pending_) return false;
  for (std::size_t i = 0; i < one_sign_.size() && i < kTracks; ++i) {
    const double T = one_sign_[i].T;
    if (T <= hi && T * (1 + kHolds * kHoldStep) + 1e-12 >= lo) return true;
  }
  return false;
}

/// A profile of duration T from a one-sign track: the hold between two consecutive members whose durations bracket T,
/// by bisection on the hold (am re-solved at each), then built with the hold that makes the duration exactly T.
bool JerkSegment::with_hold(double T, Profile& out) const {
  for (std::size_t t = 0; t < kTracks && t < one_sign_.size(); ++t) {
    const Track& tr = tracks_[t];
    for (std::size_t i = 0; i + 1 < tr.m.size(); ++i) {
      Member lo = tr.m[i], hi = tr.m[i + 1];
      if (T < std::min(lo.T, hi.T) || T > std::max(lo.T, hi.T)) continue;
      const double s = lo.T <= hi.T ? 1.0 : -1.0;  // T rises with the hold (s = 1) or falls
      for (int it = 0; it < 100 && std::abs(hi.T - lo.T) > 1e-15 * T; ++it) {
        const Member m = hold_root(0.5 * (lo.vp + hi.vp), 0.5 * (lo.hold + hi.hold), lo.ramp_first);
        if (!m.valid) break;
        (s * (m.T - T) < 0 ? lo : hi) = m;
      }
      const Member& m = std::abs(lo.T - T) <= std::abs(hi.T - T) ? lo : hi;
      const Profile p = build_one_sign(m.vp, m.ramp_first, std::max(0.0, m.hold + (T - m.T)));
      if (reaches(p) && std::abs(p.duration() - T) <= 1e-12 * T) {
        out = p;
        return true;
      }
    }
  }
  return false;
}

double JerkSegment::fastest_at(const KinState& from, const KinState& to) const {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  if (status_ != ProfileStatus::Ok) return kNaN;
  JointLimits lim;
  lim.lower = lower_;
  lim.upper = upper_;
  lim.max_velocity = V_;
  lim.max_acceleration = A_;
  lim.max_jerk = J_;
  const JerkSegment other(from, to, lim, monotone_, Unevaluated{});
  if (other.status_ != ProfileStatus::Ok || other.sign_ != sign_) return kNaN;
  if (best_one_sign_) return other.one_sign_root_near(one_sign_[best_].vp, one_sign_[best_].ramp_first);
  const Member& m = members_[best_];
  if (m.vp == 0) return kNaN;     // stopping and waiting: its duration depends on d = D exactly
  if (m.T - m.t > 1e-12 * m.T) {  // a cruise: the peak velocity stays
    const Member o = other.member(m.vp);
    return o.valid ? o.T : kNaN;
  }
  return other.root_near(m.vp);
}

/// The duration of the family-A member whose d = D nearest `vp`: at most 4 Newton steps on d′ (no_cruise_slope())
/// until |d − D| ≤ 1e-12·max(1, D), the peak kept within ±V (past V: the cruise at V completes D); NaN where the
/// member leaves its limits or the steps do not converge.
double JerkSegment::root_near(double vp) const {
  const double tol = 1e-12 * std::max(1.0, D_);
  for (int it = 0; it < 5; ++it) {
    const Member m = member(vp);
    if (!m.shape_ok || !std::isfinite(m.d)) break;
    if (std::abs(m.d - D_) <= tol) return m.t;
    if (m.valid && vp == V_) return m.T;  // the root moved past V: the cruise at V completes D
    if (it == 4) break;
    const double slope = no_cruise_slope(v0_, a0_, vp, v1_, a1_, A_, J_).dd;
    if (!(std::abs(slope) > 0) || !std::isfinite(slope)) break;
    vp = std::clamp(vp - (m.d - D_) / slope, -V_, V_);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

/// The duration of the one-sign member (B′ when `ramp_first`) whose d = D nearest `am` (secant steps from am and
/// am + 1e-7·A, at most 4, until the member is valid: |d − D| ≤ 1e-11·max(1, D)); NaN where none is found so.
double JerkSegment::one_sign_root_near(double am, bool ramp_first) const {
  Member a = member_one_sign(am, ramp_first);
  if (a.valid) return a.T;
  Member b = member_one_sign(am + (am > 0 ? -1e-7 : 1e-7) * A_, ramp_first);
  for (int it = 0; it < 4; ++it) {
    if (!std::isfinite(a.d) || !std::isfinite(b.d) || a.d == b.d) break;
    const double x = std::clamp(b.vp - (b.d - D_) * (b.vp - a.vp) / (b.d - a.d), -A_, A_);
    a = b;
    b = member_one_sign(x, ramp_first);
    if (b.valid) return b.T;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

/// True when `p` ends on the target state up to the solves' rounding: 1e-9·max(1, D) [rad], 1e-9·V, 1e-9·A.
bool JerkSegment::reaches(const Profile& p) const {
  const KinState e = p.end();
  return std::abs(e.p - to_.p) <= 1e-9 * std::max(1.0, D_) && std::abs(e.v - to_.v) <= 1e-9 * V_ &&
         (!std::isfinite(J_) || std::abs(e.a - to_.a) <= 1e-9 * A_);
}

void JerkSegment::add_interval(double lo, double hi) const {
  if (intervals_.size() < intervals_.capacity())
    intervals_.push_back({lo, hi});
  else
    cut_short_ |= kSlotsFull;
}

void JerkSegment::evaluate() {
  // The grid: 0, linear up to V (and a geometric tail towards 0); mirrored to negative vp outside monotone mode.
  std::array<double, kMembers> grid;  // the first n set below
  std::size_t n = 0;
  // The kinks of d(vp): where a velocity change is a direct ramp of the acceleration (its cheapest), d has a local
  // minimum that can dip below D between two grid members that both overshoot (a narrow valid stretch around the
  // start's or the target's velocity): vp = v0 + a0·|a0|/(2J) and vp = v1 − a1·|a1|/(2J) (mirrored; J = ∞: v0,
  // v1).
  const double kinks[2] = {std::isfinite(J_) ? v0_ + a0_ * std::abs(a0_) / (2 * J_) : v0_,
                           std::isfinite(J_) ? v1_ - a1_ * std::abs(a1_) / (2 * J_) : v1_};
  // Above both kinks (and 0) both velocity changes run towards vp, and d(vp) increases (docs/method.md §19.4): its
  // valid members there are one stretch [rising_from_, root], whose durations are [T(root), T(rising_from_)] as T
  // falls with vp. So that stretch needs only its ends and the root: the grid stops at rising_from_, then V. Below it
  // the cells' bounds of d′ find what lies between grid members (refine()), and a member's velocity band changes only
  // at the kinks and ±V — except outside monotone mode with a position range: a member's positions change with vp
  // inside a cell, so there the grid keeps every linear member and a geometric tail towards 0 (the slow members).
  const bool positions = !monotone_ && ranged_;
  rising_from_ = positions ? kInf : std::max({0.0, kinks[0], kinks[1]});
  const std::size_t tail = positions ? kGeometric : 0;
  const double unit = V_ / static_cast<double>(kLinear);
  if (!monotone_) {
    for (std::size_t i = kLinear; i >= 1; --i) grid[n++] = -unit * static_cast<double>(i);
    for (std::size_t k = 1; k <= tail; ++k) grid[n++] = -unit * kHalves[k];
  }
  grid[n++] = 0;
  for (std::size_t k = tail; k >= 1; --k) grid[n++] = unit * kHalves[k];
  for (std::size_t i = 1; i <= kLinear; ++i)
    if (unit * static_cast<double>(i) < rising_from_ || i == kLinear) grid[n++] = unit * static_cast<double>(i);
  for (const double kink : kinks)
    if (kink > (monotone_ ? 0.0 : -V_) && kink < V_) grid[n++] = kink;
  std::sort(grid.begin(), grid.begin() + static_cast<std::ptrdiff_t>(n));

  // Members, with the zero-cruise roots inserted between the grid members that bracket one.
  members_.clear();
  Member prev;
  for (std::size_t i = 0; i < n; ++i) {
    if (members_.size() + 4 > kMembers) {
      cut_short_ |= kSlotsFull;
      break;
    }
    const Member m = member(grid[i]);
    if (i > 0) refine(prev, m, 0);
    if (members_.size() < kMembers) members_.push_back(m);
    prev = m;
  }
  // Durations: between two consecutive valid members every duration between theirs (continuity in vp);
  // a valid member alone gives its own; stopping at vp = 0 with nothing left to cover gives [t, ∞).
  intervals_.clear();
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const Member& m = members_[i];
    if (!m.valid) continue;
    if (m.T < t_min_) {
      t_min_ = m.T;
      best_ = i;
    }
    if (m.vp == 0 && std::isfinite(m.T)) add_interval(m.T, kInf);
    if (std::isfinite(m.T)) add_interval(m.T, m.T);
    if (i + 1 < members_.size() && members_[i + 1].valid)
      add_interval(std::min(m.T, members_[i + 1].T), std::max(m.T, members_[i + 1].T));
  }
  // Families B and B′ (jerk-limited only): each root of d(am) = D is a member reaching the target, with its own
  // duration (an isolated point among the durations).
  one_sign_.clear();
  if (std::isfinite(J_)) {
    add_one_sign(false);
    add_one_sign(true);
    settle_one_sign();
    tracks_pending_ = !one_sign_.empty();  // traced when first needed (traced())
  }
  if (!std::isfinite(t_min_)) {
    status_ = ProfileStatus::NoMotion;
    intervals_.clear();
    tracks_pending_ = false;
    return;
  }
  merge_intervals();
  // Tracks add at most kTracks·kHolds intervals: where they might not fit, trace now, so that cut_short() is final
  // without tracing.
  if (tracks_pending_ && intervals_.size() + kTracks * kHolds > intervals_.capacity()) traced();
}

/// Sorts the intervals and merges those that overlap.
void JerkSegment::merge_intervals() const {
  std::sort(intervals_.begin(), intervals_.end());
  std::size_t w = 0;
  for (std::size_t i = 0; i < intervals_.size(); ++i) {
    if (w > 0 && intervals_[i][0] <= intervals_[w - 1][1])
      intervals_[w - 1][1] = std::max(intervals_[w - 1][1], intervals_[i][1]);
    else
      intervals_[w++] = intervals_[i];
  }
  intervals_.resize(w);
}

bool JerkSegment::admits(double duration) const {
  const auto scan = [&] {
    for (std::size_t i = 0; i < intervals_.size(); ++i)
      if (duration >= intervals_[i][0] && duration <= intervals_[i][1]) return true;
    return false;
  };
  if (scan()) return true;
  if (!may_trace(duration, duration)) return false;
  traced();
  return scan();
}

double JerkSegment::next_admitted(double duration) const {
  const auto scan = [&] {
    for (std::size_t i = 0; i < intervals_.size(); ++i)
      if (duration <= intervals_[i][1]) return std::max(duration, intervals_[i][0]);
    return kInf;
  };
  const double next = scan();
  if (!(next > duration) || !may_trace(duration, next)) return next;  // a track could only add durations below next
  traced();
  return scan();
}

Profile JerkSegment::fastest() const {
  if (best_one_sign_) return build_one_sign(one_sign_[best_].vp, one_sign_[best_].ramp_first);
  const Member& m = members_[best_];
  return build(m.vp, m.T - m.t);
}

Profile JerkSegment::with_duration(double T, ProfileStatus* status) const {
  const auto fail = [&](ProfileStatus s) {
    if (status) *status = s;
    return Profile{};
  };
  if (status_ != ProfileStatus::Ok) return fail(status_);
  if (!(T >= t_min_) || !std::isfinite(T)) return fail(ProfileStatus::DurationBlocked);
  // d(vp) + vp·(T − t(vp)) − D: the distance error of the member of vp whose cruise makes the duration T.
  const auto g = [&](const Member& m) { return m.d + m.vp * (T - m.t) - D_; };
  const auto accept = [&](const Member& m, Profile& out) {
    if (!m.shape_ok || T - m.t < -1e-12 * T) return false;
    const Profile p = build(m.vp, std::max(0.0, T - m.t));
    const bool ok = reaches(p);
    if (ok) out = p;
    return ok;
  };
  // The root of g between members a and b whose durations bracket T (g(a) = vp_a·(T − T_a) changes sign): the
  // Illinois method (illinois()) until |g| ≤ 1e-14·max(1, D) [rad] (the built profile then ends within that distance
  // of the target; reaches() allows 1e-9) or the bracket is an ulp wide.
  const double gtol = 1e-14 * std::max(1.0, D_);
  const auto solve_in = [&](const Member& lo, const Member& hi, Profile& result) {
    const auto at = [&](double x) { return member(x); };
    const auto b = illinois(lo, hi, at, g, gtol, 200, 1e-16 * V_);
    return accept(std::abs(b.flo) <= std::abs(b.fhi) ? b.lo : b.hi, result) || accept(b.lo, result) ||
           accept(b.hi, result);
  };
  Profile out;
  if (rest_ && T > t_min_) {  // the peak in [D/T, vp*]: T(D/T) = t_c + T > T, T(vp*) = t_min < T
    const Member slow = member(D_ / T);
    if (slow.valid && slow.T >= T) (void)solve_in(slow, members_[0], out);
  }
  for (std::size_t i = 0; i < one_sign_.size(); ++i)  // an isolated duration of family B or B′
    if (one_sign_[i].T == T)
      if (const Profile p = build_one_sign(one_sign_[i].vp, one_sign_[i].ramp_first); reaches(p)) {
        out = p;
        break;
      }
  for (std::size_t i = 0; i < members_.size() && out.count == 0; ++i) {
    const Member& a = members_[i];
    if (!a.valid) continue;
    // a member of (nearly) this duration: its cruise made T exactly (solving next to it can fail where the
    // member is a pure cruise, vp = v0 = v1, and T is an ulp off its own duration)
    if (std::abs(a.T - T) <= 1e-12 * T && accept(a, out)) break;
    if (a.vp == 0 && std::isfinite(a.T) && T >= a.T && accept(a, out)) break;  // stop, wait, go
    if (i + 1 >= members_.size() || !members_[i + 1].valid) continue;
    const Member& b = members_[i + 1];
    if (T < std::min(a.T, b.T) || T > std::max(a.T, b.T)) continue;
    if (solve_in(a, b, out)) break;
    // The cell's interior failed (d may touch D inside it): look at it on a finer grid of members.
    constexpr int kSplit = 16;
    Member prev = a;
    for (int q = 1; q <= kSplit && out.count == 0; ++q) {
      const Member m = q == kSplit ? b : member(a.vp + (b.vp - a.vp) * q / kSplit);
      if (prev.valid && m.valid && T >= std::min(prev.T, m.T) && T <= std::max(prev.T, m.T))
        (void)solve_in(prev, m, out);
      prev = m;
    }
    if (out.count != 0) break;
  }
  if (out.count == 0 && T > t_min_) {  // a one-sign member's hold
    if (may_trace(T, T)) traced();
    (void)with_hold(T, out);
  }
  if (out.count == 0 && !(D_ == 0 && from_.v == 0 && from_.a == 0 && to_.v == 0 && to_.a == 0))
    return fail(ProfileStatus::DurationBlocked);
  if (out.count == 0) {  // no motion at all: hold for T
    out.start = from_;
    push(out, T, 0, 0);
  }
  if (status) *status = ProfileStatus::Ok;
  return out;
}

}  // namespace armtraj::trajectory
