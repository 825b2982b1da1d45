// The third-order state-to-state solver: 10^5 random cases (tests/trajectory/jerk_profile_cases.hpp), rest-to-rest
// against the closed form of trajectory/scurve.hpp (an independent derivation), and the duration intervals against
// members built by hand (a cruise at the velocity limit, the second-order trapezoid and triangle).
#include <cmath>
#include <iostream>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "armtraj/trajectory/scurve.hpp"
#include "support.hpp"
#include "trajectory/jerk_optimality_cases.hpp"
#include "trajectory/jerk_profile_cases.hpp"

using namespace armtraj;

namespace {
/// Case i of a rest-to-rest draw: V [rad/s], A [rad/s²], J [rad/s³] (∞ in every tenth case), D [rad] of either
/// sign over four decades.
struct RestCase {
  double V, A, J, D;
};
RestCase rest_case(std::mt19937_64& g, int i) {
  std::uniform_real_distribution<double> u(0, 1);
  RestCase c{};
  c.V = 0.1 + 4.9 * u(g);
  c.A = 0.1 + 9.9 * u(g);
  c.J = i % 10 == 0 ? std::numeric_limits<double>::infinity() : 0.5 + 99.5 * u(g);
  c.D = (u(g) < 0.5 ? -1 : 1) * std::pow(10.0, 4 * u(g) - 3);
  return c;
}

/// Family A's member of peak velocity vp [rad/s] from (v0, a0) to (v1, a1), built from its phases
/// (append_velocity_change, no part of the solver's sweep): its no-cruise distance [rad] and time [s].
std::array<double, 2> built_no_cruise(double v0, double a0, double vp, double v1, double a1, double A, double J) {
  trajectory::Profile p;
  p.start = {0, v0, a0};
  trajectory::append_velocity_change(p, 1, v0, a0, vp, 0, A, J);
  trajectory::append_velocity_change(p, 1, vp, 0, v1, a1, A, J);
  return {p.end().p, p.duration()};
}

/// The kinks of d(vp) [rad/s]: v0 + a0·|a0|/(2J) and v1 − a1·|a1|/(2J) (J = ∞: v0, v1).
std::array<double, 2> kinks(double v0, double a0, double v1, double a1, double J) {
  if (!std::isfinite(J)) return {v0, v1};
  return {v0 + a0 * std::abs(a0) / (2 * J), v1 - a1 * std::abs(a1) / (2 * J)};
}
}  // namespace

TEST(JerkProfile, RandomCasesReachTheirTargetWithinTheLimits) {
  const int n = test::cases(100000);
  int no_motion = 0, failures = 0;
  std::string first;
  for (int i = 0; i < n; ++i) {
    const auto r = test::jerk_profile_case(static_cast<std::uint64_t>(i));
    no_motion += r.no_motion;
    if (!r.ok && failures++ == 0) first = r.failure;
  }
  EXPECT_EQ(failures, 0) << first;
  EXPECT_LT(no_motion, n / 2) << "random state pairs are mostly joined (the rest: doomed or only by reversing)";
}

TEST(JerkProfile, RestToRestIsTheClosedFormOptimum) {
  std::mt19937_64 g(7);
  for (int i = 0; i < test::cases(20000); ++i) {
    const auto [V, A, J, D] = rest_case(g, i);
    const trajectory::JerkSegment s({0.3, 0, 0}, {0.3 + D, 0, 0}, test::limits(V, A, J));
    ASSERT_EQ(s.status(), trajectory::ProfileStatus::Ok);
    const double closed = trajectory::rest_to_rest_time(D, V, A, J);
    ASSERT_NEAR(s.min_duration(), closed, 1e-9 * closed) << "V " << V << " A " << A << " J " << J << " D " << D;
    ASSERT_TRUE(s.admits(closed * 3)) << "rest-to-rest takes every longer duration";
  }
}

TEST(JerkProfile, MovingAgainstTheDirectionIsNoMotionInMonotoneMode) {
  // moving away from the target at full speed cannot reach it without reversing
  const trajectory::JerkSegment s({0, -1, 0}, {1, 0, 0}, test::limits(1, 1, 10));
  EXPECT_EQ(s.status(), trajectory::ProfileStatus::NoMotion);
  const trajectory::JerkSegment free({0, -1, 0}, {1, 0, 0}, test::limits(1, 1, 10), false);
  ASSERT_EQ(free.status(), trajectory::ProfileStatus::Ok);
  const auto p = free.fastest();
  const auto e = p.end();
  EXPECT_NEAR(e.p, 1, 1e-9);
  EXPECT_NEAR(e.v, 0, 1e-9);
  EXPECT_NEAR(e.a, 0, 1e-9);
}

TEST(JerkProfile, TooFastForALongSegmentIsBlocked) {
  // arriving at speed over a short distance: stopping needs more than D, so long durations are blocked
  const trajectory::JerkSegment s({0, 1, 0}, {0.1, 1, 0}, test::limits(1, 1, 10));
  ASSERT_EQ(s.status(), trajectory::ProfileStatus::Ok);
  EXPECT_NEAR(s.min_duration(), 0.1, 1e-9) << "cruise at V";
  EXPECT_FALSE(s.admits(10.0));
  trajectory::ProfileStatus st{};
  (void)s.with_duration(10.0, &st);
  EXPECT_EQ(st, trajectory::ProfileStatus::DurationBlocked);
  EXPECT_TRUE(std::isinf(s.next_admitted(10.0)));
}

