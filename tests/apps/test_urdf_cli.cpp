// URDF robots through the program: the paper arm's URDF plans exactly as its DH table, the example tasks plan
// within their limits, and bad URDFs exit 2 with one line naming the file and the element.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include "apps/cli_runner.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace armtraj;
using test::slurp;

namespace {
std::string example(const std::string& rel) {
  return (fs::path(ARMTRAJ_SOURCE_DIR) / "examples" / rel).string();
}
std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  if (at == std::string::npos) throw std::runtime_error("'" + from + "' not found");
  return s.replace(at, from.size(), to);
}
}  // namespace

TEST(UrdfCli, PaperArmUrdfPlansExactlyAsItsDhTable) {
  test::Sandbox sb;
  const auto task = slurp(example("paper_task.yaml"));
  sb.write("dh.yaml", replaced(task, "robot: paper ", "robot: " + example("paper_robot.yaml") + " "));
  sb.write("urdf.yaml", replaced(task, "robot: paper ", "robot: " + example("robots/paper_arm.urdf") + " "));
  for (const std::string name : {"dh", "urdf"})
    ASSERT_EQ(
        test::run(sb, {"plan", "--task", name + ".yaml", "--quiet", "--no-plots", "--optimizer", "gkso", "--out", name})
            .code,
        0);
  // the built-in task with --robot: the same arm again
  ASSERT_EQ(test::run(sb, {"plan", "--robot", example("robots/paper_arm.urdf"), "--quiet", "--no-plots", "--optimizer",
                           "gkso", "--out", "flag"})
                .code,
            0);
  for (const std::string file : {"trajectory_gkso.csv", "ros_joint_trajectory_gkso.yaml", "trajectory_baseline.csv"}) {
    EXPECT_EQ(slurp(sb.work() / "dh" / file), slurp(sb.work() / "urdf" / file)) << file;
    EXPECT_EQ(slurp(sb.work() / "dh" / file), slurp(sb.work() / "flag" / file)) << file;
  }
  auto a = nlohmann::json::parse(slurp(sb.work() / "dh/summary.json"));
  auto b = nlohmann::json::parse(slurp(sb.work() / "urdf/summary.json"));
  EXPECT_EQ(a["robot"]["convention"], "standard");
  EXPECT_EQ(b["robot"]["convention"], "urdf");
  ASSERT_EQ(a["results"].size(), b["results"].size());
  for (std::size_t i = 0; i < a["results"].size(); ++i) {
    EXPECT_EQ(a["results"][i]["total_time"], b["results"][i]["total_time"]);
    EXPECT_EQ(a["results"][i]["joints"], b["results"][i]["joints"]);
    EXPECT_NEAR(a["results"][i]["path_length_m"].get<double>(), b["results"][i]["path_length_m"].get<double>(), 1e-9);
  }
  EXPECT_EQ(a["limits"], b["limits"]);
}

TEST(UrdfCli, CartesianTasksForEveryExampleArmPlanWithinLimits) {
  test::Sandbox sb;
  for (const std::string task : {"ur5e_task.yaml", "irb120_task.yaml", "paper_arm_task.yaml"}) {
    const auto r = test::run(sb, {"plan", "--task", example(task), "--quiet", "--no-plots", "--method", "stop",
                                  "--outputs", "json", "--out", task + ".out"});
    ASSERT_EQ(r.code, 0) << task << ": " << r.err;
    const auto j = nlohmann::json::parse(slurp(sb.work() / (task + ".out") / "summary.json"));
    EXPECT_EQ(j["robot"]["convention"], "urdf") << task;
    ASSERT_EQ(j["cartesian_waypoints"].size(), 4u) << task;
    for (const auto& c : j["cartesian_waypoints"]) EXPECT_GE(c["ik_solutions"].get<int>(), 2) << task;
    for (const auto& res : j["results"]) EXPECT_TRUE(res["within_limits"].get<bool>()) << task;
  }
}

