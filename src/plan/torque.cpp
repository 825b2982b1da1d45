#include "armtraj/plan/torque.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace armtraj::plan {

namespace {
/// Joint j's position, velocity and acceleration over [t − r, t + r] (inside one of its segments or its hold),
/// as centre ± radius: the Taylor expansion of the segment's polynomial at t, exact for degree ≤ 5, each term
/// bounded by its magnitude at r (eq. 16.7).
struct StateBox {
  std::array<double, 3> centre{}, radius{};
};

StateBox state_box(const trajectory::Trajectory& traj, std::size_t j, double t, double r) {
  StateBox b;
  const auto& segs = traj.joint(j).segments;
  if (segs.empty()) return b;
  const auto [s, tau] = traj.locate(j, t);
  if (!s) {
    b.centre[0] = segs.back().position(segs.back().duration);
    return b;
  }
  const auto& c = s->c;
  const double d[6] = {
      s->position(tau), s->velocity(tau), s->acceleration(tau), s->jerk(tau), 24 * c[4] + 120 * c[5] * tau, 120 * c[5]};
  constexpr double inv_factorial[6] = {1, 1, 0.5, 1.0 / 6, 1.0 / 24, 1.0 / 120};
  for (int o = 0; o < 3; ++o) {
    double rad = 0, rk = 1;
    for (int k = o + 1; k < 6; ++k) {
      rk *= r;
      rad += std::abs(d[k]) * rk * inv_factorial[k - o];
    }
    b.centre[o] = d[o];
    b.radius[o] = rad * (1 + 1e-12) + 1e-15 * std::abs(d[o]);  // the rounding of the sums above
  }
  return b;
}

const robot::Dynamics& phase_at(const std::vector<TorquePhase>& phases, double t) {
  std::size_t k = 0;
  while (k + 1 < phases.size() && phases[k + 1].from <= t) ++k;
  return *phases[k].dynamics;
}

/// The recursion of certify_torque over one box.
class Certifier {
 public:
  Certifier(const std::vector<TorquePhase>& phases, const trajectory::Trajectory& traj, const std::vector<double>& lim,
            const TorqueOptions& o, TorqueReport& rep)
      : phases_(phases), traj_(traj), limits_(lim), options_(o), rep_(rep), n_(lim.size()) {
    for (auto* v : {&qlo_, &qhi_, &vlo_, &vhi_, &alo_, &ahi_, &tlo_, &thi_, &tau_}) v->resize(n_);
  }

  void box(double a, double b, int depth) {
    const robot::Dynamics& dyn = phase_at(phases_, a);
    const double m = 0.5 * (a + b), r = 0.5 * (b - a);
    for (std::size_t j = 0; j < n_; ++j) {
      const StateBox s = state_box(traj_, j, m, r);
      qlo_[j] = s.centre[0] - s.radius[0], qhi_[j] = s.centre[0] + s.radius[0];
      vlo_[j] = s.centre[1] - s.radius[1], vhi_[j] = s.centre[1] + s.radius[1];
      alo_[j] = s.centre[2] - s.radius[2], ahi_[j] = s.centre[2] + s.radius[2];
    }
    dyn.torque_bounds({qlo_.data(), qhi_.data()}, {vlo_.data(), vhi_.data()}, {alo_.data(), ahi_.data()}, tlo_.data(),
                      thi_.data());
    ++rep_.boxes;
    // A joint over its limit at the box centre is a violation: bisecting cannot prove it away. Bisect only where the
    // enclosure crosses a limit that the centre keeps (unproven so far).
    bool split = false;
    for (std::size_t j = 0; j < n_; ++j) {
      if (!(std::max(-tlo_[j], thi_[j]) > limits_[j])) continue;
      if (centre_over(j, m)) {
        record_bounds();
        span(a, b);
        return;
      }
      split = true;
    }
    if (split && depth < options_.max_depth) {
      box(a, m, depth + 1);
      box(m, b, depth + 1);
      return;
    }
    for (std::size_t j = 0; j < n_; ++j)
      if (std::max(-tlo_[j], thi_[j]) > limits_[j]) {
        over(j, m, std::max(-tlo_[j], thi_[j]), false);
        span(a, b);
      }
    record_bounds();
  }

  /// A point sample: the peaks, and a violation when over a limit.
  void sample(double t) {
    const auto& tau = torque_at(t);
    for (std::size_t j = 0; j < n_; ++j) {
      auto& J = rep_.joints[j];
      if (std::abs(tau[j]) > J.peak) J.peak = std::abs(tau[j]), J.peak_time = t;
      if (std::abs(tau[j]) > limits_[j]) {
        over(j, t, std::abs(tau[j]), true);
        span(t, t);
      }
    }
  }