TEST(JerkProfile, BadInputHasAStatus) {
  EXPECT_EQ(trajectory::JerkSegment({0, 2, 0}, {1, 0, 0}, test::limits(1, 1, 10)).status(),
            trajectory::ProfileStatus::InvalidState);
  EXPECT_EQ(trajectory::JerkSegment({0, 0, 0}, {1, 0, 0}, test::limits(0, 1, 10)).status(),
            trajectory::ProfileStatus::InvalidLimits);
  EXPECT_EQ(trajectory::JerkSegment({0, 0, 0}, {std::nan(""), 0, 0}, test::limits(1, 1, 10)).status(),
            trajectory::ProfileStatus::InvalidState);
}

// Members built by hand. A start and an end cruising at the velocity limit D apart: nothing is faster than cruising,
// so the family starts at D / V exactly, and its fastest member is that cruise. With J = ∞ between rests the family
// starts at the trapezoid's D/V + V/A (or the triangle's 2√(D/A)) and admits every longer duration.
TEST(JerkProfile, DurationIntervalsStartAtMembersBuiltByHand) {
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (int c = 0; c < test::cases(500); ++c) {
    const double V = 0.2 + 3 * u(g), A = 0.5 + 8 * u(g), J = 2 + 80 * u(g), D = 0.05 + 3 * u(g);
    const trajectory::JerkSegment cruise({0, V, 0}, {D, V, 0}, test::limits(V, A, J), true);
    ASSERT_EQ(cruise.status(), trajectory::ProfileStatus::Ok) << c;
    EXPECT_NEAR(cruise.min_duration(), D / V, 1e-9 * (1 + D / V)) << c;
    ASSERT_GE(cruise.intervals(), 1u);
    EXPECT_NEAR(cruise.interval(0)[0], D / V, 1e-9 * (1 + D / V)) << c;
    std::vector<trajectory::Segment> segs;
    cruise.fastest().append_segments(segs);
    for (const auto& s : segs)
      for (double x : {0.0, 0.5 * s.duration, s.duration}) EXPECT_NEAR(s.velocity(x), V, 1e-9) << c;

    const double inf = std::numeric_limits<double>::infinity();
    const trajectory::JerkSegment second({0, 0, 0}, {D, 0, 0}, test::limits(V, A, inf), false);
    ASSERT_EQ(second.status(), trajectory::ProfileStatus::Ok) << c;
    const double by_hand = D >= V * V / A ? D / V + V / A : 2 * std::sqrt(D / A);
    EXPECT_NEAR(second.min_duration(), by_hand, 1e-9 * by_hand) << c;
    for (double k : {1.0 + 1e-6, 1.5, 7.0}) EXPECT_TRUE(second.admits(by_hand * k)) << c << " × " << k;
    EXPECT_FALSE(second.admits(by_hand * (1 - 1e-6))) << c;
  }
}

// Optimality against the brute force of trajectory/jerk_optimality_cases.hpp: 10^4 random monotone and free pairs
// (`make soak`: 10^5 more).
TEST(JerkSegmentOptimality, NoFasterMemberOnADenseGrid) {
  const std::uint64_t n = ARMTRAJ_SANITIZED ? 500 : 10000;
  std::size_t failures = 0, exact = 0, none = 0, refusals = 0, cut = 0, bang_bang = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    const auto r = test::jerk_optimality_case(i);
    exact += r.exact;
    refusals += static_cast<std::size_t>(r.refusals);
    cut += r.cut_short != 0;
    none += r.no_motion;
    bang_bang += static_cast<std::size_t>(r.bang_bang_faster);
    if (!r.ok && failures++ < 5) ADD_FAILURE() << r.failure;
  }
  EXPECT_EQ(failures, 0u);
  EXPECT_GT(exact, n / 10);  // the exact comparison is exercised
  EXPECT_LT(none, n / 2);
  EXPECT_GT(refusals, n / 100);  // refused durations are checked
  RecordProperty("refusals", static_cast<int>(refusals));
  // the second brute force matters: in some cases it finds a profile faster than every member of family A
  EXPECT_GT(bang_bang, n / 100);
  RecordProperty("bang_bang_faster", static_cast<int>(bang_bang));
  // evaluations cut short (slots full, refinement depth) are flagged; none since a root at the end of its cell ends
  // the refinement (15 of the first 20,000 cases before)
  EXPECT_EQ(cut, 0u);
  RecordProperty("cut_short", static_cast<int>(cut));
}

