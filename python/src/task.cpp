#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <filesystem>
#include <variant>

#include "armtraj/cell/collision_model.hpp"
#include "armtraj/error.hpp"
#include "armtraj/io/cell_file.hpp"
#include "armtraj/io/task_file.hpp"
#include "armtraj/plan/task.hpp"
#include "armtraj/robot/kinematics.hpp"
#include "bindings.hpp"

namespace armtraj::python {

namespace {
std::vector<std::vector<double>> rows_of(const Array& a, const char* what, py::ssize_t columns) {
  if (a.ndim() != 2 || (columns >= 0 && a.shape(1) != columns))
    throw py::value_error(std::string(what) + ": expected a 2-D array" +
                          (columns >= 0 ? " of " + std::to_string(columns) + " columns" : std::string()));
  return to_rows(a, what);
}

/// start= / end=: per joint (velocity [rad/s or m/s], acceleration [rad/s² or m/s²]), shape (dof, 2).
std::vector<std::array<double, 2>> joint_states(const std::optional<Array>& a, std::size_t n, const char* what) {
  std::vector<std::array<double, 2>> out;
  if (!a) return out;
  for (const auto& r : rows_of(*a, what, 2)) out.push_back({r[0], r[1]});
  if (out.size() != n)
    throw py::value_error(std::string(what) + ": " + std::to_string(out.size()) + " rows, expected " +
                          std::to_string(n) + " (one [velocity, acceleration] per joint)");
  return out;
}

/// The payload dict: the body (inertial_dict) and, when it is picked or placed at waypoints, from_waypoint and
/// to_waypoint (indices from 0).
py::dict payload_dict(const plan::Task& t) {
  py::dict d = inertial_dict(t.payload);
  if (t.payload_from > 0) d["from_waypoint"] = t.payload_from;
  if (t.payload_to) d["to_waypoint"] = *t.payload_to;
  return d;
}
void set_payload(plan::Task& t, const py::handle& h) {
  py::dict body;
  t.payload_from = 0;
  t.payload_to.reset();
  for (const auto& [key, value] : h.cast<py::dict>()) {
    const auto k = key.cast<std::string>();
    if (k == "from_waypoint")
      t.payload_from = value.cast<std::size_t>();
    else if (k == "to_waypoint")
      t.payload_to = value.cast<std::size_t>();
    else
      body[key] = value;
  }
  t.payload = inertial_from(body, "payload");
}

plan::Task make_task(const robot::Kinematics& robot, const Array& waypoints, const Limit& velocity,
                     const Limit& acceleration, const std::optional<Limit>& jerk,
                     const std::optional<double>& smooth_jerk,
                     const std::optional<std::vector<std::string>>& optimizers, const std::string& method,
                     const std::string& mode, const Int& seed, const Int& population, const Int& iterations,
                     double control_period, double ros_period, const std::optional<std::vector<double>>& baseline,
                     const std::string& name, const std::string& wind_up, const std::optional<Array>& start,
                     const std::optional<Array>& end, const std::optional<Limit>& min_velocity,
                     const std::optional<Limit>& min_acceleration, const std::optional<std::filesystem::path>& cell,
                     double clearance, bool avoid, const std::optional<py::dict>& payload,
                     const std::optional<Limit>& torque, const std::optional<std::array<double, 3>>& gravity) {
  plan::Task t;
  t.name = name;
  t.robot = robot.robot();
  t.waypoints = rows_of(waypoints, "waypoints", static_cast<py::ssize_t>(robot.dof()));
  const std::size_t n = t.joints();
  const auto v = per_joint(velocity, n, "limits.velocity"), a = per_joint(acceleration, n, "limits.acceleration");
  const auto j = jerk ? per_joint(*jerk, n, "limits.jerk") : std::vector<double>(n, INFINITY);
  t.limits = plan::joint_limits(t.robot, v, a, j);
  plan::set_min_limits(
      t, min_velocity ? per_joint(*min_velocity, n, "limits.min_velocity") : std::vector<double>{},
      min_acceleration ? per_joint(*min_acceleration, n, "limits.min_acceleration") : std::vector<double>{});
  t.smooth_jerk = smooth_jerk;
  if (optimizers) t.optimizers = *optimizers;
  t.method = method;
  t.mode = util::parse_name<plan::Mode>(mode, "mode");
  t.settings.seed = int_arg(seed, "seed", 0, optim::kMaxSeed);
  t.settings.population = int_arg(population, "population", optim::kMinPopulation, optim::kMaxPopulation);
  t.settings.iterations = int_arg(iterations, "iterations", 1, optim::kMaxIterations);
  t.control_period = control_period;
  t.ros_period = ros_period;
  if (baseline) t.baseline_durations = *baseline;
  t.allow_wind_up = wind_up_allowed(wind_up);
  t.start_state = joint_states(start, n, "start");
  t.end_state = joint_states(end, n, "end");
  if (cell) t.cell = io::load_cell(cell->string(), t.robot);
  t.clearance = clearance;
  t.avoid = avoid;
  if (payload) set_payload(t, *payload);
  if (torque) t.torque_limits = per_joint(*torque, n, "limits.torque");
  if (gravity) t.gravity = Eigen::Vector3d((*gravity)[0], (*gravity)[1], (*gravity)[2]);
  t.validate();
  return t;
}

/// The smallest distance between the task's robot (at q) and its cell or itself: {distance_m, between: (a, b)}.
py::dict cell_distance(const plan::Task& t, const Array& q) {
  if (!t.cell) throw InputError("cell: the task has no cell (Task(..., cell=path) or set_cell)", "cell");
  if (q.ndim() != 1 || q.shape(0) != static_cast<py::ssize_t>(t.joints()))
    throw py::value_error("q: expected a 1-D array of " + std::to_string(t.joints()) + " joint values");
  const Eigen::Map<const Eigen::VectorXd> qv(q.data(), q.shape(0));
  if (!qv.allFinite()) throw py::value_error("q: expected finite joint values");
  const cell::CollisionModel model(t.robot, *t.cell, t.settings.seed);
  const auto [d, i] = model.min_distance(qv);
  py::dict out;
  out["distance_m"] = d;
  out["between"] = i < model.pairs().size() ? py::cast(model.names(model.pairs()[i])) : py::none();
  return out;
}

/// The joint-space waypoints; a Cartesian task's are solved by IK first (as planning does), so they are known before.
py::array_t<double> waypoint_array(const plan::Task& task) {
  plan::Task t = task;
  if (t.waypoints.empty() && !t.cartesian.empty()) (void)plan::solve_waypoints(t);
  auto a = new_array({static_cast<py::ssize_t>(t.waypoints.size()), static_cast<py::ssize_t>(t.joints())});
  auto r = a.mutable_unchecked<2>();
  for (std::size_t k = 0; k < t.waypoints.size(); ++k)
    for (std::size_t j = 0; j < t.joints(); ++j) r(k, j) = t.waypoints[k][j];
  return a;
}

/// The limits per joint as arrays: lower, upper [rad or m], velocity, acceleration, jerk (inf: none).
py::dict limits_dict(const plan::Task& t) {
  const auto n = static_cast<py::ssize_t>(t.limits.size());
  auto lo = new_array({n}), hi = new_array({n}), v = new_array({n}), a = new_array({n}), j = new_array({n}),
       vmin = new_array({n}), amin = new_array({n});
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto& l = t.limits[static_cast<std::size_t>(i)];
    lo.mutable_data()[i] = l.lower;
    hi.mutable_data()[i] = l.upper;
    v.mutable_data()[i] = l.max_velocity;
    a.mutable_data()[i] = l.max_acceleration;
    j.mutable_data()[i] = l.max_jerk;
    const auto k = static_cast<std::size_t>(i);
    vmin.mutable_data()[i] = t.velocity_range.empty() ? -l.max_velocity : t.velocity_range[k][0];
    amin.mutable_data()[i] = t.acceleration_range.empty() ? -l.max_acceleration : t.acceleration_range[k][0];
  }
  return py::dict(py::arg("lower") = lo, py::arg("upper") = hi, py::arg("velocity") = v, py::arg("acceleration") = a,
                  py::arg("jerk") = j, py::arg("min_velocity") = vmin, py::arg("min_acceleration") = amin);
}

/// The motion program as one dict per waypoint: move ('ptp' | 'lin'), stop, dwell [s], zone [rad or m].
py::list program_list(const plan::Task& t) {
  py::list out;
  for (std::size_t k = 0; k < (t.program.empty() ? 0 : t.program.size()); ++k) {
    const auto w = t.spec(k);
    out.append(py::dict(py::arg("move") = util::name_of(w.move), py::arg("stop") = w.stop, py::arg("dwell") = w.dwell,
                        py::arg("zone") = w.zone));
  }
  return out;
}

/// Sets the program from one dict per waypoint (keys move, stop, dwell, zone; missing keys: the defaults).
void set_program_list(plan::Task& t, const py::list& entries) {
  std::vector<plan::WaypointSpec> program;
  for (const auto& e : entries) {
    const auto d = e.cast<py::dict>();
    plan::WaypointSpec w;
    for (const auto& [key, value] : d) {
      const auto k = key.cast<std::string>();
      if (k == "move")
        w.move = util::parse_name<plan::Move>(value.cast<std::string>(), "move");
      else if (k == "stop")
        w.stop = value.cast<bool>();
      else if (k == "dwell")
        w.dwell = value.cast<double>();
      else if (k == "zone")
        w.zone = value.cast<double>();
      else
        throw py::value_error("program: unknown key '" + k + "', expected move, stop, dwell or zone");
    }
    program.push_back(w);
  }
  t.program = std::move(program);
}

py::dict tcp_dict(const plan::TcpLimits& L) {
  return py::dict(py::arg("velocity") = L.velocity, py::arg("acceleration") = L.acceleration, py::arg("jerk") = L.jerk,
                  py::arg("angular_velocity") = L.angular_velocity,
                  py::arg("angular_acceleration") = L.angular_acceleration, py::arg("angular_jerk") = L.angular_jerk);
}

plan::TcpLimits tcp_from(const py::dict& d) {
  plan::TcpLimits L;
  for (const auto& [key, value] : d) {
    const auto k = key.cast<std::string>();
    const double v = value.cast<double>();
    if (k == "velocity")
      L.velocity = v;
    else if (k == "acceleration")
      L.acceleration = v;
    else if (k == "jerk")
      L.jerk = v;
    else if (k == "angular_velocity")
      L.angular_velocity = v;
    else if (k == "angular_acceleration")
      L.angular_acceleration = v;
    else if (k == "angular_jerk")
      L.angular_jerk = v;
    else
      throw py::value_error("tcp_limits: unknown key '" + k + "'");
  }
  L.validate();
  return L;
}

py::dict task_state(const plan::Task& t) {
  if (t.cell)
    throw InputError("cell: a task with a cell cannot be pickled yet; pickle it without and set_cell() after", "cell");
  py::list limits, cartesian;
  for (const auto& l : t.limits)
    limits.append(py::make_tuple(l.lower, l.upper, l.max_velocity, l.max_acceleration, l.max_jerk));
  for (const auto& c : t.cartesian)
    cartesian.append(py::make_tuple(py::make_tuple(c.xyz.x(), c.xyz.y(), c.xyz.z()),
                                    py::make_tuple(c.rpy.x(), c.rpy.y(), c.rpy.z()),
                                    py::make_tuple(c.config.front, c.config.elbow_up, c.config.wrist_positive)));
  py::dict d;
  d["name"] = t.name;
  d["robot"] = robot_state(t.robot);
  d["waypoints"] = t.waypoints;
  d["cartesian"] = cartesian;
  d["ik_start"] = t.ik_start;
  d["limits"] = limits;
  d["optimizers"] = t.optimizers;
  d["settings"] = py::make_tuple(t.settings.population, t.settings.iterations, t.settings.max_evaluations,
                                 t.settings.seed, util::name_of(t.settings.init));
  d["mode"] = plan::to_string(t.mode);
  d["method"] = t.method;
  d["periods"] = py::make_tuple(t.control_period, t.ros_period);
  d["baseline_durations"] = t.baseline_durations;
  d["search"] = py::make_tuple(t.min_duration, t.max_duration, t.certify_tolerance, t.certify);
  d["outputs"] = t.outputs;
  d["max_samples"] = t.max_samples;
  d["smooth_jerk"] = t.smooth_jerk;
  d["allow_wind_up"] = t.allow_wind_up;
  d["wind_up_starts"] = t.wind_up_starts;
  d["start_state"] = t.start_state;
  d["end_state"] = t.end_state;
  d["ranges"] = py::make_tuple(t.velocity_range, t.acceleration_range);
  d["program"] = program_list(t);
  d["tcp_limits"] = tcp_dict(t.tcp_limits);
  d["payload"] = payload_dict(t);
  d["gravity"] = py::make_tuple(t.gravity.x(), t.gravity.y(), t.gravity.z());
  d["torque_limits"] = t.torque_limits;
  d["torque_slow_down"] = t.torque_slow_down;
  return d;
}

plan::Task task_from_state(const py::dict& d) {
  plan::Task t;
  t.name = d["name"].cast<std::string>();
  t.robot = robot_from_state(d["robot"].cast<py::dict>());
  t.waypoints = d["waypoints"].cast<std::vector<std::vector<double>>>();
  using Flags = std::tuple<std::optional<bool>, std::optional<bool>, std::optional<bool>>;
  for (const auto& [x, r, f] :
       d["cartesian"].cast<std::vector<std::tuple<std::array<double, 3>, std::array<double, 3>, Flags>>>())
    t.cartesian.push_back({Eigen::Vector3d(x[0], x[1], x[2]), Eigen::Vector3d(r[0], r[1], r[2]),
                           robot::Configuration{std::get<0>(f), std::get<1>(f), std::get<2>(f)}});
  t.ik_start = d["ik_start"].cast<std::optional<std::vector<double>>>();
  for (const auto& l : d["limits"].cast<std::vector<std::array<double, 5>>>())
    t.limits.push_back({l[0], l[1], l[2], l[3], l[4]});
  t.optimizers = d["optimizers"].cast<std::vector<std::string>>();
  const auto s = d["settings"].cast<py::tuple>();
  t.settings.population = s[0].cast<std::size_t>();
  t.settings.iterations = s[1].cast<std::size_t>();
  t.settings.max_evaluations = s[2].cast<std::optional<std::size_t>>();
  t.settings.seed = s[3].cast<std::uint64_t>();
  t.settings.init = util::parse_name<optim::Initialisation>(s[4].cast<std::string>(), "init");
  t.mode = util::parse_name<plan::Mode>(d["mode"].cast<std::string>(), "mode");
  t.method = d["method"].cast<std::string>();
  const auto p = d["periods"].cast<std::pair<double, double>>();
  t.control_period = p.first;
  t.ros_period = p.second;
  t.baseline_durations = d["baseline_durations"].cast<std::vector<double>>();
  const auto b = d["search"].cast<py::tuple>();
  t.min_duration = b[0].cast<double>();
  t.max_duration = b[1].cast<double>();
  t.certify_tolerance = b[2].cast<double>();
  t.certify = b[3].cast<bool>();
  t.outputs = d["outputs"].cast<std::vector<std::string>>();
  t.max_samples = d["max_samples"].cast<std::size_t>();
  t.smooth_jerk = d["smooth_jerk"].cast<std::optional<double>>();
  t.allow_wind_up = d["allow_wind_up"].cast<bool>();
  t.wind_up_starts = d["wind_up_starts"].cast<int>();
  t.start_state = d["start_state"].cast<std::vector<std::array<double, 2>>>();
  t.end_state = d["end_state"].cast<std::vector<std::array<double, 2>>>();
  const auto ranges = d["ranges"].cast<py::tuple>();
  t.velocity_range = ranges[0].cast<std::vector<std::array<double, 2>>>();
  t.acceleration_range = ranges[1].cast<std::vector<std::array<double, 2>>>();
  if (d.contains("program")) set_program_list(t, d["program"].cast<py::list>());
  if (d.contains("tcp_limits")) t.tcp_limits = tcp_from(d["tcp_limits"].cast<py::dict>());
  if (d.contains("payload")) set_payload(t, d["payload"]);
  if (d.contains("gravity")) {
    const auto g = d["gravity"].cast<std::array<double, 3>>();
    t.gravity = Eigen::Vector3d(g[0], g[1], g[2]);
  }
  if (d.contains("torque_limits")) t.torque_limits = d["torque_limits"].cast<std::vector<double>>();
  if (d.contains("torque_slow_down")) t.torque_slow_down = d["torque_slow_down"].cast<bool>();
  return t;
}
}  // namespace

