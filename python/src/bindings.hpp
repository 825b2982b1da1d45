#pragma once
// Internal to the Python module: one bind function per concept, and the numpy conversions they share.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "armtraj/robot/robot.hpp"

namespace armtraj::python {

namespace py = pybind11;

void bind_errors(py::module_& m);  // errors.cpp
void bind_robot(py::module_& m);   // robot.cpp
void bind_task(py::module_& m);    // task.cpp
void bind_plan(py::module_& m);    // plan.cpp
void bind_optim(py::module_ m);    // optim.cpp

/// A C-contiguous float64 array of the given shape, filled by the caller.
inline py::array_t<double> new_array(std::vector<py::ssize_t> shape) {
  return py::array_t<double>(shape);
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

/// An integer argument `name` in [lo, hi]: ValueError below lo, OverflowError above hi, each naming the argument,
/// its value and the range.
std::uint64_t int_arg(const Int& value, const char* name, std::uint64_t lo, std::uint64_t hi);

/// wind_up= "allow" → true, "forbid" → false; ValueError naming wind_up otherwise.
bool wind_up_allowed(const std::string& rule);

/// Raises ValueError naming `what` when any element is NaN or infinite.
void require_finite(const double* x, std::size_t n, const char* what);

/// A robot as plain Python data (dict of names, numbers and lists) and back: what pickle stores.
py::dict robot_state(const robot::Robot& r);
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
}  // namespace pybind11::detail
