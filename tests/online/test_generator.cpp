// The online generator: closed forms for rest-to-rest, synchronization, brake and stop fallbacks, errors, no
// allocation in update, and the random episodes (10^4 here; `make soak` runs 10^6).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>
#include <string>

#include "armtraj/error.hpp"
#include "armtraj/online/generator.hpp"
#include "armtraj/scheme/smooth.hpp"
#include "online/episode_cases.hpp"
#include "trajectory/jerk_profile_cases.hpp"

// Counts heap allocations while `counting` is set (the no-allocation property of update). GCC takes the malloc-based
// replacement pair for a mismatch when it inlines the standard allocators' calls. Not in sanitized builds: their
// runtime owns operator new.
namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace
#if !ARMTRAJ_SANITIZED
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  if (counting) ++allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
#endif

namespace armtraj::online {
namespace {
using trajectory::JointLimits;

using test::limits;

/// The minimal rest-to-rest duration over distance D (the double-S closed form, independent of the solver).
double rest_to_rest(double D, double V, double A, double J) {
  const auto accel_time = [&](double vp) { return vp >= A * A / J ? vp / A + A / J : 2 * std::sqrt(vp / J); };
  if (D >= V * accel_time(V)) return D / V + accel_time(V);
  double vp = (-A * A / J + std::sqrt(A * A * A * A / (J * J) + 4 * A * D)) / 2;  // vp²/A + vp·A/J = D
  if (vp < A * A / J) vp = std::cbrt(D * D * J / 4);                              // 2·vp·√(vp/J) = D
  return 2 * accel_time(vp);
}

/// A random task of `nj` joints through `rows` waypoints: limits V in [1, 2], A in [2, 4], J in [20, 40] and
/// waypoints in [−2, 2] (row-major), drawn from `gen`.
struct Task {
  std::vector<JointLimits> L;
  std::vector<double> w;
};
Task random_task(std::mt19937_64& gen, std::size_t nj, std::size_t rows) {
  std::uniform_real_distribution<double> u(-1, 1);
  Task task;
  for (std::size_t j = 0; j < nj; ++j)
    task.L.push_back(limits(1 + std::abs(u(gen)), 2 + 2 * std::abs(u(gen)), 20 + 20 * std::abs(u(gen))));
  task.w.resize(rows * nj);
  for (auto& x : task.w) x = 2 * u(gen);
  return task;
}

/// Runs the generator until it finishes; returns the cycles.
int run(Generator& g, JointState& s) {
  auto out = g.make_state();
  int cycles = 0;
  while (g.update(s, out) == Status::Working && cycles < 1000000) {
    std::swap(s, out);
    ++cycles;
  }
  std::swap(s, out);
  return cycles + 1;
}

TEST(Online, RestToRestIsTheClosedFormAndJointsArriveTogether) {
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> u(0.1, 1);
  for (int i = 0; i < 300; ++i) {
    std::vector<JointLimits> L;
    for (int j = 0; j < 6; ++j) L.push_back(limits(3 * u(gen), 10 * u(gen), 100 * u(gen)));
    Generator g(L);
    auto s = g.make_state();
    std::vector<double> target(6);
    double slowest = 0;
    for (int j = 0; j < 6; ++j) {
      s.q[j] = 2 * u(gen) - 1;
      target[j] = s.q[j] + (j % 2 ? -3 : 3) * u(gen);
      slowest = std::max(
          slowest, rest_to_rest(std::abs(target[j] - s.q[j]), L[j].max_velocity, L[j].max_acceleration, L[j].max_jerk));
    }
    g.set_target(target);
    const auto start = s;
    run(g, s);
    EXPECT_NEAR(g.duration(), slowest, 1e-9 * slowest) << i;
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(s.q[j], target[j], 1e-12) << i;
    EXPECT_EQ(test::check_plan(g, start, L, target, std::vector<double>(6), std::vector<double>(6)), "");
  }
}

// A start far over the velocity limit brakes first (the closed form of online/brake.hpp), then keeps every limit.
TEST(Online, BrakesFromOutsideTheLimits) {
  const std::vector<JointLimits> L{limits(1, 2, 10), limits(1, 2, 10)};
  Generator g(L);
  JointState s{{0, 0}, {3, 0.5}, {0, 3}};  // joint 0 at 3V toward the target, joint 1 with |a| > A
  const auto start = s;
  const std::vector<double> target{10, 1};
  g.set_target(target);
  run(g, s);
  EXPECT_EQ(g.report().braked, 2u);
  EXPECT_NEAR(g.report().brake, 0.2 + 0.9, 1e-12);  // joint 0: to −A in 0.2 s, then (2 − 0.2)/2 s at −A
  EXPECT_EQ(test::check_plan(g, start, L, target, {0, 0}, {0, 0}), "");
}

// A joint moving away from its target cannot reach it monotonically: it stops (time-optimally), then heads back;
// it never passes the stop point, so it does not wind up.
TEST(Online, MovingAwayStopsFirst) {
  const std::vector<JointLimits> L{limits(1, 2, 10)};
  Generator g(L);
  JointState s{{0}, {-0.8}, {0}};
  g.set_target(std::vector<double>{1.0});
  auto out = g.make_state();
  ASSERT_EQ(g.update(s, out), Status::Working);
  EXPECT_EQ(g.report().stopped, 1u);
  double lowest = 0;
  bool turned = false;
  for (int c = 0; c < 100000; ++c) {
    lowest = std::min(lowest, out.q[0]);
    if (out.v[0] > 0) turned = true;
    if (turned) {
      EXPECT_GE(out.v[0], -1e-12);  // after the stop it only moves toward the target
    }
    std::swap(s, out);
    if (g.update(s, out) == Status::Finished) break;
  }
  EXPECT_NEAR(out.q[0], 1.0, 1e-12);
  EXPECT_LT(lowest, -0.05);  // the stop distance: 0.8 m/s cannot be stopped in place
}

// Through waypoints the joints do not stop: the plan is faster than stopping at each, and never slower.
TEST(Online, PassesThroughWaypointsFasterThanStopping) {
  const std::vector<JointLimits> L{limits(1.5, 3, 30), limits(1, 2, 20), limits(2, 4, 40)};
  GeneratorOptions with, without;
  without.max_evaluations = 0;
  const std::vector<double> w{1, 0.5, -0.5, 2, 1, -1.2, 3, 1.8, -2};
  double durations[2];
  int i = 0;
  for (const auto& opt : {without, with}) {
    Generator g(L, opt);
    auto s = g.make_state();
    g.set_target(w);
    run(g, s);
    durations[i++] = g.duration();
    EXPECT_EQ(test::check_plan(g, g.make_state(), L, {3, 1.8, -2}, {0, 0, 0}, {0, 0, 0}), "");
  }
  // stopping at each waypoint: the sum of the synchronized rest-to-rest minima
  double stops = 0;
  const double from[3][3] = {{0, 0, 0}, {1, 0.5, -0.5}, {2, 1, -1.2}};
  for (int k = 0; k < 3; ++k) {
    double slowest = 0;
    for (int j = 0; j < 3; ++j)
      slowest = std::max(slowest, rest_to_rest(std::abs(w[k * 3 + j] - from[k][j]), L[j].max_velocity,
                                               L[j].max_acceleration, L[j].max_jerk));
    stops += slowest;
  }
  EXPECT_LT(durations[0], stops * 0.95);  // the first guess alone
  EXPECT_LE(durations[1], durations[0]);  // the search keeps only improvements
}

// Against the offline smooth planner (a second algorithm with a far larger search over the same families), on
// 100 random 6-joint tasks through 4 waypoints from rest: every online plan reaches its target within the limits,
// is never slower than stopping at every waypoint (smooth's own baseline), and is within a few per cent of smooth.
TEST(Online, CloseToTheOfflineSmoothPlanner) {
  std::mt19937_64 gen(7);
  std::vector<double> ratios;
  for (int t = 0; t < 100; ++t) {
    const std::size_t nj = 6, rows = 4;
    const auto [L, w] = random_task(gen, nj, rows);
    GeneratorOptions opt;
    opt.max_waypoints = rows;
    Generator g(L, opt);
    auto s = g.make_state(), out = g.make_state();
    g.set_target(w);
    ASSERT_EQ(g.update(s, out), Status::Working);
    const std::vector<double> last(w.end() - nj, w.end());
    ASSERT_EQ(test::check_plan(g, s, L, last, std::vector<double>(nj), std::vector<double>(nj)), "") << t;
    scheme::Input in;
    in.limits = L;
    in.waypoints.assign(nj, {0.0});
    for (std::size_t j = 0; j < nj; ++j)
      for (std::size_t k = 0; k < rows; ++k) in.waypoints[j].push_back(w[k * nj + j]);
    const auto offline = scheme::Smooth(in).solve({});
    double total = 0;
    for (double d : offline.durations) total += d;
    EXPECT_LE(g.duration(), offline.reference * (1 + 1e-9)) << t;  // never slower than stopping at each waypoint
    ratios.push_back(g.duration() / total);
  }
  std::sort(ratios.begin(), ratios.end());
  EXPECT_LT(ratios[50], 1.05);  // measured: median 1.032, worst 1.087 (default budget of 20 trial moves)
  EXPECT_LT(ratios.back(), 1.15);
  RecordProperty("median_ratio_to_smooth", std::to_string(ratios[50]));
  RecordProperty("worst_ratio_to_smooth", std::to_string(ratios.back()));
}

TEST(Online, BadInputIsNamed) {
  EXPECT_THROW(Generator({}), InputError);
  EXPECT_THROW(Generator({limits(0, 1, 1)}), InputError);
  GeneratorOptions bad;
  bad.period = 0;
  EXPECT_THROW(Generator({limits(1, 1, 1)}, bad), InputError);
  Generator g({limits(1, 1, 1), limits(1, 1, 1)});
  try {
    g.set_target(std::vector<double>{1, 2, 3});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "waypoints: 3 numbers, expected 1 to 8 rows of 2 joint positions");
  }
  try {
    g.set_target(std::vector<double>{1, 2}, std::vector<double>{0, 1.5});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "end_velocity[1]: 1.5, expected a finite value within ±1");
  }
  EXPECT_THROW(g.set_target(std::vector<double>{1, NAN}), InputError);
  auto s = g.make_state(), out = g.make_state();
  EXPECT_EQ(g.update(s, out), Status::Error);  // no target yet
  g.set_target(std::vector<double>{1, 2});
  s.v[1] = NAN;
  EXPECT_EQ(g.update(s, out), Status::Error);
  s.v[1] = 0;
  auto small = JointState{{0}, {0}, {0}};
  EXPECT_EQ(g.update(small, out), Status::Error);
  EXPECT_EQ(g.update(s, out), Status::Working);
}