// Joint 4 of the paper task on B → C at the Ruckig search's waypoint states (../shared/notes/time-optimal.md): its
// fastest profile is one-sign (family B′, ramping into a hold at −A after a first extreme of the same sign), and
// the Ruckig chain synchronized the segment at 0.933408 s, a hair above it. Family A's members start at 1.032709 s,
// so before B′ the segment took 1.033405 s; the isolated B′ member alone does not take 0.933408 s either — the
// hold extension does, and builds it within every limit.
TEST(JerkSegment, RuckigsDurationJustAboveAOneSignMinimumIsTaken) {
  const auto lim = test::limits(1.5, 2, 20, -3.14, 3.14);
  const trajectory::KinState from{0, -1.252006, 0.494279}, to{-0.35, 0.556590, 1.924752};
  const trajectory::JerkSegment seg(from, to, lim, false);
  ASSERT_EQ(seg.status(), trajectory::ProfileStatus::Ok);
  EXPECT_LT(seg.min_duration(), 0.9334);
  EXPECT_TRUE(test::keeps_one_sign(seg.fastest()));
  EXPECT_EQ(test::check_profile(seg.fastest(), to, lim, false, seg.min_duration()), "");
  ASSERT_TRUE(seg.admits(0.933408));
  trajectory::ProfileStatus st{};
  const auto p = seg.with_duration(0.933408, &st);
  ASSERT_EQ(st, trajectory::ProfileStatus::Ok);
  EXPECT_EQ(test::check_profile(p, to, lim, false, 0.933408), "");
  EXPECT_FALSE(seg.admits(1.0));  // the gap up to family A stays refused
}

// Durations just above a one-sign fastest profile (T_min·(1 + 10^-x), x ∈ [3, 9]) on random pairs whose fastest
// profile keeps its acceleration's sign: most are taken (the hold extension), and every one taken is built within
// the limits, reaching the target and lasting exactly that long (checked on the cubic pieces).
TEST(JerkSegment, DurationsJustAboveAOneSignMinimumAreBuilt) {
  const int n = test::cases(100000);
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> u(0, 1);
  int one_sign = 0, taken = 0, failures = 0;
  std::string first;
  for (int i = 0; i < n; ++i) {
    const double V = 0.1 + 4.9 * u(g), A = 0.1 + 9.9 * u(g), J = 0.5 + 99.5 * u(g), D = 6 * u(g) - 3;
    const bool monotone = u(g) < 0.5;
    const auto state = [&](double p) { return test::random_state(g, p, V, A, J, monotone, D < 0 ? -1 : 1); };
    const auto from = state(0), to = state(D);
    const auto lim = test::limits(V, A, J);
    const trajectory::JerkSegment seg(from, to, lim, monotone);
    if (seg.status() != trajectory::ProfileStatus::Ok || !test::keeps_one_sign(seg.fastest())) continue;
    ++one_sign;
    const double T = seg.min_duration() * (1 + std::pow(10.0, -3 - 6 * u(g)));
    if (!seg.admits(T)) continue;
    ++taken;
    trajectory::ProfileStatus st{};
    const auto p = seg.with_duration(T, &st);
    const std::string why = st == trajectory::ProfileStatus::Ok ? test::check_profile(p, to, lim, monotone, T)
                                                                : std::string("admitted but refused");
    if (!why.empty() && failures++ == 0)
      first = fmt::format("pair {}: V {} A {} J {} from ({}, {}, {}) to ({}, {}, {}), T {}: {}", i, V, A, J, from.p,
                          from.v, from.a, to.p, to.v, to.a, T, why);
  }
  EXPECT_EQ(failures, 0) << first;
  EXPECT_GT(one_sign, n / 400);  // about 0.6 % of the pairs
  EXPECT_GT(taken, one_sign / 2) << "one-sign minima start intervals of durations";
  RecordProperty("one_sign", one_sign);
  RecordProperty("taken", taken);
}

// A pure cruise (v0 = v1 = vp, a = 0: what a generator's first guess produces) with a duration an ulp below its
// own: admitted, and built (it once failed inside the bisection next to the member).
TEST(JerkSegment, BuildsADurationAnUlpFromAPureCruise) {
  trajectory::JointLimits L;
  L.max_velocity = 1.4639368336904732;
  L.max_acceleration = 2.3911759935739707;
  L.max_jerk = 29.135599386098626;
  const trajectory::KinState a{0.11710458405191604, -0.154887433429925, 0};
  const trajectory::KinState b{-0.16961033076995036, -0.154887433429925, 0};
  const trajectory::JerkSegment s(a, b, L);
  const double cruise = (a.p - b.p) / 0.154887433429925;
  for (const double T : {std::nextafter(std::nextafter(cruise, 0.0), 0.0), cruise, std::nextafter(cruise, 3.0)}) {
    ASSERT_TRUE(s.admits(T));
    auto st = trajectory::ProfileStatus::Ok;
    const auto p = s.with_duration(T, &st);
    ASSERT_EQ(st, trajectory::ProfileStatus::Ok) << T;
    EXPECT_EQ(test::check_profile(p, b, L, true, T), "");
  }
}

