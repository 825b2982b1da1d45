#include "armtraj/scheme/topp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "armtraj/error.hpp"
#include "armtraj/util/interrupt.hpp"

namespace armtraj::scheme {

/// One linear inequality on a grid point's (u, x): α u + β x ≤ γ (eq. 17.3).
struct Topp::Row {
  double alpha, beta, gamma;
};

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
/// x = ṡ² above this is treated as unbounded (no joint moves along the path there).
constexpr double kMaxX = 1e30;

/// A line u = p + m·x bounding u from above or below.
struct Line {
  double p, m;
  [[nodiscard]] double at(double x) const { return p + m * x; }
};

/// The set {(u, x)} of one stage as bounds on u per x, and x ∈ [lo, hi]: h(x) = min upper − max lower is concave
/// and piecewise linear, so its feasible x form an interval whose ends Newton's method on h finds in a few steps.
struct Envelope {
  std::vector<Line> up, low;
  double lo = 0, hi = kInf;
  bool empty = false;

  void add(double alpha, double beta, double gamma) {
    if (std::abs(alpha) <= 1e-12 * std::max(1.0, std::abs(beta))) {  // a bound on x alone: β x ≤ γ
      if (beta > 0)
        hi = std::min(hi, gamma / beta);
      else if (beta < 0)
        lo = std::max(lo, gamma / beta);
      else if (gamma < -1e-12)
        empty = true;
      return;
    }
    (alpha > 0 ? up : low).push_back({gamma / alpha, -beta / alpha});
  }

  /// h(x) and its slope on the side `dir` (−1 left, +1 right); `u_up`, `u_low`: the two envelopes at x.
  double h(double x, int dir, double& slope, double& u_up, double& u_low) const {
    u_up = kInf, u_low = -kInf;
    double m_up = 0, m_low = 0;
    for (const auto& l : up) {
      const double v = l.at(x);
      if (v < u_up - 1e-12 * (1 + std::abs(v)) || (v <= u_up + 1e-12 * (1 + std::abs(v)) && dir * l.m < dir * m_up))
        u_up = std::min(u_up, v), m_up = l.m;
    }
    for (const auto& l : low) {
      const double v = l.at(x);
      if (v > u_low + 1e-12 * (1 + std::abs(v)) || (v >= u_low - 1e-12 * (1 + std::abs(v)) && dir * l.m > dir * m_low))
        u_low = std::max(u_low, v), m_low = l.m;
    }
    slope = m_up - m_low;
    return u_up - u_low;
  }

  [[nodiscard]] bool feasible(double h, double u_up, double u_low) const {
    if (!std::isfinite(h)) return h > 0;
    return h >= -1e-10 * (1 + std::abs(u_up) + std::abs(u_low));
  }

  /// The end of the feasible x-interval on side `dir` (+1 its upper end, −1 its lower end); false when empty.
  bool end(int dir, double& x) const {
    if (empty || lo > hi || (dir > 0 && !std::isfinite(hi))) return false;
    x = dir > 0 ? hi : lo;
    for (int it = 0; it < 200; ++it) {
      double slope = 0, u_up = 0, u_low = 0;
      const double v = h(x, -dir, slope, u_up, u_low);
      if (feasible(v, u_up, u_low)) return true;
      // Moving inwards (towards −dir) h changes at rate −dir·slope; h concave: if it does not grow, nothing inside
      // does.
      if (!(-dir * slope > 0)) return false;
      const double next = x - v / slope;
      if (dir > 0 ? next < lo : next > hi) {
        if (x == (dir > 0 ? lo : hi)) return false;
        x = dir > 0 ? lo : hi;
        continue;
      }
      if (next == x) return false;
      x = next;
    }
    return false;
  }
};

/// Natural cubic spline second derivatives at the knots (tridiagonal system, Thomas algorithm).
std::vector<double> natural_spline(const std::vector<double>& s, const std::vector<double>& y) {
  const std::size_t n = s.size();
  std::vector<double> M(n, 0.0);
  if (n < 3) return M;
  std::vector<double> diag(n), rhs(n), upper(n);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double h0 = s[k] - s[k - 1], h1 = s[k + 1] - s[k];
    diag[k] = 2 * (h0 + h1);
    upper[k] = h1;
    rhs[k] = 6 * ((y[k + 1] - y[k]) / h1 - (y[k] - y[k - 1]) / h0);
    if (k > 1) {
      const double w = h0 / diag[k - 1];
      diag[k] -= w * upper[k - 1];
      rhs[k] -= w * rhs[k - 1];
    }
  }
  for (std::size_t k = n - 2; k >= 1; --k) {
    M[k] = (rhs[k] - (k + 2 < n ? upper[k] * M[k + 1] : 0.0)) / diag[k];
    if (k == 1) break;
  }
  return M;
}

