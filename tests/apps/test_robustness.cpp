// Regression tests of robustness round two (docs/reliability.md, "Round two"): one or more per defect class, named
// RobustnessNN_<class>. The program runs by an argument vector inside a temporary folder the test creates.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/cli_runner.hpp"
#include "armtraj/io/gnuplot.hpp"
#include "armtraj/io/output_folder.hpp"
#include "armtraj/optim/optimizer.hpp"
#include "armtraj/optim/problem.hpp"
#include "armtraj/robot/robot.hpp"
#include "armtraj/util/names.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace armtraj;
using test::CliResult;
using test::expect_input_error;
using test::finish;
using test::replace;
using test::run;
using test::RunOptions;
using test::Sandbox;
using test::slurp;
using test::small_task;
using test::spawn;

namespace {

/// A two-link URDF whose joint is named `joint_name` (raw XML text, escaped by the caller when needed).
std::string two_link_urdf(const std::string& joint_name, const std::string& origin = "0 0 0.1") {
  return "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><joint name=\"" + joint_name +
         "\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/><origin xyz=\"" + origin +
         "\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint></robot>";
}

/// The files of a results folder are consistent: the marker lists only files that exist, and every other entry is
/// the marker itself (no orphan, no staging folder).
void expect_consistent(const fs::path& dir) {
  const auto marker = nlohmann::json::parse(slurp(dir / ".armtraj-results"));
  std::set<std::string> listed;
  for (const auto& f : marker["files"]) listed.insert(f.get<std::string>());
  for (const auto& f : listed) EXPECT_TRUE(fs::exists(dir / f)) << "listed but missing: " << f;
  for (const auto& e : fs::directory_iterator(dir)) {
    const auto name = e.path().filename().string();
    if (name != ".armtraj-results") {
      EXPECT_TRUE(listed.count(name)) << "not in the marker: " << name;
    }
  }
}

/// Whether `pid` has ended (without reaping it).
bool ended(pid_t pid) {
  siginfo_t info{};
  return ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid;
}

/// Waits (≤ 60 s) until `dir` exists and holds a staging folder; false if the run ended first.
bool wait_for_staging(const fs::path& dir, pid_t pid) {
  for (int i = 0; i < 12000 && !ended(pid); ++i) {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
      if (it->path().filename().string().rfind(".armtraj-staging-", 0) == 0) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

/// Exit status of `pid` if it ends within `seconds`, else kills it and returns -1.
int wait_within(pid_t pid, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int st = 0;
  while (std::chrono::steady_clock::now() < end) {
    if (::waitpid(pid, &st, WNOHANG) == pid) return st;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &st, 0);
  return -1;
}

}  // namespace

// ---- 1. a signal during commit() ends the program (it used to wait forever holding the registry lock) ----
TEST(Robustness01_SignalInCommit, SigtermWhileFilesMoveIntoPlaceExitsAndLeavesAConsistentFolder) {
  Sandbox sb;
  const fs::path dir = sb.work() / "res";
  fs::create_directories(dir);
  nlohmann::json files = nlohmann::json::array();  // a previous run of 4000 files: commit removes them one by one
  for (int i = 0; i < 4000; ++i) {
    const std::string f = "old" + std::to_string(i) + ".txt";
    std::ofstream(dir / f) << i;
    files.push_back(f);
  }
  std::ofstream(dir / ".armtraj-results") << nlohmann::json{{"program", "armtraj"}, {"files", files}}.dump();
  const pid_t pid = ::fork();
  if (pid == 0) {
    io::install_signal_cleanup();
    io::OutputFolder f(dir.string(), "res");
    f.write("new.txt", "new");
    std::thread([&] {  // the signal arrives after the first marker and the new file are in place, mid-commit
      while (!fs::exists(dir / "new.txt")) {
      }
      ::kill(::getpid(), SIGTERM);
    })
        .detach();
    f.commit();
    std::this_thread::sleep_for(std::chrono::seconds(30));  // the signal must end the program, not this
    ::_exit(0);
  }
  const int st = wait_within(pid, 5.0);
  ASSERT_NE(st, -1) << "no exit within 5 s of SIGTERM (a hang)";
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 128 + SIGTERM);
  expect_consistent(dir);
}

// ---- 2. deeply nested XML is refused before a recursive parser sees it ----
TEST(Robustness02_DeepXml, FortyThousandNestedElementsAreAnInputErrorEverywhere) {
  Sandbox sb;
  std::string xml = "<robot name=\"r\">";
  for (int i = 0; i < 40000; ++i) xml += "<a>";
  for (int i = 0; i < 40000; ++i) xml += "</a>";
  sb.write("deep.urdf", xml + "</robot>");
  expect_input_error(run(sb, {"fk", "--robot", "deep.urdf", "--q", "0"}), "nested more than 64 levels");
  sb.write("task.yaml", replace(small_task(), "robot: paper", "robot: deep.urdf"));
  expect_input_error(run(sb, {"plan", "--task", "task.yaml", "--quiet", "--out", "res"}), "nested more than 64");
  // markup inside a comment counts nothing
  std::string comment = "<!--";
  for (int i = 0; i < 100; ++i) comment += "<a>";
  sb.write("fine.urdf", replace(two_link_urdf("j"), "<link name=\"a\"/>", comment + "--><link name=\"a\"/>"));
  EXPECT_EQ(run(sb, {"fk", "--robot", "fine.urdf", "--q", "0"}).code, 0);
}

// ---- 3. population × dimension cannot wrap ----
TEST(Robustness03_Overflow, HugePopulationsAreRefusedByTheSettings) {
  for (std::size_t p : {std::size_t{1} << 62, std::size_t{6148914691236517206ULL}, optim::kMaxPopulation + 1}) {
    optim::Settings s;
    s.population = p;
    EXPECT_THROW(s.validate(), std::invalid_argument) << p;
  }
  Sandbox sb;
  sb.write("task.yaml", replace(small_task(), "population: 10", "population: 6148914691236517206"));
  expect_input_error(run(sb, {"plan", "--task", "task.yaml", "--quiet", "--out", "res"}), "population");
}

// ---- 4. names from URDF files obey the one rule ----
TEST(Robustness04_Names, UrdfNamesWithControlCharactersBadUtf8OrOddLengthsAreRefused) {
  Sandbox sb;
  const std::vector<std::pair<std::string, std::string>> bad = {{"j&#10;x", "U+000A"},
                                                                {"j\x1b[31mred", "U+001B"},
                                                                {"", "empty"},
                                                                {std::string(100000, 'j'), "100000 bytes"},
                                                                {"j\xf4\x90\x80\x80", "not valid UTF-8"},
                                                                {"j\xc0\xaf", "not valid UTF-8"},
                                                                {"j\xc2\x85", "U+0085"}};
  for (const auto& [name, needle] : bad) {
    sb.write("bad.urdf", two_link_urdf(name));
    expect_input_error(run(sb, {"fk", "--robot", "bad.urdf", "--q", "0"}), needle);
  }
  sb.write("ok.urdf", two_link_urdf("Gelenk_ä_€_\xf0\x9f\xa4\x96"));  // any printable UTF-8
  EXPECT_EQ(run(sb, {"fk", "--robot", "ok.urdf", "--q", "0"}).code, 0);
}

TEST(Robustness04_Names, RandomCodePointsAgreeWithTheirDefinition) {
  std::mt19937_64 rng(4);
  const auto encode = [](char32_t c) {
    std::string s;
    if (c < 0x80)
      s += static_cast<char>(c);
    else if (c < 0x800)
      s += {static_cast<char>(0xc0 | (c >> 6)), static_cast<char>(0x80 | (c & 0x3f))};
    else if (c < 0x10000)
      s += {static_cast<char>(0xe0 | (c >> 12)), static_cast<char>(0x80 | ((c >> 6) & 0x3f)),
            static_cast<char>(0x80 | (c & 0x3f))};
    else
      s += {static_cast<char>(0xf0 | (c >> 18)), static_cast<char>(0x80 | ((c >> 12) & 0x3f)),
            static_cast<char>(0x80 | ((c >> 6) & 0x3f)), static_cast<char>(0x80 | (c & 0x3f))};
    return s;
  };
  for (int i = 0; i < test::cases(20000); ++i) {
    const auto c = static_cast<char32_t>(rng() % 0x110000);
    const bool control = c < 0x20 || (c >= 0x7f && c <= 0x9f), surrogate = c >= 0xd800 && c <= 0xdfff;
    std::string name = "n";
    name.append(encode(c));
    EXPECT_EQ(util::name_problem(name).empty(), !control && !surrogate) << std::hex << static_cast<unsigned>(c);
    std::string cut = name.substr(0, name.size() - 1);  // a sequence cut short is never valid
    if (encode(c).size() > 1) {
      EXPECT_FALSE(util::name_problem(cut).empty()) << std::hex << static_cast<unsigned>(c);
    }
  }
}

// ---- 5. concurrent runs with different outputs into one folder leave it consistent and usable ----
TEST(Robustness05_Concurrency, ThreeRunsWithDifferentOutputsKeepTheFolderUsable) {
  Sandbox sb;
  sb.write("task.yaml", small_task());
  for (int round = 0; round < 4; ++round) {
    std::vector<pid_t> pids;
    std::vector<fs::path> outs;
    for (const char* o : {"ros", "csv", "json"}) {
      outs.push_back(sb.root() / (std::string("o_") + o));
      outs.push_back(sb.root() / (std::string("e_") + o));
      pids.push_back(spawn(sb, {"plan", "--task", "task.yaml", "--quiet", "--outputs", o, "--out", "res"}, {},
                           outs[outs.size() - 2], outs.back()));
    }
    for (std::size_t i = 0; i < pids.size(); ++i) {
      const CliResult r = finish(pids[i], outs[2 * i], outs[2 * i + 1]);
      EXPECT_TRUE(r.code == 0 || r.code == 2) << r.err;
    }
    expect_consistent(sb.work() / "res");
    const CliResult after = run(sb, {"plan", "--task", "task.yaml", "--quiet", "--no-plots", "--out", "res"});
    EXPECT_EQ(after.code, 0) << "the folder stays usable: " << after.err;
  }
}

// ---- 6. unwritable standard streams ----
TEST(Robustness06_Streams, AFullStderrOrStdoutNeverAbortsAndAFullStdoutIsAnError) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  Sandbox sb;
  const auto status = [&](const std::vector<std::string>& args, const char* out, const char* err) {
    const pid_t pid = spawn(sb, args, {}, out, err);
    int st = 0;
    ::waitpid(pid, &st, 0);
    return st;
  };
  int st = status({"plan", "--out", "/"}, "/dev/null", "/dev/full");  // an error message that cannot be written
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 2) << "status " << st;
  st = status({"plan", "--no-plots", "--optimizer", "gkso", "--out", "r1"}, "/dev/null", "/dev/full");
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << "progress lines that cannot be written: status " << st;
  const auto err = sb.root() / "err.txt";
  st = status({"fk", "--q", "0,0,0,0,0,0"}, "/dev/full", err.c_str());
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 1) << "status " << st;
  EXPECT_NE(slurp(err).find("cannot write the standard output"), std::string::npos) << slurp(err);
}