// update allocates nothing: re-plans included (a new target every 50 cycles), counted by the global operator new.
// Warm starts (GeneratorOptions::warm_start): re-planning towards one target from the same state with a small budget
// (4 trial moves) starts from the previous plan's waypoint states, so the durations never grow and improve on the
// first plan; without warm starts every re-plan repeats the first. A target's tail after the arm has passed its
// first waypoint warm-starts too, and its plan reaches the target within the limits. 30 random 6-joint tasks
// through 4 waypoints.
TEST(Online, WarmStartsKeepImprovingTowardsOneTarget) {
  std::mt19937_64 gen(11);
  int improved = 0, tails = 0;
  std::vector<double> to_cold;
  for (int t = 0; t < 30; ++t) {
    const std::size_t nj = 6, rows = 4;
    const auto [L, w] = random_task(gen, nj, rows);
    double first[2] = {0, 0}, last[2] = {0, 0};
    for (const bool warm : {false, true}) {
      GeneratorOptions opt;
      opt.max_waypoints = rows;
      opt.max_evaluations = 4;
      opt.warm_start = warm;
      Generator g(L, opt);
      const auto s = g.make_state();
      auto out = g.make_state();
      g.set_target(w);
      double previous = std::numeric_limits<double>::infinity();
      for (int r = 0; r < 10; ++r) {
        if (r > 0) g.request_replan();
        ASSERT_EQ(g.update(s, out), Status::Working);
        ASSERT_LE(g.duration(), previous * (1 + 1e-12)) << "task " << t << " re-plan " << r;
        if (!warm && r > 0) {
          EXPECT_EQ(g.duration(), first[0]) << "a cold re-plan repeats the first";
        }
        if (r == 0) first[warm] = g.duration();
        previous = last[warm] = g.duration();
      }
      EXPECT_EQ(test::check_plan(g, s, L, {w.end() - nj, w.end()}, std::vector<double>(nj), std::vector<double>(nj)),
                "");
      if (!warm) continue;
      // the tail: from the plan's state where it passes the first waypoint, the remaining three rows
      JointState at = g.make_state();
      double t1 = 0;
      for (; t1 < g.duration(); t1 += 1e-3) {
        g.at(t1, at);
        bool reached = true;
        for (std::size_t j = 0; j < nj; ++j) reached = reached && std::abs(at.q[j] - w[j]) < 0.02;
        if (reached) break;
      }
      if (!(t1 < g.duration())) continue;
      const std::vector<double> tail(w.begin() + static_cast<std::ptrdiff_t>(nj), w.end());
      g.set_target(tail);
      ASSERT_NE(g.update(at, out), Status::Error);
      tails += g.report().warm_started;
      EXPECT_EQ(test::check_plan(g, at, L, {w.end() - nj, w.end()}, std::vector<double>(nj), std::vector<double>(nj)),
                "");
    }
    EXPECT_EQ(first[0], first[1]) << "the first plan has nothing to start from";
    improved += last[1] < first[1] * (1 - 1e-9);
    GeneratorOptions big;  // one cold plan with the ten re-plans' whole budget, for the record
    big.max_waypoints = rows;
    big.max_evaluations = 40;
    Generator cold(L, big);
    auto out = cold.make_state();
    cold.set_target(w);
    (void)cold.update(cold.make_state(), out);
    to_cold.push_back(last[1] / cold.duration());
  }
  std::sort(to_cold.begin(), to_cold.end());
  RecordProperty("median_ratio_to_one_cold_plan_of_40", std::to_string(to_cold[to_cold.size() / 2]));
  RecordProperty("worst_ratio_to_one_cold_plan_of_40", std::to_string(to_cold.back()));
  EXPECT_GT(improved, 10);
  EXPECT_GT(tails, 0);
  RecordProperty("warm_improved_tasks", std::to_string(improved));
  RecordProperty("warm_started_tails", std::to_string(tails));
}

