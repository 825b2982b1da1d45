// The quintic B-spline scheme: the Hermite-form solver against the B-spline basis (de Boor–Cox, an independent
// collocation system solved densely), C4 continuity, interpolation and rest at the ends on random knots; exact
// limit checks against dense sampling; its cycle on the paper task beside the other schemes.
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "armtraj/plan/planner.hpp"
#include "armtraj/scheme/bspline.hpp"
#include "support.hpp"

using namespace armtraj;

namespace {
/// d-th derivative of the B-spline basis function N_{i,p} on knots t at x (Cox–de Boor recursion; the right end
/// of the last non-empty interval is included so the spline is defined at its end).
double basis(const std::vector<double>& t, std::size_t i, int p, int d, double x) {
  if (d > 0) {
    if (p == 0) return 0;
    double v = 0;
    const double l = t[i + p] - t[i], r = t[i + p + 1] - t[i + 1];
    if (l > 0) v += p / l * basis(t, i, p - 1, d - 1, x);
    if (r > 0) v -= p / r * basis(t, i + 1, p - 1, d - 1, x);
    return v;
  }
  if (p == 0) {
    const bool last = x == t.back() && t[i + 1] == t.back() && t[i] < t[i + 1];
    return (t[i] <= x && x < t[i + 1]) || last ? 1.0 : 0.0;
  }
  double v = 0;
  const double l = t[i + p] - t[i], r = t[i + p + 1] - t[i + 1];
  if (l > 0) v += (x - t[i]) / l * basis(t, i, p - 1, 0, x);
  if (r > 0) v += (t[i + p + 1] - x) / r * basis(t, i + 1, p - 1, 0, x);
  return v;
}

/// The quintic B-spline through q at knot times T (clamped, simple interior knots), with q̇ = q̈ = 0 at both ends:
/// N + 4 coefficients from N interpolation and 4 end conditions. Returns the value of derivative d at x.
struct Collocation {
  std::vector<double> knots, coef;
  Collocation(const std::vector<double>& T, const std::vector<double>& q) {
    const std::size_t n = q.size(), m = n + 4;
    for (int k = 0; k < 6; ++k) knots.push_back(T.front());
    for (std::size_t k = 1; k + 1 < n; ++k) knots.push_back(T[k]);
    for (int k = 0; k < 6; ++k) knots.push_back(T.back());
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(m));
    Eigen::VectorXd b = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m));
    std::size_t row = 0;
    auto add = [&](double x, int d, double value) {
      for (std::size_t i = 0; i < m; ++i) A(row, i) = basis(knots, i, 5, d, x);
      b(row++) = value;
    };
    for (std::size_t k = 0; k < n; ++k) add(T[k], 0, q[k]);
    for (int d : {1, 2}) {
      add(T.front(), d, 0);
      add(T.back(), d, 0);
    }
    const Eigen::VectorXd c = A.fullPivLu().solve(b);
    coef.assign(c.data(), c.data() + c.size());
  }
  [[nodiscard]] double at(double x, int d) const {
    double v = 0;
    for (std::size_t i = 0; i < coef.size(); ++i) v += coef[i] * basis(knots, i, 5, d, x);
    return v;
  }
};

scheme::Input random_input(std::mt19937_64& g, std::size_t n, std::size_t joints) {
  std::uniform_real_distribution<double> q(-2, 2);
  scheme::Input in;
  for (std::size_t j = 0; j < joints; ++j) {
    std::vector<double> w;
    for (std::size_t k = 0; k < n; ++k) w.push_back(q(g));
    in.waypoints.push_back(w);
    trajectory::JointLimits l;
    l.lower = -10;
    l.upper = 10;
    l.max_velocity = 2;
    l.max_acceleration = 3;
    l.max_jerk = 20;
    in.limits.push_back(l);
  }
  return in;
}
}  // namespace

TEST(BSpline, AgreesWithTheBSplineBasisCollocationOnRandomKnots) {
  std::mt19937_64 g(7);
  for (int c = 0; c < test::cases(60); ++c) {
    const std::size_t n = 2 + static_cast<std::size_t>(c % 9);
    const auto in = random_input(g, n, 1);
    std::vector<double> h, T{0};
    for (std::size_t k = 0; k + 1 < n; ++k) {
      h.push_back(std::uniform_real_distribution<double>(0.2, 3)(g));
      T.push_back(T.back() + h.back());
    }
    const scheme::BSpline s(in);
    const auto traj = s.build(h.data());
    ASSERT_EQ(traj.joint(0).segments.size(), n - 1);
    const Collocation oracle(T, in.waypoints[0]);
    for (std::size_t k = 0; k + 1 < n; ++k) {
      const auto& seg = traj.joint(0).segments[k];
      for (double f : {0.0, 0.3, 0.7, 1.0}) {
        const double x = T[k] + f * h[k], tau = f * h[k];
        const double scale = 1 + std::abs(oracle.at(x, 0));
        EXPECT_NEAR(seg.position(tau), oracle.at(x, 0), 1e-8 * scale) << "case " << c << " segment " << k;
        EXPECT_NEAR(seg.velocity(tau), oracle.at(x, 1), 1e-7 * (1 + std::abs(oracle.at(x, 1))));
        EXPECT_NEAR(seg.acceleration(tau), oracle.at(x, 2), 1e-6 * (1 + std::abs(oracle.at(x, 2))));
      }
    }
  }
}

