// Analytic IK returns every solution and they all satisfy FK; numeric IK converges.
#include <gtest/gtest.h>

#include "armtraj/io/robot_file.hpp"
#include "armtraj/robot/configuration.hpp"
#include "armtraj/robot/inverse_kinematics.hpp"
#include "support.hpp"

using namespace armtraj;
using armtraj::test::kPi;

namespace {
double angdist(double a, double b) {
  return std::abs(std::remainder(a - b, 2 * kPi));
}

robot::JointVector random_q(const robot::Robot& r, std::mt19937_64& g) {
  robot::JointVector q(6);
  for (int i = 0; i < 6; ++i) {
    const auto [lo, hi] = r.joints[i].sampling_range();
    q[i] = std::uniform_real_distribution<double>(lo, hi)(g);
  }
  return q;
}
}  // namespace

class AnalyticIk : public ::testing::TestWithParam<int> {};

TEST_P(AnalyticIk, AllSolutionsSatisfyFkAndContainTheGenerator) {
  const std::vector<robot::Robot> arms = {robot::paper_robot(), test::puma_standard(), test::puma_modified()};
  const auto& arm = arms[static_cast<std::size_t>(GetParam())];
  robot::Kinematics kin(arm);
  ASSERT_TRUE(robot::has_spherical_wrist(kin));
  std::mt19937_64 g(1000 + GetParam());
  int poses = 0, max_solutions = 0, near_singular = 0;
  for (int n = 0; n < test::cases(3400); ++n) {
    const auto q = random_q(arm, g);
    const auto target = kin.forward(q);
    const auto sols = robot::analytic_ik(kin, target);
    ++poses;
    ASSERT_FALSE(sols.empty()) << "no solution for a reachable pose";
    ASSERT_LE(sols.size(), 8u);
    max_solutions = std::max<int>(max_solutions, static_cast<int>(sols.size()));
    bool found = false;
    for (const auto& s : sols) {
      const auto [dp, dr] = robot::pose_error(kin, s.q, target);
      ASSERT_LT(dp, 1e-12) << arm.name << " [m]";
      ASSERT_LT(dr, 1e-9) << arm.name;
      EXPECT_EQ(s.within_limits, kin.within_limits(s.q));
      double dmax = 0;
      for (int i = 0; i < 6; ++i) dmax = std::max(dmax, angdist(s.q[i], q[i]));
      found |= dmax < 1e-6;
    }
    // At a wrist singularity (sin θ5 ≈ 0) only θ4 + θ6 is determined: the generator is then one of
    // infinitely many solutions, so only FK is checked there.
    if (std::abs(std::sin(q[4])) < 1e-3) {
      ++near_singular;
      continue;
    }
    ASSERT_TRUE(found) << arm.name << ": the generating configuration is not among " << sols.size() << " solutions";
  }
  EXPECT_EQ(max_solutions, 8) << "a generic 6R arm with spherical wrist has 8 solutions somewhere";
  EXPECT_LT(near_singular, poses / 50);
}

INSTANTIATE_TEST_SUITE_P(Arms, AnalyticIk, ::testing::Values(0, 1, 2));

TEST(AnalyticIk, UnreachablePoseGivesNoSolution) {
  robot::Kinematics kin(robot::paper_robot());
  const auto far = robot::pose_from_xyz_rpy({5000, 0, 0}, {0, 0, 0});
  EXPECT_TRUE(robot::analytic_ik(kin, far).empty());
}

TEST(AnalyticIk, RejectsArmsWithoutSphericalWrist) {
  robot::Kinematics kin(test::ur5_standard());
  EXPECT_FALSE(robot::has_spherical_wrist(kin));
  EXPECT_THROW((void)robot::analytic_ik(kin, kin.forward(robot::JointVector::Zero(6))), std::invalid_argument);
}

TEST(NumericIk, EverySolutionReproducesThePoseAndTheGeneratorIsAmongThem) {
  const std::vector<robot::Robot> arms = {robot::paper_robot(), test::puma_standard(), test::ur5_standard()};
  for (const auto& arm : arms) {
    robot::Kinematics kin(arm);
    std::mt19937_64 g(77);
    int total = 0, found = 0, several = 0;
    for (int n = 0; n < test::cases(1000); ++n) {
      const auto q = random_q(arm, g);
      const auto start = random_q(arm, g);  // not the generator
      const auto target = kin.forward(q);
      robot::NumericIkOptions opt;
      opt.seed = static_cast<std::uint64_t>(n);
      const auto sols = robot::numeric_ik(kin, target, start, opt);
      ++total;
      bool hit = false;
      for (const auto& s : sols) {
        const auto [dp, dr] = robot::pose_error(kin, s.q, target);
        ASSERT_LT(dp, 1e-9) << arm.name << " [m]";
        ASSERT_LT(dr, 1e-9) << arm.name;
        double dmax = 0;
        for (int i = 0; i < 6; ++i) dmax = std::max(dmax, angdist(s.q[i], q[i]));
        hit |= dmax < 1e-6;
      }
      for (std::size_t i = 0; i < sols.size(); ++i)
        for (std::size_t k = 0; k < i; ++k) {
          double dmax = 0;
          for (int c = 0; c < 6; ++c) dmax = std::max(dmax, angdist(sols[i].q[c], sols[k].q[c]));
          ASSERT_GT(dmax, 1e-7) << "solutions " << k << " and " << i << " are the same";
        }
      found += hit;
      several += sols.size() >= 2;
    }
    EXPECT_GE(found, total * 99 / 100) << arm.name << ": generator found for " << found << " of " << total;
    EXPECT_GE(several, total * 9 / 10) << arm.name << ": two or more solutions for " << several << " of " << total;
  }
}

