// armtraj plan with a cell: bad cells are input errors naming the file, the object and the field (exit 2, one line,
// nothing written); a good one adds the clearance to the table and summary.json.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "apps/cli_runner.hpp"

namespace armtraj::test {
namespace {

const std::string kGood =
    "objects:\n  - {name: floor, shape: half_space, pose: {xyz: [0, 0, -0.1]}}\n"
    "  - {name: post, shape: cylinder, radius: 0.02, length: 0.5, pose: {xyz: [0.6, 0, 0.25]}}\n";

CliResult plan_with_cell(const Sandbox& sb, const std::string& cell_text, const std::vector<std::string>& extra = {}) {
  sb.write("task.yaml", small_task());
  sb.write("cell.yaml", cell_text);
  std::vector<std::string> args = {"plan",  "--task", "task.yaml", "--cell",    "cell.yaml",
                                   "--out", "out",    "--quiet",   "--no-plots"};
  args.insert(args.end(), extra.begin(), extra.end());
  return run(sb, args);
}

TEST(CellCli, BadCellsNameFileObjectAndField) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"objects:\n  - {name: a, shape: cone, radius: 1}\n", "cell.yaml:2:"},
      {"objects:\n  - {name: a, shape: cone, radius: 1}\n", "objects[0] ('a').shape: value 'cone' is not a shape"},
      {"objects:\n  - {name: a, shape: sphere, radius: -1}\n", "objects[0] ('a'): radius is -1"},
      {"objects:\n  - {name: a, shape: sphere, radius: .nan}\n", "objects[0] ('a').radius"},
      {"objects:\n  - {name: a, shape: box, size: [1, 0, 1]}\n", "objects[0] ('a'): size[1] is 0"},
      {"objects:\n  - {name: a, shape: sphere, radius: 1, pose: {xyz: [0, .nan, 0]}}\n", "objects[0] ('a').pose.xyz"},
      {"objects:\n  - {name: a, shape: mesh, file: absent.stl}\n", "objects[0] ('a').file"},
      {"objects:\n  - {name: a, shape: mesh, file: empty.stl}\n", "empty.stl"},
      {"objects:\n  - {name: a, shape: sphere, radius: 0.1, pose: {xyz: [2, 0, 0]}}\nallowed_contacts: [[a, elbow]]\n",
       "allowed_contacts[0]: 'elbow' is not an object"},
      {"objects:\n  - {name: a, shape: sphere, length: 1, radius: 1}\n",
       "objects[0] ('a').length: not a key of a sphere"},
      {"objects:\n  - {name: a, shape: sphere, radius: 1, colour: red}\n", "colour"},
      {"tool:\n  - {name: t, shape: half_space}\n", "tool[0] ('t').shape: a half-space cannot be part of the tool"},
  };
  for (const auto& [text, needle] : cases) {
    Sandbox sb;
    sb.write("empty.stl", "");
    const auto r = plan_with_cell(sb, text);
    SCOPED_TRACE(text);
    expect_input_error(r, needle);
    EXPECT_FALSE(fs::exists(sb.work() / "out")) << "nothing written";
  }
  Sandbox sb;
  // Configuration flags of Cartesian waypoints.
  const fs::path ex = fs::path(ARMTRAJ_SOURCE_DIR) / "examples";
  const std::string ur =
      replace(slurp(ex / "ur5e_task.yaml"), "robot: robots/ur5e.urdf", "robot: " + (ex / "robots/ur5e.urdf").string());
  sb.write("ur.yaml", replace(ur, "  cartesian:\n", "  config: {elbow: sideways}\n  cartesian:\n"));
  expect_input_error(run(sb, {"plan", "--task", "ur.yaml", "--quiet"}), "waypoints.config.elbow: value 'sideways'");
  sb.write("ur.yaml", replace(ur, "rpy: [pi, 0, pi/2]}   # pick", "rpy: [pi, 0, pi/2], config: {knee: up}}"));
  expect_input_error(run(sb, {"plan", "--task", "ur.yaml", "--quiet"}), "knee");
  expect_input_error(plan_with_cell(sb, kGood, {"--clearance", "-0.1"}), "--clearance");
  expect_input_error(plan_with_cell(sb, kGood, {"--clearance", "nan"}), "--clearance");
  sb.write("task.yaml", small_task());
  expect_input_error(run(sb, {"plan", "--task", "task.yaml", "--clearance", "0.01", "--quiet"}), "needs a cell");
  // The base sphere of the paper arm sits in a floor at z = 0: the fixed overlap is named with its remedy.
  expect_input_error(plan_with_cell(sb, "objects:\n  - {name: floor, shape: half_space}\n"),
                     "add [base, floor] to allowed_contacts");
}

