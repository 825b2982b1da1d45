#include "armtraj/plan/task.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include <fmt/ranges.h>

#include "armtraj/cell/collision_model.hpp"
#include "armtraj/error.hpp"
#include "armtraj/robot/inverse_kinematics.hpp"
#include "armtraj/scheme/scheme.hpp"
#include "armtraj/util/names.hpp"

namespace armtraj::plan {

const char* to_string(Mode m) {
  return util::name_of(m);
}

std::vector<trajectory::JointLimits> joint_limits(const robot::Robot& robot, const std::vector<double>& velocity,
                                                  const std::vector<double>& acceleration,
                                                  const std::vector<double>& jerk) {
  std::vector<trajectory::JointLimits> L;
  for (std::size_t j = 0; j < robot.dof(); ++j) {
    trajectory::JointLimits l;
    l.lower = robot.joints[j].lower;
    l.upper = robot.joints[j].upper;
    l.max_velocity = velocity.at(j);
    l.max_acceleration = acceleration.at(j);
    l.max_jerk = jerk.at(j);
    L.push_back(l);
  }
  return L;
}

void set_min_limits(Task& task, const std::vector<double>& min_velocity, const std::vector<double>& min_acceleration) {
  const std::size_t n = task.limits.size();
  // `order`: 1 velocity, 2 acceleration (the unit named in the message).
  const auto apply = [&](const std::vector<double>& mins, const char* field, int order,
                         double trajectory::JointLimits::*member, std::vector<std::array<double, 2>>& range) {
    if (mins.empty()) return;
    if (mins.size() != n)
      throw InputError(fmt::format("{}: {} values, expected {} (one per joint)", field, mins.size(), n));
    range.clear();
    for (std::size_t j = 0; j < n; ++j) {
      double& max = task.limits[j].*member;
      if (!(mins[j] < 0) || !std::isfinite(mins[j]))
        throw InputError(fmt::format("{}[{}]: value {} {}, expected a finite number < 0 (the most negative allowed)",
                                     field, j, mins[j], task.robot.joints.at(j).unit(order)));
      range.push_back({mins[j], max});
      max = std::min(max, -mins[j]);
    }
  };
  apply(min_velocity, "limits.min_velocity", 1, &trajectory::JointLimits::max_velocity, task.velocity_range);
  apply(min_acceleration, "limits.min_acceleration", 2, &trajectory::JointLimits::max_acceleration,
        task.acceleration_range);
}

std::vector<trajectory::JointLimits> effective_limits(const Task& task) {
  auto L = task.limits;
  const auto* s = scheme::find_scheme(task.method);
  if (s && s->jerk_limited && task.smooth_jerk)
    for (auto& l : L)
      if (!std::isfinite(l.max_jerk)) l.max_jerk = *task.smooth_jerk;
  return L;
}

bool Task::moving_ends(int which) const {
  const auto moving = [](const std::vector<std::array<double, 2>>& st) {
    return std::any_of(st.begin(), st.end(), [](const auto& x) { return x[0] != 0 || x[1] != 0; });
  };
  return (which != 1 && moving(start_state)) || (which != 0 && moving(end_state));
}

std::vector<double> Task::torque_limit() const {
  if (!torque_limits.empty()) return torque_limits;
  std::vector<double> out;
  for (const auto& j : robot.joints) out.push_back(j.max_torque.value_or(std::numeric_limits<double>::infinity()));
  return out;
}

namespace {
/// The mass properties, gravity and torque limits: finite, one limit per joint, and every waypoint holdable against
/// gravity (a limit below g(q) at a waypoint can never be met, whatever the timing).
void check_dynamics(const Task& t) {
  if (!t.gravity.allFinite() || t.gravity.norm() > 1e3)
    throw std::invalid_argument(
        fmt::format("gravity: [{}, {}, {}], expected a finite vector of at most 1000 m/s^2 in the base frame",
                    t.gravity.x(), t.gravity.y(), t.gravity.z()));
  t.payload.validate("payload");
  const std::size_t n = t.joints();
  if (!t.torque_limits.empty() && t.torque_limits.size() != n)
    throw std::invalid_argument(fmt::format("limits.torque: {} values, expected {}", t.torque_limits.size(), n));
  for (std::size_t j = 0; j < t.torque_limits.size(); ++j)
    if (!(t.torque_limits[j] > 0) || std::isnan(t.torque_limits[j]))
      throw std::invalid_argument(fmt::format("limits.torque[{}]: {}, expected a number > 0 [{}]", j,
                                              t.torque_limits[j], t.robot.joints[j].rotates() ? "N m" : "N"));
  const std::size_t points = t.waypoints.size();
  if (t.payload_changes()) {
    if (points >= 2 && t.payload_from + 2 > points)
      throw std::invalid_argument(
          fmt::format("payload.from_waypoint: {}, expected a waypoint index from 0 to {}", t.payload_from, points - 2));
    if (t.payload_to && (*t.payload_to <= t.payload_from || (points >= 2 && *t.payload_to >= points)))
      throw std::invalid_argument(
          fmt::format("payload.to_waypoint: {}, expected a waypoint index after "
                      "from_waypoint {} and at most {}",
                      *t.payload_to, t.payload_from, points - 1));
    if (t.mode == Mode::PerJoint)
      throw std::invalid_argument(
          "payload: picked or placed at a waypoint (from_waypoint, to_waypoint) needs "
          "mode synchronized (in per-joint mode the arm is at no waypoint at one instant)");
  }
  if (!t.checks_torque()) {
    if (!t.torque_limits.empty())
      throw std::invalid_argument(
          fmt::format("limits.torque: robot '{}' has no mass properties (URDF <inertial>, DH inertial), so torques "
                      "cannot be computed; give them or remove limits.torque",
                      t.robot.name));
    return;
  }
  const robot::Kinematics kin(t.robot);
  const robot::Dynamics held(kin, t.gravity, t.payload), bare(kin, t.gravity);
  const auto limit = t.torque_limit();
  for (std::size_t k = 0; k < points; ++k)
    for (const bool holds : {t.holds_payload(k, -1) || (k == 0 && t.holds_payload(0, 1)), t.holds_payload(k, 1)}) {
      const Eigen::VectorXd g =
          (holds ? held : bare)
              .gravity(Eigen::Map<const Eigen::VectorXd>(t.waypoints[k].data(), static_cast<Eigen::Index>(n)));
      for (std::size_t j = 0; j < n; ++j)
        if (std::abs(g[static_cast<Eigen::Index>(j)]) > limit[j])
          throw std::invalid_argument(fmt::format(
              "{}: joint '{}' needs {:.6g} {} to hold the arm still at {} (payload {} kg), more than its limit {:.6g}",
              t.torque_limits.empty() ? "robot torque limit (max_torque, URDF effort)"
                                      : fmt::format("limits.torque[{}]", j),
              t.robot.joints[j].name, std::abs(g[static_cast<Eigen::Index>(j)]),
              t.robot.joints[j].rotates() ? "N m" : "N", t.waypoint_key(k), holds ? t.payload.mass : 0.0, limit[j]));
    }
}
}  // namespace

void Task::validate() const {
  try {
    check();
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

void Task::check() const {
  if (const auto p = util::name_problem(name); !p.empty()) throw std::invalid_argument(fmt::format("name: {}", p));
  robot.validate();
  const std::size_t n = joints();
  if (waypoints.size() < 2)
    throw std::invalid_argument(fmt::format("waypoints: {} given, expected at least 2", waypoints.size()));
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    if (waypoints[k].size() != n)
      throw std::invalid_argument(
          fmt::format("waypoints[{}] has {} values, expected {} (one per joint)", k, waypoints[k].size(), n));
    for (std::size_t j = 0; j < n; ++j) {
      const double q = waypoints[k][j];
      const auto& J = robot.joints[j];
      if (!std::isfinite(q))
        throw std::invalid_argument(fmt::format("waypoints[{}] joint {} is {}, expected a finite number", k, j + 1, q));
      if (q < J.lower || q > J.upper)
        throw std::invalid_argument(fmt::format("waypoints[{}] joint {} is {} {}, outside its range [{}, {}]", k, j + 1,
                                                q, J.unit(), J.lower, J.upper));
    }
  }
  for (const auto* range : {&velocity_range, &acceleration_range}) {
    if (range->empty()) continue;
    const bool vel = range == &velocity_range;
    if (range->size() != n)
      throw std::invalid_argument(fmt::format("limits.min_{}: {} joints given, expected {}",
                                              vel ? "velocity" : "acceleration", range->size(), n));
    for (std::size_t j = 0; j < n; ++j) {
      const auto [lo, hi] = (*range)[j];
      const double box = vel ? limits.at(j).max_velocity : limits.at(j).max_acceleration;
      if (!(lo < 0 && hi > 0 && box <= std::min(hi, -lo)))
        throw std::invalid_argument(
            fmt::format("limits.min_{} joint {}: [{}, {}] with a planning box of {}, expected "
                        "min < 0 < max and the box within them",
                        vel ? "velocity" : "acceleration", j + 1, lo, hi, box));
    }
  }
  for (const auto* st : {&start_state, &end_state}) {
    if (st->empty()) continue;
    const char* key = st == &start_state ? "start" : "end";
    if (st->size() != n)
      throw std::invalid_argument(fmt::format("{}: {} joints given, expected {}", key, st->size(), n));
    for (std::size_t j = 0; j < n; ++j) {
      const auto& L = limits.at(j);
      const double v = (*st)[j][0], a = (*st)[j][1];
      if (!(std::abs(v) <= L.max_velocity))
        throw std::invalid_argument(fmt::format("{}.velocity joint {} is {} {}, expected |v| <= {}", key, j + 1, v,
                                                robot.joints[j].unit(1), L.max_velocity));
      if (!(std::abs(a) <= L.max_acceleration))
        throw std::invalid_argument(fmt::format("{}.acceleration joint {} is {} {}, expected |a| <= {}", key, j + 1, a,
                                                robot.joints[j].unit(2), L.max_acceleration));
    }
  }
  if (moving_ends())
    if (const auto* s = scheme::find_scheme(method); s && !s->moving_ends)
      throw std::invalid_argument(
          fmt::format("{}: the {} method plans from and to rest, expected method smooth for a moving start or end",
                      moving_ends(0) ? "start" : "end", method));
  if (n > kMaxJoints) throw std::invalid_argument(fmt::format("robot: {} joints, expected at most {}", n, kMaxJoints));
  if (waypoints.size() > kMaxWaypoints)
    throw std::invalid_argument(
        fmt::format("waypoints: {} given, expected at most {}", waypoints.size(), kMaxWaypoints));
  if (std::all_of(waypoints.begin(), waypoints.end(), [&](const auto& w) { return w == waypoints.front(); }))
    throw std::invalid_argument(
        "waypoints: every waypoint is the same configuration, expected at least one joint to move");
  if (limits.size() != n) throw std::invalid_argument(fmt::format("limits: {} joints, expected {}", limits.size(), n));
  for (std::size_t j = 0; j < n; ++j) {
    try {
      limits[j].validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("limits of joint {}: {}", j + 1, e.what()));
    }
  }
  const auto* s = scheme::find_scheme(method);
  if (!s)
    throw std::invalid_argument(
        fmt::format("method: value '{}' is not a method, expected {}", method, scheme::scheme_list()));
  if (mode == Mode::PerJoint && s->synchronized_only)
    throw std::invalid_argument(
        fmt::format("mode: per-joint, but method {} times every joint together; expected mode synchronized (or method "
                    "spline353 for per-joint timing)",
                    method));
  check_dynamics(*this);
  if (!std::isfinite(clearance) || clearance < 0 || clearance > cell::kMaxClearance)
    throw std::invalid_argument(
        fmt::format("clearance is {} m, expected a number from 0 to {} m", clearance, cell::kMaxClearance));
  if (clearance > 0 && !cell) throw std::invalid_argument("clearance is given, but the task has no cell (key cell)");
  if (avoid && !cell) throw std::invalid_argument("avoid is true, but the task has no cell (key cell)");
  if (cell) {
    try {
      cell->validate(robot);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("cell: {}", e.what()));
    }
    const std::size_t given = std::max(waypoints.size(), cartesian.size());
    if (cell->part && cell->part->to >= given)
      throw std::invalid_argument(
          fmt::format("cell: part '{}': held to waypoint {}, but the task has {} waypoints "
                      "(indices from 0)",
                      cell->part->body.name, cell->part->to, given));
  }
  if (allow_wind_up && !s->no_wind_up)
    throw std::invalid_argument(fmt::format(
        "wind_up: allow, but method {} has no wind-up guard to lift; expected wind_up forbid (or method smooth)",
        method));
  if (!s->own_solver && optimizers.empty())
    throw std::invalid_argument(
        fmt::format("optimizers: empty, expected at least one of {}", fmt::join(optim::optimizer_names(), ", ")));
  for (const auto& o : optimizers)
    if (!optim::find_optimizer(o))
      throw std::invalid_argument(
          fmt::format("optimizers: unknown optimizer '{}', expected {}", o, optim::optimizer_list()));
  settings.validate();
  if (!(control_period >= kMinPeriod && control_period <= kMaxDuration))
    throw std::invalid_argument(
        fmt::format("control_period is {} s, expected {} to {} s", control_period, kMinPeriod, kMaxDuration));
  if (!(ros_period == 0 || (ros_period >= kMinPeriod && ros_period <= kMaxDuration)))
    throw std::invalid_argument(
        fmt::format("ros_period is {} s, expected 0 (knots) or {} to {} s", ros_period, kMinPeriod, kMaxDuration));
  if (!(min_duration >= kMinDuration) || !(max_duration > min_duration) || !(max_duration <= kMaxDuration))
    throw std::invalid_argument(
        fmt::format("search durations [{}, {}] s: expected {} <= min_duration < max_duration <= {}", min_duration,
                    max_duration, kMinDuration, kMaxDuration));
  if (!(certify_tolerance > 0 && certify_tolerance <= 1))
    throw std::invalid_argument(
        fmt::format("certify_tolerance is {} s, expected a number in (0, 1]", certify_tolerance));
  if (max_samples < 2 || max_samples > kMaxSamplesCeiling)
    throw std::invalid_argument(fmt::format("max_samples is {}, expected 2 to {}", max_samples, kMaxSamplesCeiling));
  check_program(*s);
  if (!baseline_durations.empty()) {
    if (baseline_durations.size() != waypoints.size() - 1)
      throw std::invalid_argument(fmt::format("baseline_durations has {} values, expected {} (one per segment)",
                                              baseline_durations.size(), waypoints.size() - 1));
    for (double t : baseline_durations)
      if (!(t >= kMinDuration && t <= kMaxDuration))
        throw std::invalid_argument(
            fmt::format("baseline_durations contains {} s, expected {} to {} s", t, kMinDuration, kMaxDuration));
  }
}

