#include "armtraj/trajectory/polynomial.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace armtraj::trajectory {

Segment cubic(double q0, double qf, double v0, double vf, double T) {
  const double D = qf - q0;
  Segment s;
  s.duration = T;
  s.c = {q0, v0, 3 * D / (T * T) - (2 * v0 + vf) / T, -2 * D / (T * T * T) + (v0 + vf) / (T * T), 0, 0};
  return s;
}

Segment quintic(double q0, double qf, double v0, double vf, double a0, double af, double T) {
  const double D = qf - q0, T2 = T * T, T3 = T2 * T;
  Segment s;
  s.duration = T;
  s.c = {q0,
         v0,
         a0 / 2,
         (20 * D - (8 * vf + 12 * v0) * T - (3 * a0 - af) * T2) / (2 * T3),
         (-30 * D + (14 * vf + 16 * v0) * T + (3 * a0 - 2 * af) * T2) / (2 * T3 * T),
         (12 * D - 6 * (vf + v0) * T + (af - a0) * T2) / (2 * T3 * T2)};
  return s;
}

namespace {

/// Polynomial p(τ) = Σ p[k] τ^k of degree ≤ 4 evaluated with its derivative.
struct P {
  double k[5];
  int n;
  [[nodiscard]] double f(double t) const {
    double r = k[n];
    for (int i = n - 1; i >= 0; --i) r = r * t + k[i];
    return r;
  }
  [[nodiscard]] double df(double t) const {
    double r = n * k[n];
    for (int i = n - 1; i >= 1; --i) r = r * t + i * k[i];
    return r;
  }
};

/// Root of the monotone p on [lo, hi] with p(lo)·p(hi) < 0: Newton steps kept inside the bracket,
/// bisection when a step leaves it, until a step or the bracket is below `rel`·(1 + |x|).
double bracketed_root(const P& p, double lo, double hi, double flo, double rel = 1e-13) {
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < 80; ++it) {
    const double fx = p.f(x);
    if (fx == 0) return x;
    if ((fx < 0) == (flo < 0))
      lo = x;
    else
      hi = x;
    const double d = p.df(x);
    double xn = d != 0 ? x - fx / d : 0.5 * (lo + hi);
    if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
    // A root of a derivative locates an extremum: an error δ in t changes the peak by O(δ²), so
    // δ ≤ 1e-13·(1 + |t|) is far below rounding of the peak value itself.
    if (std::abs(xn - x) <= rel * (1 + std::abs(x)) || hi - lo <= rel * (1 + std::abs(x))) return xn;
    x = xn;
  }
  return x;
}

/// Roots in (lo, hi) of p given the sorted critical points cps (roots of p') in (lo, hi), to `rel` (bracketed_root).
int roots_between(const P& p, double lo, double hi, const double* cps, int ncp, double* out, double rel = 1e-13) {
  int n = 0;
  double a = lo, fa = p.f(lo);
  for (int i = 0; i <= ncp; ++i) {
    const double b = i < ncp ? cps[i] : hi;
    const double fb = p.f(b);
    if (fb == 0 && i < ncp) {
      out[n++] = b;
    } else if ((fa < 0 && fb > 0) || (fa > 0 && fb < 0)) {
      out[n++] = bracketed_root(p, a, b, fa, rel);
    }
    a = b;
    fa = fb;
  }
  return n;
}

/// Roots of c0 + c1 τ + c2 τ² in (lo, hi), sorted (numerically stable quadratic formula).
int quad_roots(double c0, double c1, double c2, double lo, double hi, double* out) {
  int n = 0;
  auto push = [&](double x) {
    if (x > lo && x < hi) out[n++] = x;
  };
  const double X = std::max(std::abs(lo), std::abs(hi));
  const double scale = std::abs(c0) + std::abs(c1) * X + std::abs(c2) * X * X;
  if (std::abs(c2) * X * X <= 1e-14 * scale) {
    if (c1 != 0) push(-c0 / c1);
    return n;
  }
  const double disc = c1 * c1 - 4 * c2 * c0;
  if (disc < 0) return 0;
  const double sq = std::sqrt(disc);
  const double qv = -0.5 * (c1 + std::copysign(sq, c1));
  double r1 = qv / c2, r2 = qv != 0 ? c0 / qv : r1;
  if (r1 > r2) std::swap(r1, r2);
  push(r1);
  if (r2 != r1) push(r2);
  return n;
}

