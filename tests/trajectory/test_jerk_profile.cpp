// The third-order state-to-state solver: 10^5 random cases (tests/trajectory/jerk_profile_cases.hpp), rest-to-rest
// against the closed form of trajectory/scurve.hpp (an independent derivation), and the duration intervals against
// members built by hand.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "armtraj/trajectory/scurve.hpp"
#include "support.hpp"
#include "trajectory/jerk_profile_cases.hpp"

using namespace armtraj;

TEST(JerkProfile, RandomCasesReachTheirTargetWithinTheLimits) {
  const int n = test::cases(100000);
  int no_motion = 0, failures = 0;
  std::string first;
  for (int i = 0; i < n; ++i) {
    const auto r = test::jerk_profile_case(static_cast<std::uint64_t>(i));
    no_motion += r.no_motion;
    if (!r.ok && failures++ == 0) first = r.failure;
  }
  EXPECT_EQ(failures, 0) << first;
  EXPECT_LT(no_motion, n / 2) << "random state pairs are mostly joined (the rest: doomed or only by reversing)";
}

TEST(JerkProfile, RestToRestIsTheClosedFormOptimum) {
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < test::cases(20000); ++i) {
    const double V = 0.1 + 4.9 * u(g), A = 0.1 + 9.9 * u(g);
    const double J = i % 10 == 0 ? std::numeric_limits<double>::infinity() : 0.5 + 99.5 * u(g);
    const double D = (u(g) < 0.5 ? -1 : 1) * std::pow(10.0, 4 * u(g) - 3);
    const trajectory::JerkSegment s({0.3, 0, 0}, {0.3 + D, 0, 0}, test::limits(V, A, J));
    ASSERT_EQ(s.status(), trajectory::ProfileStatus::Ok);
    const double closed = trajectory::rest_to_rest_time(D, V, A, J);
    ASSERT_NEAR(s.min_duration(), closed, 1e-9 * closed) << "V " << V << " A " << A << " J " << J << " D " << D;
    ASSERT_TRUE(s.admits(closed * 3)) << "rest-to-rest takes every longer duration";
  }
}

TEST(JerkProfile, MovingAgainstTheDirectionIsNoMotionInMonotoneMode) {
  // moving away from the target at full speed cannot reach it without reversing
  const trajectory::JerkSegment s({0, -1, 0}, {1, 0, 0}, test::limits(1, 1, 10));
  EXPECT_EQ(s.status(), trajectory::ProfileStatus::NoMotion);
  const trajectory::JerkSegment free({0, -1, 0}, {1, 0, 0}, test::limits(1, 1, 10), false);
  ASSERT_EQ(free.status(), trajectory::ProfileStatus::Ok);
  const auto p = free.fastest();
  const auto e = p.end();
  EXPECT_NEAR(e.p, 1, 1e-9);
  EXPECT_NEAR(e.v, 0, 1e-9);
  EXPECT_NEAR(e.a, 0, 1e-9);
}

TEST(JerkProfile, TooFastForALongSegmentIsBlocked) {
  // arriving at speed over a short distance: stopping needs more than D, so long durations are blocked
  const trajectory::JerkSegment s({0, 1, 0}, {0.1, 1, 0}, test::limits(1, 1, 10));
  ASSERT_EQ(s.status(), trajectory::ProfileStatus::Ok);
  EXPECT_NEAR(s.min_duration(), 0.1, 1e-9) << "cruise at V";
  EXPECT_FALSE(s.admits(10.0));
  trajectory::ProfileStatus st{};
  (void)s.with_duration(10.0, &st);
  EXPECT_EQ(st, trajectory::ProfileStatus::DurationBlocked);
  EXPECT_TRUE(std::isinf(s.next_admitted(10.0)));
}

TEST(JerkProfile, BadInputHasAStatus) {
  EXPECT_EQ(trajectory::JerkSegment({0, 2, 0}, {1, 0, 0}, test::limits(1, 1, 10)).status(),
            trajectory::ProfileStatus::InvalidState);
  EXPECT_EQ(trajectory::JerkSegment({0, 0, 0}, {1, 0, 0}, test::limits(0, 1, 10)).status(),
            trajectory::ProfileStatus::InvalidLimits);
  EXPECT_EQ(trajectory::JerkSegment({0, 0, 0}, {std::nan(""), 0, 0}, test::limits(1, 1, 10)).status(),
            trajectory::ProfileStatus::InvalidState);
}
