// The online generator (armtraj/online/generator.hpp) over numpy arrays: armtraj.Online.
#include <pybind11/stl.h>

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "armtraj/error.hpp"
#include "armtraj/online/generator.hpp"
#include "bindings.hpp"

namespace armtraj::python {

namespace {
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::vector<double> per_joint(const Array& x, const char* what, std::size_t n) {
  if (x.ndim() != 1 || (n > 0 && static_cast<std::size_t>(x.shape(0)) != n))
    throw InputError(fmt::format("{}: shape ({}), expected ({},)", what, x.ndim() == 1 ? x.shape(0) : -1, n), what);
  return {x.data(), x.data() + x.shape(0)};
}

py::array_t<double> to_array(const std::vector<double>& x) {
  auto out = new_array({static_cast<py::ssize_t>(x.size())});
  std::copy(x.begin(), x.end(), out.mutable_data());
  return out;
}

online::Generator make(const Array& V, const Array& A, const Array& J, double period, std::size_t max_waypoints,
                       std::size_t max_evaluations, bool wind_up, bool warm_start) {
  const auto v = per_joint(V, "max_velocity", 0);
  const auto a = per_joint(A, "max_acceleration", v.size()), j = per_joint(J, "max_jerk", v.size());
  std::vector<trajectory::JointLimits> limits(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    limits[i].max_velocity = v[i];
    limits[i].max_acceleration = a[i];
    limits[i].max_jerk = j[i];
  }
  online::GeneratorOptions opt;
  opt.period = period;
  opt.max_waypoints = max_waypoints;
  opt.max_evaluations = max_evaluations;
  opt.wind_up = wind_up;
  opt.warm_start = warm_start;
  return online::Generator(std::move(limits), opt);
}
}  // namespace

void bind_online(py::module_& m) {
  py::class_<online::Generator>(m, "Online",
                                "Re-plans from the moving arm inside one control cycle (C++ online::Generator): "
                                "set_target(waypoints, end state) at any time, update(q, v, a) every cycle → status "
                                "and the next setpoint. Units: rad (m), /s, /s², /s³, s.")
      .def(py::init(&make), py::arg("max_velocity"), py::arg("max_acceleration"), py::arg("max_jerk"),
           py::arg("period") = 1e-3, py::arg("max_waypoints") = 8, py::arg("max_evaluations") = 20,
           py::arg("wind_up") = false, py::arg("warm_start") = true)
      .def_property_readonly("joints", &online::Generator::joints)
      .def(
          "set_target",
          [](online::Generator& g, const Array& w, const std::optional<Array>& ev, const std::optional<Array>& ea) {
            if (w.ndim() != 2 && w.ndim() != 1)
              throw InputError(fmt::format("waypoints: {} dimensions, expected (rows, joints)", w.ndim()), "waypoints");
            const std::vector<double> flat(w.data(), w.data() + w.size());
            const auto v = ev ? per_joint(*ev, "end_velocity", g.joints()) : std::vector<double>{};
            const auto a = ea ? per_joint(*ea, "end_acceleration", g.joints()) : std::vector<double>{};
            g.set_target(flat, v, a);
          },
          py::arg("waypoints"), py::arg("end_velocity") = py::none(), py::arg("end_acceleration") = py::none(),
          "The remaining waypoints (rows × joints) and the end state (default: at rest); takes effect at the next "
          "update.")
      .def("request_replan", &online::Generator::request_replan)
      .def(
          "update",
          [](online::Generator& g, const Array& q, const Array& v, const Array& a) {
            const std::size_t n = g.joints();
            const auto state = online::JointState{per_joint(q, "q", n), per_joint(v, "v", n), per_joint(a, "a", n)};
            auto out = g.make_state();
            const auto status = g.update(state, out);
            return py::make_tuple(std::string(online::name(status)), to_array(out.q), to_array(out.v), to_array(out.a));
          },
          py::arg("q"), py::arg("v"), py::arg("a"),
          "One control cycle from the current state: ('working' | 'finished' | 'error', q, v, a) one period later.")
      .def(
          "at",
          [](const online::Generator& g, double t) {
            auto out = g.make_state();
            g.at(t, out);
            return py::make_tuple(to_array(out.q), to_array(out.v), to_array(out.a));
          },
          py::arg("t"), "The plan's state t seconds after its start.")
      .def_property_readonly("time", &online::Generator::time, "[s] since the current plan's start")
      .def_property_readonly("duration", &online::Generator::duration, "[s] of the current plan")
      .def_property_readonly(
          "report",
          [](const online::Generator& g) {
            const auto& r = g.report();
            py::dict d;
            d["duration"] = r.duration;
            d["brake"] = r.brake;
            d["braked"] = r.braked;
            d["stopped"] = r.stopped;
            d["evaluations"] = r.evaluations;
            d["end_state_relaxed"] = r.end_state_relaxed;
            d["rebuilt"] = r.rebuilt;
            d["cut_short"] = r.cut_short;
            d["warm_started"] = r.warm_started;
            return d;
          },
          "What the last re-plan did: duration [s], longest brake [s], joints braked / stopped first, search "
          "evaluations, whether the end state was relaxed to rest or the plan rebuilt from the stop baseline, "
          "families cut short, whether the search started from the previous plan's waypoint states.");
}

}  // namespace armtraj::python