// ---- 8. the loop check is linear: a 20,000-joint chain loads (bench BM_UrdfLongChain measures the time) ----
TEST(Robustness08_LoopCheck, ALongChainLoadsAndALoopAtItsEndIsFound) {
  Sandbox sb;
  const auto chain = [](int n, bool loop) {
    std::string s = "<robot name=\"r\"><link name=\"l0\"/>";
    for (int i = 0; i < n; ++i)
      s += "<link name=\"l" + std::to_string(i + 1) + "\"/><joint name=\"j" + std::to_string(i + 1) +
           "\" type=\"revolute\"><parent link=\"l" + std::to_string(i) + "\"/><child link=\"l" +
           std::to_string(loop && i + 1 == n ? 0 : i + 1) +
           "\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint>";
    return s + "</robot>";
  };
  sb.write("long.urdf", chain(test::cases(20000), false));
  const CliResult r = run(sb, {"fk", "--robot", "long.urdf", "--q", "0"});
  EXPECT_NE(r.err.find("values, expected " + std::to_string(test::cases(20000))), std::string::npos) << r.err;
  sb.write("loop.urdf", chain(test::cases(20000), true));
  expect_input_error(run(sb, {"fk", "--robot", "loop.urdf", "--q", "0"}), "a closed loop");
}

