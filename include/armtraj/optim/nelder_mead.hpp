#pragma once
/// @file nelder_mead.hpp
/// Nelder–Mead simplex minimisation (standard coefficients 1, 2, ½, ½), deterministic, used as the
/// local refiner of the smooth planner. Accepts objectives that return +∞ (treated as worst).
#include <functional>
#include <vector>

namespace armtraj::optim {

struct NelderMeadOptions {
  int max_evaluations = 2000;
  double initial_step = 0.1;   ///< simplex edge along each axis (absolute)
  double f_tolerance = 1e-12;  ///< stop when the simplex values span less than this
  double x_tolerance = 1e-10;  ///< …and the simplex is smaller than this
};

struct NelderMeadResult {
  std::vector<double> x;
  double f = 0;
  int evaluations = 0;
};

/// Minimises f from x0. Never returns a point worse than x0.
NelderMeadResult nelder_mead(const std::function<double(const std::vector<double>&)>& f, std::vector<double> x0,
                             const NelderMeadOptions& opt = {});

}  // namespace armtraj::optim
