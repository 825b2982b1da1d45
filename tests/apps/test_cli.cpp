// End-to-end tests of the armtraj program: outputs re-read and checked, and one test per class of
// bad input (exit code 2, one clear line, the output folder untouched).
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "armtraj/robot/kinematics.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace armtraj;

namespace {
using test::slurp;
struct CliRun {
  int code;
  std::string out, err;
};

fs::path scratch() {
  const auto d = fs::temp_directory_path() / ("armtraj_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

/// Runs the program with `args` split at spaces (an argument vector, no shell), stdout and stderr to files.
CliRun run(const std::string& args) {
  const auto d = scratch();
  const auto o = d / "stdout.txt", e = d / "stderr.txt";
  std::vector<std::string> words = {ARMTRAJ_CLI};
  std::istringstream split(args);
  for (std::string w; split >> w;) words.push_back(w);
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, o.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, e.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, ARMTRAJ_CLI, &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  int st = 0;
  if (rc != 0 || ::waitpid(pid, &st, 0) != pid) return {-1, "", "spawn failed"};
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, slurp(o), slurp(e)};
}

fs::path write(const std::string& name, const std::string& text) {
  const auto p = scratch() / name;
  std::ofstream(p) << text;
  return p;
}

std::vector<std::vector<double>> read_csv(const fs::path& p, std::string* header) {
  std::ifstream f(p);
  std::string line;
  std::vector<std::vector<double>> rows;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!std::isdigit(static_cast<unsigned char>(line[0])) && line[0] != '-') {
      if (header) *header = line;
      continue;
    }
    std::vector<double> r;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) r.push_back(std::stod(c));
    rows.push_back(r);
  }
  return rows;
}

std::string paper_task_text() {
  return slurp(fs::path(ARMTRAJ_SOURCE_DIR) / "examples/paper_task.yaml");
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  if (p == std::string::npos) throw std::runtime_error("test setup: '" + from + "' not in text");
  return s.replace(p, from.size(), to);
}

/// Every sample within the limits; the trajectory passes every waypoint at its arrival time.
void check_trajectory(const fs::path& dir, const std::string& opt, const nlohmann::json& summary) {
  std::string header;
  const auto rows = read_csv(dir / ("trajectory_" + opt + ".csv"), &header);
  const std::size_t n = summary["robot"]["joints"].size();
  std::string want = "t";  // columns named after the joints
  for (const char* p : {"q_", "qd_", "qdd_"})
    for (const auto& name : summary["robot"]["joints"]) want += fmt::format(",{}{}", p, name.get<std::string>());
  ASSERT_EQ(header, want);
  ASSERT_EQ(rows.front().size(), 1 + 3 * n);
  const auto& lim = summary["limits"];
  const auto& wp = summary["waypoints"];
  nlohmann::json result;
  for (const auto& r : summary["results"])
    if (r["optimizer"] == opt) result = r;
  ASSERT_FALSE(result.is_null());
  const double period = summary["settings"]["control_period"];
  EXPECT_NEAR(rows.back()[0], result["total_time"].get<double>(), 1e-12);
  for (std::size_t k = 1; k + 1 < rows.size(); ++k) ASSERT_NEAR(rows[k][0] - rows[k - 1][0], period, 1e-9);
  for (const auto& r : rows)
    for (std::size_t j = 0; j < n; ++j) {
      ASSERT_GE(r[1 + j], lim[j]["range"][0].get<double>() - 1e-12);
      ASSERT_LE(r[1 + j], lim[j]["range"][1].get<double>() + 1e-12);
      ASSERT_LE(std::abs(r[1 + n + j]), lim[j]["velocity"].get<double>() * (1 + 1e-9));
      ASSERT_LE(std::abs(r[1 + 2 * n + j]), lim[j]["acceleration"].get<double>() * (1 + 1e-9));
    }
  for (std::size_t j = 0; j < n; ++j) {
    ASSERT_NEAR(rows.front()[1 + j], wp[0][j].get<double>(), 1e-12);
    ASSERT_NEAR(rows.back()[1 + j], wp[wp.size() - 1][j].get<double>(), 1e-9);
    ASSERT_NEAR(rows.back()[1 + n + j], 0.0, 1e-12);
    double t = 0;
    const auto& seg = result["joints"][j]["segment_times"];
    for (std::size_t k = 0; k + 1 < wp.size(); ++k) {
      t += seg[k].get<double>();
      const auto i = static_cast<std::size_t>(std::llround(t / period));
      if (i >= rows.size()) continue;
      const double dt = std::abs(rows[i][0] - t);
      ASSERT_LE(std::abs(rows[i][1 + j] - wp[k + 1][j].get<double>()), lim[j]["velocity"].get<double>() * dt + 1e-9)
          << "joint " << j + 1 << " misses waypoint " << k + 1;
    }
  }
}