struct Chain {
  P pos, vel, acc, jer;
  double jr[2];
  int njr = 0;  // jerk roots  → acceleration extrema
  double ar[3];
  int nar = 0;  // acc roots   → velocity extrema
  double vr[4];
  int nvr = 0;  // vel roots   → position extrema
};

void make_polys(const Segment& s, Chain& ch) {
  const auto& c = s.c;
  ch.vel = P{{c[1], 2 * c[2], 3 * c[3], 4 * c[4], 5 * c[5]}, 4};
  ch.acc = P{{2 * c[2], 6 * c[3], 12 * c[4], 20 * c[5], 0}, 3};
  ch.jer = P{{6 * c[3], 24 * c[4], 60 * c[5], 0, 0}, 2};
}

/// Real roots in (0, T) of the cubic p (p.n == 3) in closed form (Cardano / trigonometric, on the
/// scaled variable u = τ/T), each polished by two Newton steps; sorted. Used by within_limits(),
/// which also evaluates q̇ at the jerk roots, so a near-double root the closed form might merge
/// cannot hide a velocity peak (a missed pair of roots lies next to a jerk root).
int cubic_roots(const P& p, double T, double* out) {
  const double a0 = p.k[0], a1 = p.k[1] * T, a2 = p.k[2] * T * T, a3 = p.k[3] * T * T * T;
  const double scale = std::abs(a0) + std::abs(a1) + std::abs(a2) + std::abs(a3);
  double u[3];
  int n = 0;
  if (scale == 0) return 0;
  if (std::abs(a3) <= 1e-12 * scale) {
    n = quad_roots(a0, a1, a2, 0.0, 1.0, u);
  } else {
    const double b = a2 / a3, c = a1 / a3, d = a0 / a3;
    const double pp = c - b * b / 3, qq = 2 * b * b * b / 27 - b * c / 3 + d;
    const double disc = qq * qq / 4 + pp * pp * pp / 27;
    if (disc > 0) {
      const double sq = std::sqrt(disc);
      const double A = std::cbrt(-qq / 2 + (qq <= 0 ? sq : -sq));
      const double y = A != 0 ? A - pp / (3 * A) : 0.0;
      u[n++] = y - b / 3;
    } else {
      const double r = std::sqrt(std::max(0.0, -pp / 3));
      const double arg = r > 0 ? std::clamp(-qq / (2 * r * r * r), -1.0, 1.0) : 0.0;
      const double phi = std::acos(arg) / 3;
      for (int k = 0; k < 3; ++k) u[n++] = 2 * r * std::cos(phi - 2.0943951023931957 * k) - b / 3;
    }
  }
  int m = 0;
  for (int i = 0; i < n; ++i) {
    double x = u[i] * T;
    for (int it = 0; it < 2; ++it) {
      const double d = p.df(x);
      if (d != 0) x -= p.f(x) / d;
    }
    if (x > 0 && x < T) out[m++] = x;
  }
  std::sort(out, out + m);
  return m;
}

/// Range of the Bernstein coefficients of Σ_k a_k u^k (degree n ≤ 5) on u ∈ [0, 1]: by the convex
/// hull property the polynomial stays inside it.
template <int N>
struct BernsteinTable {  // w[i][k] = C(i, k) / C(N, k)
  double w[N + 1][N + 1]{};
  constexpr BernsteinTable() {
    double C[N + 1][N + 1]{};
    for (int i = 0; i <= N; ++i) {
      C[i][0] = 1;
      for (int k = 1; k <= i; ++k) C[i][k] = C[i - 1][k - 1] + (k <= i - 1 ? C[i - 1][k] : 0);
    }
    for (int i = 0; i <= N; ++i)
      for (int k = 0; k <= i; ++k) w[i][k] = C[i][k] / C[N][k];
  }
};

template <int N>
void bernstein_hull(const double* a, double& lo, double& hi) {
  static constexpr BernsteinTable<N> tab{};
  lo = hi = a[0];
  for (int i = 1; i <= N; ++i) {
    double b = 0;
    for (int k = 0; k <= i; ++k) b += tab.w[i][k] * a[k];
    lo = std::min(lo, b);
    hi = std::max(hi, b);
  }
}

