#include "armtraj/plan/program.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "armtraj/plan/planner.hpp"

namespace armtraj::plan {

namespace {
constexpr double kPassTolerance = 1e-9;  // [rad or m] a waypoint passed "exactly" (rounding of the pieces' ends)
constexpr double kRest = 1e-12;          // [rad/s, rad/s²] at rest

robot::Frame pose_of(const Task& task, std::size_t k) {
  return robot::pose_from_xyz_rpy(task.cartesian.at(k).xyz, task.cartesian.at(k).rpy);
}

Eigen::VectorXd vec(const std::vector<double>& q) {
  return Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
}

/// The joint-space zone radius of waypoint k [rad]: the task's, or for a Cartesian waypoint r / ‖ρ‖₂ with ρ the
/// TCP lever arms (a joint motion of Euclidean length δ moves the TCP by at most ‖ρ‖₂·δ).
double joint_zone(const Task& task, std::size_t k, const std::vector<double>& levers) {
  const double r = task.spec(k).zone;
  if (task.cartesian.empty() || r == 0) return r;
  double n2 = 0;
  for (double x : levers) n2 += x * x;
  return r / std::sqrt(n2);
}

void append(std::vector<trajectory::JointTrack>& tracks, const trajectory::Trajectory& t) {
  for (std::size_t j = 0; j < tracks.size(); ++j) {
    const auto& s = t.joint(j).segments;
    tracks[j].segments.insert(tracks[j].segments.end(), s.begin(), s.end());
  }
}

/// Every joint holds where its track ends for `duration` [s].
void hold(std::vector<trajectory::JointTrack>& tracks, const std::vector<double>& q, double duration) {
  for (std::size_t j = 0; j < tracks.size(); ++j) {
    const auto& s = tracks[j].segments;
    const double at = s.empty() ? q[j] : s.back().position(s.back().duration);
    tracks[j].segments.push_back(trajectory::cubic(at, at, 0, 0, duration));
  }
}

/// The scheme's plan of the PTP chain from waypoint a to b (rest to rest unless the task's own ends move).
scheme::Solved plan_chain(const Task& task, const scheme::Entry& entry, const std::vector<trajectory::JointLimits>& L,
                          std::size_t a, std::size_t b, bool zones, const std::vector<double>& levers) {
  scheme::Input in = scheme_input(task, {}, L);
  for (auto& w : in.waypoints)
    w = std::vector<double>(w.begin() + static_cast<std::ptrdiff_t>(a), w.begin() + static_cast<std::ptrdiff_t>(b + 1));
  if (a != 0) in.start.clear();
  if (b + 1 != task.waypoints.size()) in.end.clear();
  if (zones && entry.zones)
    for (std::size_t k = a; k <= b; ++k) in.zones.push_back(k == a || k == b ? 0.0 : joint_zone(task, k, levers));
  const bool moves = std::any_of(in.waypoints.begin(), in.waypoints.end(), [](const std::vector<double>& w) {
    return std::any_of(w.begin(), w.end(), [&](double x) { return x != w.front(); });
  });
  if (!moves) {  // the joints stay where they are: a 1-µs hold per segment
    scheme::Solved s;
    s.durations.assign(b - a, 1e-6);
    std::vector<trajectory::JointTrack> tracks(task.joints());
    for (std::size_t k = a; k < b; ++k) hold(tracks, task.waypoints[a], 1e-6);
    s.trajectory = trajectory::Trajectory(std::move(tracks));
    s.reference = 1e-6 * static_cast<double>(b - a);
    return s;
  }
  return entry.make(std::move(in))->solve({task.settings, task.certify_tolerance});
}
}  // namespace

std::vector<double> tcp_levers(const robot::Robot& robot) {
  std::vector<double> rho(robot.dof(), 0.0);
  double reach = robot.tool.translation().norm();
  for (std::size_t j = robot.dof(); j-- > 0;) {
    const auto& J = robot.joints[j];
    rho[j] = J.rotates() ? reach : 1.0;
    reach += J.placement.translation().norm();
    if (!J.rotates()) reach += std::max(std::abs(J.lower), std::abs(J.upper));
  }
  return rho;
}

LinMoves plan_lin_moves(Task& task, const std::vector<trajectory::JointLimits>& limits) {
  LinMoves out(task.waypoints.size());
  if (!task.has_program()) return out;
  const robot::Kinematics kin(task.robot);
  for (std::size_t k = 1; k < task.waypoints.size(); ++k) {
    if (task.spec(k).move != Move::Lin) continue;
    out[k] =
        plan_lin(kin, task.waypoints[k - 1], pose_of(task, k), limits, task.tcp_limits, task.waypoint_key(k) + ".move");
    task.waypoints[k] = out[k]->end;
  }
  return out;
}

scheme::Solved plan_program(const Task& task, const scheme::Entry& entry,
                            const std::vector<trajectory::JointLimits>& limits, const LinMoves& lin, bool zones) {
  const std::size_t n = task.waypoints.size();
  const auto levers = tcp_levers(task.robot);
  std::vector<trajectory::JointTrack> tracks(task.joints());
  scheme::Solved out;
  out.durations.assign(n - 1, 0.0);
  double reference = 0;
  std::size_t a = 0;  // the first waypoint of the open PTP chain
  for (std::size_t k = 1; k < n; ++k) {
    const bool ends_chain = k + 1 == n || task.spec(k).stops() || (k + 1 < n && lin[k + 1]);
    if (lin[k]) {
      append(tracks, lin[k]->trajectory);
      out.durations[k - 1] += lin[k]->trajectory.duration();
      reference += lin[k]->trajectory.duration();
      a = k;
    } else if (ends_chain) {
      const auto s = plan_chain(task, entry, limits, a, k, zones, levers);
      append(tracks, s.trajectory);
      for (std::size_t i = 0; i < s.durations.size(); ++i) out.durations[a + i] += s.durations[i];
      out.evaluations += s.evaluations;
      reference += s.reference;  // NaN when the scheme has none
      a = k;
    }
    if (const double d = task.spec(k).dwell; d > 0) {
      hold(tracks, task.waypoints[k], d);
      out.durations[std::min(k, n - 2)] += d;
      reference += d;
    }
  }
  out.trajectory = trajectory::Trajectory(std::move(tracks));
  out.reference = reference;
  return out;
}

ProgramReport certify_program(const Task& task, const trajectory::Trajectory& traj,
                              const std::vector<double>& durations, const LinMoves& lin) {
  ProgramReport rep;
  const robot::Kinematics kin(task.robot);
  const auto fail = [&](std::string what) {
    if (rep.within) rep.violation = std::move(what);
    rep.within = false;
  };
  double t = 0;
  for (std::size_t k = 0; k < task.waypoints.size(); ++k) {
    const auto spec = task.spec(k);
    WaypointPass w;
    w.time = t;
    w.zone = spec.zone;
    w.stop = spec.stops() || k == 0 || k + 1 == task.waypoints.size();
    w.dwell = spec.dwell;
    const auto s = traj.at(t);
    if (task.cartesian.empty())
      w.deviation = (vec(s.q) - vec(task.waypoints[k])).norm();
    else
      w.deviation = (kin.forward(vec(s.q)).translation() - task.cartesian[k].xyz).norm();
    if (!(w.deviation <= spec.zone + kPassTolerance))
      fail(fmt::format("{}: passed {:.3g} {} from the waypoint, zone {}", task.waypoint_key(k), w.deviation,
                       task.cartesian.empty() ? "rad" : "m", spec.zone));
    if (spec.stops()) {
      // At the arrival and over the dwell (a constant piece: its ends and middle).
      for (const double u : {t, t + 0.5 * spec.dwell, t + spec.dwell}) {
        const auto x = traj.at(u);
        for (std::size_t j = 0; j < x.q.size(); ++j) {
          w.rest_speed = std::max(w.rest_speed, std::abs(x.qd[j]));
          w.rest_acceleration = std::max(w.rest_acceleration, std::abs(x.qdd[j]));
        }
      }
      if (!(w.rest_speed <= kRest && w.rest_acceleration <= kRest))
        fail(fmt::format("{}: not at rest at its stop (|q̇| {:.3g}, |q̈| {:.3g})", task.waypoint_key(k), w.rest_speed,
                         w.rest_acceleration));
    }
    rep.waypoints.push_back(w);
    if (k < durations.size()) t += durations[k];
  }
  for (std::size_t k = 1; k < lin.size(); ++k) {
    if (!lin[k]) continue;
    LinReport r;
    r.to = k;
    r.start = rep.waypoints[k - 1].time + task.spec(k - 1).dwell;
    r.duration = lin[k]->trajectory.duration();
    r.length = lin[k]->length;
    r.angle = lin[k]->angle;
    r.lower_bound = lin[k]->lower_bound;
    // The program holds the move's own pieces, shifted in time: certified on them.
    r.deviation = lin_deviation(kin, lin[k]->trajectory, kin.forward(vec(task.waypoints[k - 1])), pose_of(task, k),
                                2.5e-7, 0.005 * task.tcp_limits.velocity);
    if (!(r.deviation.position <= kLinTolerance && r.deviation.orientation <= kLinTolerance))
      fail(fmt::format("{}.move: lin leaves its line by {:.3g} m, {:.3g} rad", task.waypoint_key(k),
                       r.deviation.position, r.deviation.orientation));
    if (!(r.deviation.peak_speed <= task.tcp_limits.velocity))
      fail(fmt::format("{}.move: lin at {:.4g} m/s, over tcp_limits.velocity {}", task.waypoint_key(k),
                       r.deviation.peak_speed, task.tcp_limits.velocity));
    rep.lin.push_back(r);
  }
  return rep;
}

}  // namespace armtraj::plan
