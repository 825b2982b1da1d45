// The limit warning every output carries for a trajectory that violates a limit.
#include <cmath>

#include <fmt/format.h>

#include "armtraj/io/results.hpp"

namespace armtraj::io {

std::string limit_violation(const plan::MethodResult& r, const std::vector<trajectory::JointLimits>& limits,
                            const robot::Robot& robot) {
  constexpr double tol = 1e-9;
  std::vector<std::string> what;
  for (std::size_t j = 0; j < r.joints.size() && j < limits.size(); ++j) {
    const auto& p = r.joints[j].peaks;
    const auto& L = limits[j];
    const std::string& n = robot.joints[j].name;
    const auto u = [&](int order) { return robot.joints[j].unit(order); };
    if (!std::isfinite(p.q_min) || !std::isfinite(p.q_max) || !std::isfinite(p.v_abs) || !std::isfinite(p.a_abs))
      what.push_back(fmt::format("{} has non-finite values", n));
    if (p.q_min < L.lower - tol)
      what.push_back(fmt::format("{} position {:.6g} {} < range lower end {:.6g}", n, p.q_min, u(0), L.lower));
    if (p.q_max > L.upper + tol)
      what.push_back(fmt::format("{} position {:.6g} {} > range upper end {:.6g}", n, p.q_max, u(0), L.upper));
    if (p.v_abs > L.max_velocity * (1 + tol))
      what.push_back(fmt::format("{} |velocity| {:.6g} {} > limit {:.6g}", n, p.v_abs, u(1), L.max_velocity));
    if (p.a_abs > L.max_acceleration * (1 + tol))
      what.push_back(fmt::format("{} |acceleration| {:.6g} {} > limit {:.6g}", n, p.a_abs, u(2), L.max_acceleration));
    if (p.j_abs > L.max_jerk * (1 + tol))
      what.push_back(fmt::format("{} |jerk| {:.6g} {} > limit {:.6g}", n, p.j_abs, u(3), L.max_jerk));
  }
  if (r.clearance && !r.clearance->free()) {
    const auto& c = *r.clearance;
    if (c.status == cell::ClearanceStatus::Unproven)
      what.push_back(
          fmt::format("clearance {} m unproven: '{}' and '{}' graze it at {:.6g} s", c.clearance, c.a, c.b, c.time));
    else
      what.push_back(fmt::format("clearance {}: '{}' and '{}' {:.6g} m apart at {:.6g} s (required {} m)",
                                 util::name_of(c.status), c.a, c.b, c.min_distance, c.time, c.clearance));
  }
  if (r.program && !r.program->within) what.push_back("motion program: " + r.program->violation);
  if (r.torque && !r.torque->within) what.push_back("torque: " + r.torque->violation);
  if (what.empty() && !r.within_limits) what.push_back("the exact limit check failed");
  if (what.empty()) return {};
  std::string s = "WARNING: this trajectory violates a limit: ";
  for (std::size_t k = 0; k < what.size(); ++k) s += (k ? "; " : "") + what[k];
  return s;
}

}  // namespace armtraj::io