// A profile of a requested duration ends on the target position to rounding: the root of the cruise's distance
// error is solved to 1e-14·max(1, |D|) (JerkSegment::with_duration), so the cubic pieces chained independently end
// within 1e-12 of it (the solver's own acceptance is the looser 1e-9). Durations across every admitted interval,
// seeded random states in both modes.
TEST(JerkSegment, ProfilesOfAGivenDurationEndOnTheTarget) {
  std::mt19937_64 g(41);
  std::uniform_real_distribution<double> u(0, 1);
  int built = 0;
  double worst = 0;
  for (int i = 0; i < test::cases(20000); ++i) {
    const double V = 0.1 + 4.9 * u(g), A = 0.1 + 9.9 * u(g), J = 0.5 + 99.5 * u(g), D = 6 * u(g) - 3;
    const bool monotone = u(g) < 0.5;
    const double s = D < 0 ? -1 : 1;
    const auto from = test::random_state(g, 0, V, A, J, monotone, s),
               to = test::random_state(g, D, V, A, J, monotone, s);
    const auto L = test::limits(V, A, J);
    const trajectory::JerkSegment seg(from, to, L, monotone);
    if (seg.status() != trajectory::ProfileStatus::Ok) continue;
    const auto iv = seg.interval(static_cast<std::size_t>(u(g) * static_cast<double>(seg.intervals())));
    const double T = std::isfinite(iv[1]) ? iv[0] + (iv[1] - iv[0]) * u(g) : iv[0] * (1 + 3 * u(g));
    auto st = trajectory::ProfileStatus::Ok;
    const auto p = seg.with_duration(T, &st);
    if (st != trajectory::ProfileStatus::Ok) continue;  // an interval's rounded end (the optimality test's business)
    std::vector<trajectory::Segment> pieces;
    p.append_segments(pieces);
    double q = from.p;
    for (const auto& piece : pieces) q = piece.position(piece.duration) + (q - piece.position(0));
    worst = std::max(worst, std::abs(q - to.p) / std::max(1.0, std::abs(D)));
    ++built;
  }
  EXPECT_GT(built, test::cases(20000) / 3);
  EXPECT_LE(worst, 1e-12);
  RecordProperty("worst_end_error", std::to_string(worst));
}

// Rest to rest is solved in closed form (JerkSegment::rest_to_rest): against the general evaluation of the family
// (reached by a start velocity of 1e-300 rad/s, which changes no duration: every peak above it lies on the rising
// stretch, so the general path's root, intervals and fixed-duration solve over one wide cell), the same minimal
// duration within 1e-9 relative and the same answers for durations from the minimum up to 10^6 times it, each built
// profile checked from its cubic pieces (target, limits, duration).
TEST(JerkSegment, RestToRestClosedFormAgreesWithTheGrid) {
  std::mt19937_64 g(43);
  for (int i = 0; i < test::cases(5000); ++i) {
    const auto [V, A, J, D] = rest_case(g, i);
    const bool monotone = i % 3 != 0;
    const auto L = test::limits(V, A, J, -20, 20);  // a range the motions stay in (|D| ≤ 10)
    const trajectory::KinState from{0.3, 0, 0}, to{0.3 + D, 0, 0};
    const trajectory::JerkSegment closed(from, to, L, monotone);
    const trajectory::JerkSegment grid({0.3, D < 0 ? -1e-300 : 1e-300, 0}, to, L, monotone);
    ASSERT_EQ(closed.status(), trajectory::ProfileStatus::Ok);
    ASSERT_EQ(grid.status(), trajectory::ProfileStatus::Ok);
    const double T = closed.min_duration();
    ASSERT_NEAR(T, grid.min_duration(), 1e-9 * T) << "V " << V << " A " << A << " J " << J << " D " << D;
    EXPECT_EQ(test::check_profile(closed.fastest(), to, L, true, T), "");
    for (const double k : {1 + 1e-6, 1.01, 1.5, 4.0, 100.0, 1e6}) {
      ASSERT_EQ(closed.admits(T * k), grid.admits(T * k)) << k;
      auto st = trajectory::ProfileStatus::Ok;
      const auto p = closed.with_duration(T * k, &st);
      ASSERT_EQ(st, trajectory::ProfileStatus::Ok) << "V " << V << " A " << A << " J " << J << " D " << D << " ×" << k;
      EXPECT_EQ(test::check_profile(p, to, L, true, T * k), "") << k;
    }
  }
}

