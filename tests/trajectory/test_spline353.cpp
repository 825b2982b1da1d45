// 3-5-3: the closed form equals the linear-system form; waypoints, rest and C2 continuity hold.
#include <gtest/gtest.h>

#include "armtraj/trajectory/spline353.hpp"
#include "support.hpp"

using namespace armtraj::trajectory;

namespace {
void draw(std::mt19937_64& g, Waypoints4& q, Durations3& t) {
  std::uniform_real_distribution<double> u(-3, 3), T(0.1, 8);
  for (auto& x : q) x = u(g);
  for (auto& x : t) x = T(g);
}
}  // namespace

TEST(Spline353, ClosedFormEqualsLinearSystem) {
  std::mt19937_64 g(10);
  for (int n = 0; n < armtraj::test::cases(10000); ++n) {
    Waypoints4 q;
    Durations3 t;
    draw(g, q, t);
    const auto a = spline353(q, t), b = spline353_linear_system(q, t);
    for (int s = 0; s < 3; ++s)
      for (int k = 0; k < 6; ++k) {
        const double scale = std::pow(t[s], k);  // compare the terms' contributions, not raw coefficients
        ASSERT_NEAR(a[s].c[k] * scale, b[s].c[k] * scale, 1e-10 * (1 + std::abs(b[s].c[k] * scale)))
            << "segment " << s << " coef " << k;
      }
  }
}

TEST(Spline353, HitsWaypointsRestsAtEndsAndIsC2) {
  std::mt19937_64 g(11);
  for (int n = 0; n < armtraj::test::cases(10000); ++n) {
    Waypoints4 q;
    Durations3 t;
    draw(g, q, t);
    const auto s = spline353(q, t);
    ASSERT_EQ(s[0].position(0), q[0]);
    ASSERT_EQ(s[0].velocity(0), 0.0);
    ASSERT_EQ(s[0].acceleration(0), 0.0);
    ASSERT_NEAR(s[0].position(t[0]), q[1], 1e-12);
    ASSERT_EQ(s[1].position(0), q[1]);
    ASSERT_NEAR(s[1].position(t[1]), q[2], 1e-9);
    ASSERT_EQ(s[2].position(0), q[2]);
    ASSERT_NEAR(s[2].position(t[2]), q[3], 1e-12);
    ASSERT_NEAR(s[2].velocity(t[2]), 0.0, 1e-12);
    ASSERT_NEAR(s[2].acceleration(t[2]), 0.0, 1e-12);
    for (int j = 0; j < 2; ++j) {
      const double T = t[static_cast<std::size_t>(j)];
      ASSERT_NEAR(s[j].velocity(T), s[j + 1].velocity(0), 1e-9);
      ASSERT_NEAR(s[j].acceleration(T), s[j + 1].acceleration(0), 1e-9);
    }
  }
}

TEST(Spline353, BadDurationsAndWaypointsThrowNamingTheValue) {
  const Waypoints4 q{0, 1, 2, 3};
  for (double bad : {0.0, -1.0, std::nan("")}) {
    try {
      (void)spline353(q, {1, bad, 1});
      FAIL();
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("duration t2"), std::string::npos) << e.what();
    }
  }
  try {
    (void)spline353({0, std::nan(""), 2, 3}, {1, 1, 1});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("waypoint q1 is nan"), std::string::npos) << e.what();
  }
}