TEST(Online, UpdateDoesNotAllocate) {
  if (ARMTRAJ_SANITIZED) GTEST_SKIP() << "the sanitizer's runtime owns operator new";
  std::vector<JointLimits> L(6, limits(1.5, 3, 30));
  Generator g(L);
  auto s = g.make_state(), out = g.make_state();
  std::vector<double> w(4 * 6);
  std::mt19937_64 gen(1);
  std::uniform_real_distribution<double> u(-2, 2);
  long during = 0;
  for (int round = 0; round < 20; ++round) {
    for (auto& x : w) x = u(gen);
    g.set_target(w);
    allocations = 0;
    counting = true;
    for (int c = 0; c < 50; ++c) {
      if (c == 25) g.request_replan();  // the same target again: a warm start
      (void)g.update(s, out);
      std::swap(s, out);
    }
    counting = false;
    during += allocations;
  }
  EXPECT_EQ(during, 0);
  allocations = 0;  // the counter does see allocations: a trajectory() copy of the plan allocates
  counting = true;
  const auto copy = g.trajectory();
  counting = false;
  EXPECT_GT(allocations, 0);
  EXPECT_EQ(copy.joints(), 6u);
}

// The random episodes of online/episode_cases.hpp: 10^4 here (`make soak`: 10^6).
TEST(Online, TenThousandRandomEpisodes) {
  const std::uint64_t n = ARMTRAJ_SANITIZED ? 1000 : 10000;
  std::size_t failures = 0, replans = 0, braked = 0, stopped = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    const auto r = test::online_episode(i);
    replans += r.replans;
    braked += r.braked;
    stopped += r.stopped;
    if (!r.ok && failures++ < 5) ADD_FAILURE() << r.failure;
  }
  EXPECT_EQ(failures, 0u);
  EXPECT_GT(braked, n / 10);  // the episodes do exercise the brake and the stop
  EXPECT_GT(stopped, n / 10);
  RecordProperty("replans", static_cast<int>(replans));
}

// Episodes of the 10^6 soak that failed while the solver's swept members and its built profiles computed a velocity
// change by two formulas: next to a kink (a direct ramp of the acceleration) they took different branches, and a
// fastest profile built from a swept member arrived at a waypoint 2.7e-8 rad/s off its velocity (a jump between
// setpoints). One function computes both now.
TEST(Online, SoakEpisodesOfABranchMismatchPass) {
  for (const std::uint64_t seed : {53275u, 79907u, 109828u}) {
    const auto r = test::online_episode(seed);
    EXPECT_TRUE(r.ok) << r.failure;
  }
}

}  // namespace
}  // namespace armtraj::online