// ---- 9. memory is estimated before it is allocated ----
TEST(Robustness09_Memory, SamplesBeyondWhatTheProcessMayHoldAreRefusedNamingTheEstimate) {
  if (ARMTRAJ_SANITIZED) GTEST_SKIP() << "the sanitizers reserve address space beyond RLIMIT_AS";
  Sandbox sb;
  auto t = replace(small_task(), "control_period: 0.001", "control_period: 0.000002");
  sb.write("task.yaml", t + "max_samples: 100000000\n");
  RunOptions o;
  o.max_memory_bytes = rlim_t{2} << 30;  // 2 GiB of address space: the estimate (≈ 9 GB) exceeds its half
  expect_input_error(run(sb, {"plan", "--task", "task.yaml", "--quiet", "--out", "res"}, o), "GB of memory");
  EXPECT_FALSE(fs::exists(sb.work() / "res"));
}

// ---- 10. a task named by its file stem obeys the name rule ----
TEST(Robustness10_Stems, NonUtf8OrControlCharacterStemsAreInputErrors) {
  Sandbox sb;
  const auto task = replace(small_task(), "name: \"small\"\n", "");
  for (const std::string& stem : {std::string("\xff\xfe"), std::string("a\nb"), std::string("a\x1b[2Jb")}) {
    sb.write(stem + ".yaml", task);
    expect_input_error(run(sb, {"plan", "--task", stem + ".yaml", "--quiet", "--out", "res"}), "add a key name");
    expect_input_error(run(sb, {"experiment", "--task", stem + ".yaml", "--seeds", "1", "--quiet", "--out", "ex"}),
                       "add a key name");
  }
}