void check_json_fields(const nlohmann::json& s) {
  ASSERT_TRUE(s.contains("results"));
  for (const auto& r : s["results"]) {
    for (const char* k : {"optimizer", "mode", "joints", "evaluations", "runtime_ms", "total_time"})
      ASSERT_TRUE(r.contains(k)) << k;
    for (const auto& j : r["joints"]) {
      for (const char* k : {"segment_times", "total_time", "optimum", "gap"}) ASSERT_TRUE(j.contains(k)) << k;
      ASSERT_EQ(j["segment_times"].size(), s["waypoints"].size() - 1);
      if (!j["optimum"].is_null()) {
        EXPECT_GE(j["gap"].get<double>(), 0.0);
        EXPECT_NEAR(j["gap"].get<double>(), j["total_time"].get<double>() - j["optimum_interval"][0].get<double>(),
                    1e-12);
        EXPECT_LE(j["optimum_interval"][0].get<double>(), j["optimum"].get<double>());
      }
    }
  }
}

/// Runs a failing command against an existing armtraj results folder (a previous run's file and marker)
/// and checks the contract: exit 2, one line naming the problem, the folder untouched.
void expect_input_error(const std::string& args, const std::string& needle) {
  const auto dir = scratch() / "keep";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "sentinel.txt") << "old result";
  std::ofstream(dir / ".armtraj-results") << R"({"program": "armtraj", "files": ["sentinel.txt"]})";
  const CliRun r = run(args + " --out " + dir.string());
  EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << "stderr: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line expected: " << r.err;
  EXPECT_EQ(r.err.find("terminate"), std::string::npos);
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 2u) << "output folder changed";
  EXPECT_EQ(slurp(dir / "sentinel.txt"), "old result");
  for (const auto& e : fs::directory_iterator(dir.parent_path()))
    EXPECT_EQ(e.path().filename().string().find(".keep.tmp"), std::string::npos) << "left behind: " << e.path();
}
}  // namespace

