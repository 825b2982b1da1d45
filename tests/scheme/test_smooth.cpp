// The smooth scheme: on the paper task and on random tasks of both study distributions every limit holds (exact
// peaks and dense samples), the trajectory is C2 through every waypoint at its time, no joint winds up, the cycle
// lies between the jerk-aware lower bound and the stop baseline; against closed forms where the optimum is known
// (two waypoints; one joint cruising through monotone waypoints); deterministic; moving start and end states.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "armtraj/error.hpp"
#include "armtraj/plan/bound.hpp"
#include "armtraj/plan/planner.hpp"
#include "armtraj/plan/smooth_study.hpp"
#include "armtraj/scheme/smooth.hpp"
#include "armtraj/scheme/spline353.hpp"
#include "armtraj/scheme/stop.hpp"
#include "armtraj/trajectory/jerk_profile.hpp"
#include "armtraj/trajectory/scurve.hpp"
#include "support.hpp"
#include "trajectory_checks.hpp"

using namespace armtraj;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

scheme::Solved solve(const plan::Task& t) {
  return scheme::Smooth(plan::scheme_input(t, {}, plan::effective_limits(t))).solve({t.settings, t.certify_tolerance});
}

double stop_cycle(const plan::Task& t) {
  return scheme::Stop(plan::scheme_input(t, {}, plan::effective_limits(t)))
      .solve({t.settings, t.certify_tolerance})
      .trajectory.duration();
}

/// Every check that holds for any task: limits (exact and sampled), C2 through the waypoints, no wind-up (unless
/// allowed), stop ≥ cycle ≥ jerk-aware bound.
void expect_sound(const plan::Task& t, const scheme::Solved& r, const std::vector<bool>& may_wind_up = {}) {
  const auto L = plan::effective_limits(t);
  ASSERT_TRUE(plan::peaks_within(trajectory::exact_peaks(r.trajectory), L, 0.0)) << t.name;
  test::expect_samples_within(r.trajectory, L);
  const bool jerk_limited = std::all_of(L.begin(), L.end(), [](const auto& l) { return std::isfinite(l.max_jerk); });
  if (t.start_state.empty() && t.end_state.empty() && jerk_limited)  // no jerk limit: the acceleration jumps
    test::expect_c2_and_waypoints(r.trajectory, t.waypoints, r.durations);
  if (!t.allow_wind_up) {
    for (std::size_t j = 0; j < t.joints(); ++j) {
      if (!may_wind_up.empty() && may_wind_up[j]) continue;
      ASSERT_LE(trajectory::wind_up(r.trajectory.joint(j), plan::joint_path(t, j), r.durations), 1e-9)
          << t.name << " joint " << j + 1;
    }
  }
  if (t.start_state.empty() && t.end_state.empty()) {
    ASSERT_LE(r.trajectory.duration(), stop_cycle(t) * (1 + 1e-9)) << t.name;  // both may be slowed by ~1e-12
    ASSERT_GE(r.trajectory.duration(), plan::jerk_aware_lower_bound(t).cycle * (1 - 1e-12)) << t.name;
  }
}
}  // namespace

TEST(Smooth, PaperTaskIsSoundAndFarAheadOfStopAnd353) {
  auto t = plan::paper_task();
  t.method = "smooth";
  const auto r = solve(t);
  expect_sound(t, r);
  const scheme::Spline353 s353(plan::scheme_input(t, {}, plan::effective_limits(t)));
  optim::CertifyOptions co;
  const auto cert = s353.certify(co);
  ASSERT_EQ(cert.status, optim::Certificate::Status::Certified);
  EXPECT_LT(r.trajectory.duration(), 0.55 * cert.lower) << "the 3-5-3 optimum is more than 1.8 × slower";
  EXPECT_LT(r.trajectory.duration(), 0.8 * stop_cycle(t)) << "passing waypoints at speed buys over 20 %";
}

TEST(Smooth, AllowingWindUpIsFasterAndStaysInRange) {
  auto t = plan::paper_task();
  t.method = "smooth";
  const double forbid = solve(t).trajectory.duration();
  t.allow_wind_up = true;
  const auto r = solve(t);
  expect_sound(t, r);
  EXPECT_LT(r.trajectory.duration(), forbid);
}