TEST(UrdfCli, FkAndIkReadUrdfFilesAndTheirChainEnds) {
  test::Sandbox sb;
  const auto ur5e = example("robots/ur5e.urdf");
  auto r = test::run(sb, {"fk", "--robot", ur5e, "--q", "0,0,0,0,0,0", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto p = nlohmann::json::parse(r.out)["position"];
  // the UR5e's zero pose: x = a2 + a3, y = −(d4 + d6), z = d1 − d5
  EXPECT_NEAR(p[0].get<double>(), -0.8172, 1e-12) << "[m]";
  EXPECT_NEAR(p[1].get<double>(), -0.2329, 1e-12);
  EXPECT_NEAR(p[2].get<double>(), 0.0628, 1e-12);
  r = test::run(sb, {"fk", "--robot", ur5e, "--tip", "link3", "--q", "0,0,0", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  r = test::run(sb, {"ik", "--robot", ur5e, "--xyz", "-0.3,-0.35,0.45", "--rpy", "pi,0,pi/2", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["solutions"].size(), 8u);  // shoulder × elbow × wrist
}

// A UR5e on a 3-m rail (a prismatic joint): the rail waypoints are metres, and the ROS file read back holds those
// metres at the waypoint instants (with --ros-period knots, every waypoint is a point); the CSV says m for the rail.
TEST(UrdfCli, RailPositionsInTheRosFileAreTheRailsMetres) {
  test::Sandbox sb;
  sb.write("rail.yaml", "name: rail\nrobot: {file: " + example("robots/ur5e_on_rail.urdf") +
                            ", base: world, tip: tool0}\n"
                            "waypoints:\n  joint:\n"
                            "    - [0.2, 0, -1.9, 1.9, -1.57, -1.57, 0]\n"
                            "    - [1.5, 0.5, -1.5, 1.5, -1.57, -1.57, 0]\n"
                            "    - [2.5, 1.0, -1.9, 1.9, -1.57, -1.57, 0]\n"
                            "limits: {from_robot: true, acceleration: [0.5, 2.5, 2.5, 2.5, 2.5, 2.5, 2.5], "
                            "jerk: [2, 25, 25, 25, 25, 25, 25]}\nmethod: smooth\n");
  const auto r = test::run(sb, {"plan", "--task", "rail.yaml", "--quiet", "--outputs", "csv,ros,json", "--ros-period",
                                "knots", "--out", "o"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto summary = nlohmann::json::parse(slurp(sb.work() / "o/summary.json"));
  const auto& seg = summary["results"][0]["joints"][0]["segment_times"];
  const double at[3] = {0, seg[0].get<double>(), seg[0].get<double>() + seg[1].get<double>()};
  const double rail[3] = {0.2, 1.5, 2.5};  // [m]
  const YAML::Node ros = YAML::LoadFile((sb.work() / "o/ros_joint_trajectory_smooth.yaml").string());
  EXPECT_EQ(ros["header"]["frame_id"].as<std::string>(), "world");
  EXPECT_EQ(ros["joint_names"][0].as<std::string>(), "rail");
  int found = 0;
  for (const auto& p : ros["points"]) {
    const double t = p["time_from_start"]["sec"].as<double>() + 1e-9 * p["time_from_start"]["nanosec"].as<double>();
    for (int k = 0; k < 3; ++k)
      if (std::abs(t - at[k]) < 1e-9) {
        EXPECT_NEAR(p["positions"][0].as<double>(), rail[k], 1e-9) << "waypoint " << k << " [m]";
        ++found;
      }
    EXPECT_LE(std::abs(p["velocities"][0].as<double>()), 1.0 + 1e-9) << "the URDF's 1 m/s";
  }
  EXPECT_EQ(found, 3);
  EXPECT_NE(slurp(sb.work() / "o/ros_joint_trajectory_smooth.yaml").find("positions m rad rad"), std::string::npos);
  EXPECT_NE(slurp(sb.work() / "o/trajectory_smooth.csv").find("q_<joint> [m rad rad rad rad rad rad]"),
            std::string::npos);
  // UR's `base` frame, a sibling of base_link, as the chain's base: the chain runs up to base_link and down
  const auto fk = test::run(sb, {"fk", "--robot", example("robots/ur5e_on_rail.urdf"), "--base", "base", "--tip",
                                 "tool0", "--q", "0,0,0,0,0,0", "--json"});
  ASSERT_EQ(fk.code, 0) << fk.err;
  const auto p = nlohmann::json::parse(fk.out)["position"];
  EXPECT_NEAR(p[0].get<double>(), 0.8172, 1e-12) << "x of base_link's -0.8172 m, turned by pi about z [m]";
  EXPECT_NEAR(p[1].get<double>(), 0.2329, 1e-12);
  EXPECT_NEAR(p[2].get<double>(), 0.0628, 1e-12);
}

TEST(UrdfCli, BadUrdfExitsTwoWithOneLineNamingFileAndElement) {
  test::Sandbox sb;
  struct Case {
    std::string file, xml, expect;
    std::vector<std::string> extra;
  };
  const std::string ab = "<link name=\"a\"/><link name=\"b\"/>";
  const std::string lim = "<limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/>";
  const std::vector<Case> cases = {
      {"malformed.urdf", "<robot name=\"x\">\n<link name=\"a\">\n</robot>\n", "malformed.urdf:3: malformed XML", {}},
      {"unknown_tip.urdf",
       "<robot name=\"x\">" + ab + "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>" + lim +
           "</joint></robot>",
       "tip link 'hand' is not in the file",
       {"--tip", "hand"}},
      {"loop.urdf",
       "<robot name=\"x\">" + ab +
           "<link name=\"c\"/>\n<joint name=\"j1\" type=\"revolute\"><parent link=\"a\"/>"
           "<child link=\"b\"/>" +
           lim +
           "</joint>\n<joint name=\"j2\" type=\"revolute\"><parent link=\"c\"/>"
           "<child link=\"b\"/>" +
           lim + "</joint></robot>",
       "loop.urdf:3: joint 'j2': link 'b' is already the child of joint 'j1': a closed loop",
       {}},
      {"mimic.urdf",
       "<robot name=\"x\">" + ab + "\n<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>" +
           lim + "<mimic joint=\"k\"/></joint></robot>",
       "mimic.urdf:2: joint 'j': a mimic joint",
       {}},
      {"nolimit.urdf",
       "<robot name=\"x\">" + ab +
           "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
           "</joint></robot>",
       "nolimit.urdf:1: joint 'j': a revolute joint without <limit>",
       {}},
      {"arm.urdf.xacro",
       "<robot xmlns:xacro=\"http://www.ros.org/wiki/xacro\" name=\"x\"/>",
       "arm.urdf.xacro: a xacro file: expand it first",
       {}},
      {"hidden_xacro.urdf",
       "<robot xmlns:xacro=\"http://www.ros.org/wiki/xacro\" name=\"x\"/>",
       "hidden_xacro.urdf:1: a xacro file: expand it first",
       {}},
  };
  for (const auto& c : cases) {
    const auto path = sb.write(c.file, c.xml);
    std::vector<std::string> args = {"fk", "--robot", path.string(), "--q", "0"};
    args.insert(args.end(), c.extra.begin(), c.extra.end());
    const auto r = test::run(sb, args);
    EXPECT_EQ(r.code, 2) << c.file << ": " << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << "expected '" << c.expect << "' in: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

TEST(UrdfCli, TaskFileNamesTheChainEndsAndMissingAccelerationIsAnError) {
  test::Sandbox sb;
  const auto ur5e = example("robots/ur5e.urdf");
  const std::string base = "name: t\nrobot: {file: " + ur5e +
                           ", tip: link3}\nwaypoints:\n  joint:\n"
                           "    - [0, -1, 1]\n    - [0.5, -1.2, 1.4]\n";
  sb.write("ok.yaml", base + "limits: {from_robot: true, acceleration: 2}\nmethod: stop\n");
  auto r = test::run(sb, {"plan", "--task", "ok.yaml", "--quiet", "--outputs", "json", "--out", "ok"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(sb.work() / "ok/summary.json"))["robot"]["joints"].size(), 3u);
  sb.write("noacc.yaml", base + "limits: {from_robot: true}\nmethod: stop\n");
  r = test::run(sb, {"plan", "--task", "noacc.yaml", "--quiet", "--out", "noacc"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("limits.from_robot: joint 'joint1' has no acceleration limit"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(sb.work() / "noacc"));
  // --robot replaces the task's arm; a joint count that does not fit is an error naming the flag
  r = test::run(sb, {"plan", "--robot", ur5e, "--tip", "link3", "--quiet", "--out", "three"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--robot: 'ur5e' has 3 joints, the task 'paper_task' has 6"), std::string::npos) << r.err;
  r = test::run(sb, {"plan", "--tip", "link3", "--quiet", "--out", "three"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--base/--tip: give the URDF with --robot"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(sb.work() / "three"));
}

TEST(UrdfCli, ExperimentSolvesCartesianWaypointsOfAUrdfTask) {
  test::Sandbox sb;
  auto task = replaced(slurp(example("irb120_task.yaml")), "method: smooth", "method: spline353");
  task = replaced(task, "robot: robots/irb120.urdf", "robot: " + example("robots/irb120.urdf"));
  sb.write("irb.yaml", task);
  const auto r =
      test::run(sb, {"experiment", "--task", "irb.yaml", "--seeds", "1", "--no-plots", "--quiet", "--out", "exp"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(slurp(sb.work() / "exp/report.md").find("Task `irb120_pick_and_place`: 4 waypoints, 6 joints"),
            std::string::npos);
}

TEST(UrdfCli, ContinuousJointsPlanWithoutARange) {
  test::Sandbox sb;
  sb.write("cont.urdf",
           "<robot name=\"cont\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>"
           "<joint name=\"spin\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 1\"/>"
           "<limit velocity=\"2\" effort=\"1\"/></joint>"
           "<joint name=\"arm\" type=\"revolute\"><parent link=\"b\"/><child link=\"c\"/><origin xyz=\"0.3 0 0\"/>"
           "<axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint></robot>");
  sb.write("cont.yaml",
           "name: cont\nrobot: cont.urdf\nwaypoints:\n  joint:\n    - [0, 0]\n    - [4, 0.5]\n    - [-3, -0.5]\n"
           "limits: {from_robot: true, acceleration: 3, jerk: 30}\noptimizers: [gkso]\n");
  for (const std::string method : {"spline353", "stop", "bspline"}) {
    const auto r = test::run(
        sb, {"plan", "--task", "cont.yaml", "--method", method, "--quiet", "--outputs", "json,csv", "--out", method});
    ASSERT_EQ(r.code, 0) << method << ": " << r.err;
    const auto j = nlohmann::json::parse(slurp(sb.work() / method / "summary.json"));
    EXPECT_TRUE(j["limits"][0]["range"][0].is_null()) << "an unbounded range is written as null, never as inf";
    EXPECT_DOUBLE_EQ(j["limits"][1]["range"][1].get<double>(), 1.0);
    for (const auto& res : j["results"]) EXPECT_TRUE(res["within_limits"].get<bool>()) << method;
  }
}
