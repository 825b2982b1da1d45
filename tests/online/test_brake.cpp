// The pre-trajectory of one joint: the brake into the limits and the stop, against closed forms and by sampling.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "armtraj/online/brake.hpp"
#include "trajectory/jerk_profile_cases.hpp"

namespace armtraj::online {
namespace {
using trajectory::KinState;

using test::limits;

TEST(Brake, SafeStatesNeedNoBrake) {
  const auto L = limits(1, 2, 10);
  EXPECT_TRUE(safe({0, 1, 0}, L));
  EXPECT_TRUE(safe({0, 0.5, 2}, L));   // v_e = 0.5 + 4/20 = 0.7
  EXPECT_FALSE(safe({0, 0.9, 2}, L));  // v_e = 1.1: the velocity must pass V
  EXPECT_FALSE(safe({0, 0, 2.1}, L));  // |a| > A
  EXPECT_EQ(brake({0.3, 0.5, 1}, L).count, 0u);
}

// From (v0 > V, a = 0): jerk −J until v = V (√(2(v0 − V)/J) when −A is not reached), else to −A and a hold.
TEST(Brake, OverSpeedMatchesTheClosedForm) {
  const auto L = limits(1, 2, 10);
  const auto short_brake = brake({0, 1.1, 0}, L);
  EXPECT_NEAR(short_brake.duration(), std::sqrt(2 * 0.1 / 10), 1e-14);
  const auto long_brake = brake({0, 3, 0}, L);  // −A after 0.2 s (Δv 0.2), then (2 − 0.2)/2 s at −A
  EXPECT_NEAR(long_brake.duration(), 0.2 + 0.9, 1e-14);
  for (const auto& p : {short_brake, long_brake}) {
    const auto e = p.end();
    EXPECT_NEAR(e.v, 1.0, 1e-12);
    EXPECT_TRUE(safe(e, L));
  }
}

// Random states far outside: the brake ends safe, with |jerk| = J, and |a| never grows beyond max(|a0|, A).
TEST(Brake, RandomStatesEndSafe) {
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 20000; ++i) {
    const auto L = limits(0.2 + std::abs(u(g)) * 3, 0.5 + std::abs(u(g)) * 10,
                          i % 10 == 0 ? std::numeric_limits<double>::infinity() : 1 + std::abs(u(g)) * 200);
    const KinState s{u(g), 4 * L.max_velocity * u(g), 4 * L.max_acceleration * u(g)};
    const auto p = brake(s, L);
    ASSERT_LE(p.count, 7u);
    ASSERT_TRUE(safe(p.end(), L)) << i;
    const double amax = std::max(std::abs(s.a), L.max_acceleration) * (1 + 1e-12);
    for (std::size_t k = 0; k < p.count; ++k) {
      ASSERT_LE(std::abs(p.phases[k].a), amax);
      if (std::isfinite(L.max_jerk)) {
        ASSERT_LE(std::abs(p.phases[k].jerk), L.max_jerk * (1 + 1e-12));
        ASSERT_LE(std::abs(p.after(k + 1).a), amax);
      }
    }
    const auto halt = stop(p.end(), L);
    const auto e = halt.end();
    ASSERT_NEAR(e.v, 0, 1e-9 * L.max_velocity) << i;
    if (std::isfinite(L.max_jerk)) {
      ASSERT_NEAR(e.a, 0, 1e-9 * L.max_acceleration) << i;
    }
    // the stop never leaves the velocity band
    for (std::size_t k = 0; k <= halt.count; ++k) ASSERT_LE(std::abs(halt.after(k).v), L.max_velocity * (1 + 1e-9));
  }
}

// No state is braked sooner than the brake does: a dense search over two-phase bang-bang alternatives (any jerk
// sign sequence, durations on a grid) never reaches the safe set earlier.
TEST(Brake, NoFasterEntryOnAGrid) {
  const auto L = limits(1, 2, 10);
  std::mt19937_64 g(9);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 200; ++i) {
    const KinState s{0, 2.5 * u(g), 3 * u(g)};
    const double T = brake(s, L).duration();
    if (T == 0) continue;
    const int n = 120;
    for (int a = 0; a <= n; ++a)
      for (int sa : {-1, 1})
        for (int sb : {-1, 0, 1}) {
          const double t1 = T * a / n, t2 = T - t1;  // a total of T·(1 − 1e-6) split into two constant-jerk phases
          trajectory::Profile p;
          p.start = s;
          p.phases[0] = {t1 * (1 - 1e-6), sa * L.max_jerk, s.a};
          p.count = 1;
          const auto m = p.after(1);
          p.phases[1] = {t2 * (1 - 1e-6), sb * L.max_jerk, m.a};
          p.count = 2;
          // |a| ≤ A on the way: a phase (linear a) may only approach the band from outside on its start's side
          const double a1 = p.after(1).a;
          const bool inside = std::abs(a1) <= 2.0 || ((a1 > 0) == (s.a > 0) && std::abs(a1) <= std::abs(s.a));
          ASSERT_FALSE(inside && safe(p.end(), L) && std::abs(p.end().a) <= 2.0) << i << " " << a;
        }
  }
}

}  // namespace
}  // namespace armtraj::online
