// The topp scheme: on a straight joint-space line it equals the bang-bang closed form; on the paper path (with a
// payload that makes the torque limits bite) its cycle is within 0.5 % of an independent dynamic-programming solution
// on a fine grid computed here from the path and the point inverse dynamics; the torque decomposition against the
// point recursion; every limit holds on the continuous result (exact peaks, dense samples, the torque certificate);
// refusals.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "armtraj/error.hpp"
#include "armtraj/plan/planner.hpp"
#include "armtraj/plan/torque.hpp"
#include "armtraj/scheme/topp.hpp"
#include "trajectory_checks.hpp"

using namespace armtraj;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Bang-bang rest-to-rest time over distance d at velocity limit v and acceleration limit a.
double bang_bang(double d, double v, double a) {
  return d >= v * v / a ? d / v + v / a : 2 * std::sqrt(d / a);
}

/// The paper arm with a 2.5-kg casting at the tool, as the model a scheme sees (owns the kinematics and dynamics).
struct PaperModel {
  plan::Task task = plan::paper_task();
  robot::Kinematics kin{task.robot};
  std::optional<robot::Dynamics> dyn;
  scheme::Input input;
  PaperModel() {
    task.payload.mass = 2.5;
    task.payload.com = Eigen::Vector3d(0, 0, 0.05);
    task.payload.inertia = robot::cylinder_inertia(2.5, 0.04, 0.1, Eigen::Vector3d::UnitZ());
    dyn.emplace(kin, task.gravity, task.payload);
    input = plan::scheme_input(task, {}, plan::effective_limits(task));
    // Torque limits halfway between what holds the arm anywhere on the path and the peak of its kinematically
    // time-optimal motion, so that every joint's limit bites.
    const scheme::Topp kinematic(input);
    const auto peaks =
        plan::certify_torque({{0.0, &*dyn}}, kinematic.solve({}).trajectory, std::vector<double>(6, kInf)).joints;
    std::vector<double> q(6), qs(6), qss(6), hold(6, 0.0);
    for (double s = 0; s <= kinematic.path_end(); s += 1e-3) {
      kinematic.path(s, q.data(), qs.data(), qss.data());
      const Eigen::VectorXd g = dyn->gravity(Eigen::Map<const Eigen::VectorXd>(q.data(), 6));
      for (std::size_t j = 0; j < 6; ++j) hold[j] = std::max(hold[j], std::abs(g[static_cast<Eigen::Index>(j)]));
    }
    for (std::size_t j = 0; j < 6; ++j) task.torque_limits.push_back(hold[j] + 0.5 * (peaks[j].peak - hold[j]));
    input.model.dynamics = &*dyn;
    input.model.torque_limits = task.torque_limits;
  }
};

