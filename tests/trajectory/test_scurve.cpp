// The third-order rest-to-rest profile: on random distances and limits it ends exactly at rest at the target, is
// continuous in q, q̇, q̈, never moves backwards, keeps every limit (exact peaks), is time-optimal against the
// closed forms of its limiting cases, and keeps every limit when stretched to a longer duration.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "armtraj/trajectory/scurve.hpp"
#include "support.hpp"

using namespace armtraj;
using trajectory::rest_to_rest;
using trajectory::rest_to_rest_time;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

void expect_valid(double q0, double D, double T, double V, double A, double J, const std::string& what) {
  const auto segs = rest_to_rest(q0, D, T, V, A, J);
  double t = 0, q = q0, v = 0, a = 0;
  const double scale = 1 + std::abs(q0) + std::abs(D);
  for (const auto& s : segs) {
    ASSERT_NEAR(s.position(0), q, 1e-12 * scale) << what;
    ASSERT_NEAR(s.velocity(0), v, 1e-12 * (1 + V)) << what;
    if (std::isfinite(J)) {  // bang-bang: a jumps
      ASSERT_NEAR(s.acceleration(0), a, 1e-12 * (1 + A)) << what;
    }
    const auto e = trajectory::extrema(s);
    ASSERT_LE(e.v_abs, V * (1 + 1e-12)) << what;
    ASSERT_LE(e.a_abs, A * (1 + 1e-12)) << what;
    if (std::isfinite(J)) {
      ASSERT_LE(e.j_abs, J * (1 + 1e-12)) << what;
    }
    for (int i = 0; i <= 20; ++i)  // never against the direction of travel
      ASSERT_GE(s.velocity(s.duration * i / 20) * (D < 0 ? -1 : 1), -1e-12 * (1 + V)) << what;
    q = s.position(s.duration);
    v = s.velocity(s.duration);
    a = s.acceleration(s.duration);
    t += s.duration;
  }
  EXPECT_NEAR(t, T, 1e-12 * (1 + T)) << what;
  EXPECT_NEAR(q, q0 + D, 1e-9 * scale) << what;
  EXPECT_NEAR(v, 0, 1e-9 * (1 + V)) << what;
  if (std::isfinite(J)) {
    EXPECT_NEAR(a, 0, 1e-9 * (1 + A)) << what;
  }
}
}  // namespace

TEST(SCurve, RandomProfilesEndAtRestWithinEveryLimit) {
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> u(0, 1);
  for (int c = 0; c < test::cases(20000); ++c) {
    const double D = (u(g) < 0.5 ? -1 : 1) * std::pow(10, -3 + 4 * u(g));
    const double V = std::pow(10, -1 + 2 * u(g)), A = std::pow(10, -1 + 2 * u(g));
    const double J = c % 5 == 0 ? kInf : std::pow(10, 2 * u(g));
    const double T = rest_to_rest_time(D, V, A, J);
    ASSERT_GT(T, 0);
    expect_valid(0.3, D, T, V, A, J, "case " + std::to_string(c));
    expect_valid(-1, D, T * (1 + 3 * u(g)), V, A, J, "stretched case " + std::to_string(c));
  }
}

TEST(SCurve, MinimalTimeMatchesTheClosedFormsOfItsLimitingCases) {
  std::mt19937_64 g(6);
  std::uniform_real_distribution<double> u(0.1, 10);
  for (int c = 0; c < 1000; ++c) {
    const double D = u(g), V = u(g), A = u(g), J = u(g);
    // only a jerk limit: the triangular-jerk profile, T = ∛(32D/J)
    EXPECT_NEAR(rest_to_rest_time(D, 1e9, 1e9, J), std::cbrt(32 * D / J), 1e-9 * (1 + D));
    // no jerk limit: the bang-bang time
    const double bb = D >= V * V / A ? D / V + V / A : 2 * std::sqrt(D / A);
    EXPECT_DOUBLE_EQ(rest_to_rest_time(D, V, A, kInf), bb);
    EXPECT_NEAR(rest_to_rest_time(D, V, A, 1e12), bb, 1e-6 * bb);
    // every limit reached (V ≥ A²/J and the distance long enough to cruise): T = D/V + V/A + A/J
    const double Vr = std::max(V, A * A / J), Dfull = Vr * (Vr / A + A / J) + D;
    EXPECT_NEAR(rest_to_rest_time(Dfull, Vr, A, J), Dfull / Vr + Vr / A + A / J, 1e-12 * Dfull / Vr);
    // a jerk limit only adds time; more distance takes more time
    EXPECT_GE(rest_to_rest_time(D, V, A, J), bb * (1 - 1e-15));
    EXPECT_GT(rest_to_rest_time(D * 1.01, V, A, J), rest_to_rest_time(D, V, A, J));
  }
  // the paper task's joint 1 from A to D (2.97 rad, 1.5 rad/s, 2 rad/s², 20 rad/s³): 1.98 + 0.75 + 0.1 s
  EXPECT_NEAR(rest_to_rest_time(2.97, 1.5, 2, 20), 2.83, 1e-12);
  EXPECT_THROW((void)rest_to_rest(0, 1, 0.5 * rest_to_rest_time(1, 1, 1, 1), 1, 1, 1), std::invalid_argument);
}

// Robustness round two (found by Hypothesis through Python): a subnormal distance underflowed the S-curve's peak
// velocity to 0 and its cruise to D/0 = ∞. It now takes the quintic smoothstep: finite, exact at the target, within
// every limit (dense samples), for finite and infinite jerk limits.
TEST(SCurve, SubnormalDistancesGiveFiniteMotionsThatArrive) {
  const double inf = std::numeric_limits<double>::infinity();
  for (double D : {5e-324, -5e-324, 1e-320, -3e-310}) {
    for (double J : {20.0, 1e9, inf}) {
      const double V = 1.5, A = 2, T = armtraj::trajectory::rest_to_rest_time(D, V, A, J);
      ASSERT_TRUE(std::isfinite(T) && T > 0) << D << " J " << J << ": " << T;
      for (double duration : {T, 1e-9}) {
        const auto segs = armtraj::trajectory::rest_to_rest(0.0, D, duration, V, A, J);
        double total = 0;
        for (const auto& s : segs) {
          total += s.duration;
          for (int i = 0; i <= 100; ++i) {
            const double t = s.duration * i / 100;
            EXPECT_LE(std::abs(s.velocity(t)), V);
            EXPECT_LE(std::abs(s.acceleration(t)), A * (1 + 1e-12));
          }
        }
        EXPECT_TRUE(std::isfinite(total));
        EXPECT_EQ(segs.back().position(segs.back().duration), D) << D << " J " << J;
      }
    }
  }
}