TEST(Cli, FkJsonMatchesTheLibrary) {
  const CliRun r = run("fk --q=0.1,-0.2,0.3,0.4,-0.5,0.6 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  robot::Kinematics kin(robot::paper_robot());
  robot::JointVector q(6);
  q << 0.1, -0.2, 0.3, 0.4, -0.5, 0.6;
  const auto T = kin.forward(q);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(j["position"][i].get<double>(), T.translation()[i], 1e-9);
  const Eigen::Vector3d rpy(j["rpy"][0], j["rpy"][1], j["rpy"][2]);
  EXPECT_LT((robot::rpy_to_matrix(rpy) - T.linear()).norm(), 1e-9);
  ASSERT_EQ(j["matrix"].size(), 4u);
  EXPECT_EQ(j["matrix"][3][3].get<double>(), 1.0);
}

TEST(Cli, IkJsonSolutionsReproduceThePose) {
  const CliRun f = run("fk --q=0.1,-0.2,0.3,0.4,-0.5,0.6 --json");
  const auto p = nlohmann::json::parse(f.out);
  const std::string xyz = std::to_string(p["position"][0].get<double>()) + "," +
                          std::to_string(p["position"][1].get<double>()) + "," +
                          std::to_string(p["position"][2].get<double>());
  char rpy[128];
  std::snprintf(rpy, sizeof rpy, "%.17g,%.17g,%.17g", p["rpy"][0].get<double>(), p["rpy"][1].get<double>(),
                p["rpy"][2].get<double>());
  const CliRun r = run("ik --xyz=" + xyz + " --rpy=" + rpy + " --from=0.1,-0.2,0.3,0.4,-0.5,0.6 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_GE(j["solutions"].size(), 1u);
  ASSERT_LE(j["solutions"].size(), 8u);
  ASSERT_FALSE(j["selected"].is_null());
  EXPECT_NEAR(j["selected"][0].get<double>(), 0.1, 1e-5);
  for (const auto& s : j["solutions"]) ASSERT_TRUE(s.contains("within_limits"));
}

TEST(Cli, IkUnreachablePoseIsAnInputError) {
  const CliRun r = run("ik --xyz=5000,0,0 --rpy=0,0,0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unreachable"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
}

TEST(Cli, WorkspaceWritesThePointCloud) {
  const auto dir = scratch() / "ws";
  const CliRun r = run("workspace --samples 2000 --seed 4 --json --quiet --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["samples"].get<int>(), 2000);
  EXPECT_EQ(read_csv(dir / "workspace.csv", nullptr).size(), 2000u);
  EXPECT_GT(j["volume_m3"].get<double>(), 0);
}

TEST(Cli, PlanPaperTaskEndToEnd) {
  const auto dir = scratch() / "paper";
  const CliRun r = run("plan --quiet --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << "--quiet must be silent: " << r.err;
  const auto s = nlohmann::json::parse(slurp(dir / "summary.json"));
  check_json_fields(s);
  ASSERT_EQ(s["results"].size(), 3u);
  for (const char* o : {"gkso", "pso", "ipso"}) {
    check_trajectory(dir, o, s);
    EXPECT_TRUE(fs::exists(dir / (std::string("ros_joint_trajectory_") + o + ".yaml")));
  }
  for (const auto& r2 : s["results"]) EXPECT_TRUE(r2["within_limits"].get<bool>());
  for (const char* png : {"positions.png", "velocities.png", "accelerations.png", "convergence.png", "path3d.png"})
    EXPECT_TRUE(fs::exists(dir / png)) << png;
  // ROS layout
  const auto ros = slurp(dir / "ros_joint_trajectory_gkso.yaml");
  for (const char* k : {"joint_names:", "points:", "positions:", "velocities:", "accelerations:", "time_from_start:"})
    EXPECT_NE(ros.find(k), std::string::npos) << k;
}

TEST(Cli, PlanJsonOnStdoutAndSameSeedSameBytes) {
  const auto a = scratch() / "det_a", b = scratch() / "det_b";
  const CliRun r1 = run("plan --quiet --json --seed 5 --optimizer gkso --out " + a.string());
  const CliRun r2 = run("plan --quiet --json --seed 5 --optimizer gkso --out " + b.string());
  ASSERT_EQ(r1.code, 0);
  auto j1 = nlohmann::json::parse(r1.out), j2 = nlohmann::json::parse(r2.out);
  EXPECT_EQ(j1["seed"].get<int>(), 5);
  EXPECT_EQ(slurp(a / "trajectory_gkso.csv"), slurp(b / "trajectory_gkso.csv"));
  EXPECT_EQ(slurp(a / "ros_joint_trajectory_gkso.yaml"), slurp(b / "ros_joint_trajectory_gkso.yaml"));
  // everything but the measured wall times is identical
  auto strip = [](nlohmann::json& j) {
    for (auto& r : j["results"]) r.erase("runtime_ms");
    j["baseline"].erase("runtime_ms");
    for (auto& c : j["certificates"]) c.erase("runtime_ms");
  };
  strip(j1);
  strip(j2);
  EXPECT_EQ(j1.dump(), j2.dump());
}

TEST(Cli, PlanCartesianTaskEndToEnd) {
  const auto dir = scratch() / "cart";
  const CliRun r = run("plan --quiet --task " + std::string(ARMTRAJ_SOURCE_DIR) +
                       "/examples/cartesian_task.yaml --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto s = nlohmann::json::parse(slurp(dir / "summary.json"));
  check_json_fields(s);
  check_trajectory(dir, "gkso", s);
  robot::Kinematics kin(robot::paper_robot());
  for (const auto& c : s["cartesian_waypoints"]) {
    robot::JointVector q(6);
    for (int i = 0; i < 6; ++i) q[i] = c["selected"][i];
    const auto T = kin.forward(q);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(T.translation()[i], c["xyz"][i].get<double>(), 1e-6);
    const Eigen::Vector3d rpy(c["rpy"][0], c["rpy"][1], c["rpy"][2]);
    EXPECT_LT((robot::rpy_to_matrix(rpy) - T.linear()).norm(), 1e-9);
    EXPECT_GE(c["ik_solutions"].get<int>(), 1);
  }
}

TEST(Cli, PerJointModeHoldsEarlyJoints) {
  const auto dir = scratch() / "perjoint";
  const CliRun r = run("plan --quiet --mode per-joint --optimizer gkso --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto s = nlohmann::json::parse(slurp(dir / "summary.json"));
  check_trajectory(dir, "gkso", s);
  EXPECT_EQ(s["results"][0]["mode"], "per-joint");
}

// ---- bad input: one test per class ----
TEST(CliBadInput, MalformedYaml) {
  const auto p = write("malformed.yaml", "name: x\nrobot: paper\nwaypoints: [\n");
  expect_input_error("plan --task " + p.string(), "malformed.yaml:");
}
TEST(CliBadInput, UnknownKeySuggestsTheNearest) {
  const auto p = write("unknown.yaml", replace(paper_task_text(), "control_period:", "control_perod:"));
  expect_input_error("plan --task " + p.string(), "did you mean 'control_period'");
}
TEST(CliBadInput, MissingRequiredKey) {
  const auto p = write("missing.yaml", replace(paper_task_text(), "  acceleration: 2.0", ""));
  expect_input_error("plan --task " + p.string(), "limits.acceleration: missing required key");
}
TEST(CliBadInput, NaNLimit) {
  const auto p = write("nan.yaml", replace(paper_task_text(), "velocity: 1.5", "velocity: .nan"));
  expect_input_error("plan --task " + p.string(), "limits.velocity");
}
TEST(CliBadInput, NegativeLimit) {
  const auto p = write("negative.yaml", replace(paper_task_text(), "velocity: 1.5", "velocity: -1.5"));
  expect_input_error("plan --task " + p.string(), "must be > 0");
}
TEST(CliBadInput, ZeroLimit) {
  const auto p = write("zero.yaml", replace(paper_task_text(), "acceleration: 2.0", "acceleration: 0"));
  expect_input_error("plan --task " + p.string(), "limits.acceleration: value 0 must be > 0");
}
TEST(CliBadInput, WaypointOutsideTheRange) {
  const auto p = write("range.yaml", replace(paper_task_text(), "[-1.57, -0.79,", "[-2.57, -0.79,"));
  expect_input_error("plan --task " + p.string(), "outside its range");
}
TEST(CliBadInput, UnreachableCartesianWaypoint) {
  std::string t = slurp(fs::path(ARMTRAJ_SOURCE_DIR) / "examples/cartesian_task.yaml");
  t = replace(t, "robot: paper_robot.yaml", "robot: paper");
  t = replace(t, "[0.04131, 0.026003, 0.354773]", "[4.1, 0.026003, 0.354773]");
  const auto p = write("unreachable.yaml", t);
  expect_input_error("plan --task " + p.string(), "waypoints.cartesian[2]");
}
TEST(CliBadInput, LimitsNoDurationCanSatisfy) {
  const auto p = write("infeasible.yaml", replace(paper_task_text(), "max_duration: 10", "max_duration: 0.3"));
  expect_input_error("plan --task " + p.string(), "no segment durations");
}
TEST(CliBadInput, SmoothWindUpAndMovingEnds) {
  auto bad =
      write("windup.yaml", replace(paper_task_text(), "method: spline353", "method: smooth\nwind_up: sometimes"));
  expect_input_error("plan --task " + bad.string(), "wind_up: value 'sometimes', expected allow or forbid");
  expect_input_error("plan --method smooth --wind-up maybe", "--wind-up");
  bad = write("starts.yaml",
              replace(paper_task_text(), "method: spline353", "method: smooth\nwind_up: allow\nwind_up_starts: 65"));
  expect_input_error("plan --task " + bad.string(), "wind_up_starts");
  expect_input_error("plan --method smooth --wind-up allow --wind-up-starts -1", "--wind-up-starts");
  expect_input_error("plan --method smooth --wind-up allow --jobs -1", "--jobs");
  expect_input_error("plan --method smooth --wind-up allow --jobs many", "--jobs");
  const std::string moving = "start:\n  velocity: [0.1, 0, 0, 0, 0, 0]\n";
  bad = write("start_count.yaml",
              replace(paper_task_text(), "method: spline353", "method: smooth\nstart:\n  velocity: [0.1, 0]"));
  expect_input_error("plan --task " + bad.string(), "start.velocity");
  bad = write("start_fast.yaml", replace(paper_task_text(), "method: spline353",
                                         "method: smooth\nstart:\n  velocity: [9, 0, 0, 0, 0, 0]"));
  expect_input_error("plan --task " + bad.string(), "start.velocity joint 1 is 9 rad/s, expected |v| <= 1.5");
  bad = write("start_353.yaml", replace(paper_task_text(), "method: spline353", "method: spline353\n" + moving));
  expect_input_error("plan --task " + bad.string(), "start: the spline353 method plans from and to rest");
}
TEST(Cli, SmoothPlansFromAMovingStartAndWithWindUpAllowed) {
  const auto p =
      write("moving.yaml", replace(paper_task_text(), "method: spline353",
                                   "method: smooth\nwind_up: allow\nstart:\n  velocity: [0.2, 0, 0, 0, 0, 0]"));
  const auto out = scratch() / "moving_out";
  fs::remove_all(out);
  const CliRun r = run("plan --quiet --task " + p.string() + " --outputs json,csv --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  const auto& res = j["results"].back();
  EXPECT_EQ(res["method"], "smooth");
  EXPECT_TRUE(res["within_limits"].get<bool>());
  std::ifstream csv(out / "trajectory_smooth.csv");
  std::string line;
  std::getline(csv, line);
  while (line.rfind('#', 0) == 0 || line.rfind("t,", 0) == 0) std::getline(csv, line);
  EXPECT_EQ(line.rfind("0,", 0), 0u) << line;
  EXPECT_NE(line.find(",0.2,"), std::string::npos) << "joint 1 starts at 0.2 rad/s: " << line;
}
// plan --jobs: the wind-up searches on one thread or on every core give the same bytes (the trajectory and the ROS
// file; the summary but its wall times).
TEST(Cli, PlanJobsChangeNoByteOfTheWindUpPlan) {
  const auto p = write("jobs.yaml", replace(paper_task_text(), "method: spline353", "method: smooth\nwind_up: allow"));
  const auto a = scratch() / "jobs_1", b = scratch() / "jobs_0";
  const CliRun r1 =
      run("plan --quiet --json --jobs 1 --task " + p.string() + " --outputs json,csv,ros --out " + a.string());
  const CliRun r2 =
      run("plan --quiet --json --jobs 0 --task " + p.string() + " --outputs json,csv,ros --out " + b.string());
  ASSERT_EQ(r1.code, 0) << r1.err;
  ASSERT_EQ(r2.code, 0) << r2.err;
  EXPECT_EQ(slurp(a / "trajectory_smooth.csv"), slurp(b / "trajectory_smooth.csv"));
  EXPECT_EQ(slurp(a / "ros_joint_trajectory_smooth.yaml"), slurp(b / "ros_joint_trajectory_smooth.yaml"));
  auto j1 = nlohmann::json::parse(r1.out), j2 = nlohmann::json::parse(r2.out);
  for (auto* j : {&j1, &j2}) {
    for (auto& r : (*j)["results"]) r.erase("runtime_ms");
    (*j)["baseline"].erase("runtime_ms");
    for (auto& c : (*j)["certificates"]) c.erase("runtime_ms");
  }
  EXPECT_EQ(j1.dump(), j2.dump());
  EXPECT_LT(j1["results"].back()["total_time"].get<double>(), 3.2305);  // the wind-up plan, not the default one
}

TEST(CliBadInput, UnknownOptimizerInFileAndFlag) {
  const auto p = write("optimizer.yaml", replace(paper_task_text(), "[gkso, pso, ipso]", "[gkso, sa]"));
  expect_input_error("plan --task " + p.string(), "unknown optimizer 'sa'");
  expect_input_error("plan --optimizer sa", "--optimizer");
}
TEST(CliBadInput, MalformedFlagValue) {
  expect_input_error("plan --seed abc", "--seed");
  expect_input_error("plan --mode sideways", "--mode");
}
TEST(CliBadInput, OutputPathThatCannotBeCreated) {
  const auto file = write("a_file.txt", "not a folder");
  const CliRun r = run("plan --quiet --optimizer gkso --out " + (file / "sub").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(slurp(file), "not a folder");
}
TEST(CliBadInput, BadRobotFile) {
  const auto p = write("robot.yaml",
                       "convention: standard\njoints:\n  - {alpha: 0, a: 1, d: 0, range: [2, 1], max_velocity: 1, "
                       "max_acceleration: 1}\n");
  const CliRun r = run("fk --q=0 --robot " + p.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("robot.yaml:3:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("lower 2 > upper 1"), std::string::npos) << r.err;
}
TEST(CliBadInput, MissingTaskFile) {
  expect_input_error("plan --task /nonexistent/task.yaml", "/nonexistent/task.yaml: cannot open file");
}

// Every task prints both bound lines, the second naming what the method's bound accounts for — a 5-waypoint task too,
// and a method without a jerk limit never reads "with its jerk limit".
TEST(Cli, EveryTaskPrintsTheBoundOfItsMethodsKind) {
  const std::string five = replace(paper_task_text(), "    - [ 1.40,  0.17, -1.05,  0.26, 0.52,  0.52]",
                                   "    - [ 1.40,  0.17, -1.05,  0.26, 0.52,  0.52]\n"
                                   "    - [ 1.00,  0.00, -0.50,  0.00, 0.30,  0.20]");
  const auto task =
      write("five.yaml", replace(five, "baseline_durations: [3, 8, 3]", "baseline_durations: [3, 8, 3, 3]"));
  for (const std::string method : {"spline353", "smooth", "bspline", "stop"}) {
    const CliRun r = run("plan --task " + task.string() + " --method " + method +
                         " --optimizer gkso --outputs json --out " + (scratch() / ("five_" + method)).string());
    ASSERT_EQ(r.code, 0) << method << ": " << r.err;
    EXPECT_NE(r.out.find("physical lower bound of the cycle (bang-bang per joint): "), std::string::npos) << r.out;
    const auto at = r.out.find("lower bound of this method's cycle (");
    ASSERT_NE(at, std::string::npos) << method << ":\n" << r.out;
    const std::string line = r.out.substr(at, r.out.find('\n', at) - at);
    EXPECT_EQ(line.find("with its jerk limit") != std::string::npos, method != "spline353") << line;
    EXPECT_EQ(line.find("no wind-up") != std::string::npos, method == "smooth" || method == "stop") << line;
    const auto s = nlohmann::json::parse(slurp(scratch() / ("five_" + method) / "summary.json"));
    EXPECT_NE(line.find(s["jerk_lower_bound"]["kind"].get<std::string>()), std::string::npos) << "the same words";
  }
}

TEST(ViewCli, WritesThePageAgainAndKeepsTheFolder) {
  const auto dir = scratch() / "view_results";
  fs::remove_all(dir);
  const auto plan = run("plan --quiet --outputs csv,json,html --method smooth --out " + dir.string());
  ASSERT_EQ(plan.code, 0) << plan.err;
  const std::string page = slurp(dir / "viewer.html");
  const auto before = nlohmann::json::parse(slurp(dir / ".armtraj-results"))["files"];
  fs::remove(dir / "viewer.html");  // the user deleted the page
  const auto v = run("view " + dir.string());
  ASSERT_EQ(v.code, 0) << v.err;
  EXPECT_NE(v.out.find((fs::canonical(dir) / "viewer.html").string()), std::string::npos) << v.out;
  EXPECT_EQ(slurp(dir / "viewer.html"), page);
  const auto after = nlohmann::json::parse(slurp(dir / ".armtraj-results"))["files"];
  EXPECT_EQ(after, before);  // every file of the plan still listed, and there
  for (const auto& f : after) EXPECT_TRUE(fs::exists(dir / f.get<std::string>())) << f;
}

TEST(ViewCli, RefusesAFolderWithoutAScene) {
  const auto check = [](const std::string& args, const std::string& says) {
    const auto r = run(args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
  };
  const auto missing = scratch() / "view_nothing_here";
  fs::remove_all(missing);
  check("view " + missing.string(), "not a folder");
  const auto empty = scratch() / "view_empty";
  fs::create_directories(empty);
  check("view " + empty.string(), "viewer_scene.json: not found");
  const auto wrong = scratch() / "view_wrong";  // a folder of someone else's with a scene-named file
  fs::create_directories(wrong);
  std::ofstream(wrong / "viewer_scene.json") << "{\"format\": \"something else\"}";
  check("view " + wrong.string(), "expected \"armtraj viewer scene 1\"");
  std::ofstream(wrong / "viewer_scene.json") << "{\"format\": \"armtraj viewer scene 1\"}";
  check("view " + wrong.string(), "not an armtraj results folder");  // not armtraj's folder: nothing written
  EXPECT_FALSE(fs::exists(wrong / "viewer.html"));
}
