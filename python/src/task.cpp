#include <pybind11/stl.h>

#include <cmath>

#include "armtraj/error.hpp"
#include "armtraj/io/task_file.hpp"
#include "armtraj/plan/task.hpp"
#include "armtraj/robot/kinematics.hpp"
#include "bindings.hpp"

namespace armtraj::python {

namespace {
/// A limit given as one number for every joint or one per joint.
std::vector<double> per_joint(const py::handle& x, std::size_t n, const char* what) {
  if (py::isinstance<py::float_>(x) || py::isinstance<py::int_>(x)) return std::vector<double>(n, x.cast<double>());
  auto v = to_vector(x, what);
  if (v.size() != n)
    throw InputError(std::string(what) + ": " + std::to_string(v.size()) + " values, expected " + std::to_string(n) +
                     " (one per joint) or one number");
  return v;
}

plan::Task make_task(const robot::Kinematics& robot, const py::handle& waypoints, const py::handle& velocity,
                     const py::handle& acceleration, const py::object& jerk, const py::object& smooth_jerk,
                     const py::object& optimizers, const std::string& method, const std::string& mode,
                     std::uint64_t seed, std::size_t population, std::size_t iterations, double control_period,
                     const py::object& baseline_durations, const std::string& name) {
  plan::Task t;
  t.name = name;
  t.robot = robot.robot();
  t.waypoints = to_rows(waypoints, "waypoints");
  const std::size_t n = t.joints();
  const auto v = per_joint(velocity, n, "limits.velocity"), a = per_joint(acceleration, n, "limits.acceleration");
  const auto j = jerk.is_none() ? std::vector<double>(n, INFINITY) : per_joint(jerk, n, "limits.jerk");
  t.limits = plan::joint_limits(t.robot, v, a, j);
  if (!smooth_jerk.is_none()) t.smooth_jerk = smooth_jerk.cast<double>();
  if (!optimizers.is_none()) t.optimizers = optimizers.cast<std::vector<std::string>>();
  t.method = method;
  t.mode = util::parse_name<plan::Mode>(mode, "mode");
  t.settings.seed = seed;
  t.settings.population = population;
  t.settings.iterations = iterations;
  t.control_period = control_period;
  if (!baseline_durations.is_none()) t.baseline_durations = to_vector(baseline_durations, "baseline_durations");
  t.validate();
  return t;
}

py::array_t<double> waypoint_array(const plan::Task& t) {
  auto a = new_array({static_cast<py::ssize_t>(t.waypoints.size()), static_cast<py::ssize_t>(t.joints())});
  auto r = a.mutable_unchecked<2>();
  for (std::size_t k = 0; k < t.waypoints.size(); ++k)
    for (std::size_t j = 0; j < t.joints(); ++j) r(k, j) = t.waypoints[k][j];
  return a;
}
}  // namespace

void bind_task(py::module_& m) {
  py::class_<plan::Task>(m, "Task", "A planning task: robot, waypoints, limits, method, optimizers and seed.")
      .def(py::init(&make_task), py::arg("robot"), py::arg("waypoints"), py::arg("velocity"), py::arg("acceleration"),
           py::kw_only(), py::arg("jerk") = py::none(), py::arg("smooth_jerk") = py::none(),
           py::arg("optimizers") = py::none(), py::arg("method") = "spline353", py::arg("mode") = "synchronized",
           py::arg("seed") = 1, py::arg("population") = 50, py::arg("iterations") = 50,
           py::arg("control_period") = 0.001, py::arg("baseline_durations") = py::none(), py::arg("name") = "task",
           "waypoints: (N, dof) array [rad]; velocity, acceleration, jerk: one limit for every joint or one per joint "
           "[rad/s, rad/s², rad/s³]; ranges come from the robot. Raises InputError naming the field.")
      .def_static("paper", &plan::paper_task, "The paper's task (Table 3 waypoints, |q̇| ≤ 1.5, |q̈| ≤ 2).")
      .def_static(
          "from_file", [](const std::string& path) { return io::load_task(path); }, py::arg("path"),
          "A task file (YAML); raises InputError with the same message as `armtraj plan --task`.")
      .def_readwrite("name", &plan::Task::name)
      .def_readwrite("method", &plan::Task::method, "trajectory scheme: spline353, smooth, bspline")
      .def_readwrite("optimizers", &plan::Task::optimizers)
      .def_readwrite("control_period", &plan::Task::control_period, "[s]")
      .def_readwrite("certify", &plan::Task::certify)
      .def_readwrite("smooth_jerk", &plan::Task::smooth_jerk, "[rad/s³] for jerk-limited schemes, or None")
      .def_readwrite("allow_wind_up", &plan::Task::allow_wind_up,
                     "smooth: pass reversal waypoints at speed (overshooting them within the ranges)")
      .def_readwrite("start_state", &plan::Task::start_state,
                     "smooth: per joint [velocity rad/s, acceleration rad/s²] at the first waypoint ([] = rest)")
      .def_readwrite("end_state", &plan::Task::end_state, "smooth: the same at the last waypoint ([] = rest)")
      .def_property(
          "mode", [](const plan::Task& t) { return std::string(plan::to_string(t.mode)); },
          [](plan::Task& t, const std::string& s) { t.mode = util::parse_name<plan::Mode>(s, "mode"); })
      .def_property(
          "seed", [](const plan::Task& t) { return t.settings.seed; },
          [](plan::Task& t, std::uint64_t s) { t.settings.seed = s; })
      .def_property_readonly("waypoints", &waypoint_array, "(N, dof) array [rad]")
      .def_property_readonly("joints", &plan::Task::joints)
      .def_property_readonly("robot", [](const plan::Task& t) { return robot::Kinematics(t.robot); })
      .def("validate", &plan::Task::validate, "Raises InputError naming the field and the value.")
      .def("__repr__", [](const plan::Task& t) {
        return "<armtraj.Task '" + t.name + "': " + std::to_string(t.waypoints.size()) + " waypoints, " +
               std::to_string(t.joints()) + " joints, method " + t.method + ">";
      });
}

}  // namespace armtraj::python
