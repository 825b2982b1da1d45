#include "armtraj/plan/smooth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "armtraj/io/error.hpp"
#include "armtraj/optim/certify.hpp"
#include "armtraj/optim/gkso.hpp"
#include "armtraj/optim/nelder_mead.hpp"
#include "armtraj/trajectory/multipoint.hpp"
#include "../optim/detail.hpp"

namespace armtraj::plan {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Shape {
  std::size_t n = 0;                    // waypoints
  std::vector<double> r;                // segment fractions, Σ = 1
  std::vector<std::vector<double>> s;   // per joint: w1, α1, …, w_{n−2}, α_{n−2}
};

/// Segment k of joint j in normalised time (duration r_k).
trajectory::Segment shape_segment(const double* q, const std::vector<double>& r, const double* st, std::size_t n, std::size_t k) {
  auto state = [&](std::size_t i, double& w, double& a) {
    if (i == 0 || i + 1 == n) { w = a = 0; return; }
    w = st[2 * (i - 1)];
    a = st[2 * (i - 1) + 1];
  };
  double w0, a0, w1, a1;
  state(k, w0, a0);
  state(k + 1, w1, a1);
  return trajectory::quintic(q[k], q[k + 1], w0, w1, a0, a1, r[k]);
}

/// Shortest total time T for joint j's shape (+∞ when the shape leaves the position range).
double joint_time(const double* q, const std::vector<double>& r, const double* st, std::size_t n, const trajectory::JointLimits& L) {
  double V = 0, A = 0, J = 0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const auto e = trajectory::extrema(shape_segment(q, r, st, n, k));
    if (e.q_min < L.lower || e.q_max > L.upper) return kInf;
    V = std::max(V, e.v_abs);
    A = std::max(A, e.a_abs);
    J = std::max(J, e.j_abs);
  }
  double T = std::max(V / L.max_velocity, std::sqrt(A / L.max_acceleration));
  if (std::isfinite(L.max_jerk)) T = std::max(T, std::cbrt(J / L.max_jerk));
  return T;
}

std::vector<double> fractions(const std::vector<double>& u) {  // softmax with u_0 = 0
  std::vector<double> r(u.size() + 1);
  double m = 0;
  for (double x : u) m = std::max(m, x);
  double s = std::exp(-m);
  r[0] = std::exp(-m);
  for (std::size_t i = 0; i < u.size(); ++i) { r[i + 1] = std::exp(u[i] - m); s += r[i + 1]; }
  for (auto& x : r) x /= s;
  return r;
}

std::vector<double> logits(const std::vector<double>& r) {
  std::vector<double> u;
  for (std::size_t i = 1; i < r.size(); ++i) u.push_back(std::log(r[i] / r[0]));
  return u;
}
}  // namespace

std::vector<trajectory::JointLimits> smooth_limits(const Task& task) {
  auto L = task.limits;
  if (task.smooth_jerk)
    for (auto& l : L)
      if (!std::isfinite(l.max_jerk)) l.max_jerk = *task.smooth_jerk;
  return L;
}

