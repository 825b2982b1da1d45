// armtraj plan with a motion program: bad programs exit 2 with one line naming the waypoint and key, writing nothing;
// a good one prints the zones' gain and reports the program in summary.json.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "apps/cli_runner.hpp"

namespace armtraj::test {
namespace {

const fs::path kExamples = fs::path(ARMTRAJ_SOURCE_DIR) / "examples";

std::string pick_place() {
  return replace(slurp(kExamples / "ur5e_pick_place.yaml"), "robot: robots/ur5e.urdf",
                 "robot: " + (kExamples / "robots/ur5e.urdf").string());
}

TEST(ProgramCli, BadProgramsExitTwoNamingWaypointAndKey) {
  const std::string zones = slurp(kExamples / "paper_task_zones.yaml");
  const std::string pp = pick_place();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {replace(zones, "-0.35], zone: 0.1}", "-0.35], zone: 0.9}"),
       "waypoints.joint[1].zone: 0.9 rad is more than half the distance to waypoint"},
      {replace(zones, "-0.35], zone: 0.1}", "-0.35], dwell: -0.3}"), "waypoints.joint[1].dwell: value -0.3 s"},
      {replace(zones, "-0.35], zone: 0.1}", "-0.35], move: lin}"),
       "waypoints.joint[1].move: lin needs a pose to move to"},
      {replace(pp, "{xyz: [-0.3, -0.35, 0.33], rpy: [pi, 0, pi/2], move: lin",
               "{xyz: [-0.3, -0.35, 1.33], rpy: [pi, 0, pi/2], move: lin"),
       "waypoints.cartesian[1]"},
      {replace(pp, "tcp_limits: {velocity: 0.25", "tcp_limits: {velocity: -0.25"), "tcp_limits.velocity"},
      {replace(pp, "move: lin}               # 2", "move: lin, zone: 0.01}  # 2"), "waypoints.cartesian[2].zone"},
      {replace(zones, "method: smooth", "method: spline353"),
       "waypoints.joint[1]: stop, dwell, zone and move: lin need a method that plans motion programs"},
  };
  for (const auto& [text, needle] : cases) {
    Sandbox sb;
    sb.write("task.yaml", text);
    SCOPED_TRACE(needle);
    expect_input_error(run(sb, {"plan", "--task", "task.yaml", "--out", "out", "--quiet", "--no-plots"}), needle);
    EXPECT_FALSE(fs::exists(sb.work() / "out")) << "nothing written";
  }
}

TEST(ProgramCli, ZonesArePrintedAndReported) {
  Sandbox sb;
  sb.write("task.yaml", slurp(kExamples / "paper_task_zones.yaml"));
  const auto r = run(sb, {"plan", "--task", "task.yaml", "--out", "out", "--no-plots"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("fly-by zones save"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(slurp(sb.work() / "out" / "summary.json"));
  const auto& p = j["results"][0]["program"];
  EXPECT_TRUE(p["within"].get<bool>());
  EXPECT_GT(p["zone_gain_s"].get<double>(), 0.3);
  EXPECT_LE(p["waypoints"][1]["deviation"].get<double>(), 0.1 + 1e-9);  // the certificate's pass tolerance
  EXPECT_EQ(j["motion_program"][1]["zone"].get<double>(), 0.1);
  EXPECT_TRUE(j["physical_lower_bound"]["kind"].get<std::string>().find("none") != std::string::npos);
}

}  // namespace
}  // namespace armtraj::test