// The lemma behind the rising stretch of the grid (docs/method.md §19.4): for peak velocities vp above both kinks
// (and 0) both velocity changes run towards vp, so between two such peaks vp < vp′ the no-cruise distance and time
// grow, d(vp′) − d(vp) ≥ vp·(t(vp′) − t(vp)): d rises (one root of d = D), T = t + (D − d)/vp falls.
// Checked on members built from their phases (append_velocity_change, no part of the grid's sweep), 64 peaks
// each over seeded random boundary states with and without a jerk limit.
TEST(JerkSegment, AboveBothKinksTheNoCruiseDistanceRises) {
  std::mt19937_64 g(47);
  std::uniform_real_distribution<double> u(0, 1);
  int checked = 0;
  for (int i = 0; i < test::cases(5000); ++i) {
    const double V = 0.1 + 4.9 * u(g), A = 0.1 + 9.9 * u(g);
    const double J = i % 10 == 0 ? std::numeric_limits<double>::infinity() : 0.5 + 99.5 * u(g);
    const double v0 = V * u(g), a0 = A * (2 * u(g) - 1), v1 = V * u(g), a1 = A * (2 * u(g) - 1);
    const auto [k0, k1] = kinks(v0, a0, v1, a1, J);
    const double from = std::max({0.0, k0, k1});
    if (!(from < V)) continue;
    const auto member = [&](double vp) { return built_no_cruise(v0, a0, vp, v1, a1, A, J); };
    auto prev = member(from);
    for (int k = 1; k <= 64; ++k) {
      const double vp_prev = from + (V - from) * (k - 1) / 64, vp = from + (V - from) * k / 64;
      const auto m = member(vp);
      const double tol = 1e-12 * std::max(1.0, std::abs(m[0]));
      ASSERT_GE(m[1], prev[1] - 1e-12 * m[1]) << "time falls at vp " << vp << " (V " << V << ", J " << J << ")";
      ASSERT_GE(m[0] - prev[0], vp_prev * (m[1] - prev[1]) - tol)
          << "distance rises slower than vp·t at vp " << vp << " (v0 " << v0 << " a0 " << a0 << " v1 " << v1 << " a1 "
          << a1 << " A " << A << " J " << J << ")";
      prev = m;
    }
    ++checked;
  }
  EXPECT_GT(checked, test::cases(5000) / 4);
}

// The no-cruise time and distance's derivatives in the peak velocity (no_cruise_slope, docs/method.md §19.4), on
// which the refinement's bounds rest: against central differences of members built from their phases, at seeded
// random peaks of either sign away from the kinks (the derivatives jump there) and from the branch switch to a hold
// at A (a kink of d″ only), with and without a jerk limit.
TEST(JerkSegment, NoCruiseSlopeAgreesWithFiniteDifferences) {
  std::mt19937_64 g(53);
  std::uniform_real_distribution<double> u(0, 1);
  int checked = 0;
  for (int i = 0; i < test::cases(20000); ++i) {
    const double V = 0.1 + 4.9 * u(g), A = 0.1 + 9.9 * u(g);
    const double J = i % 10 == 0 ? std::numeric_limits<double>::infinity() : 0.5 + 99.5 * u(g);
    const double v0 = V * (2 * u(g) - 1), a0 = A * (2 * u(g) - 1), v1 = V * (2 * u(g) - 1), a1 = A * (2 * u(g) - 1);
    const double vp = V * (2 * u(g) - 1), h = 1e-6 * V;
    const auto [k0, k1] = kinks(v0, a0, v1, a1, J);
    if (std::abs(vp - k0) < 1e3 * h || std::abs(vp - k1) < 1e3 * h) continue;
    const auto member = [&](double x) { return built_no_cruise(v0, a0, x, v1, a1, A, J); };
    const auto lo = member(vp - h), hi = member(vp + h), mid = member(vp);
    const double dd = (hi[0] - lo[0]) / (2 * h), dt = (hi[1] - lo[1]) / (2 * h);
    // a switch to a hold inside [vp − h, vp + h] bends the difference quotient by up to the curvature's jump × h
    const double bend = std::abs(hi[0] - 2 * mid[0] + lo[0]) / (h * h) * h + std::abs(hi[1] - 2 * mid[1] + lo[1]) / h;
    const auto s = trajectory::no_cruise_slope(v0, a0, vp, v1, a1, A, J);
    const double scale = 1 + std::abs(dd) + std::abs(dt);
    if (bend > 1e-3 * scale) continue;
    ASSERT_NEAR(s.dt, dt, 1e-5 * scale) << "v0 " << v0 << " a0 " << a0 << " vp " << vp << " v1 " << v1 << " a1 " << a1;
    ASSERT_NEAR(s.dd, dd, 1e-5 * scale) << "v0 " << v0 << " a0 " << a0 << " vp " << vp << " v1 " << v1 << " a1 " << a1;
    ++checked;
  }
  EXPECT_GT(checked, test::cases(20000) / 2);
}

namespace {
/// The farthest [rad] the profile's positions, sampled densely from its cubic pieces, get below min(p0, p1) or above
/// max(p0, p1).
double excursion(const trajectory::Profile& p, double p0, double p1) {
  std::vector<trajectory::Segment> pieces;
  p.append_segments(pieces);
  double q = p0, lo = std::min(p0, p1), hi = std::max(p0, p1), far = 0;
  for (const auto& piece : pieces) {
    for (int k = 0; k <= 64; ++k) {
      const double x = q + piece.position(piece.duration * k / 64) - piece.position(0);
      far = std::max({far, lo - x, x - hi});
    }
    q += piece.position(piece.duration) - piece.position(0);
  }
  return far;
}
}  // namespace

