#include "armtraj/plan/smooth.hpp"
#include "armtraj/util/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <random>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "../optim/detail.hpp"
#include "armtraj/io/error.hpp"
#include "armtraj/optim/certify.hpp"
#include "armtraj/optim/gkso.hpp"
#include "armtraj/optim/nelder_mead.hpp"
#include "armtraj/plan/bound.hpp"
#include "armtraj/trajectory/multipoint.hpp"

namespace armtraj::plan {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Knots of the piecewise quintic in normalised time: every waypoint span k is split into m pieces
/// of equal duration r_k/m. Knot g (0 ≤ g ≤ P = (n−1)m) is waypoint g/m when g mod m = 0 (position
/// fixed; velocity and acceleration free inside, zero at both ends); other knots have free position,
/// velocity and acceleration. A joint's state vector lists, for g = 1..P−1, (w, α) at waypoints and
/// (q, w, α) elsewhere (σ-units: w = dq/dσ, α = d²q/dσ²).
struct Layout {
  std::size_t n = 0, m = 1;
  [[nodiscard]] std::size_t pieces() const { return (n - 1) * m; }
  [[nodiscard]] std::size_t size() const { return 2 * (n - 2) + 3 * (n - 1) * (m - 1); }
  /// State of knot g: position, w, α.
  void knot(const double* q, const double* st, std::size_t g, double& p, double& w, double& a) const {
    const std::size_t P = pieces();
    if (g == 0 || g == P) {
      p = q[g / m];
      w = a = 0;
      return;
    }
    // offset of knot g in the state vector
    const std::size_t waypoint_knots = (g - 1) / m;  // knots 1..g−1 that are waypoints (2 states each)
    const std::size_t off = 3 * (g - 1) - waypoint_knots;
    if (g % m == 0) {
      p = q[g / m];
      w = st[off];
      a = st[off + 1];
    } else {
      p = st[off];
      w = st[off + 1];
      a = st[off + 2];
    }
  }
  [[nodiscard]] trajectory::Segment piece(const double* q, const std::vector<double>& r, const double* st,
                                          std::size_t g) const {
    double p0, w0, a0, p1, w1, a1;
    knot(q, st, g, p0, w0, a0);
    knot(q, st, g + 1, p1, w1, a1);
    return trajectory::quintic(p0, p1, w0, w1, a0, a1, r[g / m] / static_cast<double>(m));
  }
};

/// Shortest total time T for one joint's shape: σ-peaks V, A, J scale as 1/T, 1/T², 1/T³
/// (+∞ when the shape leaves the position range, which does not scale with T).
double joint_time(const Layout& lay, const double* q, const std::vector<double>& r, const double* st,
                  const trajectory::JointLimits& L) {
  double V = 0, A = 0, J = 0;
  for (std::size_t g = 0; g < lay.pieces(); ++g) {
    const auto e = trajectory::peaks(lay.piece(q, r, st, g), L.lower, L.upper);
    if (!e.in_range) return kInf;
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
  double mx = 0;
  for (double x : u) mx = std::max(mx, x);
  r[0] = std::exp(-mx);
  double s = r[0];
  for (std::size_t i = 0; i < u.size(); ++i) {
    r[i + 1] = std::exp(u[i] - mx);
    s += r[i + 1];
  }
  for (auto& x : r) x /= s;
  return r;
}

std::vector<double> logits(const std::vector<double>& r) {
  std::vector<double> u;
  for (std::size_t i = 1; i < r.size(); ++i) u.push_back(std::log(r[i] / r[0]));
  return u;
}

/// The same trajectory with every piece split in two (the halves of a quintic are quintics with
/// the midpoint state), so refinement starts exactly where the coarser family ended.
std::vector<double> split_states(const Layout& from, const double* q, const std::vector<double>& r, const double* st) {
  Layout to{from.n, 2 * from.m};
  std::vector<double> out;
  for (std::size_t g = 1; g < to.pieces(); ++g) {
    if (g % 2 == 0) {  // an old knot
      double p, w, a;
      from.knot(q, st, g / 2, p, w, a);
      if (g % to.m != 0) out.push_back(p);
      out.push_back(w);
      out.push_back(a);
    } else {  // midpoint of old piece (g − 1)/2
      const auto s = from.piece(q, r, st, (g - 1) / 2);
      const double h = s.duration / 2;
      out.push_back(s.position(h));
      out.push_back(s.velocity(h));
      out.push_back(s.acceleration(h));
    }
  }
  return out;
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
  std::vector<std::vector<double>> Q;
  for (std::size_t j = 0; j < nj; ++j) Q.push_back(joint_path(task, j));

  // 1. Reference: the optimal timing of the N-waypoint scheme under the same limits.
  const auto obj = time_objective(task, {}, limits);
  const auto box = optim::default_duration_box(obj, task.min_duration, task.max_duration);
  optim::CertifyOptions co;
  co.tolerance = task.certify_tolerance;
  // Certified for up to 4 waypoints; beyond, GKSO's best (the general certificate is too slow here).
  const auto cert = n <= 4 ? optim::certify_optimum(obj, box.lower, box.upper, co) : optim::Certificate{};
  std::vector<double> t_ref;
  double reference = kInf;
  std::size_t evaluations = 0;
  if ((cert.status == optim::Certificate::Status::Certified || cert.status == optim::Certificate::Status::Budget) &&
      !cert.x.empty()) {
    t_ref = cert.x;
    reference = cert.upper;
  } else if (cert.status == optim::Certificate::Status::Unsupported) {
    optim::Settings s = task.settings;
    s.iterations = std::max<std::size_t>(s.iterations, 200);
    const auto res = optim::Gkso(s).run(optim::TimeProblem(obj, box.lower, box.upper));
    evaluations += res.evaluations;
    if (std::isfinite(res.best_f)) {
      t_ref = res.best_x;
      reference = res.best_f;
    }
  }

  // 2. Initial shape (one quintic per span) from the reference, or equal fractions at rest.
  Layout lay{n, 1};
  std::vector<double> r;
  std::vector<std::vector<double>> S(nj);
  if (!t_ref.empty()) {
    double T0 = 0;
    for (double t : t_ref) T0 += t;
    for (double t : t_ref) r.push_back(t / T0);
    for (std::size_t j = 0; j < nj; ++j)
      for (std::size_t k = 1; k + 1 < n; ++k) {
        double v, a;
        trajectory::multipoint_junction_state(Q[j].data(), t_ref.data(), n, k, v, a);
        S[j].push_back(v * T0);
        S[j].push_back(a * T0 * T0);
      }
  } else {
    r.assign(n - 1, 1.0 / static_cast<double>(n - 1));
    for (auto& s : S) s.assign(lay.size(), 0.0);
  }

  auto cycle = [&](const Layout& L, const std::vector<double>& rr, const std::vector<std::vector<double>>& SS) {
    double T = 0;
    for (std::size_t j = 0; j < nj; ++j) T = std::max(T, joint_time(L, Q[j].data(), rr, SS[j].data(), limits[j]));
    return T;
  };
  // Inner: refine each joint's states for fractions rr (in place); returns the cycle time.
  auto refine_states = [&](const Layout& L, const std::vector<double>& rr, std::vector<std::vector<double>>& SS,
                           int budget) {
    double T = 0;
    for (std::size_t j = 0; j < nj; ++j) {
      if (SS[j].empty()) {
        T = std::max(T, joint_time(L, Q[j].data(), rr, nullptr, limits[j]));
        continue;
      }
      optim::NelderMeadOptions o;
      o.max_evaluations = budget;
      o.initial_step = 0.05 * (1 + std::abs(Q[j].back() - Q[j].front()));
      const auto res = optim::nelder_mead(
          [&](const std::vector<double>& x) { return joint_time(L, Q[j].data(), rr, x.data(), limits[j]); }, SS[j], o);
      evaluations += static_cast<std::size_t>(res.evaluations);
      SS[j] = res.x;
      T = std::max(T, res.f);
    }
    return T;
  };
  // Alternating refinement of the states (inner) and of the fractions (outer).
  auto optimise = [&](const Layout& L, double best) {
    for (int round = 0; round < opt.polish_rounds; ++round) {
      best = std::min(best, refine_states(L, r, S, opt.inner_evaluations));
      if (n < 3) break;
      const auto S0 = S;
      optim::NelderMeadOptions o;
      o.max_evaluations = opt.outer_evaluations;
      o.initial_step = 0.2;
      const auto res = optim::nelder_mead(
          [&](const std::vector<double>& u) {
            auto SS = S0;
            return refine_states(L, fractions(u), SS, opt.inner_evaluations / 4);
          },
          logits(r), o);
      auto SS = S0;
      const auto r_new = fractions(res.x);
      const double T_new = refine_states(L, r_new, SS, opt.inner_evaluations);
      if (T_new < best) {
        best = T_new;
        r = r_new;
        S = SS;
      }
    }
    return best;
  };

  double best = cycle(lay, r, S);
  if (n > 2) best = optimise(lay, best);
  // 3. Richer family: two quintic pieces per span, starting from the same trajectory.
  for (int level = 0; level < opt.refinements && n > 2; ++level) {
    for (std::size_t j = 0; j < nj; ++j) S[j] = split_states(lay, Q[j].data(), r, S[j].data());
    lay.m *= 2;
    best = optimise(lay, cycle(lay, r, S));
  }
  if (!std::isfinite(best))
    throw io::InputError("limits: the smooth method found no trajectory within the position ranges");

  // 4. Real time, exact verification, and tightening by a hair if rounding put a peak over a limit.
  MethodResult res;
  res.optimizer = "smooth";
  res.method = to_string(Method::Smooth);
  res.mode = Mode::Synchronized;
  double T = best * (1 + 1e-12);
  std::vector<trajectory::JointTrack> tracks;
  for (int attempt = 0; attempt < 20; ++attempt) {
    tracks.clear();
    bool ok = true;
    for (std::size_t j = 0; j < nj; ++j) {
      trajectory::JointTrack tr;
      for (std::size_t g = 0; g < lay.pieces(); ++g) {
        auto seg = lay.piece(Q[j].data(), r, S[j].data(), g);
        double f = 1;  // σ → t = σ·T: c_i ← c_i / T^i
        for (std::size_t i = 0; i < 6; ++i) {
          seg.c[i] /= f;
          f *= T;
        }
        seg.duration *= T;
        ok = ok && trajectory::within_limits(seg, limits[j]);
        tr.segments.push_back(seg);
      }
      tracks.push_back(std::move(tr));
    }
    if (ok) break;
    T *= 1 + 1e-9;
  }
  res.trajectory = trajectory::Trajectory(std::move(tracks));
  const auto peaks = trajectory::exact_peaks(res.trajectory);
  std::vector<double> times;
  for (double f : r) times.push_back(f * T);
  for (std::size_t j = 0; j < nj; ++j) {
    JointReport jr;
    jr.segment_times = times;
    for (double x : times) jr.total_time += x;
    jr.peaks = peaks[j];
    jr.optimum = jr.gap = std::numeric_limits<double>::quiet_NaN();  // no certificate for this family
    res.joints.push_back(jr);
  }
  res.total_time = res.trajectory.duration();
  res.optimum = res.gap = std::numeric_limits<double>::quiet_NaN();
  res.reference = reference;
  res.within_limits = peaks_within(peaks, limits, 0.0);
  if (!res.within_limits) throw std::runtime_error("internal: the smooth trajectory fails the exact limit check");
  res.evaluations = evaluations;
  res.runtime_ms = clock.ms();
  return res;
}

Task random_smooth_task(std::uint64_t seed) {
  std::mt19937_64 g(seed);
  Task t = paper_task();
  t.name = fmt::format("random_{}", seed);
  const auto n = std::uniform_int_distribution<std::size_t>(4, 8)(g);
  t.waypoints.clear();
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<double> w;
    for (const auto& j : t.robot.joints)
      w.push_back(std::uniform_real_distribution<double>(0.8 * j.lower, 0.8 * j.upper)(g));
    t.waypoints.push_back(w);
  }
  for (auto& l : t.limits) {
    l.max_velocity = std::uniform_real_distribution<double>(0.5, 3)(g);
    l.max_acceleration = std::uniform_real_distribution<double>(0.5, 4)(g);
  }
  t.smooth_jerk = std::uniform_real_distribution<double>(5, 40)(g);
  t.baseline_durations.clear();
  t.max_duration = 30;
  t.method = Method::Smooth;
  return t;
}

std::vector<SmoothStudyRow> smooth_study(const SmoothStudyOptions& opt,
                                         const std::function<void(const std::string&)>& progress) {
  std::vector<SmoothStudyRow> rows(opt.tasks);
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex mu;
  std::exception_ptr error;
  auto worker = [&]() {
    try {
      for (std::size_t i = next++; i < opt.tasks; i = next++) {
        const Task t = random_smooth_task(opt.seed + i);
        const auto r = plan_smooth(t, opt.smooth);
        rows[i] = {i,
                   t.waypoints.size(),
                   r.total_time,
                   r.reference,
                   physical_lower_bound(t).cycle,
                   r.runtime_ms,
                   r.within_limits};
        const std::size_t d = ++done;
        if (progress && (d % 50 == 0 || d == opt.tasks)) {
          std::lock_guard<std::mutex> lk(mu);
          progress(fmt::format("{} / {} tasks", d, opt.tasks));
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> lk(mu);
      if (!error) error = std::current_exception();
      next = opt.tasks;
    }
  };
  util::run_workers(opt.jobs, worker);
  if (error) std::rethrow_exception(error);
  return rows;
}

}  // namespace armtraj::plan
