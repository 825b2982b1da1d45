// The N-waypoint scheme: C2 at every junction, waypoints hit, rest at both ends; N = 4 is 3-5-3.
#include <gtest/gtest.h>

#include "armtraj/trajectory/multipoint.hpp"
#include "armtraj/trajectory/spline353.hpp"
#include "support.hpp"

using namespace armtraj::trajectory;

TEST(Multipoint, FourWaypointsIsExactly353) {
  std::mt19937_64 g(20);
  std::uniform_real_distribution<double> u(-3, 3), T(0.1, 8);
  for (int n = 0; n < 1000; ++n) {
    Waypoints4 q{u(g), u(g), u(g), u(g)};
    Durations3 t{T(g), T(g), T(g)};
    const auto s = spline353(q, t);
    for (std::size_t k = 0; k < 3; ++k) {
      const auto m = multipoint_segment(q.data(), t.data(), 4, k);
      for (int c = 0; c < 6; ++c) ASSERT_DOUBLE_EQ(m.c[c], s[k].c[c]);
    }
  }
}

TEST(Multipoint, C2RestAndWaypointsForTwoToTenWaypoints) {
  std::mt19937_64 g(21);
  std::uniform_real_distribution<double> u(-3, 3), T(0.1, 5);
  for (std::size_t n = 2; n <= 10; ++n) {
    for (int rep = 0; rep < armtraj::test::cases(1000); ++rep) {
      std::vector<double> q(n), t(n - 1);
      for (auto& x : q) x = u(g);
      for (auto& x : t) x = T(g);
      std::vector<Segment> s;
      for (std::size_t k = 0; k + 1 < n; ++k) s.push_back(multipoint_segment(q.data(), t.data(), n, k));
      ASSERT_EQ(s.front().position(0), q[0]);
      ASSERT_EQ(s.front().velocity(0), 0.0);
      ASSERT_EQ(s.front().acceleration(0), 0.0);
      ASSERT_NEAR(s.back().velocity(t.back()), 0.0, 1e-9);
      ASSERT_NEAR(s.back().acceleration(t.back()), 0.0, 1e-9);
      for (std::size_t k = 0; k + 1 < n; ++k) {
        ASSERT_NEAR(s[k].position(t[k]), q[k + 1], 1e-9) << "n=" << n << " k=" << k;
        if (k + 2 < n) {
          ASSERT_NEAR(s[k].velocity(t[k]), s[k + 1].velocity(0), 1e-9) << "n=" << n << " k=" << k;
          ASSERT_NEAR(s[k].acceleration(t[k]), s[k + 1].acceleration(0), 1e-9) << "n=" << n << " k=" << k;
        }
      }
    }
  }
}

TEST(Multipoint, ReversalJunctionHasZeroVelocity) {
  const double q[6] = {0, 1, 2, 1, 0, 0.5}, t[5] = {1, 1, 1, 1, 1};
  double v, a;
  multipoint_junction_state(q, t, 6, 2, v, a);  // 1 → 2 → 1 reverses at waypoint 2
  EXPECT_EQ(v, 0.0);
  EXPECT_LT(a, 0.0);
}
