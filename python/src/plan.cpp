#include <pybind11/stl.h>

#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "armtraj/error.hpp"
#include "armtraj/io/output_folder.hpp"
#include "armtraj/io/results.hpp"
#include "armtraj/plan/planner.hpp"
#include "armtraj/util/memory.hpp"
#include "bindings.hpp"

namespace armtraj::python {

namespace {
py::object maybe(double x) {
  return std::isfinite(x) ? py::object(py::float_(x)) : py::object(py::none());
}

py::array_t<double> segment_times(const plan::MethodResult& r) {
  const std::size_t n = r.joints.size(), k = n ? r.joints[0].segment_times.size() : 0;
  auto a = new_array({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(k)});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t s = 0; s < k; ++s) m(j, s) = r.joints[j].segment_times[s];
  return a;
}

/// (t, q, qd, qdd): shapes (K,), (K, dof) ×3 — the samples at `period` (default: the task's control period).
py::tuple sample(const plan::MethodResult& r, const std::optional<double>& period_or_none, double task_period) {
  const double period = period_or_none.value_or(task_period);
  std::vector<trajectory::Sample> other;  // only when the period is not the task's (whose samples are kept)
  if (period != task_period || r.samples.empty()) {
    if (!(period > 0) || !std::isfinite(period)) throw py::value_error("period: expected a positive number [s]");
    const double K = std::floor(r.trajectory.duration() / period) + 2, n = static_cast<double>(r.trajectory.joints());
    util::check_memory(K * (3 * (40 + 8 * n) + 8 * (2 + 3 * n)), "period",
                       fmt::format("sampling the {:.6g} s trajectory every {:g} s ({:.3g} samples)",
                                   r.trajectory.duration(), period, K),
                       "sample less often, or evaluate at chosen times");
    py::gil_scoped_release release;
    other = r.trajectory.sample(period);
  }
  const auto& s = other.empty() ? r.samples : other;
  const auto K = static_cast<py::ssize_t>(s.size()), n = static_cast<py::ssize_t>(r.trajectory.joints());
  auto t = new_array({K});
  auto q = new_array({K, n}), qd = new_array({K, n}), qdd = new_array({K, n});
  double *pt = t.mutable_data(), *pq = q.mutable_data(), *pv = qd.mutable_data(), *pa = qdd.mutable_data();
  for (py::ssize_t i = 0; i < K; ++i) {
    const auto& x = s[static_cast<std::size_t>(i)];
    pt[i] = x.t;
    std::copy(x.q.begin(), x.q.end(), pq + i * n);
    std::copy(x.qd.begin(), x.qd.end(), pv + i * n);
    std::copy(x.qdd.begin(), x.qdd.end(), pa + i * n);
  }
  return py::make_tuple(t, q, qd, qdd);
}

/// The `order`-th derivative (0 position … 3 jerk) of every joint at the times `ts` [s]: shape (dof,) for a scalar
/// time, (K, dof) for K times. Before 0 the start state, after the end the held final position.
py::array_t<double> evaluate(const plan::MethodResult& r, const Array& ts, int order) {
  if (order < 0 || order > 3)
    throw py::value_error("order: " + std::to_string(order) +
                          ", expected 0 (position), 1, "
                          "2 or 3 (jerk)");
  if (ts.ndim() > 1) throw py::value_error("t: expected a number or a 1-D array of times [s]");
  require_finite(ts.data(), static_cast<std::size_t>(ts.size()), "t");
  const auto n = static_cast<py::ssize_t>(r.trajectory.joints()), K = static_cast<py::ssize_t>(ts.size());
  auto out = ts.ndim() == 0 ? new_array({n}) : new_array({K, n});
  double* o = out.mutable_data();
  for (py::ssize_t i = 0; i < K; ++i)
    for (py::ssize_t j = 0; j < n; ++j)
      o[i * n + j] = r.trajectory.derivative(static_cast<std::size_t>(j), ts.data()[i], order);
  return out;
}

plan::PlanOutput run(plan::Task task, const std::optional<std::string>& optimizer,
                     const std::optional<std::string>& mode, const std::optional<std::string>& method,
                     const std::optional<Int>& seed, const std::optional<std::string>& wind_up,
                     const std::optional<Int>& wind_up_starts, const std::optional<Int>& jobs) {
  if (optimizer && *optimizer != "all") task.optimizers = {*optimizer};
  if (mode) task.mode = util::parse_name<plan::Mode>(*mode, "mode");
  if (method) task.method = *method;
  if (seed) task.settings.seed = int_arg(*seed, "seed", 0, optim::kMaxSeed);
  if (wind_up) task.allow_wind_up = wind_up_allowed(*wind_up);
  if (wind_up_starts)
    task.wind_up_starts = static_cast<int>(int_arg(*wind_up_starts, "wind_up_starts", 0, plan::kMaxWindUpStarts));
  if (jobs) task.threads = static_cast<int>(int_arg(*jobs, "jobs", 0, 1'000'000));
  return interruptible([&] { return plan::run_plan(std::move(task)); });
}

}  // namespace

