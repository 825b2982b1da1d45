#pragma once
/// @file polynomial.hpp
/// Polynomial segments of degree ≤ 5 in local time τ ∈ [0, T] (paper eq. 3–8) and their exact
/// extrema from the roots of the derivative polynomials. Units follow the joint: rad, rad/s, …
#include <array>
#include <limits>

namespace armtraj::trajectory {

/// q(τ) = Σ_k c[k] τ^k on [0, duration]; degree 3 segments have c[4] = c[5] = 0.
struct Segment {
  std::array<double, 6> c{};  ///< coefficients, c[k] multiplies τ^k
  double duration = 0.0;      ///< T [s]

  [[nodiscard]] double position(double t) const {
    return ((((c[5] * t + c[4]) * t + c[3]) * t + c[2]) * t + c[1]) * t + c[0];
  }
  [[nodiscard]] double velocity(double t) const {
    return (((5 * c[5] * t + 4 * c[4]) * t + 3 * c[3]) * t + 2 * c[2]) * t + c[1];
  }
  [[nodiscard]] double acceleration(double t) const {
    return ((20 * c[5] * t + 12 * c[4]) * t + 6 * c[3]) * t + 2 * c[2];
  }
  [[nodiscard]] double jerk(double t) const { return (60 * c[5] * t + 24 * c[4]) * t + 6 * c[3]; }
};

/// Cubic with given end positions and velocities (paper eq. 5–6, corrected: errata item 1):
/// a2 = 3Δ/T² − (2v0+vf)/T, a3 = −2Δ/T³ + (v0+vf)/T².
Segment cubic(double q0, double qf, double v0, double vf, double T);

/// Quintic with given end positions, velocities and accelerations (paper eq. 7–8, corrected:
/// errata item 2 and the a3 term, see docs/method.md §2):
/// a3 = (20Δ − (8vf+12v0)T − (3a0−af)T²)/(2T³), a4 = (−30Δ + (14vf+16v0)T + (3a0−2af)T²)/(2T⁴),
/// a5 = (12Δ − 6(vf+v0)T + (af−a0)T²)/(2T⁵).
Segment quintic(double q0, double qf, double v0, double vf, double a0, double af, double T);

/// Exact extrema of one segment over [0, T].
struct Extrema {
  double q_min = 0, q_max = 0;  ///< position range reached
  double v_abs = 0;             ///< max |q̇|
  double a_abs = 0;             ///< max |q̈|
  double j_abs = 0;             ///< max |jerk|
};

/// Extrema from the root chain: snap (linear) → jerk extrema; jerk roots (quadratic, closed form)
/// → acceleration extrema; acceleration is monotone between them, so each of its roots is bracketed
/// and found by safeguarded Newton → velocity extrema; likewise velocity roots → position extrema.
Extrema extrema(const Segment& s);

/// Peaks needed by time scaling: max |q̇|, |q̈|, |jerk| and whether q stays in [lower, upper].
struct Peaks {
  double v_abs = 0, a_abs = 0, j_abs = 0;
  bool in_range = true;
};
/// Like extrema() but cheaper: the velocity peaks from the closed-form cubic roots of q̈ (plus q̇ at
/// the jerk roots), the range from the Bernstein hull, falling back to the root chain only when the
/// hull cannot decide.
Peaks peaks(const Segment& s, double lower, double upper);

/// Kinematic limits of one joint (rad, rad/s, rad/s², rad/s³).
struct JointLimits {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double max_velocity = 1.0;
  double max_acceleration = 1.0;
  double max_jerk = std::numeric_limits<double>::infinity();  ///< +∞ = no jerk limit
  /// Throws std::invalid_argument for NaN, lower > upper, or non-positive limits.
  void validate() const;
};

/// True when the segment stays within every limit (exact, early exit; relative slack `tol`).
bool within_limits(const Segment& s, const JointLimits& lim, double tol = 0.0);

/// All critical times in (0, T) in one pass of the root chain: the roots of jerk, acceleration and
/// velocity (in that order, each group sorted), at most 9. Returns the count.
int critical_times(const Segment& s, double* out);

/// The real roots in (lo, hi) of c[0] + c[1]·x + … + c[n]·x^n, n ≤ 4, sorted, by the root chain of extrema(): the
/// derivatives' roots, from the quadratic's closed form up, cut (lo, hi) into pieces on which the polynomial is
/// monotone, and each piece whose ends differ in sign holds one root (safeguarded Newton, until a step is below
/// `rel`·(1 + |x|)). None is missed however close to another it lies. `critical` (if given; room for n − 1) receives
/// the roots of the derivative in (lo, hi), where the polynomial may touch zero without changing sign, and
/// `ncritical` their count. Returns the number of roots (at most n).
int real_roots(const std::array<double, 5>& c, int n, double lo, double hi, double* roots, double* critical = nullptr,
               int* ncritical = nullptr, double rel = 1e-13);

}  // namespace armtraj::trajectory
