#include "armtraj/robot/robot.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace armtraj::robot {

namespace {
void require_finite(const Joint& j, const char* field, double v) {
  if (!std::isfinite(v))
    throw std::invalid_argument(
        fmt::format("joint '{}': field '{}' is {}, expected a finite number", j.name, field, v));
}
void require_positive(const Joint& j, const char* field, double v) {
  if (!std::isfinite(v) || v <= 0.0)
    throw std::invalid_argument(
        fmt::format("joint '{}': field '{}' is {}, expected a finite number > 0", j.name, field, v));
}
}  // namespace

void Robot::validate() const {
  if (joints.empty()) throw std::invalid_argument("robot has no joints, expected at least 1");
  for (const auto& j : joints) {
    require_finite(j, "alpha", j.alpha);
    require_finite(j, "a", j.a);
    require_finite(j, "d", j.d);
    require_finite(j, "offset", j.offset);
    require_finite(j, "lower", j.lower);
    require_finite(j, "upper", j.upper);
    if (j.lower > j.upper)
      throw std::invalid_argument(
          fmt::format("joint '{}': range lower {} > upper {}, expected lower <= upper", j.name, j.lower, j.upper));
    require_positive(j, "max_velocity", j.max_velocity);
    require_positive(j, "max_acceleration", j.max_acceleration);
    if (j.max_jerk) require_positive(j, "max_jerk", *j.max_jerk);
  }
}

const char* to_string(DhConvention c) {
  return util::name_of(c);
}

Robot paper_robot() {
  constexpr double pi = std::numbers::pi;
  Robot r;
  r.name = "paper_casting_sorter";
  r.convention = DhConvention::Standard;
  // Table 1 (α, a, d, θ-offset) with Table 2 (range, max speed, max acceleration).
  struct Row {
    double alpha, a, d, offset, lo, hi, v, acc;
  };
  const Row rows[6] = {
      {-pi / 2, 32, 80, 0, -1.92, 2.79, 1.48, 0.87}, {0, 108, 0, -pi / 2, -1.75, 1.75, 1.05, 0.78},
      {-pi / 2, 20, 0, 0, -2.09, 1.05, 1.13, 0.78},  {pi / 2, 0, 175, 0, -3.14, 3.14, 3.49, 1.31},
      {-pi / 2, 0, 0, 0, -3.49, 2.09, 3.49, 1.31},   {0, 0, 20, 0, -6.28, 6.28, 7.85, 1.40},
  };
  for (int i = 0; i < 6; ++i) {
    Joint j;
    j.name = fmt::format("joint{}", i + 1);
    j.alpha = rows[i].alpha;
    j.a = rows[i].a;
    j.d = rows[i].d;
    j.offset = rows[i].offset;
    j.lower = rows[i].lo;
    j.upper = rows[i].hi;
    j.max_velocity = rows[i].v;
    j.max_acceleration = rows[i].acc;
    r.joints.push_back(j);
  }
  return r;
}

}  // namespace armtraj::robot
