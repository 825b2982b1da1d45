#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>

#include "armtraj/optim/optimizer.hpp"
#include "bindings.hpp"

namespace armtraj::python {

namespace {
/// A Python objective as an optim::Problem: one call per point, or one per population when `batch` (the
/// callable then takes an (count, dim) array and returns count values). NaN counts as +∞ (infeasible).
class PythonProblem final : public optim::Problem {
 public:
  PythonProblem(py::function f, std::vector<double> lo, std::vector<double> hi, bool batch)
      : f_(std::move(f)), lo_(std::move(lo)), hi_(std::move(hi)), batch_(batch) {
    validate();
  }
  [[nodiscard]] std::size_t dimension() const override { return lo_.size(); }
  [[nodiscard]] const std::vector<double>& lower() const override { return lo_; }
  [[nodiscard]] const std::vector<double>& upper() const override { return hi_; }
  void evaluate(const double* x, std::size_t count, double* f) const override {
    py::gil_scoped_acquire gil;
    const auto d = static_cast<py::ssize_t>(dimension());
    if (batch_) {
      auto a = new_array({static_cast<py::ssize_t>(count), d});
      std::copy(x, x + count * dimension(), a.mutable_data());
      const auto r = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(f_(a));
      if (!r || static_cast<std::size_t>(r.size()) != count)
        throw py::value_error("minimize: the batch objective must return one number per row");
      for (std::size_t i = 0; i < count; ++i) f[i] = clean(r.data()[i]);
      return;
    }
    for (std::size_t i = 0; i < count; ++i) {
      auto a = new_array({d});
      std::copy(x + i * dimension(), x + (i + 1) * dimension(), a.mutable_data());
      f[i] = clean(f_(a).cast<double>());
    }
  }

 private:
  static double clean(double v) { return std::isnan(v) ? std::numeric_limits<double>::infinity() : v; }
  py::function f_;
  std::vector<double> lo_, hi_;
  bool batch_;
};

py::array_t<double> array_of(const std::vector<double>& v) {
  auto a = new_array({static_cast<py::ssize_t>(v.size())});
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

optim::Result minimize(const py::function& f, const Array& bounds, const std::string& algorithm, const Int& population,
                       const Int& iterations, const Int& seed, bool batch, const std::optional<Int>& max_evaluations) {
  const auto rows = to_rows(bounds, "bounds");
  std::vector<double> lo, hi;
  for (const auto& r : rows) {
    if (r.size() != 2) throw py::value_error("bounds: expected (dim, 2) pairs [lower, upper]");
    lo.push_back(r[0]);
    hi.push_back(r[1]);
  }
  if (!optim::find_optimizer(algorithm))
    throw py::value_error("algorithm: '" + algorithm + "' is not an optimizer, expected " + optim::optimizer_list());
  optim::Settings s;
  s.population = int_arg(population, "population", optim::kMinPopulation, optim::kMaxPopulation);
  s.iterations = int_arg(iterations, "iterations", 1, optim::kMaxIterations);
  s.seed = int_arg(seed, "seed", 0, optim::kMaxSeed);
  if (max_evaluations) s.max_evaluations = int_arg(*max_evaluations, "max_evaluations", 2, optim::kMaxEvaluations);
  try {
    s.validate();
    const PythonProblem p(f, lo, hi, batch);
    const auto opt = optim::make_optimizer(algorithm, s);
    py::gil_scoped_release release;
    return opt->run(p);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
}
}  // namespace

void bind_optim(py::module_ m) {
  py::class_<optim::Result>(m, "OptimizeResult", "Best point, best value and the convergence log of one run.")
      .def_readonly("algorithm", &optim::Result::algorithm)
      .def_property_readonly("x", [](const optim::Result& r) { return array_of(r.best_x); })
      .def_readonly("fun", &optim::Result::best_f)
      .def_readonly("nfev", &optim::Result::evaluations, "objective evaluations (SciPy's name)")
      .def_readonly("nit", &optim::Result::iterations, "iterations (SciPy's name)")
      .def_property_readonly(
          "success", [](const optim::Result& r) { return std::isfinite(r.best_f); },
          "True when a feasible point (finite value) was found")
      .def_property_readonly(
          "status", [](const optim::Result& r) { return std::isfinite(r.best_f) ? 0 : 1; },
          "0: a feasible point found; 1: every point evaluated was infeasible")
      .def_property_readonly("message",
                             [](const optim::Result& r) {
                               return std::isfinite(r.best_f)
                                          ? "budget of iterations/evaluations used; best feasible point returned"
                                          : "no feasible point found (every value NaN or +inf)";
                             })
      .def_readonly("evaluations", &optim::Result::evaluations, "the same as nfev")
      .def_readonly("iterations", &optim::Result::iterations, "the same as nit")
      .def_property_readonly(
          "convergence", [](const optim::Result& r) { return array_of(r.best_per_iteration); },
          "best value after each iteration")
      .def("__repr__", [](const optim::Result& r) {
        return "<armtraj.optim.OptimizeResult " + r.algorithm + ": fun " + std::to_string(r.best_f) + " after " +
               std::to_string(r.evaluations) + " evaluations>";
      });
  m.def("minimize", &minimize, py::arg("f"), py::arg("bounds"), py::kw_only(), py::arg("algorithm") = "gkso",
        py::arg("population") = Int{py::int_(50)}, py::arg("iterations") = Int{py::int_(50)},
        py::arg("seed") = Int{py::int_(1)}, py::arg("batch") = false, py::arg("max_evaluations") = py::none(),
        "Minimise f over the box `bounds` ((dim, 2) array of [lower, upper]) with a registered optimizer (gkso, pso, "
        "ipso). f(x) takes a 1-D array; with batch=True it takes the (count, dim) population and returns count "
        "values. NaN or +inf mark infeasible points. Deterministic per seed; an exception raised in f propagates.");
  m.def("algorithms", &optim::optimizer_names, "The registered optimizers.");
}

}  // namespace armtraj::python
