#include "armtraj/trajectory/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

namespace armtraj::trajectory {

double JointTrack::duration() const {
  double d = 0;
  for (const auto& s : segments) d += s.duration;
  return d;
}

namespace {
/// The segment of a non-empty track at time t [s] and the time into it: the first one at 0 for t ≤ 0, nullptr after
/// the end (the joint holds). At a segment boundary the earlier segment.
std::pair<const Segment*, double> locate(const std::vector<Segment>& segments, double t) {
  if (t <= 0) return {&segments.front(), 0.0};
  double start = 0;
  for (const auto& s : segments) {
    if (t <= start + s.duration) return {&s, t - start};
    start += s.duration;
  }
  return {nullptr, 0.0};
}

void check_order(int order) {
  if (order < 0 || order > 3) throw std::invalid_argument(fmt::format("derivative order {}, expected 0 to 3", order));
}

/// The `order`-th derivative in segment s at tau; s = nullptr: after the end, holding the last position.
double derivative_at(const std::vector<Segment>& segments, const Segment* s, double tau, int order) {
  if (!s) return order == 0 ? segments.back().position(segments.back().duration) : 0.0;
  switch (order) {
    case 0:
      return s->position(tau);
    case 1:
      return s->velocity(tau);
    case 2:
      return s->acceleration(tau);
    default:
      return s->jerk(tau);
  }
}
}  // namespace

void JointTrack::at(double t, double& q, double& qd, double& qdd) const {
  if (segments.empty()) {
    q = qd = qdd = 0;
    return;
  }
  const auto [s, tau] = locate(segments, t);
  if (!s) {  // hold the final position
    q = segments.back().position(segments.back().duration);
    qd = qdd = 0;
    return;
  }
  q = s->position(tau);
  qd = s->velocity(tau);
  qdd = s->acceleration(tau);
}

double JointTrack::derivative(double t, int order) const {
  check_order(order);
  if (segments.empty()) return 0;
  const auto [s, tau] = locate(segments, t);
  return derivative_at(segments, s, tau, order);
}

Trajectory::Trajectory(std::vector<JointTrack> joints) : joints_(std::move(joints)) {
  ends_.resize(joints_.size());
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    double end = 0;  // summed as JointTrack's own scan does, so both find the same segment
    for (const auto& s : joints_[j].segments) ends_[j].push_back(end += s.duration);
    duration_ = std::max(duration_, joints_[j].duration());
  }
}

std::pair<const Segment*, double> Trajectory::locate(std::size_t j, double t) const {
  const auto& segs = joints_[j].segments;
  if (t <= 0) return {&segs.front(), 0.0};
  const auto& e = ends_[j];
  const auto i = static_cast<std::size_t>(std::lower_bound(e.begin(), e.end(), t) - e.begin());
  if (i == e.size()) return {nullptr, 0.0};
  return {&segs[i], t - (i ? e[i - 1] : 0.0)};
}

double Trajectory::derivative(std::size_t j, double t, int order) const {
  check_order(order);
  if (joints_[j].segments.empty()) return 0;
  const auto [s, tau] = locate(j, t);
  return derivative_at(joints_[j].segments, s, tau, order);
}

Trajectory Trajectory::scaled_in_time(double k) const {
  if (!(k > 0) || !std::isfinite(k)) throw std::invalid_argument("scaled_in_time: the factor must be finite and > 0");
  std::vector<JointTrack> out = joints_;
  for (auto& track : out)
    for (auto& s : track.segments) {
      double f = 1;
      for (auto& c : s.c) c /= f, f *= k;
      s.duration *= k;
    }
  return Trajectory(std::move(out));
}

Sample Trajectory::at(double t) const {
  Sample s;
  s.t = t;
  s.q.resize(joints_.size());
  s.qd.resize(joints_.size());
  s.qdd.resize(joints_.size());
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    const auto& segs = joints_[j].segments;
    if (segs.empty()) continue;
    const auto [seg, tau] = locate(j, t);
    if (!seg) {  // hold the final position
      s.q[j] = segs.back().position(segs.back().duration);
      continue;
    }
    s.q[j] = seg->position(tau);
    s.qd[j] = seg->velocity(tau);
    s.qdd[j] = seg->acceleration(tau);
  }
  return s;
}