// ---- 11. nothing non-finite is written ----
TEST(Robustness11_Finite, HugeOriginsAndUnboundedBoxesAreRefused) {
  Sandbox sb;
  sb.write("far.urdf", two_link_urdf("j", "1e305 0 0"));
  expect_input_error(run(sb, {"fk", "--robot", "far.urdf", "--q", "0"}), "wrong unit");
  expect_input_error(run(sb, {"workspace", "--robot", "far.urdf", "--quiet", "--out", "ws"}), "wrong unit");
  const auto f = [](const double* x) { return x[0] * x[0]; };
  using P = optim::FunctionProblem<decltype(f)>;
  EXPECT_THROW(P(f, {-1e308}, {1e308}), std::invalid_argument);
  EXPECT_NO_THROW(P(f, {-1e307}, {1e307}));
}

// ---- 12. a signal while writing into new folders removes them again ----
TEST(Robustness12_NewFolders, EachSignalDuringAWriteIntoNewFoldersLeavesNoFolder) {
  if (!io::have_gnuplot()) GTEST_SKIP() << "needs gnuplot to have a write that lasts";
  Sandbox sb;
  sb.write("task.yaml", small_task());
  int signalled = 0;
  for (const int sig : {SIGTERM, SIGINT, SIGHUP}) {
    const auto out = sb.root() / "o.txt", err = sb.root() / "e.txt";
    const pid_t pid = spawn(sb, {"plan", "--task", "task.yaml", "--quiet", "--out", "a/b/c"}, {}, out, err);
    (void)wait_for_staging(sb.work() / "a/b/c", pid);
    ::kill(pid, sig);
    const int st = wait_within(pid, 5.0);
    ASSERT_NE(st, -1) << "no exit within 5 s of signal " << sig;
    // finished first, or the signal came while the files moved into place (the commit completes first): the
    // results are there; clean up for the next signal
    if ((WIFEXITED(st) && WEXITSTATUS(st) == 0) || fs::exists(sb.work() / "a/b/c/.armtraj-results")) {
      fs::remove_all(sb.work() / "a");
      continue;
    }
    ++signalled;
    EXPECT_EQ(WEXITSTATUS(st), 128 + sig);
    EXPECT_FALSE(fs::exists(sb.work() / "a")) << "signal " << sig << " left the new folders";
  }
  EXPECT_GT(signalled, 0) << "every run finished before its signal";
}

