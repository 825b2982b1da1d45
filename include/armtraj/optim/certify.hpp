#pragma once
/// @file certify.hpp
/// Certified global minimum of the 3-5-3 time problem (and its 2- and 3-waypoint cases) by
/// branch-and-bound over boxes of durations (docs/method.md §6).
///
/// A box is discarded when it is proven infeasible: by the closed-form end-cubic bounds, or by a
/// witness time s* ∈ [0, 1] of the quintic at which some limit is violated for every point of the box.
/// In normalised time the quintic is q(s) = q1 + Δ2 H5 + 3Δ1 (T/t1) H1 + 6Δ1 (T/t1)² H2 +
/// 3Δ3 (T/t3) H4 − 6Δ3 (T/t3)² H3 (quintic Hermite basis), so its d-th time derivative at s* is a sum
/// of five monomials c·t1^e1·T^e2·t3^e3 whose exact range over a box is attained at its corners.
/// A box is also discarded when its lower corner sum is ≥ UB − tolerance. Upper bounds UB come only
/// from points that pass the exact limit check. On exit, every point of the search box with a total
/// below `lower` is infeasible, and `x` (total `upper`) is feasible: the gap upper − lower ≤ tolerance.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "armtraj/trajectory/objective.hpp"
#include "armtraj/util/names.hpp"

namespace armtraj::optim {

struct CertifyOptions {
  double tolerance = 1e-6;            ///< certified gap [s]
  std::size_t max_boxes = 2'000'000;  ///< stop (status "budget", bounds still valid) after this many boxes
  /// …or after this wall-clock time [s]. Infinite by default: a time limit makes the reported interval depend
  /// on the machine's load, so the planner bounds the work by boxes only (deterministic results).
  double max_seconds = std::numeric_limits<double>::infinity();
  /// Relative slack on limits when proving infeasibility, covering floating-point rounding.
  double rounding_margin = 1e-9;
};

struct Certificate {
  enum class Status { Certified, Infeasible, Budget, Unsupported } status = Status::Unsupported;
  std::vector<double> x;  ///< best feasible durations found [s]
  double upper = 0;       ///< Σ x (feasible) [s]
  double lower = 0;       ///< certified lower bound on the optimum [s]
  std::size_t boxes = 0;  ///< boxes processed
  double wall_ms = 0;
  [[nodiscard]] double gap() const { return upper - lower; }
  [[nodiscard]] bool certified() const { return status == Status::Certified; }
};

const char* to_string(Certificate::Status s);

/// Global minimum of obj over the box [lower, upper]. 2–4 waypoints: monomial witness bounds (fast);
/// 5–9 waypoints: the same branch-and-bound with interval-gradient bounds (slower; hard problems end
/// with status Budget and valid bounds). Status Unsupported otherwise. `hint`, when feasible, seeds
/// the upper bound.
Certificate certify_optimum(const trajectory::TimeObjective& obj, const std::vector<double>& lower,
                            const std::vector<double>& upper, const CertifyOptions& opt = {},
                            const std::vector<double>& hint = {});

}  // namespace armtraj::optim

template <>
struct armtraj::util::EnumNames<armtraj::optim::Certificate::Status> {
  using S = optim::Certificate::Status;
  static constexpr std::string_view what = "a certificate status";
  static constexpr std::array<std::pair<S, std::string_view>, 4> table{{{S::Certified, "certified"},
                                                                        {S::Infeasible, "infeasible"},
                                                                        {S::Budget, "budget"},
                                                                        {S::Unsupported, "unsupported"}}};
};