TEST(CellCli, GoodCellAddsTheClearance) {
  Sandbox sb;
  const auto r = plan_with_cell(sb, kGood, {"--json", "--clearance", "0.005"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(sb.work() / "out" / "summary.json"));
  EXPECT_EQ(j["cell"]["objects"].size(), 2u);
  EXPECT_EQ(j["cell"]["clearance_m"], 0.005);
  for (const auto& res : j["results"]) {
    ASSERT_TRUE(res.contains("clearance"));
    const auto& c = res["clearance"];
    EXPECT_EQ(c["required_m"], 0.005);
    EXPECT_EQ(c["collision_free"], c["status"] == "free");
    if (c["status"] != "free") {
      EXPECT_FALSE(res["within_limits"].get<bool>());
    }
  }
}

// A URDF whose mesh is missing plans without a cell (one warning line) and refuses a cell, naming the link and file.
TEST(CellCli, MissingMeshWarnsAndOnlyTheCellRefuses) {
  Sandbox sb;
  sb.write("r.urdf",
           "<robot name='r'><link name='base'/><link name='arm'><collision><geometry><mesh filename='arm.stl'/>"
           "</geometry></collision></link><joint name='j' type='revolute'><parent link='base'/><child link='arm'/>"
           "<origin xyz='0 0 0.3'/><axis xyz='0 1 0'/><limit lower='-1' upper='1' velocity='1' effort='1'/></joint>"
           "</robot>");
  sb.write("t.yaml",
           "robot: r.urdf\nwaypoints:\n  joint: [[0], [0.5]]\nlimits: {velocity: 1, acceleration: 1}\n"
           "optimizers: [gkso]\nsettings: {population: 10, iterations: 5}\n");
  const auto ok = run(sb, {"plan", "--task", "t.yaml", "--out", "a", "--no-plots"});
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.err.find("warning: 1 collision mesh(es) not found"), std::string::npos) << ok.err;
  EXPECT_NE(ok.err.find("link 'arm'"), std::string::npos) << ok.err;
  sb.write("cell.yaml", kGood);
  expect_input_error(run(sb, {"plan", "--task", "t.yaml", "--cell", "cell.yaml", "--out", "b", "--quiet"}),
                     "robot body 'arm': its mesh");
}

// --avoid on the UR5e task with a post between the pick and the place: certified free, the same bytes twice.
TEST(CellCli, AvoidIsDeterministic) {
  Sandbox sb;
  const fs::path ex = fs::path(ARMTRAJ_SOURCE_DIR) / "examples";
  std::string task = slurp(ex / "ur5e_cell_task.yaml");
  task = replace(task, "robot: robots/ur5e.urdf", "robot: " + (ex / "robots/ur5e.urdf").string());
  task = replace(task, "cell: cells/foundry.yaml", "cell: cell.yaml");
  sb.write("task.yaml", task);
  sb.write("cell.yaml", slurp(ex / "cells/foundry.yaml") +
                            "  - {name: post, shape: cylinder, radius: 0.03, length: 0.2, pose: {xyz: [-0.025, -0.4, "
                            "0.39]}}\n");
  std::string cell = slurp(sb.work() / "cell.yaml");
  // The post belongs to objects (before the tool list): move the appended line up.
  const auto post = cell.substr(cell.rfind("  - {name: post"));
  cell = replace(cell.substr(0, cell.rfind("  - {name: post")), "# The gripper", post + "# The gripper");
  sb.write("cell.yaml", cell);
  std::string first;
  for (const char* out : {"a", "b"}) {
    const auto r = run(sb, {"plan", "--task", "task.yaml", "--avoid", "--out", out, "--quiet", "--no-plots"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(slurp(sb.work() / out / "summary.json"));
    EXPECT_EQ(j["cell"]["avoid"]["status"], "clear");
    EXPECT_GE(j["cell"]["avoid"]["via_points"].get<int>(), 1);
    for (const auto& res : j["results"]) EXPECT_EQ(res["clearance"]["status"], "free");
    const std::string bytes = slurp(sb.work() / out / "trajectory_smooth.csv");
    if (first.empty())
      first = bytes;
    else
      EXPECT_EQ(bytes, first) << "the same seed gives the same bytes";
  }
}

}  // namespace
}  // namespace armtraj::test
