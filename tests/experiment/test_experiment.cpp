// The experiment: shards merged equal one unsharded run byte for byte; threads do not change
// results; the rank-sum test against a hand-computed case.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "armtraj/io/error.hpp"
#include "armtraj/io/experiment_folder.hpp"
#include "armtraj/util/stats.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace armtraj;

namespace {
using test::slurp;
fs::path base() {
  static const fs::path d = [] {
    const auto p = fs::temp_directory_path() / ("armtraj_exp_" + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
  }();
  return d;
}
// Deterministic result files (table7_runtime.csv and runs.csv also hold wall times).
const char* kDeterministic[] = {"table4_first_iteration.csv",
                                "table5_final_times.csv",
                                "table6_cycle_and_path.csv",
                                "significance.csv",
                                "fig9_convergence_iterations.csv",
                                "fig9_convergence_evaluations.csv",
                                "report.md"};

experiment::Options small() {
  experiment::Options o;
  o.seeds = ARMTRAJ_SANITIZED ? 2 : 4;
  o.plots = false;
  o.jobs = 2;
  return o;
}
std::string dir(const std::string& name) {
  return (base() / name).string();
}
}  // namespace

TEST(Experiment, TwoShardsMergedEqualOneRunByteForByte) {
  const auto task = plan::paper_task();
  (void)io::run_experiment(task, small(), dir("single"));
  std::vector<std::string> shards;
  for (std::size_t k = 1; k <= 2; ++k) {
    auto s = small();
    s.shard_index = k;
    s.shard_count = 2;
    s.jobs = 1;
    const auto out = dir("shard" + std::to_string(k));
    (void)io::run_experiment(task, s, out);
    EXPECT_FALSE(fs::exists(fs::path(out) / "report.md")) << "a shard writes raw records only";
    shards.push_back(out);
  }
  io::merge_experiment(shards, (base() / "merged").string(), false);
  for (const char* f : kDeterministic) {
    const auto a = slurp(base() / "single" / f), b = slurp(base() / "merged" / f);
    ASSERT_FALSE(a.empty()) << f;
    ASSERT_FALSE(b.empty()) << f;
    if (std::string(f) == "report.md") {
      // the report embeds Table 7 wall times; compare everything before that table
      EXPECT_EQ(a.substr(0, a.find("## Table 7")), b.substr(0, b.find("## Table 7")));
    } else {
      EXPECT_EQ(a, b) << f;
    }
  }
}

TEST(Experiment, ThreadCountDoesNotChangeResults) {
  const auto task = plan::paper_task();
  auto one = small(), two = small();
  one.jobs = 1;
  two.jobs = 2;
  const auto a = io::run_experiment(task, one, dir("jobs1")), b = io::run_experiment(task, two, dir("jobs2"));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].final_time, b[i].final_time);
    ASSERT_EQ(a[i].x, b[i].x);
    ASSERT_EQ(a[i].curve, b[i].curve);
  }
  EXPECT_EQ(slurp(base() / "jobs1" / "table5_final_times.csv"), slurp(base() / "jobs2" / "table5_final_times.csv"));
}

TEST(Experiment, MergeRejectsIncompleteOrForeignFolders) {
  const auto task = plan::paper_task();
  auto s = small();
  s.shard_index = 1;
  s.shard_count = 3;
  (void)io::run_experiment(task, s, dir("lonely"));
  EXPECT_THROW(io::merge_experiment({dir("lonely")}, (base() / "m").string(), false), io::InputError);
  EXPECT_THROW(io::merge_experiment({base().string()}, (base() / "m").string(), false), io::InputError);
  auto bad = small();
  bad.shard_index = 3;
  bad.shard_count = 2;
  EXPECT_THROW((void)io::run_experiment(task, bad, dir("bad")), io::InputError);
}

TEST(RankSum, MatchesAHandComputedCase) {
  // a = {1, 2, 3}, b = {4, 5, 6}: U = 0, μ = 4.5, σ² = 9·7/12 = 5.25, z = (0 − 4.5 + 0.5)/√5.25.
  using V = std::vector<double>;
  const auto r = util::wilcoxon_rank_sum(V{1, 2, 3}, V{4, 5, 6});
  EXPECT_DOUBLE_EQ(r.u, 0.0);
  EXPECT_NEAR(r.z, -4.0 / std::sqrt(5.25), 1e-12);
  EXPECT_NEAR(r.p, std::erfc(4.0 / std::sqrt(5.25) / std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(r.p, 0.0809, 1e-4);
  // identical samples: no evidence of a difference
  EXPECT_NEAR(util::wilcoxon_rank_sum(V{1, 1, 2}, V{1, 1, 2}).p, 1.0, 1e-12);
  // symmetric in the order of the groups
  const auto x = util::wilcoxon_rank_sum(V{0.3, 1.2, 2.2, 5}, V{0.1, 0.2, 4, 7, 9});
  const auto y = util::wilcoxon_rank_sum(V{0.1, 0.2, 4, 7, 9}, V{0.3, 1.2, 2.2, 5});
  EXPECT_NEAR(x.p, y.p, 1e-12);
}