TEST(SelectSolution, PicksTheClosestInsideTheRanges) {
  robot::Kinematics kin(robot::paper_robot());
  std::mt19937_64 g(9);
  for (int n = 0; n < 200; ++n) {
    const auto q = random_q(kin.robot(), g);
    const auto sols = robot::analytic_ik(kin, kin.forward(q));
    const auto pick = robot::select_solution(sols, q);
    ASSERT_TRUE(pick.has_value());  // the generator is inside the ranges
    EXPECT_TRUE(kin.within_limits(*pick));
    for (const auto& s : sols)
      if (s.within_limits) {
        EXPECT_LE((*pick - q).norm(), (s.q - q).norm() + 1e-12);
      }
  }
  std::vector<robot::IkSolution> none = {{robot::JointVector::Zero(6), false}};
  EXPECT_FALSE(robot::select_solution(none, robot::JointVector::Zero(6)).has_value());
}

class ExampleArmIk : public ::testing::TestWithParam<const char*> {};

// 10,000 random reachable poses per example URDF: every solution reproduces the pose to 1e-9 m and 1e-9 rad, the
// generating configuration is among them (rotating joints modulo 2π) for ≥ 99 %, and an arm without a spherical
// wrist (UR5e: numeric IK) gets several distinct solutions.
TEST_P(ExampleArmIk, EverySolutionReproducesThePoseAndContainsTheGenerator) {
  const robot::Kinematics kin(
      io::load_robot(std::string(ARMTRAJ_SOURCE_DIR) + "/examples/robots/" + GetParam() + ".urdf"));
  const bool analytic = robot::has_spherical_wrist(kin);
  EXPECT_EQ(analytic, std::string(GetParam()) != "ur5e");
  std::mt19937_64 g(31);
  int total = 0, found = 0, several = 0;
  std::size_t solutions = 0;
  for (int n = 0; n < test::cases(10000); ++n) {
    const auto q = random_q(kin.robot(), g);
    const auto target = kin.forward(q);
    robot::NumericIkOptions opt;
    opt.seed = static_cast<std::uint64_t>(n);
    const auto sols = robot::inverse_kinematics(kin, target, robot::JointVector::Zero(6), opt);
    ++total;
    bool hit = false;
    for (const auto& s : sols) {
      const auto [dp, dr] = robot::pose_error(kin, s.q, target);
      ASSERT_LT(dp, 1e-9) << GetParam() << " [m]";
      ASSERT_LT(dr, 1e-9) << GetParam();
      double dmax = 0;
      for (int i = 0; i < 6; ++i) dmax = std::max(dmax, angdist(s.q[i], q[i]));
      hit |= dmax < 1e-6;
    }
    found += hit;
    several += sols.size() >= 2;
    solutions += sols.size();
  }
  EXPECT_GE(found, total * 99 / 100) << GetParam() << ": generator among the solutions for " << found << " of "
                                     << total;
  EXPECT_GE(several, total * 99 / 100) << GetParam() << ": two or more solutions for " << several << " of " << total;
  RecordProperty("generator_found", found);
  RecordProperty("mean_solutions_x100", static_cast<int>(100 * solutions / static_cast<std::size_t>(total)));
  std::printf("%s: generator found %d/%d, mean %.2f solutions\n", GetParam(), found, total,
              static_cast<double>(solutions) / total);
}

// The configuration flags tell IK branches apart: on 300 random poses whose 8 solutions were all found, the eight
// (shoulder, elbow, wrist) triples are distinct, and matches() accepts each solution for its own flags only.
TEST_P(ExampleArmIk, ConfigurationFlagsTellTheEightBranchesApart) {
  const robot::Kinematics kin(
      io::load_robot(std::string(ARMTRAJ_SOURCE_DIR) + "/examples/robots/" + GetParam() + ".urdf"));
  std::mt19937_64 g(5);
  int checked = 0;
  for (int n = 0; n < test::cases(300); ++n) {
    const auto q = random_q(kin.robot(), g);
    robot::NumericIkOptions opt;
    opt.seed = static_cast<std::uint64_t>(n);
    const auto sols = robot::inverse_kinematics(kin, kin.forward(q), robot::JointVector::Zero(6), opt);
    if (sols.size() != 8) continue;
    std::set<std::tuple<bool, bool, bool>> seen;
    for (const auto& s : sols) {
      const auto c = robot::configuration_of(kin, s.q);
      ASSERT_TRUE(c.front && c.elbow_up && c.wrist_positive);
      seen.insert({*c.front, *c.elbow_up, *c.wrist_positive});
      EXPECT_TRUE(robot::matches(kin, s.q, c));
      robot::Configuration other = c;
      other.elbow_up = !*c.elbow_up;
      int others = 0;
      for (const auto& t : sols) others += robot::matches(kin, t.q, other);
      EXPECT_GE(others, 1);
    }
    ++checked;
    EXPECT_EQ(seen.size(), 8u) << GetParam() << " pose " << n;
  }
  EXPECT_GT(checked, test::cases(300) / 3) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Urdf, ExampleArmIk, ::testing::Values("ur5e", "irb120", "paper_arm"));
