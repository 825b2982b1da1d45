// Segments meet their boundary conditions; exact extrema agree with dense sampling.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "armtraj/trajectory/polynomial.hpp"
#include "support.hpp"

using namespace armtraj::trajectory;

TEST(Polynomial, CubicMeetsBoundaryConditions) {
  std::mt19937_64 g(1);
  std::uniform_real_distribution<double> u(-2, 2), T(0.1, 5);
  for (int n = 0; n < 10000; ++n) {
    const double q0 = u(g), qf = u(g), v0 = u(g), vf = u(g), t = T(g);
    const auto s = cubic(q0, qf, v0, vf, t);
    ASSERT_NEAR(s.position(0), q0, 1e-12);
    ASSERT_NEAR(s.position(t), qf, 1e-10);
    ASSERT_NEAR(s.velocity(0), v0, 1e-12);
    ASSERT_NEAR(s.velocity(t), vf, 1e-10);
  }
}

TEST(Polynomial, QuinticMeetsBoundaryConditions) {
  std::mt19937_64 g(2);
  std::uniform_real_distribution<double> u(-2, 2), T(0.1, 5);
  for (int n = 0; n < 10000; ++n) {
    const double q0 = u(g), qf = u(g), v0 = u(g), vf = u(g), a0 = u(g), af = u(g), t = T(g);
    const auto s = quintic(q0, qf, v0, vf, a0, af, t);
    ASSERT_NEAR(s.position(t), qf, 1e-9);
    ASSERT_NEAR(s.velocity(t), vf, 1e-9);
    ASSERT_NEAR(s.acceleration(t), af, 1e-9);
    ASSERT_NEAR(s.position(0), q0, 1e-12);
    ASSERT_NEAR(s.velocity(0), v0, 1e-12);
    ASSERT_NEAR(s.acceleration(0), a0, 1e-12);
  }
}

TEST(Polynomial, ErrataItem2QuinticA5Sign) {
  // q0 = qf = 0, v0 = vf = 0, a0 = 1, af = 0, T = 1 must give a5 = −0.5 (the printed eq. 8 gives +0.5).
  EXPECT_DOUBLE_EQ(quintic(0, 0, 0, 0, 1, 0, 1).c[5], -0.5);
}

TEST(Polynomial, ExactExtremaBoundDenseSamplesOnRandomSegments) {
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> u(-2, 2), T(0.05, 6);
  const int samples = ARMTRAJ_SANITIZED ? 10000 : 100000;
  for (int n = 0; n < armtraj::test::cases(10000); ++n) {
    const double t = T(g);
    const Segment s = n % 4 == 0 ? cubic(u(g), u(g), u(g), u(g), t) : quintic(u(g), u(g), u(g), u(g), u(g), u(g), t);
    const Extrema e = extrema(s);
    double qmin = 1e300, qmax = -1e300, vm = 0, am = 0, jm = 0;
    for (int k = 0; k <= samples; ++k) {
      const double x = t * k / samples;
      qmin = std::min(qmin, s.position(x));
      qmax = std::max(qmax, s.position(x));
      vm = std::max(vm, std::abs(s.velocity(x)));
      am = std::max(am, std::abs(s.acceleration(x)));
      jm = std::max(jm, std::abs(s.jerk(x)));
    }
    // 1e-12 relative to the magnitude (rounding of a polynomial evaluation), at least 1e-12 absolute
    auto eps = [](double x) { return 1e-12 * std::max(1.0, std::abs(x)); };
    ASSERT_GE(e.v_abs, vm - eps(vm));
    ASSERT_GE(e.a_abs, am - eps(am));
    ASSERT_GE(e.j_abs, jm - eps(jm));
    ASSERT_GE(e.q_max, qmax - eps(qmax));
    ASSERT_LE(e.q_min, qmin + eps(qmin));
    ASSERT_LE(e.v_abs, vm * (1 + 1e-6) + 1e-12);
    ASSERT_LE(e.a_abs, am * (1 + 1e-6) + 1e-12);
    ASSERT_LE(e.j_abs, jm * (1 + 1e-6) + 1e-12);
    // position: relative to the segment's position magnitude (a maximum may sit near q = 0)
    const double qscale = std::max({std::abs(qmax), std::abs(qmin), 1e-12});
    ASSERT_LE(e.q_max - qmax, 1e-6 * qscale);
    ASSERT_LE(qmin - e.q_min, 1e-6 * qscale);
  }
}

TEST(Polynomial, WithinLimitsAgreesWithExtrema) {
  std::mt19937_64 g(4);
  std::uniform_real_distribution<double> u(-2, 2), T(0.2, 4), L(0.2, 4);
  int feasible = 0;
  for (int n = 0; n < armtraj::test::cases(20000); ++n) {
    const auto s = quintic(u(g), u(g), u(g), u(g), u(g), u(g), T(g));
    JointLimits lim;
    lim.lower = -L(g);
    lim.upper = L(g);
    lim.max_velocity = L(g);
    lim.max_acceleration = L(g);
    lim.max_jerk = n % 2 ? 10 * L(g) : std::numeric_limits<double>::infinity();
    const auto e = extrema(s);
    const bool expect = e.q_min >= lim.lower && e.q_max <= lim.upper && e.v_abs <= lim.max_velocity &&
                        e.a_abs <= lim.max_acceleration && e.j_abs <= lim.max_jerk;
    ASSERT_EQ(within_limits(s, lim), expect);
    feasible += expect;
  }
  EXPECT_GT(feasible, 100);  // both outcomes occur
}