// member_reach: every member of a free family, built and sampled densely, gets at most V·(V/(2A) + 4A/J) beyond the
// interval between its ends (the fastest and random durations of every interval, up to 10 times the minimum; a
// quarter of the cases at the far corners: full speed at both ends, the start moving away); and a family whose range
// leaves exactly that room is the range-free family (same minimal duration and intervals), its members inside it.
TEST(JerkSegment, MembersStayWithinTheirReachOfTheEnds) {
  std::mt19937_64 g(53);
  std::uniform_real_distribution<double> u(0, 1);
  int built = 0;
  double worst = 0;  // the largest excursion as a fraction of the reach
  for (int i = 0; i < test::cases(4000); ++i) {
    const double V = 0.1 + 4.9 * u(g), A = 0.1 + 9.9 * u(g), D = 6 * u(g) - 3;
    const double J = i % 10 == 0 ? std::numeric_limits<double>::infinity() : 0.5 + 99.5 * u(g);
    auto from = test::random_state(g, 0, V, A, J, false, 1), to = test::random_state(g, D, V, A, J, false, 1);
    if (i % 4 == 1) {  // the far corners: both ends at full speed, the start moving away (it must stop and return)
      const double s = D < 0 ? 1.0 : -1.0;
      from.v = s * V;
      to.v = u(g) < 0.5 ? -s * V : s * V;
      if (std::isfinite(J)) from.a = -s * A * u(g), to.a = A * (2 * u(g) - 1);
    }
    const double reach = trajectory::member_reach(test::limits(V, A, J));
    const trajectory::JerkSegment unranged(from, to, test::limits(V, A, J), false);
    const trajectory::JerkSegment room(
        from, to, test::limits(V, A, J, std::min(0.0, D) - reach, std::max(0.0, D) + reach), false);
    ASSERT_EQ(unranged.status(), room.status()) << i;
    if (unranged.status() != trajectory::ProfileStatus::Ok) continue;
    ASSERT_EQ(unranged.min_duration(), room.min_duration()) << i;
    ASSERT_EQ(unranged.intervals(), room.intervals()) << i;
    for (std::size_t k = 0; k < unranged.intervals(); ++k) ASSERT_EQ(unranged.interval(k), room.interval(k)) << i;
    for (int trial = 0; trial < 6; ++trial) {
      const auto iv = unranged.interval(static_cast<std::size_t>(u(g) * static_cast<double>(unranged.intervals())));
      const double hi = std::min(iv[1], 10 * unranged.min_duration());
      const double T = trial == 0 ? unranged.min_duration() : iv[0] + (std::max(iv[0], hi) - iv[0]) * u(g);
      auto st = trajectory::ProfileStatus::Ok;
      const auto p = room.with_duration(T, &st);
      if (st != trajectory::ProfileStatus::Ok) continue;
      const double far = excursion(p, from.p, to.p);
      EXPECT_LE(far, reach) << "case " << i << " T " << T;
      worst = std::max(worst, far / reach);
      ++built;
    }
  }
  EXPECT_GT(built, test::cases(4000));
  RecordProperty("worst_excursion_over_reach", std::to_string(worst));
  std::cout << "members built " << built << ", largest excursion " << worst << " of the reach\n";
}

// JerkSegment::fastest_at carries the fastest member to nearby end states (the smooth scheme's descent takes its
// slopes from it, docs/method.md §12.4). Against the family built anew at the nearby states (an independent full
// evaluation): never below its minimal duration (a member is never faster than the family's fastest, to rounding),
// and equal to it within 1e-9 relative in nearly every case (where the fastest member stays the fastest: the root
// re-solved, not the parameter kept — keeping it misses the first-order change of a root member). At the family's
// own states it is its minimal duration. Seeded random states, both modes, half the free ones with a position range.
TEST(JerkSegment, TheFastestMemberCarriedToNearbyStatesIsTheirMinimalDuration) {
  std::mt19937_64 g(59);
  std::uniform_real_distribution<double> u(0, 1);
  int carried = 0, equal = 0, nan = 0;
  double worst_below = 0;
  for (int i = 0; i < test::cases(6000); ++i) {
    const double V = 0.1 + 4.9 * u(g), A = 0.1 + 9.9 * u(g), D = 6 * u(g) - 3;
    const double J = i % 10 == 0 ? std::numeric_limits<double>::infinity() : 0.5 + 99.5 * u(g);
    const bool monotone = u(g) < 0.5;
    const double s = D < 0 ? -1 : 1;
    const auto from = test::random_state(g, 0, V, A, J, monotone, s),
               to = test::random_state(g, D, V, A, J, monotone, s);
    auto lim = test::limits(V, A, J);
    if (!monotone && u(g) < 0.5) lim = test::limits(V, A, J, std::min(0.0, D) - u(g), std::max(0.0, D) + u(g));
    const trajectory::JerkSegment seg(from, to, lim, monotone);
    if (seg.status() != trajectory::ProfileStatus::Ok) continue;
    const double self = seg.fastest_at(from, to);
    if (!std::isnan(self)) {
      ASSERT_NEAR(self, seg.min_duration(), 1e-12 * seg.min_duration()) << i;
    }
    // one coordinate of one end moved by 1e-6 of its limit, inwards
    auto f = from, t = to;
    auto& moved = u(g) < 0.5 ? f : t;
    if (std::isfinite(J) && u(g) < 0.5)
      moved.a += moved.a > 0 ? -1e-6 * A : 1e-6 * A;
    else
      moved.v += moved.v > 0 ? -1e-6 * V : 1e-6 * V;
    const trajectory::JerkSegment exact(f, t, lim, monotone);
    const double c = seg.fastest_at(f, t);
    if (exact.status() != trajectory::ProfileStatus::Ok) continue;
    if (std::isnan(c)) {
      ++nan;
      continue;
    }
    ++carried;
    const double T = exact.min_duration();
    worst_below = std::max(worst_below, (T - c) / T);
    equal += std::abs(c - T) <= 1e-9 * T;
  }
  EXPECT_LE(worst_below, 1e-10);
  EXPECT_GT(carried, test::cases(6000) / 2);
  EXPECT_GE(equal, carried * 99 / 100);
  EXPECT_LE(nan, carried / 100);
  RecordProperty("carried", carried);
  RecordProperty("equal", equal);
  RecordProperty("nan", nan);
  RecordProperty("worst_below", std::to_string(worst_below));
  std::cout << "carried " << carried << " equal " << equal << " nan " << nan << " worst below " << worst_below << "\n";
}

