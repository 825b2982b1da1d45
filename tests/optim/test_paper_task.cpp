// Issue targets on the paper task (Table 3, |q̇| ≤ 1.5, |q̈| ≤ 2, Table 2 ranges; 50 × 50):
// GKSO's median within 0.1 % of the certified optimum and its worst within 1 % over 30 seeds, in
// both modes; every returned solution passes the exact check.
#include <algorithm>

#include <gtest/gtest.h>

#include "armtraj/optim/certify.hpp"
#include "armtraj/optim/optimizer.hpp"
#include "support.hpp"

using namespace armtraj;

namespace {
void check_problem(const trajectory::TimeObjective& obj, const std::string& label) {
  const auto box = optim::default_duration_box(obj);
  const auto c = optim::certify_optimum(obj, box.lower, box.upper);
  ASSERT_TRUE(c.certified()) << label;
  optim::TimeProblem p(obj, box.lower, box.upper);
  for (const auto& name : optim::optimizer_names()) {
    std::vector<double> gaps;
    const int seeds = ARMTRAJ_SANITIZED ? 5 : 30;
    for (int seed = 1; seed <= seeds; ++seed) {
      optim::Settings s;
      s.seed = static_cast<std::uint64_t>(seed);
      const auto r = optim::make_optimizer(name, s)->run(p);
      ASSERT_TRUE(obj.feasible(r.best_x.data())) << label << " " << name;
      ASSERT_GE(r.best_f, c.lower - 1e-12);
      gaps.push_back((r.best_f - c.upper) / c.upper);
    }
    std::sort(gaps.begin(), gaps.end());
    if (name == "gkso" && !ARMTRAJ_SANITIZED) {
      EXPECT_LE(gaps[gaps.size() / 2], 1e-3) << label << " median gap";
      EXPECT_LE(gaps.back(), 1e-2) << label << " worst gap";
    }
  }
}
}  // namespace

TEST(PaperTask, PerJointGksoWithinTargets) {
  const auto W = test::paper_waypoints();
  const auto L = test::paper_limits();
  for (int j = 0; j < 6; ++j)
    check_problem(trajectory::TimeObjective({W[j]}, {L[j]}), "joint " + std::to_string(j + 1));
}

TEST(PaperTask, SynchronizedGksoWithinTargets) {
  check_problem(trajectory::TimeObjective(test::paper_waypoints(), test::paper_limits()), "synchronized");
}