TEST(Polynomial, LimitsValidateRejectsNaNAndNonPositive) {
  JointLimits l;
  l.max_velocity = std::nan("");
  EXPECT_THROW(l.validate(), std::invalid_argument);
  l.max_velocity = -1;
  try {
    l.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_velocity is -1"), std::string::npos);
  }
  l.max_velocity = 1;
  l.lower = 2;
  l.upper = 1;
  EXPECT_THROW(l.validate(), std::invalid_argument);
  l.lower = -1;
  l.max_jerk = 0;
  EXPECT_THROW(l.validate(), std::invalid_argument);
}

// real_roots() on random polynomials of degree 1–4 built from their roots (a·Π(x − r_i), some pairs 1e-4 of the
// interval apart, some roots outside it): every root inside is found, no other, sorted, each within 10³ ulps of its
// condition — ε·Σ|c_j|·|r|^j / |p′(r)|, how far rounding the coefficients alone moves it (a pair's roots are
// ~1/spacing worse conditioned) — or 1e-12 of the interval; the critical points are the derivative's roots (its
// value there against its scale).
TEST(Polynomial, RealRootsFindEveryRootOfRandomQuartics) {
  std::mt19937_64 g(17);
  std::uniform_real_distribution<double> u(0, 1);
  int checked = 0, close = 0;
  for (int i = 0; i < 20000; ++i) {
    const int n = 1 + static_cast<int>(u(g) * 4);
    const double lo = -1 - 4 * u(g), hi = lo + 0.5 + 6 * u(g), a = (u(g) < 0.5 ? -1 : 1) * std::pow(10.0, 4 * u(g) - 2);
    std::vector<std::array<double, 1>> r;
    bool paired = false;
    for (int k = 0; k < n; ++k) {
      paired = k > 0 && !paired && u(g) < 0.2;  // pairs, not triples
      if (paired) {
        r.push_back({r.back()[0] + 1e-4 * (hi - lo)});
        ++close;
      } else {
        r.push_back({lo - 1 + (hi - lo + 2) * u(g)});
      }
    }
    std::array<double, 5> c{};
    c[0] = a;
    for (int deg = 0; deg < n; ++deg) {  // multiply by (x − root)
      const double x = r[static_cast<std::size_t>(deg)][0];
      for (int k = deg + 1; k >= 1; --k)
        c[static_cast<std::size_t>(k)] = c[static_cast<std::size_t>(k - 1)] - x * c[static_cast<std::size_t>(k)];
      c[0] = -x * c[0];
    }
    double got[4], crit[3];
    int nc = 0;
    const int m = real_roots(c, n, lo, hi, got, crit, &nc);
    std::vector<std::array<double, 2>> want;  // root, tolerance
    for (const auto& x : r) {
      if (!(x[0] > lo + 1e-9 * (hi - lo) && x[0] < hi - 1e-9 * (hi - lo))) continue;
      double size = 0, slope = 0;
      for (int j = n; j >= 0; --j) size += std::abs(c[static_cast<std::size_t>(j)]) * std::pow(std::abs(x[0]), j);
      for (int j = n; j >= 1; --j) slope = slope * x[0] + j * c[static_cast<std::size_t>(j)];
      const double condition = size / std::abs(slope);
      want.push_back({x[0], std::max(1e-12 * (hi - lo), 1e3 * std::numeric_limits<double>::epsilon() * condition)});
    }
    std::sort(want.begin(), want.end());
    ASSERT_EQ(m, static_cast<int>(want.size())) << "case " << i << " degree " << n;
    for (int k = 0; k < m; ++k) {
      EXPECT_NEAR(got[k], want[static_cast<std::size_t>(k)][0], want[static_cast<std::size_t>(k)][1]) << "case " << i;
      if (k > 0) {
        EXPECT_LE(got[k - 1], got[k]);
      }
    }
    double scale = 0;
    for (int k = 1; k <= n; ++k)
      scale += k * std::abs(c[static_cast<std::size_t>(k)]) * std::pow(std::max(std::abs(lo), std::abs(hi)), k - 1);
    for (int k = 0; k < nc; ++k) {
      double d = 0;
      for (int j = n; j >= 1; --j) d = d * crit[k] + j * c[static_cast<std::size_t>(j)];
      EXPECT_LE(std::abs(d), 1e-9 * scale) << "case " << i;
      EXPECT_GT(crit[k], lo);
      EXPECT_LT(crit[k], hi);
    }
    checked += m;
  }
  EXPECT_GT(checked, 20000);
  EXPECT_GT(close, 1000);
}
