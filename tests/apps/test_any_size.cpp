// Any robot size through the program: 3- and 7-joint arms planned and run through the experiment (every table
// and the report cover every joint); the output selection (--outputs) writes exactly the chosen files.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/cli_runner.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace armtraj;

namespace {
/// A serial arm of n revolute joints (DH rows cycling through the paper arm's shapes) and a 4-waypoint task.
std::string task_text(std::size_t n) {
  std::string robot = fmt::format("  name: arm{}\n  convention: standard\n  joints:\n", n);
  const char* alpha[] = {"-pi/2", "0", "-pi/2", "pi/2", "-pi/2", "0", "pi/2"};
  const double a[] = {32, 108, 20, 0, 0, 0, 40};
  for (std::size_t j = 0; j < n; ++j)
    robot += fmt::format(
        "    - {{name: j{}, type: revolute, alpha: {}, a: {}, d: {}, offset: 0, range: [-3, 3], max_velocity: 2, "
        "max_acceleration: 2}}\n",
        j + 1, alpha[j % 7], a[j % 7], j % 2 ? 0 : 50);
  std::string w = "waypoints:\n  joint:\n";
  for (int k = 0; k < 4; ++k) {
    std::vector<std::string> q;
    for (std::size_t j = 0; j < n; ++j) q.push_back(fmt::format("{:.3f}", 0.4 * std::sin(1.3 * k + 0.7 * j) * (k + 1)));
    w += fmt::format("    - [{}]\n", fmt::join(q, ", "));
  }
  return fmt::format(
      "name: arm{}\nrobot:\n{}{}limits:\n  velocity: 1.5\n  acceleration: 2\n  smooth_jerk: 20\n"
      "optimizers: [gkso, ipso]\nseed: 3\n",
      n, robot, w);
}
}  // namespace

class AnySize : public ::testing::TestWithParam<std::size_t> {};

TEST_P(AnySize, PlanAndExperimentCoverEveryJoint) {
  const std::size_t n = GetParam();
  test::Sandbox sb;
  const auto task = sb.write("task.yaml", task_text(n));
  for (const std::string method : {"spline353", "bspline", "smooth"}) {
    const auto r = test::run(
        sb, {"plan", "--task", task.string(), "--method", method, "--quiet", "--no-plots", "--out", "p_" + method});
    ASSERT_EQ(r.code, 0) << method << ": " << r.err;
    const auto j = nlohmann::json::parse(test::slurp(sb.work() / ("p_" + method) / "summary.json"));
    EXPECT_EQ(j["robot"]["joints"].size(), n);
    for (const auto& res : j["results"]) {
      EXPECT_EQ(res["joints"].size(), n);
      EXPECT_TRUE(res["within_limits"].get<bool>()) << method;
    }
  }
  const auto e = test::run(sb, {"experiment", "--task", task.string(), "--seeds", "1", "--jobs", "2", "--quiet",
                                "--no-plots", "--out", "e"});
  ASSERT_EQ(e.code, 0) << e.err;
  const auto t5 = test::slurp(sb.work() / "e" / "table5_final_times.csv");
  for (std::size_t j = 1; j <= n; ++j) EXPECT_NE(t5.find(fmt::format(",ipso,joint{},", j)), std::string::npos) << j;
  EXPECT_EQ(t5.find(fmt::format(",joint{},", n + 1)), std::string::npos);
  const auto report = test::slurp(sb.work() / "e" / "report.md");
  EXPECT_NE(report.find(fmt::format("{} joints", n)), std::string::npos);
  EXPECT_NE(report.find("I-PSO ours"), std::string::npos);
  EXPECT_EQ(report.find("PSO paper | PSO ours"), std::string::npos) << "only the task's optimizers";
}

INSTANTIATE_TEST_SUITE_P(Joints, AnySize, ::testing::Values(3, 6, 7));

TEST(Outputs, OnlyTheChosenOutputsAreWritten) {
  test::Sandbox sb;
  auto r = test::run(sb, {"plan", "--quiet", "--optimizer", "gkso", "--outputs", "ros", "--out", "ros"});
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<std::string> files;
  for (const auto& f : fs::directory_iterator(sb.work() / "ros")) files.push_back(f.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{".armtraj-results", "ros_joint_trajectory_baseline.yaml",
                                             "ros_joint_trajectory_gkso.yaml"}));
  // --json prints the summary from memory even when summary.json is not written
  r = test::run(sb, {"plan", "--quiet", "--optimizer", "gkso", "--outputs", "csv", "--json", "--out", "csv"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(fs::exists(sb.work() / "csv" / "summary.json"));
  EXPECT_TRUE(fs::exists(sb.work() / "csv" / "trajectory_gkso.csv"));
  EXPECT_EQ(j["results"][0]["optimizer"], "gkso");
  EXPECT_NE(std::find(j["files"].begin(), j["files"].end(), "trajectory_gkso.csv"), j["files"].end());
  // an unknown output is an input error naming the flag, and nothing is written
  r = test::run(sb, {"plan", "--quiet", "--outputs", "csv,pdf", "--out", "bad"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--outputs 'csv,pdf': 'pdf' is not an output"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(sb.work() / "bad"));
  // the task key, and its bad value named with file and line
  const auto text = test::slurp(fs::path(ARMTRAJ_SOURCE_DIR) / "examples/paper_task.yaml");
  const auto task = sb.write("json_only.yaml", text + "outputs: [json]\n");
  r = test::run(sb, {"plan", "--task", task.string(), "--quiet", "--optimizer", "gkso", "--out", "json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(sb.work() / "json" / "summary.json"));
  EXPECT_FALSE(fs::exists(sb.work() / "json" / "trajectory_gkso.csv"));
  const auto bad = sb.write("bad_outputs.yaml", text + "outputs: [json, mp4]\n");
  r = test::run(sb, {"plan", "--task", bad.string(), "--quiet", "--out", "bad2"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("outputs[1]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'mp4' is not an output"), std::string::npos) << r.err;
}
