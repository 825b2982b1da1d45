#include "armtraj/online/brake.hpp"

#include <algorithm>
#include <cmath>

namespace armtraj::online {

namespace {
using trajectory::KinState;
using trajectory::Profile;
constexpr double kSlack = 1e-12;  // relative: a state on a limit up to rounding is on it

/// The velocity reached when the acceleration ramps to 0 at the jerk limit (v with no jerk limit).
double ramped_velocity(const KinState& s, double J) {
  return std::isfinite(J) ? s.v + s.a * std::abs(s.a) / (2 * J) : s.v;
}

/// Appends a phase of `h` seconds at `jerk` from `s` and advances `s` over it (exact cubic integration).
void advance(Profile& p, KinState& s, double h, double jerk) {
  if (!(h > 0)) return;
  p.phases[p.count++] = {h, jerk, s.a};
  s.p += s.v * h + s.a * h * h / 2 + jerk * h * h * h / 6;
  s.v += s.a * h + jerk * h * h / 2;
  s.a += jerk * h;
}

/// One forced brake step from `s` (not safe): the acceleration back to ±A, or the velocity back to the band.
void brake_step(Profile& p, KinState& s, double V, double A, double J) {
  if (std::isfinite(J) && std::abs(s.a) > A) {
    const double sa = s.a > 0 ? 1.0 : -1.0;
    advance(p, s, (std::abs(s.a) - A) / J, -sa * J);
    s.a = sa * A;
    return;
  }
  // mirrored so that the velocity is over +V (or bound to pass it): reduce it at the jerk limit, holding at −A
  const double sg = (s.v > V || ramped_velocity(s, J) > V) ? 1.0 : -1.0;
  const double v0 = sg * s.v, a0 = sg * s.a;
  if (!std::isfinite(J)) {
    s.a = -sg * A;
    advance(p, s, std::max(0.0, (v0 - V) / A), 0);
    s.v = sg * V;
    return;
  }
  // Mirrored, at jerk −J from (v0, a0): v(t) = V at `hit` (the ramp's falling side), a(t) = −A at `floor`, and
  // v_e(t) = v(t) − a(t)²/(2J) = −V at `low` (with a ≤ 0: v_e falls twice as fast as v; only when A²/(2J) > V
  // can it pass −V first). From there the jerk turns to +J, which keeps v_e = −V while v falls to V (§19.1).
  const double hit = (a0 + std::sqrt(std::max(0.0, a0 * a0 + 2 * J * (v0 - V)))) / J;
  const double floor = (a0 + A) / J;
  const double low = (a0 + std::sqrt(std::max(0.0, a0 * a0 / 2 + J * (v0 + V)))) / J;
  const auto turn = [&] {  // +J (mirrored) until v = V: v_s + a_s·t + J·t²/2 = V, the smaller root
    const double as = sg * s.a, vs = sg * s.v;
    advance(p, s, std::max(0.0, (-as - std::sqrt(std::max(0.0, as * as - 2 * J * (vs - V)))) / J), sg * J);
  };
  if (hit <= std::min(floor, low)) {
    advance(p, s, hit, -sg * J);
  } else if (low <= floor) {
    advance(p, s, std::max(0.0, low), -sg * J);
    turn();
  } else {
    advance(p, s, floor, -sg * J);
    s.a = -sg * A;
    // hold at −A until v = V or v_e = −V (v = A²/(2J) − V), whichever comes first
    const double until = std::max(V, A * A / (2 * J) - V);
    advance(p, s, std::max(0.0, (sg * s.v - until) / A), 0);
    if (until > V) turn();
  }
  s.v = sg * V;
}
}  // namespace

bool safe(const KinState& s, const trajectory::JointLimits& L) {
  const double V = L.max_velocity * (1 + kSlack), A = L.max_acceleration * (1 + kSlack);
  return std::abs(s.v) <= V && std::abs(s.a) <= A && std::abs(ramped_velocity(s, L.max_jerk)) <= V;
}

Profile brake(const KinState& s, const trajectory::JointLimits& L) {
  Profile p;
  p.start = s;
  const double A = L.max_acceleration;
  if (!std::isfinite(L.max_jerk)) p.start.a = std::clamp(s.a, -A, A);  // the acceleration may jump
  KinState cur = p.start;
  // Each step removes one violation: an acceleration step (1 phase) is followed by one velocity step (≤ 3 phases)
  // that ends safe, except from a start over the band on both sides (v > V, v_e < −V: only when A² > 4JV), where a
  // second velocity step from the other side follows.
  for (int step = 0; step < 3 && p.count + 3 <= p.phases.size() && !safe(cur, L); ++step)
    brake_step(p, cur, L.max_velocity, A, L.max_jerk);
  p.departure = p.count;
  return p;
}

Profile stop(const KinState& s, const trajectory::JointLimits& L) {
  Profile p;
  p.start = s;
  trajectory::append_velocity_change(p, 1.0, s.v, s.a, 0.0, 0.0, L.max_acceleration, L.max_jerk);
  p.departure = p.count;
  return p;
}

}  // namespace armtraj::online
