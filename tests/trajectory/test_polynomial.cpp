// Segments meet their boundary conditions; exact extrema agree with dense sampling.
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