/// Time-optimal timing of `topp`'s path by dynamic programming over (stage, ṡ level): stages uniform in s, each
/// with constant s̈ = (x_b − x_a)/(2Δ); every limit checked at both ends of a stage from the path and the point
/// inverse dynamics (velocity, acceleration, torque τ(q, q′ṡ, q′s̈ + q″ṡ²)). Levels uniform in ṡ up to
/// the largest velocity-feasible one.
double dp_cycle(const scheme::Topp& topp, const scheme::Input& in, std::size_t stages, std::size_t levels) {
  const std::size_t n = in.joints();
  const double S = topp.path_end(), delta = S / static_cast<double>(stages);
  struct Point {
    std::vector<double> q, qs, qss, a, b, c;  // torque = a u + b x + c, from three point recursions
    double sd_max = kInf;
  };
  std::vector<Point> P(stages + 1);
  for (std::size_t i = 0; i <= stages; ++i) {
    auto& p = P[i];
    p.q.resize(n), p.qs.resize(n), p.qss.resize(n), p.a.resize(n), p.b.resize(n), p.c.resize(n);
    topp.path(delta * static_cast<double>(i), p.q.data(), p.qs.data(), p.qss.data());
    const std::vector<double> zero(n, 0.0);
    in.model.dynamics->inverse_dynamics(p.q.data(), zero.data(), zero.data(), p.c.data());
    in.model.dynamics->inverse_dynamics(p.q.data(), zero.data(), p.qs.data(), p.a.data());
    in.model.dynamics->inverse_dynamics(p.q.data(), p.qs.data(), p.qss.data(), p.b.data());
    for (std::size_t j = 0; j < n; ++j) {
      p.a[j] -= p.c[j], p.b[j] -= p.c[j];
      if (p.qs[j] != 0) p.sd_max = std::min(p.sd_max, in.limits[j].max_velocity / std::abs(p.qs[j]));
    }
  }
  // The s̈ interval that the limits at p allow at x, and the interval of the next x (at q, the next point) that they
  // allow when the stage starts at xa: all linear in u and x.
  const auto clip = [](double k, double m, double lo, double hi, double& a, double& b) {  // lo ≤ k·v + m ≤ hi
    if (k == 0) {
      if (m < lo - 1e-12 || m > hi + 1e-12) a = kInf, b = -kInf;
      return;
    }
    const double v1 = (lo - m) / k, v2 = (hi - m) / k;
    a = std::max(a, std::min(v1, v2)), b = std::min(b, std::max(v1, v2));
  };
  const auto step = [&](std::size_t i) { return std::min(P[i].sd_max, 1e3) / static_cast<double>(levels); };
  // cost[l]: least time from grid point i at ṡ = l·step(i) to the end at rest.
  std::vector<double> cost(levels + 1, kInf), next(levels + 1);
  cost[0] = 0;
  for (std::size_t i = stages; i-- > 0;) {
    std::fill(next.begin(), next.end(), kInf);
    const Point &p = P[i], &q = P[i + 1];
    for (std::size_t la = 0; la <= levels; ++la) {
      const double va = step(i) * static_cast<double>(la), xa = va * va;
      double ulo = -kInf, uhi = kInf, xlo = 0, xhi = kInf;
      for (std::size_t j = 0; j < n; ++j) {
        const double A = in.limits[j].max_acceleration, T = in.model.torque_limits[j];
        clip(p.qs[j], p.qss[j] * xa, -A, A, ulo, uhi);
        clip(p.a[j], p.b[j] * xa + p.c[j], -T, T, ulo, uhi);
        // At the next point u = (xb − xa)/(2Δ).
        clip(q.qs[j] / (2 * delta) + q.qss[j], -q.qs[j] * xa / (2 * delta), -A, A, xlo, xhi);
        clip(q.a[j] / (2 * delta) + q.b[j], -q.a[j] * xa / (2 * delta) + q.c[j], -T, T, xlo, xhi);
      }
      xlo = std::max(xlo, xa + 2 * delta * ulo), xhi = std::min(xhi, xa + 2 * delta * uhi);
      if (!(xlo <= xhi)) continue;
      const double h = step(i + 1);
      const auto l0 = static_cast<std::size_t>(std::max(0.0, std::ceil(std::sqrt(std::max(0.0, xlo)) / h - 1e-9)));
      const auto l1 = static_cast<std::size_t>(std::min<double>(levels, std::floor(std::sqrt(xhi) / h + 1e-9)));
      for (std::size_t lb = l0; lb <= l1; ++lb) {
        const double vb = h * static_cast<double>(lb);
        if (!std::isfinite(cost[lb]) || va + vb == 0) continue;
        next[la] = std::min(next[la], 2 * delta / (va + vb) + cost[lb]);
      }
      // The ends of the interval too (bang-bang arcs run along them), their cost-to-go interpolated in ṡ.
      for (const double xb : {xlo, xhi}) {
        const double vb = std::sqrt(std::max(0.0, xb)), f = vb / h;
        const auto k = static_cast<std::size_t>(std::floor(f));
        if (k >= levels || va + vb == 0 || !std::isfinite(cost[k]) || !std::isfinite(cost[k + 1])) continue;
        const double w = f - static_cast<double>(k);
        next[la] = std::min(next[la], 2 * delta / (va + vb) + (1 - w) * cost[k] + w * cost[k + 1]);
      }
    }
    std::swap(cost, next);
  }
  return cost[0];
}
}  // namespace