/// Bernstein coefficients of Σ_k a_k u^k (degree N) on [0, 1].
template <int N>
void to_bernstein(const double* a, double* b) {
  static constexpr BernsteinTable<N> tab{};
  for (int i = 0; i <= N; ++i) {
    double x = 0;
    for (int k = 0; k <= i; ++k) x += tab.w[i][k] * a[k];
    b[i] = x;
  }
}

enum class Hull { Inside, Outside, Unknown };

/// Decides lo ≤ p(u) ≤ hi on [0, 1] from Bernstein coefficients b (degree N) by the convex hull
/// property, splitting pieces in half (de Casteljau) up to `depth` times. Outside is certain (an
/// end coefficient is a value of p); Unknown leaves the decision to the roots.
template <int N>
Hull hull_check(const double* b, double lo, double hi, int depth) {
  if (b[0] < lo || b[0] > hi || b[N] < lo || b[N] > hi) return Hull::Outside;
  double mn = b[0], mx = b[0];
  for (int i = 1; i <= N; ++i) {
    mn = std::min(mn, b[i]);
    mx = std::max(mx, b[i]);
  }
  if (mn >= lo && mx <= hi) return Hull::Inside;
  if (depth == 0) return Hull::Unknown;
  double l[N + 1], r[N + 1], w[N + 1];
  for (int i = 0; i <= N; ++i) w[i] = b[i];
  for (int k = 0; k <= N; ++k) {
    l[k] = w[0];
    r[N - k] = w[N - k];
    for (int i = 0; i < N - k; ++i) w[i] = 0.5 * (w[i] + w[i + 1]);
  }
  const Hull a = hull_check<N>(l, lo, hi, depth - 1);
  if (a == Hull::Outside) return a;
  const Hull c = hull_check<N>(r, lo, hi, depth - 1);
  if (c == Hull::Outside) return c;
  return a == Hull::Inside && c == Hull::Inside ? Hull::Inside : Hull::Unknown;
}

}  // namespace

int real_roots(const std::array<double, 5>& c, int n, double lo, double hi, double* roots, double* critical,
               int* ncritical, double rel) {
  if (ncritical) *ncritical = 0;
  if (n < 1 || n > 4 || !(hi > lo)) return 0;
  P d[5];  // the polynomial and its derivatives
  d[0].n = n;
  for (int i = 0; i <= n; ++i) d[0].k[i] = c[static_cast<std::size_t>(i)];
  for (int m = 1; m < n; ++m) {
    d[m].n = n - m;
    for (int i = 0; i <= d[m].n; ++i) d[m].k[i] = (i + 1) * d[m - 1].k[i + 1];
  }
  double r[2][4];
  int nr = 0, cur = 0;
  if (n == 1) {
    if (d[0].k[1] != 0) {
      const double x = -d[0].k[0] / d[0].k[1];
      if (x > lo && x < hi) r[0][nr++] = x;
    }
  } else {
    nr = quad_roots(d[n - 2].k[0], d[n - 2].k[1], d[n - 2].k[2], lo, hi, r[0]);
    if (n == 2 && critical && ncritical && d[1].k[1] != 0) {  // the quadratic's vertex
      const double x = -d[1].k[0] / d[1].k[1];
      if (x > lo && x < hi) critical[(*ncritical)++] = x;
    }
    for (int m = n - 3; m >= 0; --m) {
      if (m == 0 && critical && ncritical)
        for (int i = 0; i < nr; ++i) critical[(*ncritical)++] = r[cur][i];
      nr = roots_between(d[m], lo, hi, r[cur], nr, r[1 - cur], rel);
      cur = 1 - cur;
    }
  }
  for (int i = 0; i < nr; ++i) roots[i] = r[cur][i];
  return nr;
}

int critical_times(const Segment& s, double* out) {
  Chain ch;
  make_polys(s, ch);
  const double T = s.duration;
  ch.njr = quad_roots(ch.jer.k[0], ch.jer.k[1], ch.jer.k[2], 0.0, T, ch.jr);
  ch.nar = roots_between(ch.acc, 0.0, T, ch.jr, ch.njr, ch.ar);
  ch.nvr = roots_between(ch.vel, 0.0, T, ch.ar, ch.nar, ch.vr);
  int n = 0;
  for (int i = 0; i < ch.njr; ++i) out[n++] = ch.jr[i];
  for (int i = 0; i < ch.nar; ++i) out[n++] = ch.ar[i];
  for (int i = 0; i < ch.nvr; ++i) out[n++] = ch.vr[i];
  return n;
}

