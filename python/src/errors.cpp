#include <cmath>

#include "armtraj/error.hpp"
#include "bindings.hpp"

namespace armtraj::python {

std::vector<double> to_vector(const py::handle& x, const char* what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(x);  // empty if not numeric
  if (!a || a.ndim() != 1) throw py::value_error(std::string(what) + ": expected a 1-D sequence of numbers");
  return {a.data(), a.data() + a.size()};
}

std::vector<double> per_joint(const Limit& x, std::size_t n, const char* what) {
  PyObject* p = x.value.ptr();
  const auto kind = py::isinstance<py::array>(x.value) ? x.value.attr("dtype").attr("kind").cast<std::string>() : "";
  const bool refused = PyUnicode_Check(p) || PyBytes_Check(p) || PyBool_Check(p) || kind == "c" || kind == "b";
  const auto a = refused ? Array() : Array::ensure(x.value);
  if (refused || !a)
    throw py::type_error(std::string(what) + ": " +
                         py::str(py::type::handle_of(x.value).attr("__name__")).cast<std::string>() +
                         ", expected a number or one number per joint");
  const bool scalar = (!PySequence_Check(p) && PyNumber_Check(p)) ||
                      (py::isinstance<py::array>(x.value) && x.value.attr("ndim").cast<int>() == 0);
  if (scalar) return std::vector<double>(n, PyFloat_AsDouble(p));
  if (a.ndim() != 1)
    throw InputError(std::string(what) + ": a " + std::to_string(a.ndim()) + "-D array, expected " + std::to_string(n) +
                     " values (one per joint) or one number");
  if (static_cast<std::size_t>(a.size()) != n)
    throw InputError(std::string(what) + ": " + std::to_string(a.size()) + " values, expected " + std::to_string(n) +
                     " (one per joint) or one number");
  return {a.data(), a.data() + a.size()};
}

std::vector<std::vector<double>> to_rows(const py::handle& x, const char* what) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(x);
  if (!a || a.ndim() != 2) throw py::value_error(std::string(what) + ": expected a 2-D array (rows × columns)");
  std::vector<std::vector<double>> rows(static_cast<std::size_t>(a.shape(0)));
  const py::ssize_t n = a.shape(1);  // pointer arithmetic, not a.data(i, 0): a row may be empty
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    rows[static_cast<std::size_t>(i)].assign(a.data() + i * n, a.data() + (i + 1) * n);
  return rows;
}

py::array_t<double> to_array(const Eigen::MatrixXd& m) {
  auto a = new_array({m.rows(), m.cols()});
  auto r = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) r(i, j) = m(i, j);
  return a;
}

std::uint64_t int_arg(const Int& arg, const char* name, std::uint64_t lo, std::uint64_t hi) {
  const py::int_& value = arg.value;
  const std::string v = py::str(py::handle(value)).cast<std::string>();
  const std::string range = std::to_string(lo) + ".." + std::to_string(hi);
  if (value < py::int_(lo)) throw py::value_error(std::string(name) + ": " + v + " is out of range, expected " + range);
  if (value > py::int_(hi)) {
    PyErr_SetString(PyExc_OverflowError, (std::string(name) + ": " + v + " is too large, expected " + range).c_str());
    throw py::error_already_set();
  }
  return value.cast<std::uint64_t>();
}

bool wind_up_allowed(const std::string& w) {
  if (w != "allow" && w != "forbid")
    throw py::value_error("wind_up: '" + w + "' is not a wind-up rule, expected 'forbid' or 'allow'");
  return w == "allow";
}

void require_finite(const double* x, std::size_t n, const char* what) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(x[i]))
      throw py::value_error(std::string(what) + ": element " + std::to_string(i) + " is " + std::to_string(x[i]) +
                            ", expected finite numbers");
}

void bind_errors(py::module_& m) {
  // InputError is a ValueError: bad input, with the task file's message (file:line:column, field, value).
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<OutputError>(m, "OutputError", PyExc_OSError);
}

}  // namespace armtraj::python