TEST(Topp, StraightLineEqualsTheBangBangClosedForm) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 20; ++k) {
    scheme::Input in;
    double v_path = kInf, a_path = kInf, h = 0;
    for (int j = 0; j < 6; ++j) {
      const double d = (u(rng) < 0.5 ? -1 : 1) * (0.05 + 2 * u(rng));
      in.waypoints.push_back({0.3 * u(rng), 0});
      in.waypoints.back()[1] = in.waypoints.back()[0] + d;
      trajectory::JointLimits L;
      L.max_velocity = 0.5 + 2 * u(rng);
      L.max_acceleration = 0.5 + 5 * u(rng);
      in.limits.push_back(L);
    }
    // The path parameter runs over [0, h] with h = max |Δq_j| / v_j; the line's own velocity and acceleration
    // limits in those units are the tightest joint's.
    for (int j = 0; j < 6; ++j)
      h = std::max(h, std::abs(in.waypoints[j][1] - in.waypoints[j][0]) / in.limits[j].max_velocity);
    for (int j = 0; j < 6; ++j) {
      const double d = std::abs(in.waypoints[j][1] - in.waypoints[j][0]);
      v_path = std::min(v_path, in.limits[j].max_velocity * h / d);
      a_path = std::min(a_path, in.limits[j].max_acceleration * h / d);
    }
    const double expected = bang_bang(h, v_path, a_path);
    scheme::ToppOptions o;
    o.margin = 0;
    o.stages = 5000;  // the switching stages cost O(Δs²): 1.8e-6 s at 2,000 stages
    const scheme::Topp topp(in, o);
    EXPECT_NEAR(topp.profile().duration, expected, 1e-6) << "task " << k;
    const auto solved = topp.solve({});
    EXPECT_NEAR(solved.trajectory.duration(), expected, 1e-6) << "task " << k;
    ASSERT_TRUE(plan::peaks_within(trajectory::exact_peaks(solved.trajectory), in.limits, 1e-9)) << "task " << k;
    // The geometric path is the line: every joint's progress is the same fraction at every instant.
    for (double t = 0; t <= solved.trajectory.duration(); t += 0.01) {
      const auto s = solved.trajectory.at(t);
      const double f0 = (s.q[0] - in.waypoints[0][0]) / (in.waypoints[0][1] - in.waypoints[0][0]);
      for (std::size_t j = 1; j < 6; ++j)
        ASSERT_NEAR((s.q[j] - in.waypoints[j][0]) / (in.waypoints[j][1] - in.waypoints[j][0]), f0, 1e-6);
    }
  }
}

TEST(Topp, TorqueAlongThePathIsAffineInSddotAndSdotSquared) {
  PaperModel m;
  const scheme::Topp topp(m.input);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> q(6), qs(6), qss(6), a(6), b(6), c(6), qd(6), qdd(6), tau(6);
  for (int k = 0; k < 200; ++k) {
    topp.path(topp.path_end() * u(rng), q.data(), qs.data(), qss.data());
    m.dyn->path_torque(q.data(), qs.data(), qss.data(), a.data(), b.data(), c.data());
    const double sdd = 4 * (u(rng) - 0.5), x = 2 * u(rng);
    for (std::size_t j = 0; j < 6; ++j) qd[j] = qs[j] * std::sqrt(x), qdd[j] = qs[j] * sdd + qss[j] * x;
    m.dyn->inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data());  // the paper arm has no friction
    for (std::size_t j = 0; j < 6; ++j)
      ASSERT_NEAR(a[j] * sdd + b[j] * x + c[j], tau[j], 1e-10 * (1 + std::abs(tau[j]))) << "joint " << j;
  }
}

TEST(Topp, PaperPathIsWithinHalfAPercentOfFineGridDynamicProgramming) {
  PaperModel m;
  const scheme::Topp topp(m.input);
  const auto solved = topp.solve({});
  // The DP converges from above as its grid gets finer (measured: 4.0209 s at 100 stages × 1,000 ṡ levels,
  // 4.0028 s at 200 × 2,000, 3.9942 s at 400 × 4,000; topp 4.0069 s with its torque margin, 3.9823 s without).
  const double dp = dp_cycle(topp, m.input, 400, 4000);
  ASSERT_TRUE(std::isfinite(dp));
  EXPECT_NEAR(solved.trajectory.duration(), dp, 0.005 * dp) << "topp " << solved.trajectory.duration() << " s";
  // The torque limits bite: without them the same path is faster, and the motors could not follow it.
  scheme::Input kinematic = m.input;
  kinematic.model = {};
  const auto fast = scheme::Topp(kinematic).solve({}).trajectory;
  EXPECT_LT(fast.duration(), 0.995 * solved.trajectory.duration());
  EXPECT_FALSE(plan::certify_torque({{0.0, &*m.dyn}}, fast, m.input.model.torque_limits).within);
}

