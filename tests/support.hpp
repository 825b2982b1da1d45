#pragma once
// Shared fixtures for the tests: reference arms, the paper's task, seeded random draws.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <unistd.h>

#include "armtraj/plan/task.hpp"
#include "armtraj/robot/robot.hpp"
#include "armtraj/trajectory/polynomial.hpp"

namespace armtraj::test {

constexpr double kPi = std::numbers::pi;

/// The whole file as bytes.
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// A folder of the test's own under the system's temporary folder (mkdtemp: `prefix` + six random characters),
/// removed with everything in it at the end.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& prefix = "armtraj_test_") {
    std::string t = (std::filesystem::temp_directory_path() / (prefix + "XXXXXX")).string();
    if (!::mkdtemp(t.data())) throw std::runtime_error("mkdtemp failed");
    path = t;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

/// Case counts shrink under the sanitizer build, which runs ~10× slower; the release run uses the full counts.
inline int cases(int n) {
  return ARMTRAJ_SANITIZED ? std::max(1, n / 10) : n;
}

inline robot::Robot make_arm(const std::string& name, robot::DhConvention c, const double (&alpha)[6],
                             const double (&a)[6], const double (&d)[6], const double (&offset)[6]) {
  std::vector<robot::Joint> joints;
  std::vector<robot::DhParameters> rows;
  for (int i = 0; i < 6; ++i) {
    robot::Joint j;
    j.name = fmt::format("j{}", i + 1);
    j.lower = -kPi;
    j.upper = kPi;
    j.max_acceleration = 1.0;
    joints.push_back(j);
    rows.push_back({alpha[i], a[i], d[i], offset[i]});
  }
  return robot::make_dh_robot(name, c, std::move(joints), std::move(rows));
}

/// PUMA-560-like, standard DH (spherical wrist).
inline robot::Robot puma_standard() {
  return make_arm("puma_std", robot::DhConvention::Standard, {kPi / 2, 0, -kPi / 2, kPi / 2, -kPi / 2, 0},
                  {0, 0.4318, 0.02032, 0, 0, 0}, {0, 0, 0.15005, 0.4318, 0, 0.05625}, {0, 0, 0, 0, 0, 0});
}
/// PUMA 560 in Craig's modified DH (spherical wrist).
inline robot::Robot puma_modified() {
  return make_arm("puma_craig", robot::DhConvention::Modified, {0, -kPi / 2, 0, -kPi / 2, kPi / 2, -kPi / 2},
                  {0, 0, 0.4318, 0.02032, 0, 0}, {0, 0, 0.14909, 0.43307, 0, 0}, {0, 0, 0, 0, 0, 0});
}
/// UR5-like, standard DH (no spherical wrist).
inline robot::Robot ur5_standard() {
  return make_arm("ur5_std", robot::DhConvention::Standard, {kPi / 2, 0, 0, kPi / 2, -kPi / 2, 0},
                  {0, -0.425, -0.39225, 0, 0, 0}, {0.089159, 0, 0, 0.10915, 0.09465, 0.0823}, {0, 0, 0, 0, 0, 0});
}
/// The same numbers read in the other convention.
inline robot::Robot reread(const robot::Robot& r) {
  const auto other =
      r.dh->convention == robot::DhConvention::Standard ? robot::DhConvention::Modified : robot::DhConvention::Standard;
  return robot::make_dh_robot(r.name + "_reread", other, r.joints, r.dh->rows);
}

/// Paper Table 3 (joint 5 at C is 0.35 rad, errata item 7): waypoints[j] = {A, B, C, D} of joint j.
inline std::vector<std::vector<double>> paper_waypoints() {
  const double W[4][6] = {{-1.57, -0.79, 0.17, 0.35, 0.52, 0.70},
                          {-0.79, -1.05, -0.34, 0, 0.17, -0.35},
                          {0.61, -0.52, -0.61, -0.35, 0.35, 0.17},
                          {1.40, 0.17, -1.05, 0.26, 0.52, 0.52}};
  std::vector<std::vector<double>> out(6);
  for (int j = 0; j < 6; ++j)
    for (int k = 0; k < 4; ++k) out[j].push_back(W[k][j]);
  return out;
}

/// The paper experiment's limits: Table 2 ranges, |q̇| ≤ 1.5 rad/s, |q̈| ≤ 2 rad/s² (errata item 9).
inline std::vector<trajectory::JointLimits> paper_limits() {
  const auto r = robot::paper_robot();
  std::vector<trajectory::JointLimits> out;
  for (const auto& j : r.joints) {
    trajectory::JointLimits l;
    l.lower = j.lower;
    l.upper = j.upper;
    l.max_velocity = 1.5;
    l.max_acceleration = 2.0;
    out.push_back(l);
  }
  return out;
}

/// The paper arm with n random waypoints (10–90 % of each range) and random limits, drawn as in the 40-task study
/// (docs/method.md §9): velocity 0.5–2 rad/s, acceleration 0.5–3 rad/s², jerk 5–40 rad/s³.
inline plan::Task random_paper_arm_task(std::mt19937_64& g, std::size_t n) {
  std::uniform_real_distribution<double> u(0, 1);
  auto t = plan::paper_task();
  t.baseline_durations.clear();
  t.certify = false;
  t.max_duration = 30;
  t.waypoints.clear();
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<double> w;
    for (const auto& j : t.robot.joints) w.push_back(j.lower + (0.1 + 0.8 * u(g)) * (j.upper - j.lower));
    t.waypoints.push_back(w);
  }
  for (auto& l : t.limits) {
    l.max_velocity = 0.5 + 1.5 * u(g);
    l.max_acceleration = 0.5 + 2.5 * u(g);
  }
  t.smooth_jerk = 5 + 35 * u(g);
  return t;
}

}  // namespace armtraj::test
