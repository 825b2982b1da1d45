// Sequential linear programming for sums of maxima (optim/minimax): the linear program against the closed form of a
// one-variable piecewise-linear sum of maxima, and the trust-region descent against a dense grid on random sums of
// maxima of convex quadratics (an upper bound of their minimum that no descent of ours computes); the box and the
// starting value are never left behind.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "armtraj/optim/minimax.hpp"
#include "support.hpp"

using namespace armtraj::optim;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

/// f(x) = c + w·|x − p|², its gradient 2w(x − p).
struct Quad {
  double c, w, p[2];
  [[nodiscard]] double at(const double* x) const {
    return c + w * ((x[0] - p[0]) * (x[0] - p[0]) + (x[1] - p[1]) * (x[1] - p[1]));
  }
};

/// Σ_k max_i q_ki(x) over the box [−1, 1]², for minimize_sum_of_maxima; records every point it is moved to.
struct QuadModel {
  std::vector<std::vector<Quad>> groups_;
  double x[2] = {0, 0}, previous[2] = {0, 0};
  std::vector<std::array<double, 2>> visited;

  [[nodiscard]] std::size_t variables() const { return 2; }
  [[nodiscard]] std::size_t groups() const { return groups_.size(); }
  [[nodiscard]] double value() const { return value_at(x); }
  [[nodiscard]] double value_at(const double* y) const {
    double s = 0;
    for (const auto& g : groups_) {
      double m = -kInf;
      for (const auto& q : g) m = std::max(m, q.at(y));
      s += m;
    }
    return s;
  }
  void linearize(std::vector<MinimaxRow>& rows) const {
    rows.clear();
    for (std::size_t k = 0; k < groups_.size(); ++k)
      for (const auto& q : groups_[k])
        rows.push_back({k, q.at(x), {{0, 2 * q.w * (x[0] - q.p[0])}, {1, 2 * q.w * (x[1] - q.p[1])}}});
  }
  void room(std::vector<double>& lower, std::vector<double>& upper) const {
    for (int i = 0; i < 2; ++i) {
      lower[i] = -1 - x[i];
      upper[i] = 1 - x[i];
    }
  }
  void move(std::span<const double> d) {
    previous[0] = x[0];
    previous[1] = x[1];
    x[0] += d[0];
    x[1] += d[1];
    visited.push_back({x[0], x[1]});
  }
  void undo() {
    x[0] = previous[0];
    x[1] = previous[1];
  }
};

QuadModel random_model(std::mt19937_64& g) {
  std::uniform_real_distribution<double> u(-1.5, 1.5), w(0.2, 3), c(-1, 1);
  std::uniform_int_distribution<int> n_groups(1, 3), n_quads(1, 4);
  QuadModel m;
  m.groups_.resize(static_cast<std::size_t>(n_groups(g)));
  for (auto& grp : m.groups_) {
    grp.resize(static_cast<std::size_t>(n_quads(g)));
    for (auto& q : grp) q = {c(g), w(g), {u(g), u(g)}};
  }
  std::uniform_real_distribution<double> start(-1, 1);
  m.x[0] = start(g);
  m.x[1] = start(g);
  return m;
}
}  // namespace

// One variable d ∈ [lo, hi], groups of lines b + a·d: Σ_k max_i is convex and piecewise linear, so its minimum lies
// at an end or where two lines of one group cross — the closed form the linear program must equal.
TEST(Minimax, TheLinearProgramEqualsTheClosedFormOfOneVariable) {
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int c = 0; c < armtraj::test::cases(500); ++c) {
    const std::size_t groups = 1 + c % 3;
    std::vector<MinimaxRow> rows;
    for (std::size_t k = 0; k < groups; ++k)
      for (int i = 0; i < 1 + c % 4; ++i) rows.push_back({k, u(g), {{0, u(g)}}});
    const double lo = -std::abs(u(g)), hi = std::abs(u(g));
    const auto F = [&](double d) {
      std::vector<double> m(groups, -kInf);
      for (const auto& r : rows) m[r.group] = std::max(m[r.group], r.value + r.gradient[0].second * d);
      double s = 0;
      for (const double x : m) s += x;
      return s;
    };
    std::vector<double> candidates{lo, hi};
    for (const auto& a : rows)
      for (const auto& b : rows) {
        const double da = a.gradient[0].second, db = b.gradient[0].second;
        if (a.group != b.group || da == db) continue;
        const double d = (b.value - a.value) / (da - db);
        if (d > lo && d < hi) candidates.push_back(d);
      }
    double best = kInf;
    for (const double d : candidates) best = std::min(best, F(d));
    const std::vector<double> lower{lo}, upper{hi};
    const auto step = minimax_step(rows, groups, lower, upper);
    ASSERT_TRUE(step.has_value()) << "case " << c;
    ASSERT_GE(step->d[0], lo);
    ASSERT_LE(step->d[0], hi);
    EXPECT_NEAR(step->model, best, 1e-9 * (1 + std::abs(best))) << "case " << c;
    EXPECT_NEAR(F(step->d[0]), best, 1e-9 * (1 + std::abs(best))) << "case " << c << ": the step is the minimiser";
  }
}