bool Task::has_program() const {
  return std::any_of(program.begin(), program.end(),
                     [](const WaypointSpec& w) { return w.stops() || w.zone > 0 || w.move == Move::Lin; });
}

std::string Task::waypoint_key(std::size_t k) const {
  return fmt::format("waypoints.{}[{}]", cartesian.empty() ? "joint" : "cartesian", k);
}

double Task::waypoint_distance(std::size_t a, std::size_t b) const {
  if (!cartesian.empty()) return (cartesian.at(a).xyz - cartesian.at(b).xyz).norm();
  double d2 = 0;
  for (std::size_t j = 0; j < joints(); ++j) d2 += std::pow(waypoints.at(a)[j] - waypoints.at(b)[j], 2);
  return std::sqrt(d2);
}

void Task::check_program(const scheme::Entry& entry) const {
  tcp_limits.validate();
  if (program.empty()) return;
  const std::size_t nw = waypoints.size();
  if (program.size() != nw)
    throw std::invalid_argument(fmt::format("waypoints: a program of {} entries for {} waypoints", program.size(), nw));
  if (has_program() && !entry.programs) {
    std::size_t k = 0;
    while (!(program[k].stops() || program[k].zone > 0 || program[k].move == Move::Lin)) ++k;
    throw std::invalid_argument(
        fmt::format("{}: stop, dwell, zone and move: lin need a method that plans motion programs (smooth or stop), "
                    "but the method is {}",
                    waypoint_key(k), method));
  }
  const char* unit = cartesian.empty() ? "rad" : "m";
  for (std::size_t k = 0; k < nw; ++k) {
    const auto& w = program[k];
    const std::string key = waypoint_key(k);
    if (!(std::isfinite(w.dwell) && w.dwell >= 0 && w.dwell <= kMaxDuration))
      throw std::invalid_argument(fmt::format("{}.dwell: {} s, expected 0 to {} s", key, w.dwell, kMaxDuration));
    if (!(std::isfinite(w.zone) && w.zone >= 0))
      throw std::invalid_argument(fmt::format("{}.zone: {} {}, expected a finite number >= 0", key, w.zone, unit));
    if (w.move == Move::Lin && k == 0)
      throw std::invalid_argument(fmt::format("{}.move: lin on the first waypoint, which no move leads into", key));
    if (w.move == Move::Lin && cartesian.empty())
      throw std::invalid_argument(fmt::format(
          "{}.move: lin needs a pose to move to, but the waypoint is a joint waypoint (give waypoints.cartesian)",
          key));
    if (w.move == Move::Lin && ((k == 1 && moving_ends(0)) || (k + 1 == nw && moving_ends(1))))
      throw std::invalid_argument(fmt::format("{}.move: lin moves start and end at rest, but the task {}s moving", key,
                                              k == 1 && moving_ends(0) ? "start" : "end"));
    if (w.zone == 0) continue;
    if (k == 0 || k + 1 == nw)
      throw std::invalid_argument(fmt::format("{}.zone: the first and last waypoints are reached exactly", key));
    if (w.stops())
      throw std::invalid_argument(fmt::format("{}.zone: a waypoint with a stop or dwell is reached exactly", key));
    if (w.move == Move::Lin || program[k + 1].move == Move::Lin)
      throw std::invalid_argument(
          fmt::format("{}.zone: a LIN move {} this waypoint, and LIN moves start and end at rest; give ptp on both "
                      "sides or no zone",
                      key, w.move == Move::Lin ? "ends at" : "starts from"));
    for (const std::size_t n : {k - 1, k + 1}) {
      const double half = 0.5 * waypoint_distance(k, n);
      if (w.zone > half)
        throw std::invalid_argument(
            fmt::format("{}.zone: {} {} is more than half the distance to waypoint {} ({:.6g} "
                        "{}), expected at most {:.6g} {}",
                        key, w.zone, unit, n, 2 * half, unit, half, unit));
    }
  }
}

