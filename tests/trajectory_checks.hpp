#pragma once
// Checks of a planned trajectory shared by the planner and scheme tests: dense samples against the limits
// (independent of the exact root-based check), and rest at the ends, C2 junctions, waypoints at their times.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "armtraj/trajectory/trajectory.hpp"

namespace armtraj::test {

/// Dense-sample check of a trajectory against limits (independent of the root-based check).
inline void expect_samples_within(const trajectory::Trajectory& tr, const std::vector<trajectory::JointLimits>& L) {
  for (const auto& s : tr.sample(0.0005))
    for (std::size_t j = 0; j < L.size(); ++j) {
      ASSERT_LE(std::abs(s.qd[j]), L[j].max_velocity * (1 + 1e-9));
      ASSERT_LE(std::abs(s.qdd[j]), L[j].max_acceleration * (1 + 1e-9));
      ASSERT_GE(s.q[j], L[j].lower - 1e-12);
      ASSERT_LE(s.q[j], L[j].upper + 1e-12);
    }
}
/// Rest at both ends, C2 at every segment junction, and every waypoint hit at its arrival time
/// (the cumulative segment_times); a span may consist of several polynomial pieces.
inline void expect_c2_and_waypoints(const trajectory::Trajectory& tr, const std::vector<std::vector<double>>& W,
                                    const std::vector<double>& segment_times) {
  for (std::size_t j = 0; j < tr.joints(); ++j) {
    const auto& segs = tr.joint(j).segments;
    ASSERT_GE(segs.size(), W.size() - 1);
    EXPECT_EQ(segs.front().velocity(0), 0.0);
    EXPECT_EQ(segs.front().acceleration(0), 0.0);
    EXPECT_NEAR(segs.back().velocity(segs.back().duration), 0.0, 1e-9);
    EXPECT_NEAR(segs.back().acceleration(segs.back().duration), 0.0, 1e-9);
    for (std::size_t k = 0; k + 1 < segs.size(); ++k) {
      EXPECT_NEAR(segs[k].position(segs[k].duration), segs[k + 1].position(0), 1e-9);
      EXPECT_NEAR(segs[k].velocity(segs[k].duration), segs[k + 1].velocity(0), 1e-9);
      EXPECT_NEAR(segs[k].acceleration(segs[k].duration), segs[k + 1].acceleration(0), 1e-9);
    }
    double t = 0;
    for (std::size_t k = 0; k < W.size(); ++k) {
      double q, qd, qdd;
      tr.joint(j).at(t, q, qd, qdd);
      EXPECT_NEAR(q, W[k][j], 1e-9) << "joint " << j + 1 << " waypoint " << k;
      if (k + 1 < W.size()) t += segment_times[k];
    }
  }
}

}  // namespace armtraj::test