TEST(Topp, EveryLimitHoldsOnTheContinuousResult) {
  PaperModel m;
  const plan::TorqueOptions options;
  const std::vector<plan::TorquePhase> phases{{0.0, &*m.dyn}};
  m.input.model.violations = [&](const trajectory::Trajectory& t, const std::vector<double>&) {
    return plan::certify_torque(phases, t, m.input.model.torque_limits, options).spans;
  };
  const auto solved = scheme::Topp(m.input).solve({});
  ASSERT_TRUE(plan::peaks_within(trajectory::exact_peaks(solved.trajectory), m.input.limits, 1e-9));
  test::expect_samples_within(solved.trajectory, m.input.limits);
  const auto rep = plan::certify_torque(phases, solved.trajectory, m.input.model.torque_limits);
  EXPECT_TRUE(rep.within) << rep.violation;
  EXPECT_TRUE(rep.spans.empty());
  std::vector<double> tau(6);
  for (double t = 0; t <= solved.trajectory.duration(); t += 1e-4) {
    const auto s = solved.trajectory.at(t);
    m.dyn->inverse_dynamics(s.q.data(), s.qd.data(), s.qdd.data(), tau.data());
    for (std::size_t j = 0; j < 6; ++j) ASSERT_LE(std::abs(tau[j]), m.input.model.torque_limits[j]) << "t " << t;
  }
  // Passes every waypoint at the reported instants.
  double t = 0;
  for (std::size_t k = 0; k < m.input.points(); ++k) {
    const auto s = solved.trajectory.at(t);
    for (std::size_t j = 0; j < 6; ++j) EXPECT_NEAR(s.q[j], m.input.waypoints[j][k], 1e-9) << "waypoint " << k;
    if (k + 1 < m.input.points()) t += solved.durations[k];
  }
}

TEST(Topp, PlannerResultIsCertifiedAndBeatsTheBoxLimitedSmoothSlowDown) {
  PaperModel m;
  plan::Task t = m.task;
  t.method = "topp";
  const auto out = plan::run_plan(t);
  const auto& r = out.results.front();
  EXPECT_TRUE(r.within_limits);
  ASSERT_TRUE(r.torque.has_value());
  EXPECT_TRUE(r.torque->within) << r.torque->violation;
  EXPECT_EQ(r.torque_slowdown, 1.0);
  t.method = "smooth";
  const auto smooth = plan::run_plan(t);
  EXPECT_LT(r.total_time, smooth.results.front().total_time);
}

TEST(Topp, RefusesWhatItCannotPlan) {
  plan::Task t = plan::paper_task();
  auto in = plan::scheme_input(t, {}, plan::effective_limits(t));
  auto jerk = in;
  jerk.limits[2].max_jerk = 20;
  EXPECT_THROW(scheme::Topp{jerk}, InputError);
  auto repeat = in;
  for (auto& w : repeat.waypoints) w[2] = w[1];
  EXPECT_THROW(scheme::Topp{repeat}, InputError);
  auto narrow = in;  // a range that the spline's overshoot leaves (joint 1 passes its waypoints at speed)
  for (std::size_t j = 0; j < narrow.joints(); ++j) {
    const auto [lo, hi] = std::minmax_element(narrow.waypoints[j].begin(), narrow.waypoints[j].end());
    narrow.limits[j].lower = *lo, narrow.limits[j].upper = *hi;
  }
  EXPECT_THROW(scheme::Topp{narrow}, InputError);
  // A torque limit below what holds the arm on the path: no timing exists.
  PaperModel m;
  m.input.model.torque_limits[1] =
      0.2 * m.dyn->gravity(Eigen::Map<const Eigen::VectorXd>(t.waypoints[1].data(), 6)).cwiseAbs().maxCoeff();
  EXPECT_THROW((void)scheme::Topp(m.input).solve({}), InputError);
}