 private:
  /// τ at time t under its phase's model (into tau_, reused).
  const std::vector<double>& torque_at(double t) {
    const auto s = traj_.at(t);
    phase_at(phases_, t).inverse_dynamics(s.q.data(), s.qd.data(), s.qdd.data(), tau_.data());
    return tau_;
  }
  /// Adds [a, b] to the report's spans, merged with the last one where they touch.
  void span(double a, double b) {
    auto& s = rep_.spans;
    if (!s.empty() && (a <= s.back()[1] || s.size() >= kMaxSpans))
      s.back()[1] = std::max(s.back()[1], b);
    else
      s.push_back({a, b});
  }
  void record_bounds() {
    for (std::size_t j = 0; j < n_; ++j)
      rep_.joints[j].bound = std::max(rep_.joints[j].bound, std::max(-tlo_[j], thi_[j]));
  }
  /// True (and recorded) when joint j's torque at t is over its limit.
  bool centre_over(std::size_t j, double t) {
    const auto& tau = torque_at(t);
    if (!(std::abs(tau[j]) > limits_[j])) return false;
    over(j, t, std::abs(tau[j]), true);
    return true;
  }
  /// Records the worst finding: a sampled excess beats an unproven bound; larger excess ratios beat smaller.
  void over(std::size_t j, double t, double value, bool sampled) {
    rep_.within = false;
    const double ratio = value / limits_[j];
    if (sampled < worst_sampled_ || (sampled == worst_sampled_ && ratio <= worst_ratio_)) return;
    worst_sampled_ = sampled, worst_ratio_ = ratio;
    const char* unit = j < options_.prismatic.size() && options_.prismatic[j] ? "N" : "N m";
    const std::string name = j < options_.names.size() ? options_.names[j] : fmt::format("joint {}", j + 1);
    rep_.violation = sampled ? fmt::format("{}: |tau| {:.6g} {} > limit {:.6g} {} at t = {:.6f} s", name, value, unit,
                                           limits_[j], unit, t)
                             : fmt::format(
                                   "{}: not proven within its limit {:.6g} {} near t = {:.6f} s (bound "
                                   "{:.6g}, no sample over it)",
                                   name, limits_[j], unit, t, value);
  }

  const std::vector<TorquePhase>& phases_;
  const trajectory::Trajectory& traj_;
  const std::vector<double>& limits_;
  const TorqueOptions& options_;
  TorqueReport& rep_;
  std::size_t n_;
  std::vector<double> qlo_, qhi_, vlo_, vhi_, alo_, ahi_, tlo_, thi_, tau_;
  bool worst_sampled_ = false;
  double worst_ratio_ = 0;
};
}  // namespace

TorqueReport certify_torque(const std::vector<TorquePhase>& phases, const trajectory::Trajectory& traj,
                            const std::vector<double>& limits, const TorqueOptions& options) {
  if (phases.empty() || !phases.front().dynamics || phases.front().from != 0)
    throw std::invalid_argument("certify_torque: the first phase must start at 0");
  if (limits.size() != traj.joints() || phases.front().dynamics->dof() != traj.joints())
    throw std::invalid_argument("certify_torque: one limit per joint and a model of the trajectory's robot expected");
  if (!(options.step > 0)) throw std::invalid_argument("certify_torque: step must be > 0");
  TorqueReport rep;
  rep.joints.resize(limits.size());
  for (std::size_t j = 0; j < limits.size(); ++j) rep.joints[j].limit = limits[j];
  rep.sample_step = options.step;
  // Boxes never cross a piece end of any joint nor a phase change: the states are polynomial inside each.
  std::vector<double> cuts = traj.knots();
  for (const auto& p : phases)
    if (p.from > 0 && p.from < traj.duration()) cuts.push_back(p.from);
  std::sort(cuts.begin(), cuts.end());
  Certifier c(phases, traj, limits, options, rep);
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double a = cuts[k], b = cuts[k + 1];
    if (!(b - a > 1e-12)) continue;
    const auto n = static_cast<std::size_t>(std::ceil((b - a) / options.step));
    for (std::size_t i = 0; i < n; ++i) {
      const double lo = a + (b - a) * static_cast<double>(i) / static_cast<double>(n);
      const double hi = i + 1 == n ? b : a + (b - a) * static_cast<double>(i + 1) / static_cast<double>(n);
      c.sample(lo);
      c.box(lo, hi, 0);
    }
  }
  c.sample(traj.duration());
  return rep;
}

TorqueSlowDown slow_down_for_torque(const std::vector<TorquePhase>& phases, const trajectory::Trajectory& traj,
                                    const std::vector<double>& limits, const TorqueOptions& options,
                                    double max_factor) {
  const auto at = [&](double k) {
    std::vector<TorquePhase> p = phases;
    for (auto& x : p) x.from *= k;
    return certify_torque(p, traj.scaled_in_time(k), limits, options);
  };
  TorqueSlowDown best{1.0, at(1.0)};
  if (best.report.within) return best;
  // Grow k geometrically to a passing factor, then bisect between the last failing and the first passing one.
  double lo = 1.0, hi = 1.0;
  TorqueReport passing;
  for (hi = 1.25;; hi = std::min(max_factor, hi * 1.25)) {
    passing = at(hi);
    if (passing.within) break;
    lo = hi;
    if (hi >= max_factor) return {max_factor, passing};
  }
  while (hi - lo > 1e-3 * hi) {
    const double mid = 0.5 * (lo + hi);
    auto rep = at(mid);
    if (rep.within)
      hi = mid, passing = std::move(rep);
    else
      lo = mid;
  }
  return {hi, passing};
}

std::vector<std::vector<double>> sample_torques(const std::vector<TorquePhase>& phases,
                                                const std::vector<trajectory::Sample>& samples) {
  std::vector<std::vector<double>> out;
  out.reserve(samples.size());
  for (const auto& s : samples) {
    std::vector<double> tau(s.q.size());
    phase_at(phases, s.t).inverse_dynamics(s.q.data(), s.qd.data(), s.qdd.data(), tau.data());
    out.push_back(std::move(tau));
  }
  return out;
}

}  // namespace armtraj::plan
