#include <gtest/gtest.h>

#include "armtraj/robot/workspace.hpp"
#include "support.hpp"

using namespace armtraj;

TEST(Workspace, SameSeedSamePointsAndPointsAreFkOfInRangeConfigurations) {
  robot::Kinematics kin(robot::paper_robot());
  robot::WorkspaceOptions o;
  o.samples = 3000;
  o.seed = 5;
  const auto a = robot::sample_workspace(kin, o), b = robot::sample_workspace(kin, o);
  ASSERT_EQ(a.points.size(), 3000u);
  for (std::size_t i = 0; i < a.points.size(); ++i) ASSERT_EQ(a.points[i], b.points[i]);
  o.seed = 6;
  const auto c = robot::sample_workspace(kin, o);
  EXPECT_NE(a.points[0], c.points[0]);
  // reach bound of a revolute chain: the sum of its fixed translations
  const double reach = kin.length_scale();
  for (const auto& p : a.points) {
    ASSERT_LE(p.norm(), reach + 1e-9);
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(p[k] >= a.min[k] && p[k] <= a.max[k]);
  }
  EXPECT_GT(a.volume_m3, 0);
  EXPECT_EQ(a.volume_m3, static_cast<double>(a.voxels) * o.voxel * o.voxel * o.voxel);
}

TEST(Workspace, RejectsZeroSamples) {
  robot::Kinematics kin(robot::paper_robot());
  robot::WorkspaceOptions o;
  o.samples = 0;
  EXPECT_THROW((void)robot::sample_workspace(kin, o), std::invalid_argument);
}
