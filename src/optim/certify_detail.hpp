#pragma once
// Internal pieces shared by the two certifiers (certify.cpp: 2-4 waypoints with monomial bounds;
// certify_general.cpp: 5-9 waypoints with interval gradients). Not installed.
#include <array>
#include <cstddef>
#include <vector>

#include "armtraj/optim/certify.hpp"

namespace armtraj::optim::detail {

/// d-th derivative (w.r.t. s) of the quintic Hermite basis functions, in the order H5, H1, H2, H4, H3
/// (H0 = 1 − H5; p(s) = P0 H0 + V0 H1 + A0 H2 + A1 H3 + V1 H4 + P1 H5 on [0, 1]).
std::array<double, 5> hermite_basis(double s, int d);

/// Lower bound of Σx over the box [lo, hi] (dimension D) subject to the first-order relaxation
/// Σ_k φ_k(x_k − c_k) ≤ β, φ_k(y) = gh_k·y for y < 0 and gl_k·y for y ≥ 0 (mean-value theorem with
/// the derivative ranges [gl_k, gh_k]). Exact per cell around c (a fractional knapsack); +∞ when no
/// cell is feasible.
double cell_knapsack_bound(std::size_t D, const double* lo, const double* hi, const double* c, const double* gl, const double* gh,
                           double beta);

Certificate certify_general(const trajectory::TimeObjective& obj, const std::vector<double>& lower, const std::vector<double>& upper,
                            const CertifyOptions& opt, const std::vector<double>& hint);

}  // namespace armtraj::optim::detail
