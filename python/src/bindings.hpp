#pragma once
// Internal to the Python module: one bind function per concept, and the numpy conversions they share.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <vector>

#include <Eigen/Core>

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

}  // namespace armtraj::python
