// The waypoint-velocity bound (docs/method.md §11.1): the double integrator's least time against a brute force over
// bang–cruise–bang profiles, the box and stop bounds against dense samples, the jerk lag (eq. 11.4) against random
// jerk-limited motions integrated exactly, and the bound against planned cycles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "armtraj/error.hpp"
#include "armtraj/plan/bound.hpp"
#include "armtraj/plan/planner.hpp"
#include "armtraj/plan/velocity_bound.hpp"
#include "armtraj/scheme/scheme.hpp"
#include "support.hpp"

using namespace armtraj;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

/// The least time over profiles ±A for t1, a cruise at the velocity reached, ∓A or ±A to v1, with t1 on a grid of
/// `steps` points: every such profile is admissible, so this is an upper estimate of the least time that tends to it.
double brute_force_time(double d, double v0, double v1, double V, double A, int steps) {
  double best = kInf;
  for (const double a1 : {A, -A}) {
    const double t1_max = (a1 > 0 ? V - v0 : V + v0) / A;  // until the velocity limit
    for (int i = 0; i <= steps; ++i) {
      const double t1 = t1_max * i / steps, vm = v0 + a1 * t1;
      const double t3 = std::abs(v1 - vm) / A;
      const double d13 = (vm * vm - v0 * v0) / (2 * a1) + (v1 * v1 - vm * vm) / (2 * (v1 >= vm ? A : -A));
      const double rest = d - d13;
      double t2 = 0;
      if (std::abs(rest) > 1e-12) {
        if (vm == 0 || (rest > 0) != (vm > 0)) continue;
        t2 = rest / vm;
      }
      best = std::min(best, t1 + t2 + t3);
    }
  }
  return best;
}

/// Position and velocity after a motion from rest whose jerk is piecewise constant on `dt` steps [rad, rad/s].
struct Motion {
  std::vector<double> x, v, a;  // at the step ends
};

/// A random admissible motion from rest: each step's jerk drawn in [−J, J], cut so that |q̈| ≤ A and the velocity
/// stays within ±V (it turns the acceleration back in time: |q̇ + q̈|q̈|/2J| ≤ V at every step end).
Motion random_jerk_motion(std::mt19937_64& g, double V, double A, double J, double dt, int steps, bool extreme) {
  std::uniform_real_distribution<double> u(-1, 1);
  Motion m;
  double x = 0, v = 0, a = 0;
  for (int i = 0; i < steps; ++i) {
    double jerk = extreme ? J : J * u(g);
    const auto stays = [&](double j) {
      const double a1 = a + j * dt, v1 = v + a * dt + j * dt * dt / 2;
      return std::abs(a1) <= A && std::abs(v1 + a1 * std::abs(a1) / (2 * J)) <= V;
    };
    if (!stays(jerk)) jerk = stays(-J) ? -J : (stays(0) ? 0 : (a > 0 ? -J : J));
    x += v * dt + a * dt * dt / 2 + jerk * dt * dt * dt / 6;
    v += a * dt + jerk * dt * dt / 2;
    a += jerk * dt;
    m.x.push_back(x);
    m.v.push_back(v);
    m.a.push_back(a);
  }
  return m;
}

/// The paper arm with n random waypoints and limits (test::random_paper_arm_task), planned by the smooth method.
plan::Task random_task(std::mt19937_64& g, std::size_t n, bool wind_up) {
  auto t = test::random_paper_arm_task(g, n);
  t.method = "smooth";
  t.allow_wind_up = wind_up;
  return t;
}
}  // namespace

TEST(VelocityBound, DoubleIntegratorTimeMatchesABruteForceOverProfiles) {
  std::mt19937_64 g(31);
  std::uniform_real_distribution<double> u(0, 1);
  for (int c = 0; c < test::cases(400); ++c) {
    const double V = 0.3 + 2 * u(g), A = 0.3 + 3 * u(g);
    const double d = (c % 4 == 0 ? 0.05 : 3) * (2 * u(g) - 1), v0 = V * (2 * u(g) - 1), v1 = V * (2 * u(g) - 1);
    const double exact = plan::double_integrator_time(d, v0, v1, V, A);
    const double brute = brute_force_time(d, v0, v1, V, A, 20000);
    ASSERT_TRUE(std::isfinite(exact)) << "case " << c;
    // never above an admissible profile (the bound stays below the least time), and not far below the best found
    EXPECT_LE(exact, brute + 1e-9) << "case " << c;
    EXPECT_GE(exact, brute - 2e-3 * (V / A + 1)) << "case " << c;
    // time reversal: from v0 to v1 over d takes as long as from v1 to v0; the mirror image as long as the motion
    EXPECT_NEAR(exact, plan::double_integrator_time(d, v1, v0, V, A), 1e-12 * (1 + exact)) << "case " << c;
    EXPECT_NEAR(exact, plan::double_integrator_time(-d, -v0, -v1, V, A), 1e-12 * (1 + exact)) << "case " << c;
  }
}

