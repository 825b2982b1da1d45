// Regression tests of the safety findings (one or more per numbered finding of the hostile-user review):
// the program is run by an argument vector (no shell) inside a temporary folder the test creates, with
// HOME pointed at a temporary folder too, so that nothing outside it can be touched even on failure.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include "apps/cli_runner.hpp"
#include "armtraj/io/gnuplot.hpp"
#include "armtraj/io/output_folder.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace armtraj;
using test::CliResult;
using test::expect_input_error;
using test::finish;
using test::lines;
using test::paper_task;
using test::replace;
using test::run;
using test::RunOptions;
using test::Sandbox;
using test::slurp;
using test::small_task;
using test::spawn;

namespace {

/// Every file of the tree with its bytes.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) m[fs::relative(e.path(), dir).string()] = slurp(e.path());
  return m;
}

bool csv_numbers_finite(const std::string& text) {
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) {
    if (line.empty() || line[0] == '#' || std::isalpha(static_cast<unsigned char>(line[0]))) continue;
    std::stringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ','))
      if (!std::isfinite(std::stod(c))) return false;
  }
  return true;
}

const std::string kInjection = "x';touch INJECTED;'";
const std::string kGnuplotInjection = "a'; system 'touch INJECTED'; print '";

bool injected(const Sandbox& sb) {
  for (const auto& e : fs::recursive_directory_iterator(sb.root()))
    if (e.path().filename() == "INJECTED") return true;
  return false;
}

}  // namespace