/// The cubic of one spline segment as a polynomial in τ = s − s_k on [0, h].
trajectory::Segment spline_piece(double y0, double y1, double M0, double M1, double h) {
  trajectory::Segment seg;
  seg.c = {y0, (y1 - y0) / h - h * (2 * M0 + M1) / 6, M0 / 2, (M1 - M0) / (6 * h), 0, 0};
  seg.duration = h;
  return seg;
}
}  // namespace

Topp::Topp(Input input, ToppOptions options) : input_(std::move(input)), options_(options) {
  const std::size_t n = input_.joints(), points = input_.points();
  if (n == 0 || points < 2) throw std::invalid_argument("topp: at least one joint and two waypoints expected");
  for (const auto& l : input_.limits) l.validate();
  if (!input_.start.empty() || !input_.end.empty())
    throw InputError("method topp plans from rest to rest; use method smooth for moving start or end states", "method");
  for (std::size_t j = 0; j < n; ++j)
    if (std::isfinite(input_.limits[j].max_jerk))
      throw InputError(fmt::format("limits: joint {} has a jerk limit ({} rad/s^3) but method topp has none (its "
                                   "acceleration may jump); use method smooth, or remove the jerk limit",
                                   j + 1, input_.limits[j].max_jerk),
                       "method");
  knots_.assign(points, 0.0);
  for (std::size_t k = 0; k + 1 < points; ++k) {
    double h = 0;
    for (std::size_t j = 0; j < n; ++j)
      h = std::max(h, std::abs(input_.waypoints[j][k + 1] - input_.waypoints[j][k]) / input_.limits[j].max_velocity);
    if (!(h > 1e-9))
      throw InputError(fmt::format("waypoints: waypoints {} and {} are the same configuration; method topp follows a "
                                   "path through distinct waypoints (remove the repeat, or use a dwell with smooth)",
                                   k + 1, k + 2),
                       "waypoints");
    knots_[k + 1] = knots_[k] + h;
  }
  for (std::size_t j = 0; j < n; ++j) second_.push_back(natural_spline(knots_, input_.waypoints[j]));
  check_range();
  // The grid: stages in proportion to each segment's length, every waypoint on a grid point.
  const std::size_t total = std::max(options_.stages, kMinStagesPerSegment * (points - 1));
  for (std::size_t k = 0; k + 1 < points; ++k) {
    const double h = knots_[k + 1] - knots_[k];
    const auto m = std::max(kMinStagesPerSegment,
                            static_cast<std::size_t>(std::lround(static_cast<double>(total) * h / knots_.back())));
    waypoint_points_.push_back(grid_.size());
    for (std::size_t i = 0; i < m; ++i)
      grid_.push_back(knots_[k] + h * static_cast<double>(i) / static_cast<double>(m));
  }
  waypoint_points_.push_back(grid_.size());
  grid_.push_back(knots_.back());
  const std::size_t g = grid_.size();
  q_.resize(g * n), qs_.resize(g * n), qss_.resize(g * n);
  for (std::size_t i = 0; i < g; ++i) path(grid_[i], &q_[i * n], &qs_[i * n], &qss_[i * n]);
  const auto& model = input_.model;
  if (!model.dynamics) return;
  for (std::size_t k = 0; k + 1 < points; ++k)
    if (!model.segment(k) || model.segment(k)->dof() != n)
      throw std::invalid_argument("topp: a dynamics model of the group's joints expected");
  if (model.torque_limits.size() != n) throw std::invalid_argument("topp: one torque limit per joint");
  for (int side = 0; side < 2; ++side) ta_[side].resize(g * n), tb_[side].resize(g * n), tc_[side].resize(g * n);
  // Side 0 under the model of the segment each grid point starts a stage of, side 1 a copy except at the waypoints
  // where the model changes (the stage before ends under the previous one).
  for (std::size_t k = 0; k + 1 < points; ++k)
    for (std::size_t i = waypoint_points_[k]; i < waypoint_points_[k + 1] + (k + 2 == points ? 1 : 0); ++i)
      model.segment(k)->path_torque(&q_[i * n], &qs_[i * n], &qss_[i * n], &ta_[0][i * n], &tb_[0][i * n],
                                    &tc_[0][i * n]);
  ta_[1] = ta_[0], tb_[1] = tb_[0], tc_[1] = tc_[0];
  for (std::size_t k = 1; k + 1 < points; ++k) {
    const std::size_t i = waypoint_points_[k];
    if (model.segment(k - 1) != model.segment(k))
      model.segment(k - 1)->path_torque(&q_[i * n], &qs_[i * n], &qss_[i * n], &ta_[1][i * n], &tb_[1][i * n],
                                        &tc_[1][i * n]);
  }
}