TEST(Smooth, TwoWaypointsTakeTheSlowestJointsRestToRestOptimum) {
  std::mt19937_64 g(3);
  for (int c = 0; c < test::cases(200); ++c) {
    auto t = plan::random_smooth_task(g(), plan::StudyDistribution::Wide);
    t.waypoints.resize(2);
    if (c % 4 == 0)  // the acceleration-limited problem
      for (auto& l : t.limits) l.max_jerk = kInf;
    t.smooth_jerk.reset();
    if (t.waypoints[0] == t.waypoints[1]) continue;
    const auto r = solve(t);
    expect_sound(t, r);
    double slowest = 0;
    for (std::size_t j = 0; j < t.joints(); ++j) {
      const auto& l = t.limits[j];
      slowest = std::max(slowest, trajectory::rest_to_rest_time(t.waypoints[1][j] - t.waypoints[0][j], l.max_velocity,
                                                                l.max_acceleration, l.max_jerk));
    }
    ASSERT_NEAR(r.trajectory.duration(), slowest, 1e-9 * slowest) << t.name;
  }
}

TEST(Smooth, OneJointCruisesThroughMonotoneWaypoints) {
  // Far apart, increasing waypoints: the optimum is the rest-to-rest motion over the whole distance, passing each
  // waypoint at full speed with zero acceleration (a member of the searched states: v = V, a = 0).
  for (const double J : {20.0, kInf}) {
    scheme::Input in;
    in.waypoints = {{0.0, 2.0, 3.5, 6.0}};
    trajectory::JointLimits l;
    l.lower = -10;
    l.upper = 10;
    l.max_velocity = 1;
    l.max_acceleration = 2;
    l.max_jerk = J;
    in.limits = {l};
    const auto r = scheme::Smooth(in).solve({});
    const double whole = trajectory::rest_to_rest_time(6.0, 1, 2, J);
    EXPECT_NEAR(r.trajectory.duration(), whole, 1e-9 * whole) << "J " << J;
  }
}

TEST(Smooth, RandomTasksOfBothDistributionsAreSound) {
  for (const auto d : {plan::StudyDistribution::Wide, plan::StudyDistribution::Paper})
    for (int c = 0; c < test::cases(30); ++c) {
      auto t = plan::random_smooth_task(500 + static_cast<std::uint64_t>(c), d);
      t.allow_wind_up = c % 3 == 2;
      expect_sound(t, solve(t));
    }
}

// With wind-up allowed the paper task's cycle is at or below the best known jerk-limited motion, a chain of Ruckig
// segments found by a 1.4-s search over the B and C states (3.230513 s, ../shared/notes/time-optimal.md; its states
// synchronize to that cycle in our families, test above) — with the default scattered starts and without any.
TEST(Smooth, WindUpReachesTheRuckigChainsCycleOnThePaperTask) {
  auto t = plan::paper_task();
  t.method = "smooth";
  t.allow_wind_up = true;
  for (const int starts : {4, 0}) {
    t.wind_up_starts = starts;
    const auto r = solve(t);
    expect_sound(t, r);
    EXPECT_LE(r.trajectory.duration(), 3.230513) << starts << " starts";
  }
}

// A wind-up that reaches a joint's range (random paper-arm task 30: joint 3 down to its lower limit) is planned a
// hair inside it: the exact position peaks of the cubic pieces stay within the range (before, rounding put one
// 5e-12 rad below it and the plan ended in an internal error).
TEST(Smooth, AWindUpThatReachesTheRangeStaysInside) {
  auto t = plan::random_smooth_task(30, plan::StudyDistribution::Paper);
  t.allow_wind_up = true;
  const auto r = solve(t);
  expect_sound(t, r);
  const auto peaks = trajectory::exact_peaks(r.trajectory);
  double closest = kInf;
  for (std::size_t j = 0; j < t.joints(); ++j)
    closest = std::min({closest, peaks[j].q_min - t.limits[j].lower, t.limits[j].upper - peaks[j].q_max});
  EXPECT_LT(closest, 1e-6) << "no joint reaches its range: the case no longer tests it";
}

namespace {
/// Bit for bit the same result: durations, evaluations and every cubic piece's coefficients.
bool same(const scheme::Solved& a, const scheme::Solved& b) {
  if (a.durations != b.durations || a.evaluations != b.evaluations) return false;
  for (std::size_t j = 0; j < a.trajectory.joints(); ++j) {
    const auto &sa = a.trajectory.joint(j).segments, &sb = b.trajectory.joint(j).segments;
    if (sa.size() != sb.size()) return false;
    for (std::size_t i = 0; i < sa.size(); ++i)
      if (sa[i].c != sb[i].c || sa[i].duration != sb[i].duration) return false;
  }
  return true;
}
}  // namespace

