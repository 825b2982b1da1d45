#include "armtraj/scheme/smooth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include "armtraj/optim/certify.hpp"
#include "armtraj/optim/gkso.hpp"
#include "armtraj/optim/nelder_mead.hpp"
#include "armtraj/scheme/spline353.hpp"
#include "armtraj/scheme/stop.hpp"
#include "armtraj/trajectory/multipoint.hpp"
#include "optim/detail.hpp"

namespace armtraj::scheme {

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

/// `s` time-scaled by `k` ≥ 1: durations ×k, c_i ÷ k^i (velocity, acceleration, jerk peaks shrink by k, k², k³).
Solved time_scaled(const Solved& s, double k) {
  std::vector<trajectory::JointTrack> tracks;
  for (std::size_t j = 0; j < s.trajectory.joints(); ++j) {
    trajectory::JointTrack tr = s.trajectory.joint(j);
    for (auto& seg : tr.segments) {
      double f = 1;
      for (auto& c : seg.c) {
        c /= f;
        f *= k;
      }
      seg.duration *= k;
    }
    tracks.push_back(std::move(tr));
  }
  Solved out = s;
  out.trajectory = trajectory::Trajectory(std::move(tracks));
  for (auto& d : out.durations) d *= k;
  return out;
}

/// The stop trajectory as the smooth result: its peaks sit on the limits, so rounding may put one an ulp over;
/// it is slowed by 1e-12 relative steps until the exact check passes with no tolerance, as the quintics are.
Solved strictly_within(Solved stop, const std::vector<trajectory::JointLimits>& limits, double reference,
                       std::size_t evaluations) {
  const auto within = [&](const Solved& s) {
    for (std::size_t j = 0; j < s.trajectory.joints(); ++j)
      for (const auto& seg : s.trajectory.joint(j).segments)
        if (!trajectory::within_limits(seg, limits[j])) return false;
    return true;
  };
  Solved out = stop;
  for (int attempt = 1; attempt <= 20 && !within(out); ++attempt)
    out = time_scaled(stop, 1 + 1e-12 * attempt * attempt);
  out.reference = reference;
  out.evaluations += evaluations;
  return out;
}
}  // namespace

Smooth::Smooth(Input input, SmoothOptions options) : input_(std::move(input)), options_(options) {
  (void)trajectory::TimeObjective(input_.waypoints, input_.limits);  // validates waypoints and limits
}

Solved Smooth::solve(const SolveContext& context) const {
  const auto& opt = options_;
  const auto& Q = input_.waypoints;
  const auto& limits = input_.limits;
  const std::size_t n = input_.points(), nj = input_.joints();

  // 1. Reference: the optimal timing of the N-waypoint scheme under the same limits.
  const Spline353 reference_scheme(input_);
  const auto& tp = reference_scheme.time_problem();
  optim::CertifyOptions co;
  co.tolerance = context.certify_tolerance;
  // Certified for up to 4 waypoints; beyond, GKSO's best (the general certificate is too slow here).
  const auto cert = n <= 4 ? reference_scheme.certify(co) : optim::Certificate{};
  std::vector<double> t_ref;
  double reference = kInf;
  std::size_t evaluations = 0;
  if ((cert.status == optim::Certificate::Status::Certified || cert.status == optim::Certificate::Status::Budget) &&
      !cert.x.empty()) {
    t_ref = cert.x;
    reference = cert.upper;
  } else if (cert.status == optim::Certificate::Status::Unsupported) {
    optim::Settings s = context.settings;
    s.iterations = std::max<std::size_t>(s.iterations, 200);
    const auto res = optim::Gkso(s).run(tp);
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
  // 5. Never slower than stopping at every waypoint (a member of every C2 jerk-limited family through the waypoints):
  // when the stop trajectory is faster, or the search found nothing inside the ranges, it is the result.
  Solved stop = Stop(input_).solve(context);
  const double stop_cycle = std::accumulate(stop.durations.begin(), stop.durations.end(), 0.0);
  if (!std::isfinite(best) || stop_cycle <= best)
    return strictly_within(std::move(stop), limits, reference, evaluations);

  // 4. Real time, exact verification, and tightening by a hair if rounding put a peak over a limit.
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
  Solved res;
  res.trajectory = trajectory::Trajectory(std::move(tracks));
  for (double f : r) res.durations.push_back(f * T);
  res.reference = reference;
  res.evaluations = evaluations;
  return res;
}

}  // namespace armtraj::scheme