Extrema extrema(const Segment& s) {
  Chain ch;
  make_polys(s, ch);
  const double T = s.duration;
  Extrema e;
  // jerk: quadratic, extremum at the snap root
  e.j_abs = std::max(std::abs(s.jerk(0)), std::abs(s.jerk(T)));
  if (s.c[5] != 0) {
    const double ts = -24 * s.c[4] / (120 * s.c[5]);
    if (ts > 0 && ts < T) e.j_abs = std::max(e.j_abs, std::abs(s.jerk(ts)));
  }
  ch.njr = quad_roots(ch.jer.k[0], ch.jer.k[1], ch.jer.k[2], 0.0, T, ch.jr);
  e.a_abs = std::max(std::abs(s.acceleration(0)), std::abs(s.acceleration(T)));
  for (int i = 0; i < ch.njr; ++i) e.a_abs = std::max(e.a_abs, std::abs(s.acceleration(ch.jr[i])));
  ch.nar = roots_between(ch.acc, 0.0, T, ch.jr, ch.njr, ch.ar);
  e.v_abs = std::max(std::abs(s.velocity(0)), std::abs(s.velocity(T)));
  for (int i = 0; i < ch.nar; ++i) e.v_abs = std::max(e.v_abs, std::abs(s.velocity(ch.ar[i])));
  ch.nvr = roots_between(ch.vel, 0.0, T, ch.ar, ch.nar, ch.vr);
  e.q_min = std::min(s.position(0), s.position(T));
  e.q_max = std::max(s.position(0), s.position(T));
  for (int i = 0; i < ch.nvr; ++i) {
    const double q = s.position(ch.vr[i]);
    e.q_min = std::min(e.q_min, q);
    e.q_max = std::max(e.q_max, q);
  }
  return e;
}

Peaks peaks(const Segment& s, double lower, double upper) {
  const double T = s.duration;
  Peaks p;
  p.j_abs = std::max(std::abs(s.jerk(0)), std::abs(s.jerk(T)));
  if (s.c[5] != 0) {
    const double ts = -s.c[4] / (5 * s.c[5]);
    if (ts > 0 && ts < T) p.j_abs = std::max(p.j_abs, std::abs(s.jerk(ts)));
  }
  Chain ch;
  make_polys(s, ch);
  ch.njr = quad_roots(ch.jer.k[0], ch.jer.k[1], ch.jer.k[2], 0.0, T, ch.jr);
  p.a_abs = std::max(std::abs(s.acceleration(0)), std::abs(s.acceleration(T)));
  p.v_abs = std::max(std::abs(s.velocity(0)), std::abs(s.velocity(T)));
  for (int i = 0; i < ch.njr; ++i) {
    p.a_abs = std::max(p.a_abs, std::abs(s.acceleration(ch.jr[i])));
    p.v_abs = std::max(p.v_abs, std::abs(s.velocity(ch.jr[i])));
  }
  ch.nar = cubic_roots(ch.acc, T, ch.ar);
  for (int i = 0; i < ch.nar; ++i) p.v_abs = std::max(p.v_abs, std::abs(s.velocity(ch.ar[i])));
  if (!std::isfinite(lower) && !std::isfinite(upper)) return p;
  double a[6], f = 1, b[6];
  for (std::size_t k = 0; k < 6; ++k) {
    a[k] = s.c[k] * f;
    f *= T;
  }
  to_bernstein<5>(a, b);
  const Hull h = hull_check<5>(b, lower, upper, 3);
  if (h != Hull::Unknown) {
    p.in_range = h == Hull::Inside;
    return p;
  }
  ch.nar = roots_between(ch.acc, 0.0, T, ch.jr, ch.njr, ch.ar);
  ch.nvr = roots_between(ch.vel, 0.0, T, ch.ar, ch.nar, ch.vr);
  for (int i = 0; i < ch.nvr; ++i) {
    const double q = s.position(ch.vr[i]);
    if (q < lower || q > upper) {
      p.in_range = false;
      break;
    }
  }
  return p;
}