std::vector<Sample> Trajectory::sample(double period) const {
  if (!std::isfinite(period) || period <= 0)
    throw std::invalid_argument(fmt::format("control period is {}, expected a finite number > 0 [s]", period));
  std::vector<Sample> out;
  const auto steps = static_cast<std::size_t>(std::floor(duration_ / period + 1e-9));
  out.reserve(steps + 2);
  for (std::size_t k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * period;
    if (t > duration_) break;
    out.push_back(at(t));
  }
  if (out.empty() || duration_ - out.back().t > 1e-12 * std::max(1.0, duration_))
    out.push_back(at(duration_));
  else
    out.back() = at(duration_);
  return out;
}

std::vector<double> Trajectory::knots() const {
  std::vector<double> t = {0.0, duration_};
  for (const auto& j : joints_) {
    double end = 0;
    for (const auto& s : j.segments) t.push_back(end += s.duration);
  }
  std::sort(t.begin(), t.end());
  std::vector<double> out;
  for (double x : t)
    if (x <= duration_ && (out.empty() || x - out.back() > 1e-12)) out.push_back(x);
  if (out.back() != duration_) out.back() = duration_;  // the last knot is the end itself
  return out;
}

std::vector<Extrema> exact_peaks(const Trajectory& traj) {
  std::vector<Extrema> out;
  for (std::size_t j = 0; j < traj.joints(); ++j) {
    Extrema m;
    bool first = true;
    for (const auto& s : traj.joint(j).segments) {
      const Extrema e = extrema(s);
      if (first) {
        m = e;
        first = false;
        continue;
      }
      m.q_min = std::min(m.q_min, e.q_min);
      m.q_max = std::max(m.q_max, e.q_max);
      m.v_abs = std::max(m.v_abs, e.v_abs);
      m.a_abs = std::max(m.a_abs, e.a_abs);
      m.j_abs = std::max(m.j_abs, e.j_abs);
    }
    out.push_back(m);
  }
  return out;
}

namespace {
/// Largest s·(q(t1) − q(t2)) over t1 < t2 in [ta, tb]: the track at every segment end and critical time in between.
double drawdown(const JointTrack& track, double ta, double tb, double s) {
  std::vector<double> times = {ta, tb};
  double start = 0, crit[9];
  for (const auto& seg : track.segments) {
    const double end = start + seg.duration;
    if (end > ta && start < tb) {
      times.push_back(std::clamp(start, ta, tb));
      times.push_back(std::clamp(end, ta, tb));
      const int n = critical_times(seg, crit);
      for (int i = 0; i < n; ++i)
        if (start + crit[i] > ta && start + crit[i] < tb) times.push_back(start + crit[i]);
    }
    start = end;
  }
  std::sort(times.begin(), times.end());
  double best = -std::numeric_limits<double>::infinity(), worst = 0, q, qd, qdd;
  for (const double t : times) {
    track.at(t, q, qd, qdd);
    best = std::max(best, s * q);
    worst = std::max(worst, best - s * q);
  }
  return worst;
}
}  // namespace

double wind_up(const JointTrack& track, const std::vector<double>& waypoints,
               const std::vector<double>& segment_times) {
  double out = 0, t = 0, run_start = 0;
  int dir = 0;
  for (std::size_t k = 0; k + 1 < waypoints.size(); ++k) {
    const double d = waypoints[k + 1] - waypoints[k];
    const int s = d > 0 ? 1 : (d < 0 ? -1 : 0);
    if (s != 0 && dir != 0 && s != dir) {  // the run ends at waypoint k
      out = std::max(out, drawdown(track, run_start, t, dir));
      run_start = t;
    }
    if (s != 0) dir = s;
    t += segment_times.at(k);
  }
  if (dir != 0) out = std::max(out, drawdown(track, run_start, t, dir));
  return out;
}

}  // namespace armtraj::trajectory