namespace {
/// Family B's (B′'s when `ramp_first`) members that reach the target, found by a dense scan independent of the
/// solver's closed forms (docs/method.md §12.1): am on 20,001 points of [−A, A], each member built here with the
/// optimality test's integrator (eq. 12.1 and one ramp), bisection (80 halvings) wherever d − D changes sign between
/// neighbours; a root counts when its velocity keeps within ±V (and the motion's sign in monotone mode) and it ends
/// within 1e-9·max(1, D) of D. Returns the members' turning accelerations and durations [s].
std::vector<std::array<double, 2>> one_sign_scan(const trajectory::KinState& from, const trajectory::KinState& to,
                                                 double V, double A, double J, bool monotone, bool ramp_first) {
  const double sg = to.p < from.p ? -1.0 : 1.0, D = sg * (to.p - from.p);
  const double v0 = sg * from.v, a0 = sg * from.a, v1 = sg * to.v, a1 = sg * to.a;
  const auto at = [&](double am) {
    test::detail::Integrator m;
    m.v = m.lo = m.hi = v0;
    m.a = a0;
    if (ramp_first) {
      m.phase(std::abs(am - a0) / J, am >= a0 ? J : -J);
      m.a = am;
      m.change(v1, a1, A, J);
    } else {
      m.change(v1 - (am + a1) * std::abs(a1 - am) / (2 * J), am, A, J);
      m.a = am;
      m.phase(std::abs(a1 - am) / J, a1 >= am ? J : -J);
    }
    return m;
  };
  std::vector<std::array<double, 2>> found;
  constexpr int kGrid = 20000;
  double xp = -A, fp = at(-A).d - D;
  for (int i = 1; i <= kGrid; ++i) {
    const double x = -A + 2 * A * i / kGrid, f = at(x).d - D;
    if ((fp < 0) != (f < 0)) {
      double lo = xp, hi = x, flo = fp;
      for (int k = 0; k < 80; ++k) {
        const double mid = 0.5 * (lo + hi), fm = at(mid).d - D;
        ((fm < 0) == (flo < 0) ? lo : hi) = mid;
        if ((fm < 0) == (flo < 0)) flo = fm;
      }
      const auto m = at(lo);
      const double tol = 1e-12 * V;
      if (std::abs(m.d - D) <= 1e-9 * std::max(1.0, D) && m.hi <= V + tol && m.lo >= -V - tol &&
          (!monotone || m.lo >= -tol))
        found.push_back({lo, m.t});
    }
    xp = x;
    fp = f;
  }
  return found;
}

/// One state pair of the regression tests below: limits V [rad/s], A [rad/s²], J [rad/s³], mode, end states.
struct StatePair {
  double V, A, J;
  bool monotone;
  trajectory::KinState from, to;
};
}  // namespace

// Families B and B′ are complete: on random jerk-limited pairs every one-sign member a dense scan of the turning
// acceleration finds (one_sign_scan, 20,001 points and bisection) is a duration the solver takes (within 1e-9
// relative), and the solver's minimal duration is at most the fastest of them. Cases where two of the scan's roots
// lie within one cell of a 17-point grid over [−A, A] (what the solver once sampled) are counted: they are the ones
// a grid with roots only at sign changes misses.
TEST(JerkSegment, EveryOneSignMemberOfADenseScanIsTaken) {
  const int n = test::cases(5000);
  std::mt19937_64 g(29);
  std::uniform_real_distribution<double> u(0, 1);
  int with_members = 0, members = 0, close_pairs = 0, failures = 0;
  std::string first;
  for (int i = 0; i < n; ++i) {
    const double V = 0.1 + 4.9 * u(g), A = 0.1 + 9.9 * u(g), J = 0.5 + 99.5 * u(g), D = 6 * u(g) - 3;
    const bool monotone = u(g) < 0.5;
    const auto state = [&](double p) { return test::random_state(g, p, V, A, J, monotone, D < 0 ? -1 : 1); };
    const auto from = state(0), to = state(D);
    const trajectory::JerkSegment seg(from, to, test::limits(V, A, J), monotone);
    bool any = false;
    for (const bool ramp_first : {false, true}) {
      const auto found = one_sign_scan(from, to, V, A, J, monotone, ramp_first);
      for (std::size_t k = 0; k < found.size(); ++k) {
        any = true;
        ++members;
        if (k > 0 && std::floor((found[k][0] + A) / (A / 8)) == std::floor((found[k - 1][0] + A) / (A / 8)))
          ++close_pairs;
        const double T = found[k][1];
        const bool ok = seg.status() == trajectory::ProfileStatus::Ok && seg.min_duration() <= T * (1 + 1e-9) &&
                        seg.next_admitted(T * (1 - 1e-9)) <= T * (1 + 1e-9);
        if (!ok && failures++ == 0)
          first = fmt::format(
              "pair {}: V {} A {} J {} monotone {} from ({}, {}, {}) to ({}, {}, {}): {} member am {} "
              "of {} s not taken (status {}, minimum {} s)",
              i, V, A, J, monotone, from.p, from.v, from.a, to.p, to.v, to.a, ramp_first ? "B′" : "B", found[k][0], T,
              trajectory::name(seg.status()), seg.min_duration());
      }
    }
    with_members += any;
  }
  EXPECT_EQ(failures, 0) << first;
  EXPECT_GT(with_members, n / 50);
  RecordProperty("with_members", with_members);
  RecordProperty("members", members);
  RecordProperty("close_pairs", close_pairs);
  std::cout << "one-sign members " << members << " in " << with_members << " of " << n << " pairs, " << close_pairs
            << " within one cell of a 17-point grid, " << failures << " not taken\n";
}

