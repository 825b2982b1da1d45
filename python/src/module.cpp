// The armtraj Python module: robots, tasks, the planner and the optimizers over numpy arrays. The GIL is released
// while C++ plans; arrays are filled in C++ (no per-element Python loops).
#include <pybind11/pybind11.h>

#include "armtraj/version.hpp"
#include "bindings.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_armtraj, m) {
  m.doc() = "armtraj: time-optimal, smooth joint trajectories for industrial robot arms (SI units: rad, s, m)";
  m.attr("__version__") = armtraj::kVersion;
  armtraj::python::bind_errors(m);
  armtraj::python::bind_robot(m);
  armtraj::python::bind_task(m);
  armtraj::python::bind_plan(m);
  armtraj::python::bind_online(m);
  armtraj::python::bind_optim(m.def_submodule("optim", "GKSO, PSO and I-PSO on your own problems"));
}