// ---- 1. command injection ----
TEST(Safety1_NoShell, HostileTaskAndJointNamesAndOutPathRunNothing) {
  Sandbox sb;
  auto t = small_task(kGnuplotInjection);
  t = replace(t, "robot: paper ", "robot: robot.yaml ");
  auto robot = slurp(fs::path(ARMTRAJ_SOURCE_DIR) / "examples/paper_robot.yaml");
  robot = replace(robot, "{name: joint1,", "{name: \"" + kGnuplotInjection + "\",");
  robot = replace(robot, "{name: joint2,", "{name: \"" + kInjection + "\",");
  sb.write("robot.yaml", robot);
  const auto task = sb.write("task.yaml", t);
  const CliResult r = run(sb, {"plan", "--task", task.string(), "--quiet", "--out", (sb.work() / kInjection).string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(injected(sb)) << "a name or path ran a command";
  if (io::have_gnuplot()) {
    EXPECT_TRUE(fs::exists(sb.work() / kInjection / "velocities.png"));
  }
  const auto ros = YAML::LoadFile((sb.work() / kInjection / "ros_joint_trajectory_gkso.yaml").string());
  EXPECT_EQ(ros["joint_names"][0].as<std::string>(), kGnuplotInjection);
  EXPECT_EQ(ros["joint_names"][1].as<std::string>(), kInjection);
}

TEST(Safety1_NoShell, HostileOutPathOfWorkspaceAndExperimentRunsNothing) {
  Sandbox sb;
  const CliResult w = run(sb, {"workspace", "--samples", "200", "--quiet", "--out", kInjection});
  ASSERT_EQ(w.code, 0) << w.err;
  const auto task = sb.write("task.yaml", small_task());
  const CliResult e =
      run(sb, {"experiment", "--task", task.string(), "--seeds", "1", "--quiet", "--out", kInjection + "e"});
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_FALSE(injected(sb));
  if (io::have_gnuplot()) {
    EXPECT_TRUE(fs::exists(sb.work() / kInjection / "workspace.png"));
  }
}

TEST(Safety1_NoShell, GnuplotStringsDoubleQuotesAndDropLineBreaks) {
  EXPECT_EQ(io::gnuplot_string("a'b"), "'a''b'");
  EXPECT_EQ(io::gnuplot_string("x\nsystem 'rm'"), "'x system ''rm'''");
  EXPECT_EQ(io::gnuplot_string(""), "''");
}

// ---- 2. --out on an existing folder ----
TEST(Safety2_OutFolders, AFolderWithTheUsersFilesIsRefusedAndUntouched) {
  Sandbox sb;
  fs::create_directories(sb.work() / "mine" / "sub");
  sb.write("mine/notes.txt", "my notes");
  sb.write("mine/sub/data.csv", "1,2,3");
  const auto before = snapshot(sb.work() / "mine");
  expect_input_error(run(sb, {"plan", "--quiet", "--out", "mine"}), "not an armtraj results folder");
  EXPECT_EQ(snapshot(sb.work() / "mine"), before);
}

TEST(Safety2_OutFolders, CurrentFolderItsParentsRootAndHomeAreRefused) {
  Sandbox sb;
  sb.write("source.cpp", "int main() {}");
  for (const std::string& out :
       std::vector<std::string>{".", "..", "./", sb.work().string(), "/", sb.home().string(), sb.root().string()}) {
    const CliResult r = run(sb, {"plan", "--quiet", "--out", out});
    EXPECT_EQ(r.code, 2) << out << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
  }
  expect_input_error(run(sb, {"workspace", "--quiet", "--out", "."}), "current folder");
  expect_input_error(run(sb, {"plan", "--quiet", "--out", sb.home().string()}), "home folder");
  EXPECT_EQ(slurp(sb.work() / "source.cpp"), "int main() {}");
}

TEST(Safety2_OutFolders, ARerunReplacesOnlyItsOwnFilesAndKeepsTheUsers) {
  Sandbox sb;
  const auto task = sb.write("task.yaml", small_task());
  ASSERT_EQ(run(sb, {"plan", "--task", task.string(), "--quiet", "--no-plots", "--out", "res"}).code, 0);
  ASSERT_TRUE(fs::exists(sb.work() / "res" / ".armtraj-results"));
  sb.write("res/my_analysis.txt", "keep me");
  const auto old_csv = slurp(sb.work() / "res" / "trajectory_gkso.csv");
  // second run with another optimizer: gkso's files (written by the first run) go, ipso's come, mine stay
  sb.write("task2.yaml", replace(small_task(), "optimizers: [gkso]", "optimizers: [ipso]"));
  const CliResult r =
      run(sb, {"plan", "--task", (sb.work() / "task2.yaml").string(), "--quiet", "--no-plots", "--out", "res/"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(sb.work() / "res" / "my_analysis.txt"), "keep me");
  EXPECT_FALSE(fs::exists(sb.work() / "res" / "trajectory_gkso.csv"));
  EXPECT_TRUE(fs::exists(sb.work() / "res" / "trajectory_ipso.csv"));
  EXPECT_FALSE(old_csv.empty());
  for (const auto& e : fs::directory_iterator(sb.work() / "res"))
    EXPECT_EQ(e.path().filename().string().find(".armtraj-staging"), std::string::npos) << e.path();
}

TEST(Safety2_OutFolders, AUserFileNamedLikeAResultIsNeverOverwritten) {
  Sandbox sb;
  const auto task = sb.write("task.yaml", small_task());
  ASSERT_EQ(run(sb, {"plan", "--task", task.string(), "--quiet", "--no-plots", "--out", "res"}).code, 0);
  fs::remove(sb.work() / "res" / "ee_waypoints.csv");
  sb.write("res/ee_waypoints.csv", "the user's own file");
  // written by armtraj last time? The marker says yes, so it is armtraj's to replace. A file not listed is not:
  sb.write("res/trajectory_pso.csv", "the user's own file");
  sb.write("task2.yaml", replace(small_task(), "optimizers: [gkso]", "optimizers: [pso]"));
  expect_input_error(
      run(sb, {"plan", "--task", (sb.work() / "task2.yaml").string(), "--quiet", "--no-plots", "--out", "res"}),
      "was not written by armtraj");
  EXPECT_EQ(slurp(sb.work() / "res" / "trajectory_pso.csv"), "the user's own file");
}

TEST(Safety2_OutFolders, SigtermDuringAWriteRemovesTheStagingAndKeepsThePreviousResults) {
  if (!io::have_gnuplot()) GTEST_SKIP() << "needs gnuplot to have a write that lasts";
  Sandbox sb;
  const auto task = sb.write("task.yaml", small_task());
  ASSERT_EQ(run(sb, {"plan", "--task", task.string(), "--quiet", "--no-plots", "--out", "res"}).code, 0);
  const auto before = snapshot(sb.work() / "res");
  const auto out = sb.root() / "o.txt", err = sb.root() / "e.txt";
  const pid_t pid = spawn(sb, {"plan", "--task", task.string(), "--quiet", "--out", "res"}, {}, out, err);
  bool staged = false;
  for (int i = 0; i < 4000 && !staged; ++i) {  // wait (≤ 40 s) until the staging folder exists
    for (const auto& e : fs::directory_iterator(sb.work() / "res"))
      staged |= e.path().filename().string().rfind(".armtraj-staging-", 0) == 0;
    if (!staged) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid, SIGTERM);
  const CliResult r = finish(pid, out, err);
  ASSERT_TRUE(staged);
  if (r.code == 0) GTEST_SKIP() << "the run finished before the signal arrived";
  EXPECT_EQ(r.code, 128 + SIGTERM) << r.err;
  EXPECT_EQ(snapshot(sb.work() / "res"), before) << "staging removed, previous results intact";
}

// ---- 3. disk full ----
TEST(Safety3_WriteErrors, AFullDiskExitsOneAndLeavesThePreviousResultIntact) {
  Sandbox sb;
  const auto task = sb.write("task.yaml", small_task());
  ASSERT_EQ(run(sb, {"plan", "--task", task.string(), "--quiet", "--no-plots", "--out", "res"}).code, 0);
  const auto before = snapshot(sb.work() / "res");
  RunOptions o;
  o.max_file_bytes = 200 * 1024;  // the trajectory CSVs are larger: a write fails with EFBIG
  const CliResult r = run(sb, {"plan", "--task", task.string(), "--quiet", "--no-plots", "--out", "res"}, o);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("cannot write"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("previous results are unchanged"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(sb.work() / "res"), before);
}

TEST(Safety3_WriteErrors, AFullDiskOnANewFolderLeavesNothing) {
  Sandbox sb;
  RunOptions o;
  o.max_file_bytes = 10 * 1024;
  const CliResult r = run(sb, {"plan", "--quiet", "--no-plots", "--optimizer", "gkso", "--out", "new/res"}, o);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_FALSE(fs::exists(sb.work() / "new")) << "the folders this run created are removed again";
}

// ---- 4. NaN and degenerate tasks ----
TEST(Safety4_Finite, TasksThatDoNotMoveAreInputErrors) {
  Sandbox sb;
  const std::string still =
      "name: still\nrobot: paper\nwaypoints:\n  joint:\n    - [0, 0, 0, 0, 0, 0]\n    - [0, 0, 0, 0, 0, 0]\n"
      "limits: {velocity: 1.5, acceleration: 2}\n";
  for (const std::string method : {"smooth", "spline353"}) {
    const auto t = sb.write("still.yaml", still + "method: " + method + "\n");
    expect_input_error(run(sb, {"plan", "--task", t.string(), "--quiet", "--out", "r"}), "same configuration");
  }
}

TEST(Safety4_Finite, AJointThatDoesNotMoveGivesFiniteOutputs) {
  Sandbox sb;
  const std::string t =
      "name: partly\nrobot: paper\nwaypoints:\n  joint:\n    - [0, 0, 0, 0, 0, 0]\n    - [0, 0, 0, 0, 0, 0]\n"
      "    - [0.1, 0, 0, 0, 0, 0]\nlimits: {velocity: 1.5, acceleration: 2, jerk: 20}\nmethod: smooth\n";
  const CliResult r =
      run(sb, {"plan", "--task", sb.write("p.yaml", t).string(), "--quiet", "--no-plots", "--out", "r"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(csv_numbers_finite(slurp(sb.work() / "r" / "trajectory_smooth.csv")));
  const auto s = nlohmann::json::parse(slurp(sb.work() / "r" / "summary.json"));
  EXPECT_TRUE(s["results"][0]["within_limits"].get<bool>());
}

TEST(Safety4_Finite, TinyBaselineAndHugeSearchBoxAreInputErrors) {
  Sandbox sb;
  auto a = replace(small_task(), "baseline_durations: [3, 8, 3]", "baseline_durations: [1e-300, 8, 3]");
  expect_input_error(run(sb, {"plan", "--task", sb.write("a.yaml", a).string(), "--quiet", "--out", "r"}),
                     "baseline_durations");
  auto b = replace(small_task(), "max_duration: 10", "max_duration: 1e300");
  expect_input_error(run(sb, {"plan", "--task", sb.write("b.yaml", b).string(), "--quiet", "--out", "r"}),
                     "max_duration");
  EXPECT_FALSE(fs::exists(sb.work() / "r"));
}

// ---- 5. buffer overflows ----
TEST(Safety5_Overflows, IkOnAThreeJointArmPrintsThreeValues) {
  Sandbox sb;
  const auto robot = sb.write("r3.yaml",
                              "name: r3\nconvention: standard\njoints:\n"
                              "  - {alpha: pi/2, a: 0, d: 100, range: [-3, 3], max_velocity: 1, max_acceleration: 1}\n"
                              "  - {alpha: 0, a: 200, d: 0, range: [-3, 3], max_velocity: 1, max_acceleration: 1}\n"
                              "  - {alpha: 0, a: 150, d: 0, range: [-3, 3], max_velocity: 1, max_acceleration: 1}\n");
  const CliResult fk = run(sb, {"fk", "--robot", robot.string(), "--q", "0.1,0.2,0.3", "--json"});
  ASSERT_EQ(fk.code, 0) << fk.err;
  const auto p = nlohmann::json::parse(fk.out)["position"];
  const CliResult r =
      run(sb, {"ik", "--robot", robot.string(), "--xyz",
               fmt::format("{},{},{}", p[0].get<double>(), p[1].get<double>(), p[2].get<double>()), "--rpy", "0,0,0"});
  EXPECT_TRUE(r.code == 0 || r.code == 2) << r.err;
  if (r.code == 0)
    for (std::size_t pos = r.out.find("solution "); pos != std::string::npos; pos = r.out.find("solution ", pos + 1)) {
      const auto line = r.out.substr(pos, r.out.find('\n', pos) - pos);
      EXPECT_EQ(std::count(line.begin(), line.end(), ','), 2) << line;
    }
}

TEST(Safety5_Overflows, MergeOfARunsFileWithABlankLineIsAnInputError) {
  Sandbox sb;
  const auto task = sb.write("task.yaml", small_task());
  for (const std::string k : {"1", "2"})
    ASSERT_EQ(run(sb, {"experiment", "--task", task.string(), "--seeds", "2", "--shard", k + "/2", "--quiet",
                       "--no-plots", "--out", "s" + k})
                  .code,
              0);
  const auto runs = sb.work() / "s1" / "runs.csv";
  const auto text = slurp(runs);
  sb.write("s1/runs.csv.tmp", text.substr(0, text.find('\n') + 1) + "\n" + text.substr(text.find('\n') + 1));
  fs::rename(sb.work() / "s1/runs.csv.tmp", runs);
  expect_input_error(run(sb, {"experiment", "merge", "s1", "s2", "--quiet", "--no-plots", "--out", "m"}), "empty line");
  sb.write("s1/runs.csv.tmp", text.substr(0, text.size() / 2));  // truncated mid-record
  fs::rename(sb.work() / "s1/runs.csv.tmp", runs);
  expect_input_error(run(sb, {"experiment", "merge", "s1", "s2", "--quiet", "--no-plots", "--out", "m"}), "runs.csv");
  sb.write("s2/shard.json.tmp", "{\"seeds\": ");
  fs::rename(sb.work() / "s2/shard.json.tmp", sb.work() / "s2/shard.json");
  expect_input_error(run(sb, {"experiment", "merge", "s2", "--quiet", "--no-plots", "--out", "m"}), "shard.json");
  sb.write("s2/shard.json.tmp", "{\"seeds\": \"x\", \"shard\": 3}");
  fs::rename(sb.work() / "s2/shard.json.tmp", sb.work() / "s2/shard.json");
  expect_input_error(run(sb, {"experiment", "merge", "s2", "--quiet", "--no-plots", "--out", "m"}), "shard.json");
}

// ---- 6. thread counts ----
TEST(Safety6_Threads, HugeJobCountsAreCappedNotFatal) {
  Sandbox sb;
  const auto task = sb.write("task.yaml", small_task());
  const CliResult r =
      run(sb, {"experiment", "--task", task.string(), "--seeds", "1", "--jobs", "100000", "--no-plots", "--out", "e"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("--jobs 100000"), std::string::npos) << "a note says the count was capped: " << r.err;
  const CliResult s = run(sb, {"study-smooth", "--tasks", "2", "--jobs", "100000", "--quiet", "--out", "s"});
  EXPECT_NE(s.code, -1) << s.err;
  EXPECT_EQ(s.signal, 0);
}

// ---- 7. resource guards ----
TEST(Safety7_Guards, SizesBeyondTheGuardsAreInputErrorsNamingTheLimit) {
  Sandbox sb;
  const auto t = small_task();
  auto plan = [&](const std::string& text) {
    return run(sb, {"plan", "--task", sb.write("g.yaml", text).string(), "--quiet", "--out", "g"});
  };
  expect_input_error(plan(replace(t, "control_period: 0.001", "control_period: 1e-9")), "control_period");
  expect_input_error(plan(replace(t, "control_period: 0.001", "control_period: 1e-6")), "max_samples");
  expect_input_error(plan(replace(t, "max_duration: 10", "max_duration: 1e8")), "max_duration");
  expect_input_error(run(sb, {"experiment", "--seeds", "1000000", "--quiet", "--out", "e"}), "--seeds");
  expect_input_error(run(sb, {"workspace", "--samples", "18446744073709551615", "--quiet", "--out", "w"}), "--samples");
  std::string robot = "name: long\nconvention: standard\njoints:\n";
  for (int i = 0; i < 100; ++i)
    robot += "  - {alpha: 0, a: 10, d: 0, range: [-3, 3], max_velocity: 1, max_acceleration: 1}\n";
  sb.write("long.yaml", robot);
  std::string task = "name: long\nrobot: long.yaml\nwaypoints:\n  joint:\n    - [";
  for (int i = 0; i < 100; ++i) task += i ? ", 0" : "0";
  task += "]\n    - [";
  for (int i = 0; i < 100; ++i) task += i ? ", 0.1" : "0.1";
  task += "]\nlimits: {velocity: 1, acceleration: 1}\n";
  expect_input_error(plan(task), "at most 32");
  EXPECT_FALSE(fs::exists(sb.work() / "g"));
}

// ---- 8. honest certificates ----
TEST(Safety8_Certificates, ALooseToleranceNeverShowsANegativeGap) {
  Sandbox sb;
  for (const std::string tol : {"0.01", "0.5"}) {
    const auto t = replace(paper_task(), "control_period: 0.001", "control_period: 0.01\ncertify_tolerance: " + tol);
    const CliResult r =
        run(sb, {"plan", "--task", sb.write("c.yaml", t).string(), "--quiet", "--no-plots", "--out", "c" + tol});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto s = nlohmann::json::parse(slurp(sb.work() / ("c" + tol) / "summary.json"));
    for (const auto& res : s["results"]) {
      const double lower = res["optimum_interval"][0], upper = res["optimum_interval"][1], total = res["total_time"];
      EXPECT_GE(res["gap"].get<double>(), 0.0) << tol;
      EXPECT_LE(lower, total) << "no result below the certified lower end";
      EXPECT_LE(lower, upper);
      if (!res["optimum"].is_null()) {
        EXPECT_LE(upper - lower, std::stod(tol) + 1e-12);
      }
      for (const auto& other : s["results"])
        EXPECT_LE(upper, other["total_time"].get<double>() + 1e-12) << "upper = best known";
    }
  }
}

// ---- 9. ROS YAML ----
TEST(Safety9_RosYaml, AwkwardJointNamesRoundTrip) {
  Sandbox sb;
  const std::vector<std::string> names = {"a, b: [c]", "#x", "x]", "q\"uote", "'single'", "ünï", "- dash", "&anchor"};
  auto robot = slurp(fs::path(ARMTRAJ_SOURCE_DIR) / "examples/paper_robot.yaml");
  for (int j = 0; j < 6; ++j) {
    YAML::Emitter e;
    e << YAML::DoubleQuoted << names[static_cast<std::size_t>(j)];
    robot = replace(robot, fmt::format("{{name: joint{},", j + 1), fmt::format("{{name: {},", e.c_str()));
  }
  sb.write("robot.yaml", robot);
  const auto t = replace(small_task(), "robot: paper ", "robot: robot.yaml ");
  const CliResult r =
      run(sb, {"plan", "--task", sb.write("t.yaml", t).string(), "--quiet", "--no-plots", "--out", "r"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto ros = YAML::LoadFile((sb.work() / "r" / "ros_joint_trajectory_gkso.yaml").string());
  ASSERT_EQ(ros["joint_names"].size(), 6u);
  for (std::size_t j = 0; j < 6; ++j) EXPECT_EQ(ros["joint_names"][j].as<std::string>(), names[j]);
  EXPECT_GT(ros["points"].size(), 100u);
  const auto s = nlohmann::json::parse(slurp(sb.work() / "r" / "summary.json"));
  for (std::size_t j = 0; j < 6; ++j) EXPECT_EQ(s["robot"]["joints"][j].get<std::string>(), names[j]);
}

// ---- 10. strict YAML ----
TEST(Safety10_StrictYaml, DuplicateKeysSecondDocumentsAndYes_NoAreErrors) {
  Sandbox sb;
  const auto t = small_task();
  auto plan = [&](const std::string& text) {
    return run(sb, {"plan", "--task", sb.write("y.yaml", text).string(), "--quiet", "--out", "y"});
  };
  expect_input_error(plan(replace(t, "  acceleration: 2.0 ", "  acceleration: 2.0\n  velocity: 0.001 ")),
                     "duplicate key 'velocity'");
  expect_input_error(plan(t + "---\nname: second\n"), "second YAML document");
  expect_input_error(plan(replace(t, "  velocity: 1.5 ", "  from_robot: yes\n  velocity: 1.5 ")),
                     "expected true or false");
  const CliResult dup = plan(replace(t, "seed: 1", "seed: 1\nseed: 2"));
  expect_input_error(dup, "duplicate key 'seed'");
  EXPECT_NE(dup.err.find(":22:1:"), std::string::npos) << "file:line:column of the second key: " << dup.err;
}

// ---- 11. exit codes ----
TEST(Safety11_ExitCodes, BadInputsThatUsedToExitOneExitTwo) {
  Sandbox sb;
  const auto t = small_task();
  auto plan = [&](const std::string& text) {
    return run(sb, {"plan", "--task", sb.write("x.yaml", text).string(), "--quiet", "--out", "x"});
  };
  expect_input_error(plan(replace(t, "seed: 1", "seed: 1\n[1]: 2")), "plain string");
  expect_input_error(plan(replace(t, "  velocity: 1.5 ", "  from_robot: [1]\n  velocity: 1.5 ")),
                     "expected true or false");
  expect_input_error(plan(replace(t, "name: \"small\"", "name: \"caf\xe9\"")), "not UTF-8");
  expect_input_error(plan(replace(t, "name: \"small\"", "name: \".\"")), "not a valid task name");
  expect_input_error(plan(replace(t, "name: \"small\"", "name: \"..\"")), "not a valid task name");
  expect_input_error(plan(replace(t, "name: \"small\"", "name: \"a\\nb\"")), "control character");
  fs::create_symlink(sb.work() / "nowhere", sb.work() / "dangling");
  expect_input_error(run(sb, {"plan", "--quiet", "--out", "dangling"}), "symbolic link");
  fs::create_symlink(sb.work() / "loop", sb.work() / "loop");
  expect_input_error(run(sb, {"plan", "--quiet", "--out", "loop"}), "symbolic link");
  expect_input_error(run(sb, {"plan", "--quiet", "--seed", "-1", "--out", "x"}), "--seed");
  expect_input_error(run(sb, {"plan", "--quiet", "--seed", "18446744073709551616", "--out", "x"}), "--seed");
  expect_input_error(run(sb, {"fk", "--q", "0.1,0.2,0.3,0.4,0.5,0.6,"}), "--q");
  expect_input_error(run(sb, {"fk", "--q", "0.1,0.2\n0.3,0.4,0.5,0.6"}), "--q");
  EXPECT_FALSE(fs::exists(sb.work() / "x"));
}

TEST(Safety11_ExitCodes, OutWithATrailingSlashWorks) {
  Sandbox sb;
  const CliResult r = run(sb, {"plan", "--quiet", "--no-plots", "--optimizer", "gkso", "--out", "res/"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(sb.work() / "res" / "summary.json"));
}

// ---- 12. temporary folders ----
TEST(Safety12_Staging, StagingFoldersOfDeadRunsAreRemovedAndOthersKept) {
  Sandbox sb;
  const auto task = sb.write("task.yaml", small_task());
  ASSERT_EQ(run(sb, {"plan", "--task", task.string(), "--quiet", "--no-plots", "--out", "res"}).code, 0);
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const auto stale = sb.work() / "res" / fmt::format(".armtraj-staging-{}-0000abcd", dead);
  fs::create_directories(stale);
  sb.write(fs::relative(stale / ".armtraj-staging", sb.work()).string(), "tag");
  sb.write(fs::relative(stale / "trajectory_gkso.csv", sb.work()).string(), "partial");
  const auto foreign = sb.work() / "res" / fmt::format(".armtraj-staging-{}-0000beef", dead);  // no tag: not ours
  fs::create_directories(foreign);
  ASSERT_EQ(run(sb, {"plan", "--task", task.string(), "--quiet", "--no-plots", "--out", "res"}).code, 0);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(foreign));
}

TEST(Safety12_Staging, ConcurrentRunsIntoOneFolderBothSucceed) {
  Sandbox sb;
  const auto task = sb.write("task.yaml", small_task());
  ASSERT_EQ(run(sb, {"plan", "--task", task.string(), "--quiet", "--no-plots", "--out", "res"}).code, 0);
  const auto o1 = sb.root() / "o1", e1 = sb.root() / "e1", o2 = sb.root() / "o2", e2 = sb.root() / "e2";
  const pid_t a = spawn(sb, {"plan", "--task", task.string(), "--quiet", "--no-plots", "--out", "res"}, {}, o1, e1);
  const pid_t b = spawn(sb, {"plan", "--task", task.string(), "--quiet", "--no-plots", "--out", "res"}, {}, o2, e2);
  const CliResult ra = finish(a, o1, e1), rb = finish(b, o2, e2);
  EXPECT_EQ(ra.code, 0) << ra.err;
  EXPECT_EQ(rb.code, 0) << rb.err;
  const auto marker = nlohmann::json::parse(slurp(sb.work() / "res" / ".armtraj-results"));
  for (const auto& f : marker["files"]) EXPECT_TRUE(fs::exists(sb.work() / "res" / f.get<std::string>())) << f;
}

// ---- 13. violating trajectories are labelled ----
TEST(Safety13_Warnings, TheViolatingBaselineSaysSoInEveryFile) {
  Sandbox sb;
  const CliResult r = run(sb, {"plan", "--quiet", "--no-plots", "--optimizer", "gkso", "--out", "res"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto dir = sb.work() / "res";
  for (const char* f : {"trajectory_baseline.csv", "ros_joint_trajectory_baseline.yaml", "ee_path_baseline.csv",
                        "waypoints_baseline.csv"}) {
    const auto text = slurp(dir / f);
    const auto first = text.substr(0, text.find('\n'));
    EXPECT_EQ(first.rfind("# WARNING: this trajectory violates a limit", 0), 0u) << f << ": " << first;
    EXPECT_NE(first.find("joint2 position"), std::string::npos) << first;
  }
  EXPECT_EQ(slurp(dir / "trajectory_gkso.csv").rfind("# units", 0), 0u) << "a trajectory within limits has no warning";
  const auto text = slurp(dir / "summary.json");
  EXPECT_EQ(text.find("\"warnings\""), 4u) << "summary.json starts with its warnings";
  const auto s = nlohmann::json::parse(text);
  ASSERT_EQ(s["warnings"].size(), 1u);
  EXPECT_NE(s["warnings"][0].get<std::string>().find("baseline"), std::string::npos);
}

// ---- the library's folder rules, directly ----
TEST(OutputFolder, WriteCommitAndRewriteKeepUnknownFiles) {
  Sandbox sb;
  const auto dest = sb.work() / "out";
  {
    io::OutputFolder f(dest.string(), "test");
    f.write("a.txt", "1");
    f.write("b.txt", "2");
    EXPECT_FALSE(fs::exists(dest / "a.txt")) << "nothing visible before commit";
    f.commit();
  }
  EXPECT_EQ(slurp(dest / "a.txt"), "1");
  sb.write("out/user.txt", "u");
  {
    io::OutputFolder f(dest.string(), "test");
    f.write("a.txt", "3");
    f.commit();
  }
  EXPECT_EQ(slurp(dest / "a.txt"), "3");
  EXPECT_FALSE(fs::exists(dest / "b.txt")) << "the previous run's file this run did not write";
  EXPECT_EQ(slurp(dest / "user.txt"), "u");
  {
    io::OutputFolder f(dest.string(), "test");
    f.write("a.txt", "4");
  }  // not committed: nothing changes, no staging left
  EXPECT_EQ(slurp(dest / "a.txt"), "3");
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dest)) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 3u) << "a.txt, user.txt, marker";
}

// ---- the property run ----
TEST(PropertyRun, ShardsAddUpToTheSingleRunAndFindNoDefect) {
  Sandbox sb;
  const std::string n = ARMTRAJ_SANITIZED ? "40" : "200";
  ASSERT_EQ(run(sb, {"study", "--tasks", n, "--seed", "11", "--quiet", "--out", "one"}).code, 0);
  for (const std::string k : {"1", "2"})
    ASSERT_EQ(run(sb, {"study", "--tasks", n, "--seed", "11", "--shard", k + "/2", "--jobs", "1", "--quiet", "--out",
                       "s" + k})
                  .code,
              0);
  const CliResult m = run(sb, {"study", "merge", "s1", "s2", "--quiet", "--out", "merged"});
  ASSERT_EQ(m.code, 0) << m.err;
  const auto one = nlohmann::json::parse(slurp(sb.work() / "one" / "study.json"))["counts"];
  const auto merged = nlohmann::json::parse(slurp(sb.work() / "merged" / "study.json"))["counts"];
  EXPECT_EQ(one, merged);
  EXPECT_EQ(one["tasks"].get<int>(), std::stoi(n));
  EXPECT_GT(one["planned"].get<int>(), std::stoi(n) / 2);
  EXPECT_GT(one["samples_checked"].get<long>(), 1000);
  EXPECT_EQ(one["internal_errors"].get<int>() + one["non_finite"].get<int>() + one["violations"].get<int>(), 0)
      << one.dump();
  expect_input_error(run(sb, {"study", "merge", "s1", "--quiet", "--out", "m2"}), "1 of 2 shards");
  expect_input_error(run(sb, {"study", "merge", "s1", "s1", "--quiet", "--out", "m3"}), "given twice");
}

/// True when `line` calls one of `names` (the name not preceded by an identifier character, then optional
/// spaces and '('). Written by hand: std::regex trips GCC 12's -Wmaybe-uninitialized under the sanitizers.
bool calls_any(const std::string& line, const std::vector<std::string>& names) {
  for (const auto& n : names)
    for (auto p = line.find(n); p != std::string::npos; p = line.find(n, p + 1)) {
      const bool start = p == 0 || !(std::isalnum(static_cast<unsigned char>(line[p - 1])) || line[p - 1] == '_');
      auto q = p + n.size();
      while (q < line.size() && line[q] == ' ') ++q;
      if (start && q < line.size() && line[q] == '(') return true;
    }
  return false;
}

TEST(Safety1_NoShell, NoSourceFileCallsSystemOrPopen) {
  const std::vector<std::string> shell = {"system", "popen", "execl", "execlp", "execvp"};
  EXPECT_TRUE(calls_any("  std::system(cmd.c_str());", shell)) << "the check itself";
  EXPECT_TRUE(calls_any("popen (x)", shell));
  EXPECT_FALSE(calls_any("catch (const std::system_error&) {", shell));
  EXPECT_FALSE(calls_any("filesystem(x)", shell));
  std::size_t files = 0;
  // the program, and everything that runs it: tests, the Python package, fuzzers, benchmarks, examples
  for (const char* dir : {"src", "apps", "tests", "python", "fuzz", "bench", "examples"})
    for (const auto& e : fs::recursive_directory_iterator(fs::path(ARMTRAJ_SOURCE_DIR) / dir)) {
      if (!e.is_regular_file()) continue;
      ++files;
      std::istringstream in(slurp(e.path()));
      std::string line;
      for (int n = 1; std::getline(in, line); ++n)
        if (line.find("calls_any(") == std::string::npos) {  // the checks of the check above
          EXPECT_FALSE(calls_any(line, shell)) << e.path() << ":" << n << ": " << line;
        }
    }
  EXPECT_GT(files, 20u);
}