// Random sums of maxima of convex quadratics on [−1, 1]²: the descent ends at or below the minimum of a 401 × 401
// grid (an upper bound of the true minimum), never above its start, and every point it tries lies in the box.
TEST(Minimax, TheDescentReachesTheMinimumOfADenseGrid) {
  std::mt19937_64 g(12);
  int below_start = 0;
  for (int c = 0; c < armtraj::test::cases(100); ++c) {
    QuadModel m = random_model(g);
    const double start = m.value();
    double grid = kInf;
    for (int i = 0; i <= 400; ++i)
      for (int j = 0; j <= 400; ++j) {
        const double y[2] = {-1 + i / 200.0, -1 + j / 200.0};
        grid = std::min(grid, m.value_at(y));
      }
    TrustRegionOptions opt;
    opt.max_iterations = 400;
    opt.min_radius = 1e-12;
    const auto r = minimize_sum_of_maxima(m, opt);
    EXPECT_DOUBLE_EQ(r.value, m.value()) << "case " << c << ": the result is the model's current value";
    EXPECT_LE(r.value, start) << "case " << c;
    EXPECT_LE(r.value, grid + 1e-7 * (1 + std::abs(grid))) << "case " << c << ": above the grid's minimum";
    for (const auto& p : m.visited) {
      ASSERT_GE(p[0], -1 - 1e-15);
      ASSERT_LE(p[0], 1 + 1e-15);
      ASSERT_GE(p[1], -1 - 1e-15);
      ASSERT_LE(p[1], 1 + 1e-15);
    }
    below_start += r.value < start - 1e-9;
  }
  EXPECT_GT(below_start, armtraj::test::cases(100) / 2) << "the descent hardly ever moved: the cases test nothing";
}

// Converged is when the model predicts less than min_gain of F: a smaller region cannot predict more, so the descent
// stops there after one program instead of shrinking its region to min_radius; a prediction above it is followed.
TEST(Minimax, TheDescentStopsWhenTheModelPredictsLessThanItsMinimalGain) {
  for (const double offset : {0.0, 0.01})  // the minimum at x = (offset, 0): the model predicts 2·offset·radius
    for (const double min_gain : {1e-9, 1e-2})
      for (const double level : {1.0, -1.0}) {  // the share is of |F|: at a negative F no gain is no gain either
        QuadModel m;
        m.groups_ = {{Quad{level, 1.0, {offset, 0.0}}}};
        TrustRegionOptions opt;
        opt.min_gain = min_gain;
        const bool follows = 2 * offset * opt.radius > min_gain * std::abs(m.value());
        const auto r = minimize_sum_of_maxima(m, opt);
        const auto what = [&] {
          return testing::Message() << "offset " << offset << ", min_gain " << min_gain << ", level " << level;
        };
        if (follows) {
          EXPECT_GT(r.accepted, 0) << what();
          EXPECT_LT(r.value, level + offset * offset) << what();
        } else {
          EXPECT_EQ(r.iterations, 1) << what() << ": went on instead of stopping";
          EXPECT_EQ(r.accepted, 0) << what();
          EXPECT_TRUE(m.visited.empty()) << what();
        }
      }
}

// A checkpoint gives a start up only when, after `checkpoint` programs, F is still above `checkpoint_value`: random
// sums of maxima of quadratics, descended with a value each start cannot have reached (it stops after exactly that
// many programs, at or below its start) and with one it has already passed (the same descent as without).
TEST(Minimax, ACheckpointGivesUpOnlyAStartStillAboveItsValue) {
  std::mt19937_64 g(31);
  int stopped = 0;
  for (int c = 0; c < armtraj::test::cases(50); ++c) {
    const QuadModel start = random_model(g);
    TrustRegionOptions opt;
    opt.max_iterations = 60;
    QuadModel free = start;
    const auto full = minimize_sum_of_maxima(free, opt);
    if (full.iterations <= 3) continue;
    opt.checkpoint = 3;
    opt.checkpoint_value = -kInf;  // never reached: given up after 3 programs
    QuadModel given_up = start;
    const auto r = minimize_sum_of_maxima(given_up, opt);
    EXPECT_EQ(r.iterations, 3) << "case " << c;
    EXPECT_LE(r.value, start.value()) << "case " << c;
    opt.checkpoint_value = kInf;  // always passed: the checkpoint changes nothing
    QuadModel kept = start;
    const auto k = minimize_sum_of_maxima(kept, opt);
    EXPECT_EQ(k.iterations, full.iterations) << "case " << c;
    EXPECT_EQ(k.value, full.value) << "case " << c;
    ++stopped;
  }
  EXPECT_GT(stopped, armtraj::test::cases(50) / 2) << "the descents were too short to test a checkpoint";
}