bool within_limits(const Segment& s, const JointLimits& lim, double tol) {
  const double T = s.duration;
  const double amax = lim.max_acceleration * (1 + tol), vmax = lim.max_velocity * (1 + tol),
               jmax = lim.max_jerk * (1 + tol);
  const double span = (lim.upper - lim.lower);
  const double qlo = lim.lower - tol * (std::isfinite(span) ? span : 0.0),
               qhi = lim.upper + tol * (std::isfinite(span) ? span : 0.0);
  if (std::isfinite(jmax)) {
    if (std::abs(s.jerk(0)) > jmax || std::abs(s.jerk(T)) > jmax) return false;
    if (s.c[5] != 0) {
      const double ts = -s.c[4] / (5 * s.c[5]);
      if (ts > 0 && ts < T && std::abs(s.jerk(ts)) > jmax) return false;
    }
  }
  Chain ch;
  make_polys(s, ch);
  if (std::abs(s.acceleration(0)) > amax || std::abs(s.acceleration(T)) > amax) return false;
  ch.njr = quad_roots(ch.jer.k[0], ch.jer.k[1], ch.jer.k[2], 0.0, T, ch.jr);
  for (int i = 0; i < ch.njr; ++i)
    if (std::abs(s.acceleration(ch.jr[i])) > amax) return false;
  if (std::abs(s.velocity(0)) > vmax || std::abs(s.velocity(T)) > vmax) return false;
  // Convex-hull shortcuts: the Bernstein coefficients on [0, T] (split up to 3 times) decide most
  // cases without roots; exactness is kept (the hull bounds the polynomial, end coefficients are values).
  double a[6], f = 1;
  for (int k = 0; k < 6; ++k) {
    a[k] = s.c[static_cast<std::size_t>(k)] * f;
    f *= T;
  }
  double va[5], vb[5];
  for (int m = 0; m < 5; ++m) va[m] = (m + 1) * a[m + 1] / T;  // q̇ in u = τ/T
  to_bernstein<4>(va, vb);
  const Hull hv = hull_check<4>(vb, -vmax, vmax, 3);
  if (hv == Hull::Outside) return false;
  if (hv == Hull::Unknown) {
    ch.nar = cubic_roots(ch.acc, T, ch.ar);
    for (int i = 0; i < ch.nar; ++i)
      if (std::abs(s.velocity(ch.ar[i])) > vmax) return false;
    for (int i = 0; i < ch.njr; ++i)
      if (std::abs(s.velocity(ch.jr[i])) > vmax) return false;
  }
  if (!std::isfinite(lim.lower) && !std::isfinite(lim.upper)) return true;
  double pb[6];
  to_bernstein<5>(a, pb);
  const Hull hp = hull_check<5>(pb, qlo, qhi, 3);
  if (hp == Hull::Outside) return false;
  if (hp == Hull::Inside) return true;
  // The quartic's roots are bracketed by the acceleration roots (velocity is monotone between
  // them), so this rare fallback uses the complete bracketed chain, not the closed form.
  ch.nar = roots_between(ch.acc, 0.0, T, ch.jr, ch.njr, ch.ar);
  ch.nvr = roots_between(ch.vel, 0.0, T, ch.ar, ch.nar, ch.vr);
  for (int i = 0; i < ch.nvr; ++i) {
    const double q = s.position(ch.vr[i]);
    if (q < qlo || q > qhi) return false;
  }
  return true;
}

void JointLimits::validate() const {
  if (std::isnan(lower) || std::isnan(upper))
    throw std::invalid_argument(fmt::format("position range [{}, {}] contains NaN", lower, upper));
  if (lower > upper) throw std::invalid_argument(fmt::format("position range lower {} > upper {}", lower, upper));
  auto pos = [](const char* name, double v, bool allow_inf) {
    if (std::isnan(v) || v <= 0 || (!allow_inf && std::isinf(v)))
      throw std::invalid_argument(fmt::format("{} is {}, expected a finite number > 0", name, v));
  };
  pos("max_velocity", max_velocity, false);
  pos("max_acceleration", max_acceleration, false);
  pos("max_jerk", max_jerk, true);
}

}  // namespace armtraj::trajectory
