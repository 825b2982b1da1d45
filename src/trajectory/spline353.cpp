#include "armtraj/trajectory/spline353.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/LU>

namespace armtraj::trajectory {

void validate_durations(const double* t, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(t[i]) || t[i] <= 0)
      throw std::invalid_argument(fmt::format("duration t{} is {}, expected a finite number > 0 [s]", i + 1, t[i]));
}

void validate_waypoints(const double* q, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(q[i]))
      throw std::invalid_argument(fmt::format("waypoint q{} is {}, expected a finite number", i, q[i]));
}

std::array<Segment, 3> spline353(const Waypoints4& q, const Durations3& t) {
  validate_durations(t.data(), 3);
  validate_waypoints(q.data(), 4);
  const double D1 = q[1] - q[0], D3 = q[3] - q[2];
  std::array<Segment, 3> s;
  s[0].duration = t[0];
  s[0].c = {q[0], 0, 0, D1 / (t[0] * t[0] * t[0]), 0, 0};
  s[1] = quintic(q[1], q[2], 3 * D1 / t[0], 3 * D3 / t[2], 6 * D1 / (t[0] * t[0]), -6 * D3 / (t[2] * t[2]), t[1]);
  s[2].duration = t[2];
  s[2].c = {q[2], 3 * D3 / t[2], -3 * D3 / (t[2] * t[2]), D3 / (t[2] * t[2] * t[2]), 0, 0};
  return s;
}

std::array<Segment, 3> spline353_linear_system(const Waypoints4& q, const Durations3& t) {
  validate_durations(t.data(), 3);
  validate_waypoints(q.data(), 4);
  // Unknowns A = [a10..a13, a20..a25, a30..a33], each segment in its own local time.
  Eigen::Matrix<double, 14, 14> M = Eigen::Matrix<double, 14, 14>::Zero();
  Eigen::Matrix<double, 14, 1> Q = Eigen::Matrix<double, 14, 1>::Zero();
  auto pos = [](double x, int k) { return std::pow(x, k); };
  auto vel = [](double x, int k) { return k >= 1 ? k * std::pow(x, k - 1) : 0.0; };
  auto acc = [](double x, int k) { return k >= 2 ? k * (k - 1) * std::pow(x, k - 2) : 0.0; };
  int row = 0;
  auto put = [&](int base, int deg, double x, auto f, double sign) {
    for (int k = 0; k <= deg; ++k) M(row, base + k) += sign * f(x, k);
  };
  // segment 1 starts at rest at q0
  put(0, 3, 0.0, pos, 1);
  Q(row++) = q[0];
  put(0, 3, 0.0, vel, 1);
  Q(row++) = 0;
  put(0, 3, 0.0, acc, 1);
  Q(row++) = 0;
  // segment (left) ends at waypoint value qk over duration T, segment (right) starts there; q̇, q̈ continuous
  auto junction = [&](int left, int left_deg, double T, int right, int right_deg, double qk) {
    put(left, left_deg, T, pos, 1);
    Q(row++) = qk;
    put(right, right_deg, 0.0, pos, 1);
    Q(row++) = qk;
    auto continuous = [&](auto f) {
      put(left, left_deg, T, f, 1);
      put(right, right_deg, 0.0, f, -1);
      Q(row++) = 0;
    };
    continuous(vel);
    continuous(acc);
  };
  junction(0, 3, t[0], 4, 5, q[1]);   // cubic 1 → quintic 2 at q1
  junction(4, 5, t[1], 10, 3, q[2]);  // quintic 2 → cubic 3 at q2
  // segment 3 ends at rest at q3
  put(10, 3, t[2], pos, 1);
  Q(row++) = q[3];
  put(10, 3, t[2], vel, 1);
  Q(row++) = 0;
  put(10, 3, t[2], acc, 1);
  Q(row++) = 0;
  const Eigen::Matrix<double, 14, 1> A = M.fullPivLu().solve(Q);
  std::array<Segment, 3> s;
  for (int k = 0; k < 4; ++k) s[0].c[k] = A(k);
  for (int k = 0; k < 6; ++k) s[1].c[k] = A(4 + k);
  for (int k = 0; k < 4; ++k) s[2].c[k] = A(10 + k);
  for (int i = 0; i < 3; ++i) s[i].duration = t[i];
  return s;
}

}  // namespace armtraj::trajectory