TEST(VelocityBound, BoxBoundsStayBelowEverySampledTime) {
  std::mt19937_64 g(32);
  std::uniform_real_distribution<double> u(0, 1);
  for (int c = 0; c < test::cases(300); ++c) {
    trajectory::JointLimits l;
    l.max_velocity = 0.3 + 2 * u(g);
    l.max_acceleration = 0.3 + 3 * u(g);
    const auto L = plan::run_limits(l);
    const double d1 = (c % 3 == 0 ? 0.05 : 2) * u(g) + 1e-3, d2 = d1 + (c % 2 == 0 ? 0.0 : 0.3 * u(g));
    const double w = L.V * (c % 5 == 0 ? 1.0 : 0.1) * u(g), va = std::clamp(L.V * (2 * u(g) - 1), -L.V, L.V - w);
    const double vb = va + w;
    const double box = plan::to_rest_time_over(d1, d2, va, vb, L), stop = plan::to_stop_time_over(d1, va, vb, L);
    double box_min = kInf, stop_min = kInf;
    for (int i = 0; i <= 40; ++i) {
      const double v = va + (vb - va) * i / 40;
      for (int k = 0; k <= 40; ++k) {
        const double dd = d1 + (d2 - d1) * k / 40;
        box_min = std::min(box_min, plan::double_integrator_time(dd, v, 0, L.V, L.A));
      }
      const double reach = L.V * L.V / (2 * L.A) + 0.1;  // stopping at least d1 further: up to past the stop
      for (int k = 0; k <= 2000; ++k)
        stop_min = std::min(stop_min, plan::double_integrator_time(d1 + reach * k / 2000, v, 0, L.V, L.A));
    }
    EXPECT_LE(box, box_min + 1e-12) << "case " << c;
    EXPECT_LE(stop, stop_min + 1e-12) << "case " << c;
    if (d1 == d2 && w == 0) {  // one point: the time itself
      EXPECT_NEAR(box, box_min, 1e-12) << "case " << c;
    }
    EXPECT_GE(stop, stop_min - 1e-2 * (1 + w / L.A)) << "case " << c;  // tight up to the samples
  }
}

// eq. 11.4: a motion from rest with |jerk| ≤ J reaches every state it has at t ≥ A/J, up to a position offset of
// A³/(24J²), by a double integrator in t − A/(2J). The extreme motion (jerk +J through the ramp) needs the offset.
TEST(VelocityBound, JerkLimitedMotionsLagTheDoubleIntegrator) {
  std::mt19937_64 g(33);
  std::uniform_real_distribution<double> u(0, 1);
  int checked = 0;
  for (int c = 0; c < test::cases(300); ++c) {
    trajectory::JointLimits l;
    l.max_velocity = 0.5 + 2 * u(g);
    l.max_acceleration = 0.3 + 3 * u(g);
    l.max_jerk = 5 + 40 * u(g);
    const auto L = plan::run_limits(l);
    if (!(L.lag > 0)) continue;
    const double dt = L.ramp / 64;
    const bool extreme = c % 10 == 0;
    const auto m = random_jerk_motion(g, L.V, L.A, l.max_jerk, dt, 64 * 6, extreme);
    for (std::size_t i = 63; i < m.x.size(); i += 17) {
      if (std::abs(m.v[i]) > L.V) continue;  // the draw cut the velocity too late (rare): not admissible
      const double t = dt * static_cast<double>(i + 1);
      double reach = kInf, inner = kInf;  // least double-integrator time over the offsets, and over 90 % of them
      for (int k = -50; k <= 50; ++k) {
        const double e = L.shift * k / 50;
        const double T = plan::double_integrator_time(m.x[i] + e, 0, m.v[i], L.V, L.A);
        reach = std::min(reach, T);
        if (std::abs(k) <= 45) inner = std::min(inner, T);
      }
      ASSERT_LE(L.lag + reach, t + 1e-9) << "case " << c << " step " << i;
      if (extreme && i == 63) {
        EXPECT_GT(L.lag + inner, t + 1e-12) << "case " << c << ": the offset is needed";
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, test::cases(300) * 10);
}

// The bound is a bound: no plan of any scheme, with or without wind-up, is faster, than it or than the combined
// bound it enters (jerk_aware_lower_bound takes the largest; without wind-up the segment floors with their lag).
TEST(VelocityBound, NoPlanIsFasterOnRandomTasks) {
  std::mt19937_64 g(34);
  int compared = 0;
  for (int c = 0; c < test::cases(40); ++c) {
    auto t = random_task(g, 3 + static_cast<std::size_t>(c % 4), c % 2 == 0);
    t.optimizers = {"gkso"};
    t.settings.iterations = 20;
    t.settings.population = 20;
    for (const std::string m : {"smooth", "stop", "topp"}) {
      t.method = m;
      const double bound = plan::waypoint_velocity_bound(t, plan::effective_limits(t));
      plan::PlanOutput out;
      try {
        out = plan::run_plan(t);
      } catch (const InputError&) {  // no durations in the box: nothing to compare
        continue;
      }
      for (const auto& r : out.results) {
        ASSERT_TRUE(r.within_limits) << m << " case " << c;
        ASSERT_GE(r.total_time, bound * (1 - 1e-12)) << m << " case " << c;
        ASSERT_GE(out.jerk_bound.cycle, bound * (1 - 1e-15)) << m << " case " << c;
        ASSERT_GE(r.total_time, out.jerk_bound.cycle * (1 - 1e-12)) << m << " case " << c << " (every bound)";
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 2 * test::cases(40)) << "most draws must plan, or the bound is not compared with anything";
}

// On the paper task with wind-up allowed the bound is within 2 % of the smooth planner's cycle (3.1743 against
// 3.2372 s), where the per-joint and arrival-time bounds stopped at 3.0100 s.
TEST(VelocityBound, PaperTaskWithinTwoPercentOfTheWindUpCycle) {
  auto t = plan::paper_task();
  t.method = "smooth";
  t.allow_wind_up = true;
  const auto out = plan::run_plan(t);
  const double cycle = out.results.front().total_time;
  EXPECT_LE(cycle / out.jerk_bound.cycle, 1.02);
  EXPECT_GE(cycle, out.jerk_bound.cycle);
  // fewer velocity cells only weaken it
  const auto limits = plan::effective_limits(t);
  EXPECT_LE(plan::waypoint_velocity_bound(t, limits, 64), plan::waypoint_velocity_bound(t, limits, 512) + 1e-12);
}
