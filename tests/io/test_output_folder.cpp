// A results folder stays consistent whatever instant its run stops at: every file the marker lists as the last
// run's is present, and every entry of armtraj's is in the marker (as a file or as pending).
#include "armtraj/io/output_folder.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <iostream>
#include <random>
#include <set>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "../support.hpp"
#include "armtraj/io/error.hpp"

namespace fs = std::filesystem;
using namespace armtraj;
using armtraj::test::slurp;

namespace {

struct Marker {
  std::set<std::string> files, pending;
};

Marker read_marker(const fs::path& dir) {
  const auto j = nlohmann::json::parse(slurp(dir / ".armtraj-results"));
  Marker m;
  for (const auto& f : j.at("files")) m.files.insert(f.get<std::string>());
  if (j.contains("pending"))
    for (const auto& f : j.at("pending")) m.pending.insert(f.get<std::string>());
  return m;
}

/// The folder's invariant; `user` names the entries that are the user's own. Staging folders are allowed (a
/// killed run's, removed by the next run). Returns the marker read.
Marker expect_consistent(const fs::path& dir, const std::set<std::string>& user) {
  const Marker m = read_marker(dir);
  for (const auto& f : m.files) EXPECT_TRUE(fs::is_regular_file(dir / f)) << "listed but missing: " << f;
  for (const auto& e : fs::directory_iterator(dir)) {
    const auto name = e.path().filename().string();
    if (name == ".armtraj-results" || user.count(name) || name.rfind(".armtraj-staging-", 0) == 0) continue;
    EXPECT_TRUE(m.files.count(name) || m.pending.count(name)) << "not in the marker: " << name;
  }
  return m;
}

/// Commits files `prefix`0 … `prefix`(n-1) into `dest`, each holding its name and `tag`.
void commit_files(const fs::path& dest, const std::string& prefix, int n, const std::string& tag) {
  io::OutputFolder f(dest.string(), "test");
  for (int i = 0; i < n; ++i) f.write(fmt::format("{}{}", prefix, i), fmt::format("{}{} {}", prefix, i, tag));
  f.commit();
}

}  // namespace

// A run that fails while moving its files in (here: one name of the previous run's is now a non-empty folder, so
// renaming over it fails) leaves the state a kill at that instant would: the moved files pending, the rest as before.
TEST(OutputFolder, AFailureWhileMovingInLeavesEveryListedFilePresent) {
  test::TempDir tmp;
  const fs::path dest = tmp.path / "res";
  commit_files(dest, "old", 20, "first");
  fs::remove(dest / "old10");
  fs::create_directories(dest / "old10" / "inside");  // listed by the marker, so the next run may replace it
  {
    io::OutputFolder f(dest.string(), "test");
    for (const std::string name : {"new0", "new1", "old0", "old10", "new2", "new3"}) f.write(name, name + " second");
    EXPECT_THROW(f.commit(), io::OutputError);
  }
  const Marker m = expect_consistent(dest, {});
  EXPECT_EQ(slurp(dest / "new0"), "new0 second") << "moved in before the failure";
  EXPECT_EQ(slurp(dest / "old0"), "old0 second");
  EXPECT_FALSE(fs::exists(dest / "new2")) << "not moved: the run stopped at old10";
  EXPECT_EQ(slurp(dest / "old5"), "old5 first") << "not yet removed";
  EXPECT_TRUE(m.pending.count("new0") && m.pending.count("new2") && m.pending.count("old5"));
  EXPECT_TRUE(m.files.count("old0")) << "present before and after: never pending";
  // The next run takes over the pending files (replaces or removes them) and lists only its own.
  fs::remove_all(dest / "old10");
  commit_files(dest, "new", 2, "third");
  const Marker after = expect_consistent(dest, {});
  EXPECT_EQ(after.files, (std::set<std::string>{"new0", "new1"}));
  EXPECT_TRUE(after.pending.empty());
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dest)) entries += e.path().filename() != ".armtraj-results";
  EXPECT_EQ(entries, 2u) << "the pending files of the failed run are gone";
}

namespace {
/// Starts a process that commits a60 … a179 over the folder `commit_files(dest, "a", 120, …)` made: 60 files
/// replaced, 60 added, 60 dropped.
pid_t start_second_run(const fs::path& dest) {
  fs::remove_all(dest);
  commit_files(dest, "a", 120, "first");
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  try {
    io::OutputFolder f(dest.string(), "test");
    for (int i = 60; i < 180; ++i) f.write(fmt::format("a{}", i), "second");
    f.commit();
  } catch (...) {
    ::_exit(1);
  }
  ::_exit(0);
}
}  // namespace

// SIGKILL at seeded random instants of such a run (drawn over 1.2 times the length of one run uninterrupted):
// after every kill the folder is consistent; the next run removes what the killed ones left.
TEST(OutputFolder, AKillAtAnyInstantLeavesTheFolderConsistent) {
  test::TempDir tmp;
  const fs::path dest = tmp.path / "res";
  int st = 0;
  const pid_t first = start_second_run(dest);
  ASSERT_GT(first, 0);
  const auto t0 = std::chrono::steady_clock::now();
  ::waitpid(first, &st, 0);
  const auto length = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0);
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0);
  EXPECT_EQ(expect_consistent(dest, {}).files.size(), 120u);
  std::mt19937 rng(20261221);
  std::uniform_int_distribution<long> delay(0, static_cast<long>(1.2 * static_cast<double>(length.count())));
  int mid_move = 0;
  const int kills = test::cases(40);
  for (int k = 0; k < kills; ++k) {
    const pid_t pid = start_second_run(dest);
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::microseconds(delay(rng)));
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &st, 0);
    EXPECT_FALSE(WIFEXITED(st) && WEXITSTATUS(st) != 0) << "the run failed before its kill";
    mid_move += !expect_consistent(dest, {}).pending.empty();
  }
  std::cout << fmt::format("one run {} us; {} kills, {} of them while the files moved\n", length.count(), kills,
                           mid_move);
  commit_files(dest, "b", 3, "last");
  const Marker m = expect_consistent(dest, {});
  EXPECT_EQ(m.files, (std::set<std::string>{"b0", "b1", "b2"}));
  for (const auto& e : fs::directory_iterator(dest)) {
    const auto name = e.path().filename().string();
    // A run killed between creating its staging folder and its tag leaves it empty and untagged: not provably
    // armtraj's, so kept (Safety12_Staging).
    if (name.rfind(".armtraj-staging-", 0) == 0 && !fs::exists(e.path() / ".armtraj-staging") && fs::is_empty(e.path()))
      continue;
    EXPECT_TRUE(name == ".armtraj-results" || m.files.count(name)) << "left behind: " << name;
  }
}