Task paper_task() {
  Task t;
  t.name = "paper_task";
  t.robot = robot::paper_robot();
  t.waypoints = {{-1.57, -0.79, 0.17, 0.35, 0.52, 0.70},
                 {-0.79, -1.05, -0.34, 0, 0.17, -0.35},
                 {0.61, -0.52, -0.61, -0.35, 0.35, 0.17},
                 {1.40, 0.17, -1.05, 0.26, 0.52, 0.52}};
  const std::size_t n = t.robot.dof();
  t.limits = joint_limits(t.robot, std::vector<double>(n, 1.5), std::vector<double>(n, 2.0),
                          std::vector<double>(n, std::numeric_limits<double>::infinity()));
  t.settings.population = 50;
  t.settings.iterations = 50;
  t.settings.seed = 1;
  t.baseline_durations = {3, 8, 3};
  t.smooth_jerk = 20.0;
  return t;
}

Task with_robot(Task task, robot::Robot robot) {
  if (robot.dof() != task.joints())
    throw InputError(fmt::format("robot: '{}' has {} joints, the task '{}' has {}", robot.name, robot.dof(), task.name,
                                 task.joints()),
                     "robot");
  std::vector<double> v, a, jerk;
  for (const auto& l : task.limits) {
    v.push_back(l.max_velocity);
    a.push_back(l.max_acceleration);
    jerk.push_back(l.max_jerk);
  }
  task.robot = std::move(robot);
  task.limits = joint_limits(task.robot, v, a, jerk);
  return task;
}