// Same input, same bytes: without wind-up the method draws nothing (the seed changes nothing); with wind-up allowed
// it scatters seeded starting states, so the same seed gives the same bytes and the seed is what decides.
TEST(Smooth, SameInputSameBytes) {
  auto t = plan::random_smooth_task(77, plan::StudyDistribution::Paper);
  const auto a = solve(t);
  t.settings.seed = 12345;
  EXPECT_TRUE(same(a, solve(t))) << "without wind-up no seed decides the result";
  t.allow_wind_up = true;
  int differs = 0;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    t.settings.seed = seed;
    const auto w = solve(t);
    EXPECT_TRUE(same(w, solve(t))) << "seed " << seed << ": the seeded wind-up search gives the same bytes";
    t.settings.seed = seed + 100;
    differs += !same(w, solve(t));
  }
  EXPECT_GT(differs, 0) << "the wind-up search never depends on its seed: the seeded path did not run";
}

// The search's segment cache reuses families (docs/method.md §12.4): with none, the default 512 slots and 5 slots
// (a family evicted at almost every step) every result is the same bytes — on random tasks of both distributions,
// with and without wind-up, with fly-by zones (the same states in three modes: exact, zone, free) and moving ends.
TEST(Smooth, TheSegmentCacheChangesNoResult) {
  std::mt19937_64 g(2026);
  std::uniform_real_distribution<double> u(0, 1);
  for (int c = 0; c < test::cases(16); ++c) {
    auto t = plan::random_smooth_task(900 + static_cast<std::uint64_t>(c),
                                      c % 2 ? plan::StudyDistribution::Paper : plan::StudyDistribution::Wide);
    t.allow_wind_up = c % 4 < 2;  // case 0 (the one case under the sanitizer) with wind-up and zones
    const auto L = plan::effective_limits(t);
    if (c % 8 == 5)  // moving ends: joints leave the start at a fifth of their velocity limit
      for (std::size_t j = 0; j < t.joints(); ++j) {
        const double s = t.waypoints[1][j] > t.waypoints[0][j] ? 1.0 : -1.0;
        t.start_state.push_back({0.2 * s * L[j].max_velocity, 0.0});
        t.end_state.push_back({0.0, 0.0});
      }
    scheme::Input in = plan::scheme_input(t, {}, L);
    if (c % 3 != 1) {
      in.zones.assign(in.points(), 0.0);
      for (std::size_t k = 1; k + 1 < in.points(); ++k) in.zones[k] = 0.02 + 0.1 * u(g);
    }
    std::vector<scheme::Solved> r;
    for (const std::size_t slots : {std::size_t{0}, scheme::SmoothOptions{}.segment_cache, std::size_t{5}}) {
      scheme::SmoothOptions o;
      o.segment_cache = slots;
      r.push_back(scheme::Smooth(in, o).solve({t.settings, t.certify_tolerance}));
    }
    EXPECT_TRUE(same(r[0], r[1])) << "case " << c << ": the default slots change the result";
    EXPECT_TRUE(same(r[0], r[2])) << "case " << c << ": 5 slots change the result";
  }
}

// With wind-up allowed the scattered starts run on SmoothOptions::threads threads, each thread with its own segment
// cache (docs/method.md §12.4): 1, 2, 3 and 5 threads give the same bytes on random tasks of both distributions, and
// in some of them a scattered start decides the result (shorter than without scattered starts), so the start a
// thread other than the calling one kept is the one polished (under the sanitizer: case 0, such a task).
TEST(Smooth, TheScatteredStartsGiveTheSameBytesOnAnyNumberOfThreads) {
  int decided = 0;
  for (int c = 0; c < test::cases(10); ++c) {
    auto t = plan::random_smooth_task(703 + static_cast<std::uint64_t>(c),
                                      c % 2 ? plan::StudyDistribution::Paper : plan::StudyDistribution::Wide);
    t.allow_wind_up = true;
    const auto L = plan::effective_limits(t);
    const scheme::Input in = plan::scheme_input(t, {}, L);
    std::vector<scheme::Solved> r;
    for (const int threads : {1, 2, 3, 5}) {
      scheme::SmoothOptions o;
      o.threads = threads;
      r.push_back(scheme::Smooth(in, o).solve({t.settings, t.certify_tolerance}));
    }
    for (std::size_t i = 1; i < r.size(); ++i) EXPECT_TRUE(same(r[0], r[i])) << "case " << c << ", run " << i;
    auto none = in;
    none.wind_up_starts = 0;
    const double alone = scheme::Smooth(none).solve({t.settings, t.certify_tolerance}).trajectory.duration();
    std::cout << "case " << c << " " << r[0].trajectory.duration() << " alone " << alone << "\n";
    decided += r[0].trajectory.duration() < alone;
  }
  EXPECT_GT(decided, 0) << "no scattered start decided a result: the threads' starts were not tested";
}