// ---- 13. a folder the user may not search is an input error ----
TEST(Robustness13_Permissions, AFolderWithoutSearchPermissionIsAnInputError) {
  Sandbox sb;
  RunOptions o;
  if (::geteuid() == 0) o.user = 65534;  // root passes every permission check: run as nobody
  fs::permissions(sb.root(), fs::perms::all);
  fs::permissions(sb.work(), fs::perms::all);
  fs::create_directories(sb.work() / "locked");
  fs::permissions(sb.work() / "locked", fs::perms::owner_read | fs::perms::owner_write);
  if (o.user) ::chown((sb.work() / "locked").c_str(), 0, 0);
  const auto out = sb.root() / "o.txt", err = sb.root() / "e.txt";
  std::ofstream(out).close();
  std::ofstream(err).close();
  fs::permissions(out, fs::perms::all);
  fs::permissions(err, fs::perms::all);
  for (const char* dest : {"locked/res", "locked"}) {
    const CliResult r = finish(spawn(sb, {"plan", "--quiet", "--no-plots", "--out", dest}, o, out, err), out, err);
    if (o.user && (r.code == 127 || r.code == 121 || r.code == 120))
      GTEST_SKIP() << "the program or the sandbox cannot be reached as user " << o.user << " (exit " << r.code << ")";
    expect_input_error(r, std::string("--out ") + dest);
  }
  fs::permissions(sb.work() / "locked", fs::perms::all);
}

// ---- 14. input is never silently ignored or overridden ----
TEST(Robustness14_NothingIgnored, EmptyListsEmptyValuesAndOverriddenModesAreInputErrors) {
  Sandbox sb;
  sb.write("task.yaml", small_task());
  sb.write("empty.yaml", small_task() + "outputs: []\n");
  expect_input_error(run(sb, {"plan", "--task", "empty.yaml", "--quiet", "--out", "r"}), "outputs: empty list");
  expect_input_error(run(sb, {"plan", "--task", "task.yaml", "--outputs", "", "--out", "r"}), "--outputs: empty");
  expect_input_error(run(sb, {"plan", "--task", "task.yaml", "--seed", "", "--out", "r"}), "--seed: empty");
  expect_input_error(run(sb, {"plan", "--task", "task.yaml", "--method", "smooth", "--mode", "per-joint"}),
                     "mode: per-joint");
  expect_input_error(run(sb, {"plan", "--task", "task.yaml", "--wind-up", "allow", "--quiet", "--out", "r"}),
                     "wind_up: allow");
  auto ur = slurp(fs::path(ARMTRAJ_SOURCE_DIR) / "examples/ur5e_task.yaml");
  ur = replace(ur, "from_robot: true", "from_robot: 'true'");
  ur = replace(ur, "robot: robots/ur5e.urdf",
               "robot: " + (fs::path(ARMTRAJ_SOURCE_DIR) / "examples/robots/ur5e.urdf").string());
  sb.write("ur.yaml", ur);
  expect_input_error(run(sb, {"plan", "--task", "ur.yaml", "--quiet", "--out", "r"}), "quoted string");
  sb.write("sub.yaml", replace(small_task(), "control_period: 0.001", "control_period: 5e-324"));
  expect_input_error(run(sb, {"plan", "--task", "sub.yaml", "--quiet", "--out", "r"}), "control_period is 5e-324");
  const std::string good = two_link_urdf("j");
  const std::vector<std::pair<std::string, std::string>> urdfs = {
      {replace(good, "<link name=\"a\"/>", "<link name=\"a\"><visual><xacro:box/></visual></link>"), "xacro element"},
      {good + std::string(1, '\0') + "<robot/>", "NUL byte"},
      {good + "<robot name=\"second\"/>", "second root element"},
      {replace(good, " effort=\"1\"", ""), "joint 'j': <limit> without effort"}};
  for (const auto& [text, needle] : urdfs) {
    sb.write("x.urdf", text);
    expect_input_error(run(sb, {"fk", "--robot", "x.urdf", "--q", "0"}), needle);
  }
}