TEST(BSpline, IsC4InterpolatesAndRestsAtBothEnds) {
  std::mt19937_64 g(11);
  for (int c = 0; c < test::cases(300); ++c) {
    const std::size_t n = 2 + static_cast<std::size_t>(c % 30);
    const auto in = random_input(g, n, 2);
    std::vector<double> h;
    for (std::size_t k = 0; k + 1 < n; ++k) h.push_back(std::uniform_real_distribution<double>(0.05, 4)(g));
    const scheme::BSpline s(in);
    const auto traj = s.build(h.data());
    for (std::size_t j = 0; j < 2; ++j) {
      const auto& segs = traj.joint(j).segments;
      ASSERT_EQ(segs.size(), n - 1);
      EXPECT_EQ(segs.front().velocity(0), 0.0);
      EXPECT_EQ(segs.front().acceleration(0), 0.0);
      EXPECT_NEAR(segs.back().velocity(h.back()), 0.0, 1e-9);
      EXPECT_NEAR(segs.back().acceleration(h.back()), 0.0, 1e-9);
      for (std::size_t k = 0; k < n; ++k) {
        const double q = k + 1 < n ? segs[k].position(0) : segs[k - 1].position(h[k - 1]);
        EXPECT_NEAR(q, in.waypoints[j][k], 1e-10 * (1 + std::abs(q)));  // the end: Horner rounding
      }
      for (std::size_t k = 1; k + 1 < n; ++k) {  // derivatives 1..4 continuous at every interior knot
        const auto &L = segs[k - 1], &R = segs[k];
        const double t = h[k - 1];
        const double snapL = 24 * L.c[4] + 120 * L.c[5] * t, snapR = 24 * R.c[4];
        const double left[4] = {L.velocity(t), L.acceleration(t), L.jerk(t), snapL};
        const double right[4] = {R.velocity(0), R.acceleration(0), R.jerk(0), snapR};
        for (int d = 0; d < 4; ++d)
          EXPECT_NEAR(left[d], right[d], 1e-7 * (1 + std::abs(left[d]))) << "derivative " << d + 1 << " knot " << k;
      }
    }
  }
}

TEST(BSpline, ObjectiveIsTheTotalExactlyWhenEverySampleIsWithinLimits) {
  std::mt19937_64 g(13);
  int feasible = 0;
  for (int c = 0; c < test::cases(400); ++c) {
    const std::size_t n = 2 + static_cast<std::size_t>(c % 7);
    const auto in = random_input(g, n, 2);
    const scheme::BSpline s(in);
    const auto& p = *s.problem();
    std::vector<double> h;
    for (std::size_t k = 0; k + 1 < n; ++k)
      h.push_back(std::uniform_real_distribution<double>(p.lower()[k], 2.5 * p.lower()[k] + 0.5)(g));
    double f = 0;
    p.evaluate(h.data(), 1, &f);
    const auto traj = s.build(h.data());
    bool sampled_ok = true;  // dense sampling: a necessary condition, so f finite ⇒ every sample within limits
    for (std::size_t j = 0; j < 2; ++j)
      for (const auto& seg : traj.joint(j).segments)
        for (int i = 0; i <= 400; ++i) {
          const double t = seg.duration * i / 400;
          const auto& L = in.limits[j];
          sampled_ok &= std::abs(seg.velocity(t)) <= L.max_velocity * (1 + 1e-9) &&
                        std::abs(seg.acceleration(t)) <= L.max_acceleration * (1 + 1e-9) &&
                        std::abs(seg.jerk(t)) <= L.max_jerk * (1 + 1e-9);
        }
    if (std::isfinite(f)) {
      ++feasible;
      double total = 0;
      for (double x : h) total += x;
      EXPECT_DOUBLE_EQ(f, total);
      EXPECT_TRUE(sampled_ok) << "case " << c;
      EXPECT_TRUE(plan::peaks_within(trajectory::exact_peaks(traj), in.limits, 0.0));
    } else {
      EXPECT_FALSE(plan::peaks_within(trajectory::exact_peaks(traj), in.limits, 0.0)) << "case " << c;
    }
  }
  EXPECT_GT(feasible, test::cases(400) / 10) << "the draw must exercise both outcomes";
}

TEST(BSpline, PaperTaskIsJerkLimitedAndFasterThanThe353Optimum) {
  auto t = plan::paper_task();
  t.method = "bspline";
  t.optimizers = {"gkso"};
  const auto out = plan::run_plan(t);
  const auto& r = out.results.front();
  EXPECT_TRUE(r.within_limits);
  for (const auto& jr : r.joints) {
    EXPECT_LE(jr.peaks.j_abs, 20.0 * (1 + 1e-9));
    EXPECT_LE(jr.peaks.v_abs, 1.5 * (1 + 1e-9));
  }
  auto s = plan::paper_task();
  s.optimizers = {"gkso"};
  const auto ref = plan::run_plan(s).results.front();
  EXPECT_LT(r.total_time, ref.optimum_upper) << "passing B and C at speed beats the 3-5-3 optimum";
  EXPECT_GE(r.total_time, out.bound.cycle);
  EXPECT_TRUE(std::isnan(r.optimum)) << "no certificate for this family";
  RecordProperty("bspline_cycle_s", std::to_string(r.total_time));
}