void bind_task(py::module_& m) {
  py::class_<plan::Task>(m, "Task", "A planning task: robot, waypoints, limits, method, optimizers and seed.")
      .def(py::init(&make_task), py::arg("robot"), py::arg("waypoints"), py::arg("velocity"), py::arg("acceleration"),
           py::kw_only(), py::arg("jerk") = py::none(), py::arg("smooth_jerk") = py::none(),
           py::arg("optimizers") = py::none(), py::arg("method") = "spline353", py::arg("mode") = "synchronized",
           py::arg("seed") = Int{py::int_(1)}, py::arg("population") = Int{py::int_(50)},
           py::arg("iterations") = Int{py::int_(50)}, py::arg("control_period") = plan::Task{}.control_period,
           py::arg("ros_period") = plan::Task{}.ros_period, py::arg("baseline_durations") = py::none(),
           py::arg("name") = "task", py::arg("wind_up") = "forbid", py::arg("start") = py::none(),
           py::arg("end") = py::none(), py::arg("min_velocity") = py::none(), py::arg("min_acceleration") = py::none(),
           py::arg("cell") = py::none(), py::arg("clearance") = 0.0, py::arg("avoid") = false,
           py::arg("payload") = py::none(), py::arg("torque") = py::none(), py::arg("gravity") = py::none(),
           "waypoints: (N, dof) array [rad, or m for a prismatic joint]; velocity, acceleration, jerk: one limit for "
           "every joint or one per joint [rad/s, rad/s², rad/s³ or m/s, m/s², m/s³]; ranges come from the robot. "
           "method: spline353, smooth, bspline, stop or topp; wind_up: 'forbid' (default) or 'allow' (smooth); start, "
           "end: "
           "(dof, 2) [velocity, acceleration] per joint at the first / last waypoint (smooth; default rest); "
           "ros_period [s]: the ROS file's point spacing (0: the knots only); min_velocity, min_acceleration: "
           "asymmetric "
           "lower limits (< 0, as Ruckig's; the methods plan in the symmetric box inside). cell: a cell file (YAML) "
           "whose clearance every result is certified against; clearance [m]: the distance every pair keeps; avoid: "
           "go around collisions with OMPL via points. payload: {mass [kg], com [m], inertia 3x3 [kg m^2]} held at "
           "the "
           "tool (end-effector frame); torque: torque limits [N m] (default the robot's effort); gravity [m/s²] in "
           "the base frame. Integers are range-checked "
           "(ValueError / OverflowError naming them); other bad input raises InputError naming the field.")
      .def_static("paper", &plan::paper_task, "The paper's task (Table 3 waypoints, |q̇| ≤ 1.5, |q̈| ≤ 2).")
      .def_static(
          "from_file", [](const std::filesystem::path& path) { return io::load_task(path.string()); }, py::arg("path"),
          "A task file (YAML; str or os.PathLike); raises InputError with the same message as `armtraj plan --task`.")
      .def_readwrite("name", &plan::Task::name)
      .def_readwrite("method", &plan::Task::method, "trajectory scheme: spline353, smooth, bspline, stop or topp")
      .def_readwrite("optimizers", &plan::Task::optimizers)
      .def_readwrite("control_period", &plan::Task::control_period, "[s] (the CSV samples)")
      .def_readwrite("ros_period", &plan::Task::ros_period, "[s] the ROS file's point spacing; 0: the knots only")
      .def_readwrite("certify", &plan::Task::certify)
      .def_readwrite("smooth_jerk", &plan::Task::smooth_jerk, "[rad/s³] for jerk-limited schemes, or None")
      .def_readwrite("allow_wind_up", &plan::Task::allow_wind_up,
                     "smooth: pass reversal waypoints at speed (overshooting them within the ranges); wind_up='allow'")
      .def_property(
          "wind_up", [](const plan::Task& t) { return std::string(t.allow_wind_up ? "allow" : "forbid"); },
          [](plan::Task& t, const std::string& w) { t.allow_wind_up = wind_up_allowed(w); },
          "'forbid' (default) or 'allow'")
      .def_property(
          "wind_up_starts", [](const plan::Task& t) { return t.wind_up_starts; },
          [](plan::Task& t, const Int& n) {
            t.wind_up_starts = static_cast<int>(int_arg(n, "wind_up_starts", 0, plan::kMaxWindUpStarts));
          },
          "smooth with wind-up allowed: searches from scattered states, 0 (fastest) … 64 (default 4)")
      .def_readwrite("start_state", &plan::Task::start_state,
                     "smooth: per joint [velocity, acceleration] at the first waypoint ([] = rest)")
      .def_readwrite("end_state", &plan::Task::end_state, "smooth: the same at the last waypoint ([] = rest)")
      .def_property(
          "mode", [](const plan::Task& t) { return std::string(plan::to_string(t.mode)); },
          [](plan::Task& t, const std::string& s) { t.mode = util::parse_name<plan::Mode>(s, "mode"); })
      .def_property(
          "seed", [](const plan::Task& t) { return t.settings.seed; },
          [](plan::Task& t, const Int& s) { t.settings.seed = int_arg(s, "seed", 0, optim::kMaxSeed); })
      .def_property_readonly("waypoints", &waypoint_array,
                             "(N, dof) array [rad or m]; a Cartesian task's solved by IK as planning does")
      .def_property_readonly("limits", &limits_dict,
                             "per joint arrays: lower, upper [rad or m], velocity, acceleration, jerk (inf: none) — "
                             "the symmetric box planned "
                             "in — and min_velocity, min_acceleration (the asymmetric lower limits, or −velocity, "
                             "−acceleration)")
      .def_property_readonly("joints", &plan::Task::joints)
      .def_property_readonly("robot", [](const plan::Task& t) { return robot::Kinematics(t.robot); })
      .def("validate", &plan::Task::validate, "Raises InputError naming the field and the value.")
      .def_readwrite("clearance", &plan::Task::clearance, "[m] the distance every checked pair keeps (needs a cell)")
      .def_readwrite("avoid", &plan::Task::avoid, "go around collisions with OMPL via points (needs a cell)")
      .def_property_readonly("has_cell", [](const plan::Task& t) { return t.cell.has_value(); })
      .def_property(
          "program", &program_list,
          [](plan::Task& t, const py::list& p) {
            set_program_list(t, p);
            t.validate();
          },
          "the motion program: one dict per waypoint, {move: 'ptp' | 'lin', stop: bool, dwell: s, zone: rad (joint "
          "waypoints, Euclidean) or m (Cartesian, TCP)}; [] = through every waypoint exactly. Needs method smooth "
          "or stop; lin needs Cartesian waypoints (Task.from_file)")
      .def_property(
          "tcp_limits", [](const plan::Task& t) { return tcp_dict(t.tcp_limits); },
          [](plan::Task& t, const py::dict& d) { t.tcp_limits = tcp_from(d); },
          "LIN moves' TCP limits: velocity [m/s], acceleration [m/s²], jerk [m/s³], angular_velocity [rad/s], "
          "angular_acceleration [rad/s²], angular_jerk [rad/s³]")
      .def_property(
          "payload", [](const plan::Task& t) { return payload_dict(t); },
          [](plan::Task& t, const py::dict& d) {
            set_payload(t, d);
            if (!t.waypoints.empty()) t.validate();  // a Cartesian task is checked when planned (IK first)
          },
          "the body the tool holds: {mass [kg], com (3,) [m], inertia (3, 3) [kg m^2] about the centre of mass}, in "
          "the end-effector frame; optional from_waypoint, to_waypoint (indices from 0): picked and placed there")
      .def_property(
          "torque_limits", &plan::Task::torque_limit,
          [](plan::Task& t, const std::vector<double>& v) {
            t.torque_limits = v;
            if (!t.waypoints.empty()) t.validate();
          },
          "per joint torque limit in force [N m, or N] (the robot's effort unless set; inf: none)")
      .def_property(
          "torque_policy", [](const plan::Task& t) { return std::string(t.torque_slow_down ? "slow_down" : "report"); },
          [](plan::Task& t, const std::string& v) {
            if (v != "slow_down" && v != "report")
              throw InputError("torque_policy: '" + v + "', expected slow_down or report", "torque_policy");
            t.torque_slow_down = v == "slow_down";
          },
          "'slow_down' (default): a result over a torque limit is slowed down uniformly until certified within; "
          "'report': only reported")
      .def_property(
          "gravity", [](const plan::Task& t) { return py::make_tuple(t.gravity.x(), t.gravity.y(), t.gravity.z()); },
          [](plan::Task& t, const std::array<double, 3>& g) {
            t.gravity = Eigen::Vector3d(g[0], g[1], g[2]);
            if (!t.waypoints.empty()) t.validate();
          },
          "gravitational acceleration in the base frame [m/s²]")
      .def(
          "set_cell",
          [](plan::Task& t, const std::optional<std::filesystem::path>& path) {
            if (path)
              t.cell = io::load_cell(path->string(), t.robot);
            else
              t.cell.reset();
          },
          py::arg("path"), "Reads a cell file (YAML; None removes the cell); raises InputError naming file and field.")
      .def("distance", &cell_distance, py::arg("q"),
           "Smallest distance [m] between the robot at q (dof,) and its cell or itself, with the two names.")
      .def(py::pickle(&task_state, &task_from_state))
      .def("__repr__", [](const plan::Task& t) {
        return "<armtraj.Task '" + t.name + "': " + std::to_string(std::max(t.waypoints.size(), t.cartesian.size())) +
               " waypoints, " + std::to_string(t.joints()) + " joints, method " + t.method + ">";
      });
}

}  // namespace armtraj::python