void Topp::path(double s, double* q, double* qs, double* qss) const {
  const auto it = std::upper_bound(knots_.begin(), knots_.end() - 1, s);
  const auto k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - knots_.begin() - 1));
  const double h = knots_[k + 1] - knots_[k], t = s - knots_[k];
  for (std::size_t j = 0; j < input_.joints(); ++j) {
    const auto seg =
        spline_piece(input_.waypoints[j][k], input_.waypoints[j][k + 1], second_[j][k], second_[j][k + 1], h);
    q[j] = seg.position(t), qs[j] = seg.velocity(t), qss[j] = seg.acceleration(t);
  }
}

void Topp::check_range() const {
  for (std::size_t j = 0; j < input_.joints(); ++j)
    for (std::size_t k = 0; k + 1 < knots_.size(); ++k) {
      const auto e = trajectory::extrema(spline_piece(input_.waypoints[j][k], input_.waypoints[j][k + 1], second_[j][k],
                                                      second_[j][k + 1], knots_[k + 1] - knots_[k]));
      const auto& L = input_.limits[j];
      if (e.q_min < L.lower || e.q_max > L.upper)
        throw InputError(fmt::format("waypoints: the spline path of method topp leaves joint {}'s range [{}, {}] "
                                     "between waypoints {} and {} (reaches {:.6g}); use method smooth, which stays "
                                     "between its waypoints",
                                     j + 1, L.lower, L.upper, k + 1, k + 2, e.q_min < L.lower ? e.q_min : e.q_max),
                         "waypoints");
    }
}

std::vector<Topp::Row> Topp::rows(std::size_t i, int side, double scale, double& x_max) const {
  const std::size_t n = input_.joints();
  const double* qs = &qs_[i * n];
  const double* qss = &qss_[i * n];
  std::vector<Row> r;
  r.reserve(4 * n);
  x_max = kInf;
  for (std::size_t j = 0; j < n; ++j) {  // |q′| √x ≤ v (eq. 17.1)
    const double v = scale * input_.limits[j].max_velocity;
    if (qs[j] != 0) x_max = std::min(x_max, v * v / (qs[j] * qs[j]));
  }
  for (std::size_t j = 0; j < n; ++j) {  // |q′u + q″x| ≤ a (eq. 17.1)
    const double a = scale * input_.limits[j].max_acceleration;
    r.push_back({qs[j], qss[j], a});
    r.push_back({-qs[j], -qss[j], a});
  }
  if (!input_.model.dynamics) return r;
  const auto& dyn = *input_.model.dynamics;  // friction is the robot's, whatever the payload
  for (std::size_t j = 0; j < n; ++j) {      // |a u + b x + c + friction| ≤ τ_max (eq. 17.2–17.3)
    const double limit = scale * (1 - options_.torque_margin) * input_.model.torque_limits[j];
    if (!std::isfinite(limit)) continue;
    const double a = ta_[side][i * n + j], b = tb_[side][i * n + j], c = tc_[side][i * n + j];
    const double coulomb = dyn.coulomb(j), k = dyn.viscous(j) * qs[j];
    // Viscous k√x over x ∈ [0, X]: between the chord k x/√X and the tangent k(x + X)/(2√X) at X (which is which
    // depends on the sign of k).
    double chord = 0, tangent_slope = 0, tangent_offset = 0;
    const double X = qs[j] != 0 ? std::min(x_max, std::pow(scale * input_.limits[j].max_velocity / qs[j], 2)) : 0;
    if (k != 0 && X > 0 && std::isfinite(X))
      chord = k / std::sqrt(X), tangent_slope = k / (2 * std::sqrt(X)), tangent_offset = k * std::sqrt(X) / 2;
    const bool up_is_tangent = k > 0;
    r.push_back(
        {a, b + (up_is_tangent ? tangent_slope : chord), limit - c - coulomb - (up_is_tangent ? tangent_offset : 0)});
    r.push_back(
        {-a, -b - (up_is_tangent ? chord : tangent_slope), limit + c - coulomb + (up_is_tangent ? 0 : tangent_offset)});
  }
  return r;
}