// The best known wind-up motion of the paper task, a chain of Ruckig segments through the B and C states found by a
// 1.4-s search (../shared/notes/time-optimal.md: 1.345397 + 0.933408 + 0.951707 = 3.230513 s, states to 6 digits):
// the smooth scheme's families at those states synchronize to the same three durations (before the one-sign holds
// the middle segment took 1.033405 s: joint 4's fastest profile is one-sign, 0.933313 s, and the durations just
// above it were refused), and each joint builds a profile of exactly those durations within its limits.
TEST(Smooth, TheRuckigChainsStatesSynchronizeToItsCycle) {
  auto t = plan::paper_task();
  t.method = "smooth";
  const auto L = plan::effective_limits(t);
  const std::array<std::array<double, 2>, 6> B = {{{1.499992, 0.008973},
                                                   {0.410936, -1.379632},
                                                   {-0.146442, 1.895209},
                                                   {-1.252006, 0.494279},
                                                   {0.109070, 0.857923},
                                                   {-0.359704, 1.998107}}};
  const std::array<std::array<double, 2>, 6> C = {{{1.494921, 0.098029},
                                                   {1.231298, 1.846063},
                                                   {-0.483573, 1.728238},
                                                   {0.556590, 1.924752},
                                                   {0.618046, 0.504819},
                                                   {1.228516, -1.338201}}};
  const double ruckig[3] = {1.345397, 0.933408, 0.951707};
  double cycle = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    std::vector<trajectory::JerkSegment> segs;
    for (std::size_t j = 0; j < 6; ++j) {
      const auto state = [&](std::size_t w) -> trajectory::KinState {
        const double q = t.waypoints[w][j];
        if (w == 1) return {q, B[j][0], B[j][1]};
        if (w == 2) return {q, C[j][0], C[j][1]};
        return {q, 0, 0};
      };
      segs.emplace_back(state(k), state(k + 1), L[j], false);
      ASSERT_EQ(segs.back().status(), trajectory::ProfileStatus::Ok) << "segment " << k << " joint " << j + 1;
    }
    const double T = trajectory::common_duration(
        segs.size(), [&](std::size_t j) -> const trajectory::JerkSegment& { return segs[j]; },
        [](std::size_t) { return 0.0; });
    EXPECT_NEAR(T, ruckig[k], 2e-6) << "segment " << k;  // the states are given to 6 digits
    for (std::size_t j = 0; j < 6; ++j) {
      trajectory::ProfileStatus st{};
      const auto p = segs[j].with_duration(T, &st);
      ASSERT_EQ(st, trajectory::ProfileStatus::Ok) << "segment " << k << " joint " << j + 1;
      std::vector<trajectory::Segment> pieces;
      p.append_segments(pieces);
      for (const auto& piece : pieces) EXPECT_TRUE(trajectory::within_limits(piece, L[j], 1e-9));
      EXPECT_NEAR(p.duration(), T, 1e-12 * T);
    }
    cycle += T;
  }
  EXPECT_NEAR(cycle, 3.230513, 3e-6);
  RecordProperty("cycle_ns", static_cast<int>(std::lround(cycle * 1e9)));
}

TEST(Smooth, MovingStartAndEndStatesAreKept) {
  auto t = plan::paper_task();
  t.method = "smooth";
  for (std::size_t j = 0; j < t.joints(); ++j) {
    const double s = t.waypoints[1][j] > t.waypoints[0][j] ? 1.0 : -1.0;
    t.start_state.push_back({(j % 2 ? -0.4 : 0.6) * s, 0.5});  // joint 2, 4, 6 start moving away from B
    t.end_state.push_back({0.0, j % 3 == 0 ? -0.3 : 0.0});
  }
  const auto r = solve(t);
  std::vector<bool> away(t.joints());  // a joint that starts moving away from B must first turn back
  for (std::size_t j = 0; j < t.joints(); ++j) away[j] = j % 2 == 1;
  expect_sound(t, r, away);
  const auto first = r.trajectory.at(0), last = r.trajectory.at(r.trajectory.duration());
  for (std::size_t j = 0; j < t.joints(); ++j) {
    EXPECT_NEAR(first.q[j], t.waypoints[0][j], 1e-12);
    EXPECT_NEAR(first.qd[j], t.start_state[j][0], 1e-12);
    EXPECT_NEAR(first.qdd[j], t.start_state[j][1], 1e-12);
    const auto& segs = r.trajectory.joint(j).segments;
    EXPECT_NEAR(segs.back().position(segs.back().duration), t.waypoints.back()[j], 1e-8);
    EXPECT_NEAR(segs.back().velocity(segs.back().duration), t.end_state[j][0], 1e-8);
    EXPECT_NEAR(segs.back().acceleration(segs.back().duration), t.end_state[j][1], 1e-8);
  }
  t.method = "spline353";
  EXPECT_THROW(t.validate(), InputError) << "only smooth plans from a moving start";
}
