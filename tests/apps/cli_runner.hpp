#pragma once
// Runs the armtraj program by an argument vector (fork + exec, no shell) inside a sandbox: a temporary
// folder the test creates, with its own HOME, removed at the end.
#include <fcntl.h>
#include <grp.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support.hpp"

namespace armtraj::test {

namespace fs = std::filesystem;

/// A fresh temporary folder for one test, removed at the end.
class Sandbox {
 public:
  Sandbox() {
    std::string t = (fs::temp_directory_path() / "armtraj_safety_XXXXXX").string();
    if (!::mkdtemp(t.data())) throw std::runtime_error("mkdtemp failed");
    root_ = t;
    fs::create_directories(root_ / "home");
    fs::create_directories(root_ / "work");
  }
  ~Sandbox() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  [[nodiscard]] const fs::path& root() const { return root_; }
  [[nodiscard]] fs::path work() const { return root_ / "work"; }
  [[nodiscard]] fs::path home() const { return root_ / "home"; }
  fs::path write(const std::string& name, const std::string& text) const {
    const auto p = work() / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

 private:
  fs::path root_;
};

struct CliResult {
  int code = -1;
  int signal = 0;
  std::string out, err;
};

struct RunOptions {
  fs::path cwd;                 ///< default: the sandbox's work folder
  rlim_t max_file_bytes = 0;    ///< RLIMIT_FSIZE in the child (0: unlimited)
  rlim_t max_memory_bytes = 0;  ///< RLIMIT_AS in the child (0: unlimited)
  uid_t user = 0;               ///< run as this user and group id (0: as the test)
};

inline pid_t spawn(const Sandbox& sb, const std::vector<std::string>& args, const RunOptions& o, const fs::path& out,
                   const fs::path& err) {
  std::vector<std::string> v = {ARMTRAJ_CLI};
  v.insert(v.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : v) argv.push_back(s.data());
  argv.push_back(nullptr);
  const std::string cwd = (o.cwd.empty() ? sb.work() : o.cwd).string(), home = sb.home().string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fo = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644),
              fe = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fo, 1);
    ::dup2(fe, 2);
    if (::chdir(cwd.c_str()) != 0) ::_exit(120);
    ::setenv("HOME", home.c_str(), 1);
    if (o.max_file_bytes) {
      rlimit rl{o.max_file_bytes, o.max_file_bytes};
      ::setrlimit(RLIMIT_FSIZE, &rl);
    }
    if (o.max_memory_bytes) {
      rlimit rl{o.max_memory_bytes, o.max_memory_bytes};
      ::setrlimit(RLIMIT_AS, &rl);
    }
    if (o.user != 0 && (::setgroups(0, nullptr) != 0 || ::setgid(o.user) != 0 || ::setuid(o.user) != 0)) ::_exit(121);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

inline CliResult finish(pid_t pid, const fs::path& out, const fs::path& err) {
  int st = 0;
  ::waitpid(pid, &st, 0);
  CliResult r;
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.signal = WIFSIGNALED(st) ? WTERMSIG(st) : 0;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

inline CliResult run(const Sandbox& sb, const std::vector<std::string>& args, const RunOptions& o = {}) {
  const auto out = sb.root() / "stdout.txt", err = sb.root() / "stderr.txt";
  return finish(spawn(sb, args, o, out, err), out, err);
}

inline std::size_t lines(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

/// Exit 2, one line on stderr containing `needle`, no sanitizer report.
inline void expect_input_error(const CliResult& r, const std::string& needle) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1u) << "one line expected:\n" << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << "expected '" << needle << "' in: " << r.err;
}

inline std::string paper_task() {
  return slurp(fs::path(ARMTRAJ_SOURCE_DIR) / "examples/paper_task.yaml");
}

/// `s` with the first `from` replaced by `to` (a test-setup error when `from` is missing).
inline std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  if (p == std::string::npos) throw std::runtime_error("test setup: '" + from + "' not in text");
  return s.replace(p, from.size(), to);
}

/// The paper task named `name` with one optimizer and a small budget (fast runs).
inline std::string small_task(const std::string& name = "small") {
  auto t = replace(paper_task(), "name: paper_task", "name: \"" + name + "\"");
  t = replace(t, "optimizers: [gkso, pso, ipso]", "optimizers: [gkso]");
  t = replace(t, "  population: 50\n  iterations: 50", "  population: 10\n  iterations: 10");
  return t;
}

/// SHA-256 of a file, by coreutils' sha256sum (run by an argument vector).
inline std::string sha256_of(const Sandbox& sb, const fs::path& file) {
  const auto out = sb.root() / "sha.txt", err = sb.root() / "sha.err";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fo = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fo, 1);
    std::string prog = "sha256sum", path = file.string();
    char* argv[] = {prog.data(), path.data(), nullptr};
    ::execv("/usr/bin/sha256sum", argv);
    ::_exit(127);
  }
  int st = 0;
  ::waitpid(pid, &st, 0);
  const auto text = slurp(out);
  return text.substr(0, text.find(' '));
}

}  // namespace armtraj::test