std::vector<Topp::Row> Topp::stage_rows(std::size_t i, double scale, double& x_max) const {
  // Stage i keeps u constant: its limits at s_i hold for (u, x_i), and those at s_{i+1} for (u, x_i + 2Δu), which is
  // linear in (u, x_i) too: (α + 2Δβ) u + β x_i ≤ γ (TOPP-RA checks the first only).
  auto r = rows(i, 0, scale, x_max);
  double x_max_end = 0;
  const double two_delta = 2 * (grid_[i + 1] - grid_[i]);
  for (const auto& e : rows(i + 1, 1, scale, x_max_end)) r.push_back({e.alpha + two_delta * e.beta, e.beta, e.gamma});
  return r;
}

ToppProfile Topp::profile(const std::vector<double>& scale) const {
  const std::size_t g = grid_.size();
  if (!scale.empty() && scale.size() + 1 != g) throw std::invalid_argument("topp: one scale per stage");
  const auto scale_at = [&](std::size_t i) { return scale.empty() ? 1.0 : scale[i]; };
  std::vector<double> x_max(g), K_lo(g, 0.0), K_hi(g, 0.0);
  // Stage i's (u, x) set with its target x_{i+1} ∈ K_{i+1} (eq. 17.4), kept for the forward pass.
  std::vector<Envelope> E(g - 1);
  const auto envelope = [&](std::size_t i) -> const Envelope& {
    Envelope& e = E[i];
    const auto rows = stage_rows(i, scale_at(i), x_max[i]);
    e.up.reserve(rows.size() + 1), e.low.reserve(rows.size() + 1);
    e.hi = std::min(x_max[i], kMaxX);
    for (const auto& r : rows) e.add(r.alpha, r.beta, r.gamma);
    const double two_delta = 2 * (grid_[i + 1] - grid_[i]);  // x_{i+1} = x_i + 2Δ u
    e.up.push_back({K_hi[i + 1] / two_delta, -1 / two_delta});
    e.low.push_back({K_lo[i + 1] / two_delta, -1 / two_delta});
    return e;
  };
  // Backward: K_N = {0} (at rest), K_i = the x from which a feasible u reaches K_{i+1}.
  for (std::size_t i = g - 1; i-- > 0;) {
    const Envelope& e = envelope(i);
    if (!e.end(+1, K_hi[i]) || !e.end(-1, K_lo[i]) || (i == 0 && K_lo[0] > 1e-12 * (1 + K_hi[0]))) {
      const auto k = static_cast<std::size_t>(std::upper_bound(waypoint_points_.begin(), waypoint_points_.end(), i) -
                                              waypoint_points_.begin());
      throw InputError(fmt::format("limits: no timing of method topp's path satisfies the limits between waypoints "
                                   "{} and {} (at path parameter s = {:.6g} of {:.6g}): the motors cannot move the arm "
                                   "along it there",
                                   k, k + 1, grid_[i], grid_.back()),
                       "limits");
    }
  }
  // Forward: from rest, the largest u that keeps x_{i+1} controllable.
  ToppProfile p;
  p.s = grid_;
  p.waypoint_points = waypoint_points_;
  p.x.assign(g, 0.0);
  p.u.assign(g - 1, 0.0);
  for (std::size_t i = 0; i + 1 < g; ++i) {
    const Envelope& e = E[i];
    double slope = 0, u_up = 0, u_low = 0;
    e.h(p.x[i], +1, slope, u_up, u_low);
    const double two_delta = 2 * (grid_[i + 1] - grid_[i]);
    const double next =
        i + 2 == g ? 0.0 : std::clamp(p.x[i] + two_delta * std::max(u_up, u_low), K_lo[i + 1], K_hi[i + 1]);
    p.x[i + 1] = std::max(0.0, next);
    p.u[i] = (p.x[i + 1] - p.x[i]) / two_delta;
    const double speed = std::sqrt(p.x[i]) + std::sqrt(p.x[i + 1]);
    if (!(speed > 0)) throw std::runtime_error("internal: topp stalls on its path");
    p.duration += two_delta / speed;
  }
  return p;
}