MethodResult plan_smooth(const Task& task, const SmoothOptions& opt) {
  optim::detail::Stopwatch clock;
  const std::size_t n = task.waypoints.size(), nj = task.joints();
  const auto limits = smooth_limits(task);
  std::vector<std::vector<double>> Q(nj);
  for (std::size_t j = 0; j < nj; ++j)
    for (std::size_t k = 0; k < n; ++k) Q[j].push_back(task.waypoints[k][j]);

  // 1. Reference: the optimal timing of the N-waypoint scheme under the same limits.
  trajectory::TimeObjective obj(Q, limits);
  const auto box = optim::default_duration_box(obj, task.min_duration, task.max_duration);
  optim::CertifyOptions co;
  co.tolerance = task.certify_tolerance;
  const auto cert = optim::certify_optimum(obj, box.lower, box.upper, co);
  std::vector<double> t_ref;
  double reference = kInf;
  std::size_t evaluations = 0;
  if (cert.status == optim::Certificate::Status::Certified || cert.status == optim::Certificate::Status::Budget) {
    t_ref = cert.x;
    reference = cert.upper;
  } else if (cert.status == optim::Certificate::Status::Unsupported) {
    optim::Settings s = task.settings;
    s.iterations = std::max<std::size_t>(s.iterations, 200);
    const auto res = optim::Gkso(s).run(optim::TimeProblem(obj, box.lower, box.upper));
    evaluations += res.evaluations;
    if (std::isfinite(res.best_f)) { t_ref = res.best_x; reference = res.best_f; }
  }

  // 2. Initial shape from the reference (or equal fractions at rest when none is feasible).
  Shape sh;
  sh.n = n;
  if (!t_ref.empty()) {
    double T0 = 0;
    for (double t : t_ref) T0 += t;
    for (double t : t_ref) sh.r.push_back(t / T0);
    for (std::size_t j = 0; j < nj; ++j) {
      std::vector<double> st;
      for (std::size_t k = 1; k + 1 < n; ++k) {
        double v, a;
        trajectory::multipoint_junction_state(Q[j].data(), t_ref.data(), n, k, v, a);
        st.push_back(v * T0);
        st.push_back(a * T0 * T0);
      }
      sh.s.push_back(st);
    }
  } else {
    sh.r.assign(n - 1, 1.0 / static_cast<double>(n - 1));
    sh.s.assign(nj, std::vector<double>(2 * (n - 2), 0.0));
  }

  auto cycle = [&](const std::vector<double>& r, const std::vector<std::vector<double>>& S) {
    double T = 0;
    for (std::size_t j = 0; j < nj; ++j) T = std::max(T, joint_time(Q[j].data(), r, S[j].data(), n, limits[j]));
    return T;
  };
  // Inner: refine each joint's states for fractions r, starting from S (updated in place).
  auto refine_states = [&](const std::vector<double>& r, std::vector<std::vector<double>>& S, int budget) {
    double T = 0;
    for (std::size_t j = 0; j < nj; ++j) {
      if (S[j].empty()) { T = std::max(T, joint_time(Q[j].data(), r, nullptr, n, limits[j])); continue; }
      optim::NelderMeadOptions o;
      o.max_evaluations = budget;
      o.initial_step = 0.05 * (1 + std::abs(Q[j].back() - Q[j].front()));
      const auto res = optim::nelder_mead([&](const std::vector<double>& x) { return joint_time(Q[j].data(), r, x.data(), n, limits[j]); }, S[j], o);
      evaluations += static_cast<std::size_t>(res.evaluations);
      S[j] = res.x;
      T = std::max(T, res.f);
    }
    return T;
  };

  double best = cycle(sh.r, sh.s);
  for (int round = 0; round < opt.polish_rounds && n > 2; ++round) {
    best = std::min(best, refine_states(sh.r, sh.s, opt.inner_evaluations));
    if (n < 3) break;
    // Outer: the fractions, each evaluation warm-starting the states from the best so far.
    auto S_best = sh.s;
    optim::NelderMeadOptions o;
    o.max_evaluations = opt.outer_evaluations;
    o.initial_step = 0.2;
    const auto res = optim::nelder_mead(
        [&](const std::vector<double>& u) {
          auto S = S_best;
          const double T = refine_states(fractions(u), S, opt.inner_evaluations / 4);
          return T;
        },
        logits(sh.r), o);
    auto S = S_best;
    const auto r_new = fractions(res.x);
    const double T_new = refine_states(r_new, S, opt.inner_evaluations);
    if (T_new < best) {
      best = T_new;
      sh.r = r_new;
      sh.s = S;
    }
  }
  if (!std::isfinite(best))
    throw io::InputError("limits: the smooth method found no trajectory within the position ranges");

  // 3. Real time, exact verification, and tightening by a hair if rounding put a peak over a limit.
  MethodResult r;
  r.optimizer = "smooth";
  r.method = to_string(Method::Smooth);
  r.mode = Mode::Synchronized;
  double T = best * (1 + 1e-12);
  std::vector<trajectory::JointTrack> tracks;
  for (int attempt = 0; attempt < 20; ++attempt) {
    tracks.clear();
    bool ok = true;
    for (std::size_t j = 0; j < nj; ++j) {
      trajectory::JointTrack tr;
      for (std::size_t k = 0; k + 1 < n; ++k) {
        auto seg = shape_segment(Q[j].data(), sh.r, sh.s[j].data(), n, k);
        // scale σ → t = σ·T: c_i ← c_i / T^i
        double f = 1;
        for (int i = 0; i < 6; ++i) { seg.c[static_cast<std::size_t>(i)] /= f; f *= T; }
        seg.duration = sh.r[k] * T;
        ok = ok && trajectory::within_limits(seg, limits[j]);
        tr.segments.push_back(seg);
      }
      tracks.push_back(std::move(tr));
    }
    if (ok) break;
    T *= 1 + 1e-9;
  }
  r.trajectory = trajectory::Trajectory(std::move(tracks));
  const auto peaks = trajectory::exact_peaks(r.trajectory);
  std::vector<double> times;
  for (double f : sh.r) times.push_back(f * T);
  for (std::size_t j = 0; j < nj; ++j) {
    JointReport jr;
    jr.segment_times = times;
    for (double x : times) jr.total_time += x;
    jr.peaks = peaks[j];
    jr.optimum = reference;
    jr.gap = jr.total_time - reference;
    r.joints.push_back(jr);
  }
  r.total_time = r.trajectory.duration();
  r.optimum = reference;
  r.gap = r.total_time - reference;
  r.within_limits = true;
  for (std::size_t j = 0; j < nj; ++j) {
    const auto& p = peaks[j];
    const auto& L = limits[j];
    r.within_limits = r.within_limits && p.v_abs <= L.max_velocity && p.a_abs <= L.max_acceleration && p.j_abs <= L.max_jerk &&
                      p.q_min >= L.lower && p.q_max <= L.upper;
  }
  if (!r.within_limits) throw std::runtime_error("internal: the smooth trajectory fails the exact limit check");
  r.evaluations = evaluations;
  r.runtime_ms = clock.ms();
  return r;
}

}  // namespace armtraj::plan
