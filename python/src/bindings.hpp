#pragma once
// Internal to the Python module: one bind function per concept, and the numpy conversions they share.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <chrono>
#include <cstdint>
#include <future>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Core>

#include "armtraj/robot/robot.hpp"
#include "armtraj/util/interrupt.hpp"

namespace armtraj::python {

namespace py = pybind11;

void bind_errors(py::module_& m);  // errors.cpp
void bind_robot(py::module_& m);   // robot.cpp
void bind_task(py::module_& m);    // task.cpp
void bind_plan(py::module_& m);    // plan.cpp
void bind_optim(py::module_ m);    // optim.cpp
void bind_online(py::module_& m);  // online.cpp

/// A C-contiguous float64 array of the given shape, filled by the caller.
inline py::array_t<double> new_array(std::vector<py::ssize_t> shape) {
  return py::array_t<double>(shape);
}

/// Runs `f` (which must not touch Python objects) on a worker thread with the GIL released, checking for signals
/// every 20 ms: Ctrl-C stops the computation at its next interruption point and raises KeyboardInterrupt.
template <class F>
auto interruptible(F&& f) -> decltype(f()) {
  std::packaged_task<decltype(f())()> task(std::forward<F>(f));
  auto done = task.get_future();
  std::thread worker(std::move(task));
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    while (done.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready) {
      py::gil_scoped_acquire acquire;
      if (!interrupted && PyErr_CheckSignals() != 0) {
        interrupted = true;
        util::request_interrupt();
      }
    }
  }
  worker.join();
  if (interrupted) {
    util::clear_interrupt();
    throw py::error_already_set();  // the KeyboardInterrupt PyErr_CheckSignals raised
  }
  return done.get();
}

/// A 1-D sequence of numbers as a vector (numpy array, list or tuple); ValueError naming `what` otherwise.
std::vector<double> to_vector(const py::handle& x, const char* what);
/// A 2-D array-like as rows; every row the same length.
std::vector<std::vector<double>> to_rows(const py::handle& x, const char* what);
/// An Eigen matrix as a numpy array (copied).
py::array_t<double> to_array(const Eigen::MatrixXd& m);

/// A float64 array argument, converted from any numeric array-like (lists, float32, int arrays).
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// An integer argument of any size (Python int, numpy integers: anything with __index__, not bool or float), range
/// checked by int_arg; shown as `int` in signatures.
struct Int {
  py::int_ value;
};

/// A limit argument: one number for every joint or one per joint. Taken as any object and converted by
/// per_joint, so that every wrong value (a string, a 0-d or 2-D array, complex numbers) is an error naming the field.
struct Limit {
  py::object value;
};

/// The per-joint values of `x` (a number is repeated n times): TypeError for what is not numbers, ValueError for a
/// wrong count, each naming `what`.
std::vector<double> per_joint(const Limit& x, std::size_t n, const char* what);

/// An integer argument `name` in [lo, hi]: ValueError below lo, OverflowError above hi, each naming the argument,
/// its value and the range.
std::uint64_t int_arg(const Int& value, const char* name, std::uint64_t lo, std::uint64_t hi);

/// wind_up= "allow" → true, "forbid" → false; ValueError naming wind_up otherwise.
bool wind_up_allowed(const std::string& rule);

/// Raises ValueError naming `what` when any element is NaN or infinite.
void require_finite(const double* x, std::size_t n, const char* what);

/// A robot as plain Python data (dict of names, numbers and lists) and back: what pickle stores.
py::dict robot_state(const robot::Robot& r);
/// Mass properties as {mass [kg], com (3,) [m], inertia (3, 3) [kg·m²]} and back (ValueError naming `what`).
py::dict inertial_dict(const robot::Inertial& in);
robot::Inertial inertial_from(const py::handle& d, const std::string& what);
robot::Robot robot_from_state(const py::dict& d);

}  // namespace armtraj::python

namespace pybind11::detail {
template <>
struct type_caster<armtraj::python::Int> {
  PYBIND11_TYPE_CASTER(armtraj::python::Int, const_name("int"));
  bool load(handle src, bool) {
    if (!src || PyBool_Check(src.ptr()) || !PyIndex_Check(src.ptr())) return false;
    value.value = reinterpret_steal<int_>(PyNumber_Index(src.ptr()));
    if (!value.value) PyErr_Clear();
    return static_cast<bool>(value.value);
  }
  static handle cast(const armtraj::python::Int& v, return_value_policy, handle) { return v.value.inc_ref(); }
};
template <>
struct type_caster<armtraj::python::Limit> {
  PYBIND11_TYPE_CASTER(armtraj::python::Limit, const_name("Union[float, List[float]]"));
  bool load(handle src, bool) {
    if (!src || src.is_none()) return false;
    value.value = reinterpret_borrow<object>(src);
    return true;
  }
  static handle cast(const armtraj::python::Limit& v, return_value_policy, handle) { return v.value.inc_ref(); }
};
}  // namespace pybind11::detail