trajectory::Trajectory Topp::timed(const ToppProfile& p, std::vector<double>& durations) const {
  const std::size_t n = input_.joints(), g = p.s.size();
  std::vector<trajectory::JointTrack> tracks(n);
  for (auto& t : tracks) t.segments.reserve(g - 1);
  durations.assign(input_.points() - 1, 0.0);
  std::size_t segment = 0;
  for (std::size_t i = 0; i + 1 < g; ++i) {
    while (segment + 2 < waypoint_points_.size() && i >= waypoint_points_[segment + 1]) ++segment;
    const double r0 = std::sqrt(p.x[i]), r1 = std::sqrt(p.x[i + 1]);
    const double dt = 2 * (p.s[i + 1] - p.s[i]) / (r0 + r1);
    durations[segment] += dt;
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t a = i * n + j, b = (i + 1) * n + j;
      tracks[j].segments.push_back(trajectory::quintic(q_[a], q_[b], qs_[a] * r0, qs_[b] * r1,
                                                       qs_[a] * p.u[i] + qss_[a] * p.x[i],
                                                       qs_[b] * p.u[i] + qss_[b] * p.x[i + 1], dt));
    }
  }
  return trajectory::Trajectory(std::move(tracks));
}

std::vector<double> Topp::excess(const ToppProfile& p, const trajectory::Trajectory& t,
                                 const std::vector<double>& durations) const {
  const std::size_t stages = p.s.size() - 1;
  std::vector<double> over(stages, 1.0);
  for (std::size_t j = 0; j < input_.joints(); ++j) {
    const auto& L = input_.limits[j];
    for (std::size_t i = 0; i < stages; ++i) {
      const auto e = trajectory::extrema(t.joint(j).segments[i]);
      // Over by more than the 1e-9 (relative) the planner's exact check allows: the grid points meet their limits to
      // rounding.
      const double r = std::max(e.v_abs / L.max_velocity, e.a_abs / L.max_acceleration);
      if (r > 1 + 1e-9) over[i] = std::max(over[i], r);
    }
  }
  if (input_.model.violations) {
    std::vector<double> ends(stages);
    double sum = 0;
    for (std::size_t i = 0; i < stages; ++i) ends[i] = sum += t.joint(0).segments[i].duration;
    for (const auto& span : input_.model.violations(t, durations)) {
      auto i = static_cast<std::size_t>(std::lower_bound(ends.begin(), ends.end(), span[0]) - ends.begin());
      for (; i < stages; ++i) {
        over[i] = std::max(over[i], 1 / options_.tighten);
        if (ends[i] >= span[1]) break;
      }
    }
  }
  return over;
}

Solved Topp::solve(const SolveContext&) const {
  const std::size_t stages = grid_.size() - 1;
  std::vector<double> scale(stages, 1 - options_.margin);
  Solved out;
  for (int round = 0;; ++round) {
    util::interruption_point();
    const ToppProfile p = profile(scale);
    out.trajectory = timed(p, out.durations);
    out.evaluations += stages;
    const auto over = excess(p, out.trajectory, out.durations);
    if (std::all_of(over.begin(), over.end(), [](double r) { return r == 1; }) || round == options_.rounds) break;
    // A limit fails between grid points: the stage and its neighbours (whose grid points time it) get their limits
    // scaled down by the excess, and the margin once more.
    std::vector<double> factor(stages, 1.0);
    for (std::size_t i = 0; i < stages; ++i)
      if (over[i] > 1)
        for (std::size_t k = i > 0 ? i - 1 : 0; k <= i + 1 && k < stages; ++k)
          factor[k] = std::min(factor[k], (1 - options_.margin) / over[i]);
    for (std::size_t k = 0; k < stages; ++k) scale[k] *= factor[k];
  }
  // What still fails the joint boxes: the uniform slow-down that brings every peak within (v ∝ 1/k, a ∝ 1/k²).
  double k = 1;
  for (std::size_t j = 0; j < input_.joints(); ++j) {
    const auto& L = input_.limits[j];
    for (const auto& seg : out.trajectory.joint(j).segments) {
      const auto e = trajectory::extrema(seg);
      if (e.q_min < L.lower || e.q_max > L.upper)
        throw InputError(fmt::format("waypoints: method topp's timed path leaves joint {}'s range [{}, {}]; use method "
                                     "smooth",
                                     j + 1, L.lower, L.upper),
                         "waypoints");
      k = std::max({k, e.v_abs / L.max_velocity, std::sqrt(e.a_abs / L.max_acceleration)});
    }
  }
  if (k > 1) {
    k *= 1 + 1e-12;
    out.trajectory = out.trajectory.scaled_in_time(k);
    for (auto& d : out.durations) d *= k;
  }
  return out;
}

}  // namespace armtraj::scheme