void bind_plan(py::module_& m) {
  py::class_<plan::MethodResult>(m, "Result", "One planned trajectory (one optimizer, or a scheme's own solver).")
      .def_readonly("optimizer", &plan::MethodResult::optimizer)
      .def_readonly("method", &plan::MethodResult::method)
      .def_property_readonly("mode", [](const plan::MethodResult& r) { return std::string(plan::to_string(r.mode)); })
      .def_readonly("total_time", &plan::MethodResult::total_time, "cycle time [s]")
      .def_property_readonly("segment_times", &segment_times, "(dof, N−1) array of segment durations [s]")
      .def_property_readonly(
          "optimum", [](const plan::MethodResult& r) { return maybe(r.optimum); },
          "certified optimal cycle of the family [s], or None")
      .def_property_readonly(
          "gap", [](const plan::MethodResult& r) { return maybe(r.gap); },
          "total_time − certified lower end [s], or None")
      .def_property_readonly(
          "optimum_interval",
          [](const plan::MethodResult& r) { return py::make_tuple(maybe(r.optimum_lower), maybe(r.optimum_upper)); },
          "(lower, upper): the optimal cycle lies within [s] (None when no certificate applies)")
      .def_readonly("lower_bound", &plan::MethodResult::lower_bound, "physical lower bound of the cycle [s]")
      .def_property_readonly(
          "reference", [](const plan::MethodResult& r) { return maybe(r.reference); },
          "smooth: the stop baseline's cycle [s] (stopping at every waypoint), or None")
      .def_readonly("within_limits", &plan::MethodResult::within_limits, "every limit holds (exact check)")
      .def_property_readonly(
          "clearance",
          [](const plan::MethodResult& r) -> py::object {
            if (!r.clearance) return py::none();
            const auto& c = *r.clearance;
            py::dict d;
            d["status"] = util::name_of(c.status);
            d["collision_free"] = c.free();
            d["required_m"] = c.clearance;
            d["certified_m"] = maybe(c.certified);
            d["min_distance_m"] = maybe(c.min_distance);
            d["between"] = c.a.empty() ? py::object(py::none()) : py::object(py::make_tuple(c.a, c.b));
            d["time_s"] = c.time;
            return d;
          },
          "the clearance certificate against the task's cell (None without one): status free | too_close | colliding "
          "| unproven, certified_m (proven lower bound), min_distance_m with the pair and time_s")
      .def_property_readonly(
          "program",
          [](const plan::MethodResult& r) -> py::object {
            if (!r.program) return py::none();
            const auto& p = *r.program;
            py::list w, lin;
            for (const auto& x : p.waypoints)
              w.append(py::dict(py::arg("time_s") = x.time, py::arg("deviation") = x.deviation,
                                py::arg("zone") = x.zone, py::arg("stop") = x.stop, py::arg("dwell_s") = x.dwell,
                                py::arg("rest_speed") = x.rest_speed,
                                py::arg("rest_acceleration") = x.rest_acceleration));
            for (const auto& l : p.lin)
              lin.append(py::dict(py::arg("to") = l.to, py::arg("start_s") = l.start,
                                  py::arg("duration_s") = l.duration, py::arg("length_m") = l.length,
                                  py::arg("lower_bound_s") = l.lower_bound,
                                  py::arg("deviation_m") = l.deviation.position,
                                  py::arg("orientation_deviation_rad") = l.deviation.orientation,
                                  py::arg("peak_tcp_speed_m_s") = l.deviation.peak_speed));
            return py::dict(py::arg("waypoints") = w, py::arg("lin") = lin,
                            py::arg("exact_cycle_s") = maybe(p.exact_cycle), py::arg("within") = p.within,
                            py::arg("violation") = p.violation);
          },
          "a motion program's certificate (None without a program): per waypoint time_s, deviation (rad or m, an "
          "upper bound of the closest approach), zone, stop, dwell_s, rest_speed; per LIN move deviation_m, "
          "orientation_deviation_rad, peak_tcp_speed_m_s (certified); exact_cycle_s (every zone 0)")
      .def_property_readonly(
          "torque",
          [](const plan::MethodResult& r) -> py::object {
            if (!r.torque) return py::none();
            py::list joints;
            for (const auto& x : r.torque->joints)
              joints.append(py::dict(py::arg("limit") = x.limit, py::arg("peak") = x.peak,
                                     py::arg("peak_time_s") = x.peak_time, py::arg("certified_bound") = x.bound));
            return py::dict(py::arg("joints") = joints, py::arg("within") = r.torque->within,
                            py::arg("violation") = r.torque->violation, py::arg("boxes") = r.torque->boxes,
                            py::arg("slowdown") = r.torque_slowdown);
          },
          "the torque certificate (None for a robot without mass properties): per joint limit, peak at the samples, "
          "peak_time_s and certified_bound over the whole motion [N m]; within, violation; slowdown (the uniform "
          "slow-down factor applied to keep them, 1 if none)")
      .def_property_readonly(
          "torques",
          [](const plan::MethodResult& r) {
            const auto K = static_cast<py::ssize_t>(r.torques.size()), n = static_cast<py::ssize_t>(r.joints.size());
            auto a = new_array({K, n});
            for (py::ssize_t i = 0; i < K; ++i)
              std::copy(r.torques[static_cast<std::size_t>(i)].begin(), r.torques[static_cast<std::size_t>(i)].end(),
                        a.mutable_data() + i * n);
            return a;
          },
          "(K, dof) joint torques [N m] at the control samples (the times of sample()); (0, dof) without mass "
          "properties")
      .def_readonly("evaluations", &plan::MethodResult::evaluations)
      .def_readonly("runtime_ms", &plan::MethodResult::runtime_ms, "optimizer wall time [ms]")
      .def_readonly("path_length_m", &plan::MethodResult::path_length_m,
                    "end-effector path length from FK at the control samples [m]")
      .def_property_readonly(
          "convergence",
          [](const plan::MethodResult& r) {
            std::vector<py::array_t<double>> c;
            for (const auto& v : r.convergence) {
              auto a = new_array({static_cast<py::ssize_t>(v.size())});
              std::copy(v.begin(), v.end(), a.mutable_data());
              c.push_back(a);
            }
            return c;
          },
          "best total time after each iteration: one array (synchronized) or one per joint")
      .def_property_readonly(
          "peaks",
          [](const plan::MethodResult& r) {
            std::vector<py::dict> p;
            for (const auto& j : r.joints)
              p.push_back(py::dict(py::arg("velocity") = j.peaks.v_abs, py::arg("acceleration") = j.peaks.a_abs,
                                   py::arg("jerk") = j.peaks.j_abs, py::arg("position_min") = j.peaks.q_min,
                                   py::arg("position_max") = j.peaks.q_max));
            return p;
          },
          "exact peaks per joint")
      .def("__repr__", [](const plan::MethodResult& r) {
        return "<armtraj.Result " + r.optimizer + ": cycle " + std::to_string(r.total_time) + " s>";
      });

  py::class_<plan::PlanOutput>(m, "PlanOutput", "Everything the planner returns (wrapped by armtraj.Plan).")
      .def_readonly("results", &plan::PlanOutput::results)
      .def_property_readonly("baseline",
                             [](const plan::PlanOutput& p) {
                               return p.task.baseline_durations.empty() ? py::object(py::none()) : py::cast(p.baseline);
                             })
      .def_readonly("task", &plan::PlanOutput::task)
      .def_property_readonly("lower_bound", [](const plan::PlanOutput& p) { return p.bound.cycle; })
      .def_property_readonly("jerk_lower_bound", [](const plan::PlanOutput& p) { return p.jerk_bound.cycle; })
      .def(
          "sample",
          [](const plan::PlanOutput& p, std::size_t i, const std::optional<double>& period) {
            return sample(p.results.at(i), period, p.task.control_period);
          },
          py::arg("index"), py::arg("period") = py::none())
      .def(
          "evaluate",
          [](const plan::PlanOutput& p, std::size_t i, const Array& ts, int order) {
            return evaluate(p.results.at(i), ts, order);
          },
          py::arg("index"), py::arg("t"), py::arg("order") = 0)
      .def(
          "ros_yaml",
          [](const plan::PlanOutput& p, std::size_t i) {
            const auto& r = p.results.at(i);
            return io::ros_trajectory_yaml(p.task.robot, io::ros_points(r.trajectory, p.task.ros_period),
                                           io::limit_violation(r, p.limits, p.task.robot));
          },
          py::arg("index"))
      .def(
          "csv",
          [](const plan::PlanOutput& p, std::size_t i) {
            const auto& r = p.results.at(i);
            return io::trajectory_csv(p.task.robot, r.samples, io::limit_violation(r, p.limits, p.task.robot));
          },
          py::arg("index"))
      .def("summary_json", [](const plan::PlanOutput& p) { return io::summary_text(p, {}); })
      .def(
          "save",
          [](const plan::PlanOutput& p, const std::string& folder, const std::vector<std::string>& outputs) {
            py::gil_scoped_release release;
            io::OutputFolder f(folder, folder);
            io::WriteOptions o;
            if (!outputs.empty()) o.outputs = {outputs.begin(), outputs.end()};
            const auto rep = io::write_plan(p, f, o);
            f.commit();
            return rep.files;
          },
          py::arg("folder"), py::arg("outputs") = std::vector<std::string>{});

  m.def("_plan", &run, py::arg("task"), py::arg("optimizer") = py::none(), py::arg("mode") = py::none(),
        py::arg("method") = py::none(), py::arg("seed") = py::none(), py::arg("wind_up") = py::none(),
        py::arg("wind_up_starts") = py::none(), py::arg("jobs") = py::none());
  m.def(
      "_plan_times_ms",
      [](const plan::Task& task, int repeats) {
        py::gil_scoped_release release;
        std::vector<double> ms;
        for (int i = 0; i < repeats; ++i) {
          const auto t0 = std::chrono::steady_clock::now();
          (void)plan::run_plan(task);
          ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        }
        return ms;
      },
      py::arg("task"), py::arg("repeats"), "Wall times of run_plan called from C++ (for the overhead benchmark).");
}

}  // namespace armtraj::python
