#include <gtest/gtest.h>

#include "armtraj/trajectory/spline353.hpp"
#include "armtraj/trajectory/trajectory.hpp"
#include "support.hpp"

using namespace armtraj::trajectory;

namespace {
Trajectory two_joints() {
  const auto a = spline353({0, 1, 2, 3}, {1, 2, 1});
  const auto b = spline353({0, -1, -0.5, 0.5}, {1.5, 1.0, 1.0});
  return Trajectory({JointTrack{{a.begin(), a.end()}}, JointTrack{{b.begin(), b.end()}}});
}
}  // namespace

TEST(Trajectory, SamplingIncludesTheFinalPointExactlyAndEarlyJointsHold) {
  const auto tr = two_joints();
  EXPECT_DOUBLE_EQ(tr.duration(), 4.0);
  for (double period : {0.001, 0.003, 0.07}) {
    const auto s = tr.sample(period);
    EXPECT_EQ(s.front().t, 0.0);
    EXPECT_EQ(s.back().t, 4.0);
    for (std::size_t k = 1; k < s.size(); ++k) ASSERT_GT(s[k].t, s[k - 1].t);
    for (std::size_t k = 0; k + 1 < s.size(); ++k)
      ASSERT_NEAR(s[k + 1].t - s[k].t, period, period * 1e-6 + (k + 2 == s.size() ? period : 0));
    EXPECT_NEAR(s.back().q[0], 3.0, 1e-12);
    EXPECT_NEAR(s.back().q[1], 0.5, 1e-12);
    // joint 2 arrives at 3.5 s, then holds
    for (const auto& x : s)
      if (x.t > 3.5) {
        ASSERT_NEAR(x.q[1], 0.5, 1e-12);
        ASSERT_EQ(x.qd[1], 0.0);
        ASSERT_EQ(x.qdd[1], 0.0);
      }
  }
  EXPECT_THROW((void)tr.sample(0.0), std::invalid_argument);
  EXPECT_THROW((void)tr.sample(std::nan("")), std::invalid_argument);
}

TEST(Trajectory, ExactPeaksBoundSamples) {
  const auto tr = two_joints();
  const auto peaks = exact_peaks(tr);
  for (const auto& s : tr.sample(0.0005))
    for (std::size_t j = 0; j < 2; ++j) {
      ASSERT_LE(std::abs(s.qd[j]), peaks[j].v_abs + 1e-12);
      ASSERT_LE(std::abs(s.qdd[j]), peaks[j].a_abs + 1e-12);
      ASSERT_LE(s.q[j], peaks[j].q_max + 1e-12);
      ASSERT_GE(s.q[j], peaks[j].q_min - 1e-12);
    }
}