// Four pairs (of 200,000 random ones) with a one-sign member that sampling the turning acceleration on 17 points of
// [−A, A] and bracketing sign changes missed: a root next to the end of the turning range (am = a1), or two roots in
// one cell. Each member the dense scan finds is taken (within 1e-9 relative).
TEST(JerkSegment, OneSignMembersBetweenSamplesAreTaken) {
  const StatePair pairs[] = {
      {1.67134,
       5.88596,
       11.8589,
       true,
       {0, 0.25956376680177123, 5.35187806469518},
       {0.9448064214667995, 0.50638367073610391, -3.8159439474595733}},
      {4.15742,
       7.10867,
       9.51507,
       true,
       {0, -1.5234364240198723, -2.2726143405416854},
       {-0.16267308160984806, -1.7222300123277468, -1.5524894686351725}},
      {3.91079,
       9.92355,
       4.25198,
       false,
       {0, -3.2403893145186258, 5.9999727724276886},
       {-0.81336494031517415, 0.85857577206666513, 3.4526791847327378}},
      {4.98137,
       9.76665,
       2.29303,
       true,
       {0, 3.7216545740766569, 0.9334846143603619},
       {2.2949564559277222, 4.0099127704594499, 0.17024779837886975}},
  };
  for (const StatePair& c : pairs) {
    const trajectory::JerkSegment seg(c.from, c.to, test::limits(c.V, c.A, c.J), c.monotone);
    ASSERT_EQ(seg.status(), trajectory::ProfileStatus::Ok);
    std::size_t found = 0;
    for (const bool ramp_first : {false, true})
      for (const auto& [am, T] : one_sign_scan(c.from, c.to, c.V, c.A, c.J, c.monotone, ramp_first)) {
        ++found;
        EXPECT_LE(seg.next_admitted(T * (1 - 1e-9)), T * (1 + 1e-9))
            << (ramp_first ? "B′" : "B") << " member am " << am << " of " << T << " s, V " << c.V;
      }
    EXPECT_GE(found, 2u);
  }
}

// Two pairs whose root of d(vp) = D lies next to a kink, where d is steep: neighbouring floats' distances differ by
// more than the 1e-13 that counts as d = D, so the root found sat at the end of its cell and the refinement split the
// same cell again until its depth limit (cut_short() = kDepthLimit, 41 of 200,000 random pairs). Now complete, with
// the same fastest profile, built within the limits.
TEST(JerkSegment, ARootAtTheEndOfItsCellEndsTheRefinement) {
  const StatePair pairs[] = {
      {4.3851295626846634,
       8.7691773125279529,
       30.303018708781941,
       false,
       {0, 3.7696231554138762, -7.6735365658023804},
       {1.9907424410511689, 3.4414723956096327, 7.4176932423852113}},
      {3.409667116233241,
       5.0416767839144265,
       59.946758182463221,
       true,
       {0, -1.7553649428856901, 1.159784201865701},
       {-0.90367165275558792, -3.0264767918014615, -1.4729386045238855}},
  };
  for (const StatePair& c : pairs) {
    const auto lim = test::limits(c.V, c.A, c.J);
    const trajectory::JerkSegment seg(c.from, c.to, lim, c.monotone);
    ASSERT_EQ(seg.status(), trajectory::ProfileStatus::Ok);
    EXPECT_EQ(seg.cut_short(), 0u);
    EXPECT_EQ(test::check_profile(seg.fastest(), c.to, lim, c.monotone, seg.min_duration()), "");
    bool exact = false;
    EXPECT_LE(seg.min_duration(),
              test::brute_force_family_a(c.from, c.to, c.V, c.A, c.J, c.monotone, exact) * (1 + 1e-9));
  }
}