namespace {
/// The solutions inside the ranges whose configuration keeps the clearance in the cell; throws InputError naming the
/// closest pair when every one collides.
std::vector<robot::IkSolution> clear_solutions(const cell::CollisionModel& model,
                                               const std::vector<robot::IkSolution>& sols, double clearance,
                                               const std::string& where) {
  std::vector<robot::IkSolution> clear;
  std::pair<double, std::size_t> closest{std::numeric_limits<double>::infinity(), 0};
  for (const auto& s : sols) {
    if (!s.within_limits) continue;
    const auto d = model.min_distance(s.q);
    if (d.first - geometry::kDistanceTolerance >= clearance)
      clear.push_back(s);
    else if (d.first < closest.first)
      closest = d;
  }
  if (clear.empty() && std::isfinite(closest.first)) {
    const auto names = model.names(model.pairs()[closest.second]);
    throw InputError(fmt::format("{}: every inverse-kinematics solution within the ranges collides or comes closer "
                                 "than the clearance {} m (nearest: '{}' and '{}' {} m apart)",
                                 where, clearance, names[0], names[1], closest.first),
                     "waypoints");
  }
  return clear;
}
}  // namespace

std::vector<std::size_t> solve_waypoints(Task& task) {
  std::vector<std::size_t> counts;
  if (task.cartesian.empty()) return counts;
  robot::Kinematics kin(task.robot);
  const auto n = static_cast<Eigen::Index>(task.joints());
  robot::JointVector prev = robot::JointVector::Zero(n);
  if (task.ik_start) {
    if (task.ik_start->size() != task.joints())
      throw InputError(fmt::format("waypoints.start has {} values, expected {}", task.ik_start->size(), task.joints()));
    for (Eigen::Index i = 0; i < n; ++i) prev[i] = (*task.ik_start)[static_cast<std::size_t>(i)];
  }
  task.waypoints.clear();
  std::optional<cell::CollisionModel> model;
  if (task.cell) model.emplace(task.robot, *task.cell, task.settings.seed);
  for (std::size_t k = 0; k < task.cartesian.size(); ++k) {
    const auto& c = task.cartesian[k];
    const auto pose = robot::pose_from_xyz_rpy(c.xyz, c.rpy);
    robot::NumericIkOptions o;
    o.seed = task.settings.seed + k;
    const auto sols = robot::inverse_kinematics(kin, pose, prev, o);
    const std::string where = fmt::format("waypoints.cartesian[{}] (xyz [{}, {}, {}] m, rpy [{}, {}, {}])", k,
                                          c.xyz.x(), c.xyz.y(), c.xyz.z(), c.rpy.x(), c.rpy.y(), c.rpy.z());
    if (sols.empty())
      throw InputError(fmt::format(
          "{}: unreachable: no inverse-kinematics solution (outside the arm's reach or orientation)", where));
    std::vector<robot::IkSolution> fitting;
    for (const auto& s : sols)
      if (robot::matches(kin, s.q, c.config)) fitting.push_back(s);
    if (fitting.empty())
      throw InputError(fmt::format("{}: none of the {} inverse-kinematics solutions has the configuration asked "
                                   "(config: {})",
                                   where, sols.size(), robot::to_string(c.config)),
                       "waypoints");
    const auto pick =
        robot::select_solution(model ? clear_solutions(*model, fitting, task.clearance, where) : fitting, prev);
    if (!pick)
      throw InputError(fmt::format(
          "{}: unreachable within the joint ranges: all {} inverse-kinematics solutions violate a joint range", where,
          sols.size()));
    counts.push_back(sols.size());
    prev = *pick;
    task.waypoints.emplace_back(pick->data(), pick->data() + pick->size());
  }
  return counts;
}

}  // namespace armtraj::plan
