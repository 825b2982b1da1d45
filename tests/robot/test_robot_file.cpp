// Robot files: round trip of the shipped example, and one test per class of bad file.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "armtraj/io/error.hpp"
#include "armtraj/io/robot_file.hpp"
#include "support.hpp"

using namespace armtraj;

namespace {
std::string write_tmp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "armtraj_robot_tests";
  std::filesystem::create_directories(dir);
  const auto p = (dir / name).string();
  std::ofstream(p) << text;
  return p;
}
std::string error_of(const std::string& path) {
  try {
    (void)io::load_robot(path);
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}
const char* kGood = R"(name: two_link
convention: standard
joints:
  - {name: a, alpha: 0, a: 100, d: 0, range: [-1, 1], max_velocity: 1, max_acceleration: 2}
  - {name: b, alpha: -pi/2, a: 50, d: 0, range: [-2, 2], max_velocity: 1, max_acceleration: 2, max_jerk: 10}
)";
}  // namespace

TEST(RobotFile, ShippedPaperRobotEqualsTheBuiltIn) {
  const auto r = io::load_robot(std::string(ARMTRAJ_SOURCE_DIR) + "/examples/paper_robot.yaml");
  const auto b = robot::paper_robot();
  ASSERT_EQ(r.dof(), b.dof());
  ASSERT_TRUE(r.dh && b.dh);
  EXPECT_EQ(r.dh->convention, b.dh->convention);
  EXPECT_EQ(r.source, "standard");
  for (std::size_t i = 0; i < r.dof(); ++i) {
    EXPECT_DOUBLE_EQ(r.dh->rows[i].alpha, b.dh->rows[i].alpha);
    EXPECT_DOUBLE_EQ(r.dh->rows[i].a, b.dh->rows[i].a);
    EXPECT_DOUBLE_EQ(r.dh->rows[i].d, b.dh->rows[i].d);
    EXPECT_DOUBLE_EQ(r.dh->rows[i].offset, b.dh->rows[i].offset);
    EXPECT_TRUE(r.joints[i].placement.isApprox(b.joints[i].placement, 1e-15));
    EXPECT_DOUBLE_EQ(r.joints[i].lower, b.joints[i].lower);
    EXPECT_DOUBLE_EQ(r.joints[i].upper, b.joints[i].upper);
    EXPECT_DOUBLE_EQ(r.joints[i].max_velocity, b.joints[i].max_velocity);
    EXPECT_EQ(r.joints[i].max_acceleration, b.joints[i].max_acceleration);
  }
}

TEST(RobotFile, ReadsAGoodFileWithPiExpressions) {
  const auto r = io::load_robot(write_tmp("good.yaml", kGood));
  ASSERT_EQ(r.dof(), 2u);
  EXPECT_DOUBLE_EQ(r.dh->rows[1].alpha, -test::kPi / 2);
  ASSERT_TRUE(r.joints[1].max_jerk.has_value());
  EXPECT_DOUBLE_EQ(*r.joints[1].max_jerk, 10);
}

TEST(RobotFile, MissingField) {
  const auto e = error_of(write_tmp(
      "missing.yaml",
      "convention: standard\njoints:\n  - {alpha: 0, a: 1, range: [-1, 1], max_velocity: 1, max_acceleration: 1}\n"));
  EXPECT_NE(e.find("missing.yaml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("joints[0].d"), std::string::npos) << e;
  EXPECT_NE(e.find("missing required key"), std::string::npos) << e;
}

TEST(RobotFile, NonNumericValue) {
  const auto e = error_of(write_tmp("nonnum.yaml",
                                    "convention: standard\njoints:\n  - {alpha: 0, a: abc, d: 0, range: [-1, 1], "
                                    "max_velocity: 1, max_acceleration: 1}\n"));
  EXPECT_NE(e.find("nonnum.yaml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("joints[0].a"), std::string::npos) << e;
  EXPECT_NE(e.find("'abc' is not a number"), std::string::npos) << e;
}

TEST(RobotFile, NaNValue) {
  const auto e = error_of(write_tmp("nan.yaml",
                                    "convention: standard\njoints:\n  - {alpha: 0, a: 1, d: .nan, range: [-1, 1], "
                                    "max_velocity: 1, max_acceleration: 1}\n"));
  EXPECT_NE(e.find("joints[0].d"), std::string::npos) << e;
  EXPECT_NE(e.find("not finite"), std::string::npos) << e;
}

TEST(RobotFile, LowerAboveUpper) {
  const auto e = error_of(write_tmp("range.yaml",
                                    "convention: standard\njoints:\n  - {alpha: 0, a: 1, d: 0, range: [2, 1], "
                                    "max_velocity: 1, max_acceleration: 1}\n"));
  EXPECT_NE(e.find("joints[0].range"), std::string::npos) << e;
  EXPECT_NE(e.find("lower 2 > upper 1"), std::string::npos) << e;
}

TEST(RobotFile, NoJoints) {
  const auto e = error_of(write_tmp("nojoints.yaml", "convention: standard\njoints: []\n"));
  EXPECT_NE(e.find("nojoints.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("no joints"), std::string::npos) << e;
}

TEST(RobotFile, UnknownKeySuggestsNearest) {
  const auto e = error_of(write_tmp("typo.yaml",
                                    "convention: standard\njoints:\n  - {alpha: 0, a: 1, d: 0, range: [-1, 1], "
                                    "max_velocty: 1, max_acceleration: 1}\n"));
  EXPECT_NE(e.find("unknown key 'max_velocty'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'max_velocity'"), std::string::npos) << e;
}

TEST(RobotFile, MalformedYamlGivesLineAndColumn) {
  const auto e = error_of(write_tmp("bad.yaml", "convention: standard\njoints: [\n  - {a: 1\n"));
  EXPECT_NE(e.find("bad.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("malformed YAML"), std::string::npos) << e;
}

TEST(RobotFile, RoundTripThroughYaml) {
  const auto b = robot::paper_robot();
  const auto p = write_tmp("rt.yaml", io::robot_to_yaml(b));
  const auto r = io::load_robot(p);
  for (std::size_t i = 0; i < r.dof(); ++i) {
    EXPECT_DOUBLE_EQ(r.dh->rows[i].alpha, b.dh->rows[i].alpha);
    EXPECT_EQ(r.joints[i].max_acceleration, b.joints[i].max_acceleration);
    EXPECT_TRUE(r.joints[i].placement.isApprox(b.joints[i].placement, 1e-15));
  }
}
