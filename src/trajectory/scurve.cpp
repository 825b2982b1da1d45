#include "armtraj/trajectory/scurve.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace armtraj::trajectory {

namespace {
/// Time to accelerate from rest to velocity v and its peak acceleration (jerk-limited when J is finite).
void accelerate(double v, double A, double J, double& time, double& peak) {
  if (!std::isfinite(J)) {
    peak = A;
    time = v / A;
  } else if (v >= A * A / J) {
    peak = A;
    time = v / A + A / J;
  } else {
    peak = std::sqrt(v * J);
    time = 2 * std::sqrt(v / J);
  }
}

/// Peak velocity of the profile that does not reach V: v·T_a(v) = D.
double peak_velocity(double D, double A, double J) {
  if (!std::isfinite(J)) return std::sqrt(D * A);  // v²/A = D
  const double v_plateau = A * A / J;
  if (v_plateau * (v_plateau / A + A / J) <= D)  // the acceleration plateau is reached: v²/A + vA/J − D = 0
    return 0.5 * A * (-A / J + std::sqrt(A * A / (J * J) + 4 * D / A));
  return std::cbrt(D * D * J / 4);  // triangular acceleration: D = v·2√(v/J)
}

struct Phases {
  double jerk_time, plateau_time, cruise_time, peak_acc, peak_vel;
};

Phases phases(double D, double V, double A, double J) {
  double ta = 0, ap = 0;
  accelerate(V, A, J, ta, ap);
  double v = V;
  if (D < V * ta) {
    v = peak_velocity(D, A, J);
    accelerate(v, A, J, ta, ap);
  }
  const double tj = std::isfinite(J) ? ap / J : 0.0;
  return {tj, std::max(0.0, ta - 2 * tj), std::max(0.0, D / v - ta), ap, v};
}
}  // namespace

/// The S-curve's minimal time from its phases (bang-bang's closed form without a jerk limit), as if nothing
/// underflowed.
double scurve_time(const Phases& p, double D, double V, double A, double J) {
  if (!std::isfinite(J)) return D >= V * V / A ? D / V + V / A : 2 * std::sqrt(D / A);
  return 4 * p.jerk_time + 2 * p.plateau_time + p.cruise_time;
}

/// A distance so small (subnormal) that the S-curve underflows: its time `t` rounds to 0, or its peak velocity to 0
/// and its cruise to D/0 = ∞.
bool underflows(const Phases& p, double D, double t) {
  return !(t > 0) || !std::isfinite(t) || !(p.peak_vel > 0) || !std::isfinite(D / p.peak_vel);
}

/// The quintic smoothstep q0 + D·(10τ³ − 15τ⁴ + 6τ⁵), τ = t/T, peaking at 15/8·D/T, 10/√3·D/T²,
/// 60·D/T³: the shortest T that keeps all three within V, A, J (used only where the S-curve underflows), and at least
/// 1e-60 s so that the polynomial's coefficients (D/T⁵) are representable doubles.
double smoothstep_time(double D, double V, double A, double J) {
  return std::max({15.0 / 8.0 * D / V, std::sqrt(10 / std::sqrt(3.0) * D / A), std::cbrt(60 * D / J), 1e-60});
}

double rest_to_rest_time(double distance, double V, double A, double J) {
  const double D = std::abs(distance);
  if (D == 0) return 0;
  const auto p = phases(D, V, A, J);
  const double t = scurve_time(p, D, V, A, J);
  return underflows(p, D, t) ? smoothstep_time(D, V, A, J) : t;
}

std::vector<Segment> rest_to_rest(double q0, double distance, double duration, double V, double A, double J) {
  const double D = std::abs(distance), sign = distance < 0 ? -1.0 : 1.0;
  if (D == 0) {
    if (!(duration >= 0) || !std::isfinite(duration))
      throw std::invalid_argument("rest_to_rest: duration shorter than the minimal time");
    Segment s;
    s.c = {q0, 0, 0, 0, 0, 0};
    s.duration = duration;
    return {s};
  }
  const auto p = phases(D, V, A, J);
  const double ts = scurve_time(p, D, V, A, J);
  const bool tiny = underflows(p, D, ts);
  const double tmin = tiny ? smoothstep_time(D, V, A, J) : ts;
  if (!(duration >= tmin * (1 - 1e-12)) || !std::isfinite(duration))
    throw std::invalid_argument("rest_to_rest: duration shorter than the minimal time");
  if (tiny) {  // a subnormal distance: the quintic smoothstep
    const double T = duration, d = sign * D;
    Segment seg;
    seg.c = {q0, 0, 0, 10 * d / (T * T * T), -15 * d / (T * T * T * T), 6 * d / (T * T * T * T * T)};
    seg.duration = duration;
    return {seg};
  }
  const double s = duration / tmin;  // time scaling: durations × s, jerk / s³
  const double j = std::isfinite(J) ? p.peak_acc / p.jerk_time / (s * s * s) : 0.0;
  const double a_plateau = p.peak_acc / (s * s);
  struct Phase {
    double duration, jerk;
    bool set_acc;  // second-order profile: the phase has constant acceleration acc
    double acc;
  };
  std::vector<Phase> plan;
  const double tj = p.jerk_time * s, tp = p.plateau_time * s, tc = p.cruise_time * s;
  if (std::isfinite(J)) {
    plan = {{tj, j, false, 0},  {tp, 0, false, 0}, {tj, -j, false, 0}, {tc, 0, false, 0},
            {tj, -j, false, 0}, {tp, 0, false, 0}, {tj, j, false, 0}};
  } else {
    plan = {{tp, 0, true, a_plateau}, {tc, 0, true, 0}, {tp, 0, true, -a_plateau}};
  }
  std::vector<Segment> out;
  double q = 0, v = 0, a = 0;
  for (const auto& ph : plan) {
    if (ph.duration <= 0) continue;
    if (ph.set_acc) a = ph.acc;
    Segment seg;
    seg.duration = ph.duration;
    seg.c = {q0 + sign * q, sign * v, sign * a / 2, sign * ph.jerk / 6, 0, 0};
    out.push_back(seg);
    const double h = ph.duration;
    q += v * h + a * h * h / 2 + ph.jerk * h * h * h / 6;
    v += a * h + ph.jerk * h * h / 2;
    a += ph.jerk * h;
  }
  return out;
}

}  // namespace armtraj::trajectory
