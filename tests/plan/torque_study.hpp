#pragma once
// Random torque-limited tasks planned by every registered method, each result checked against dense samples every
// 0.1 ms (the point recursion and the exact joint states, independent of the certificates): a result reported within
// its limits must have no sample over any limit, and a result with a sample over a torque limit must have a failing
// torque certificate. Task i depends on i only (seeded), so shards of a long run (`make soak`) and the short run of
// `make test` (tests/plan/test_torque.cpp) see the same tasks.
#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "armtraj/error.hpp"
#include "armtraj/io/urdf_file.hpp"
#include "armtraj/plan/planner.hpp"
#include "armtraj/scheme/scheme.hpp"

namespace armtraj::test {

struct TorqueStudy {
  struct PerMethod {
    std::size_t within = 0;   ///< results certified within every limit
    std::size_t slowed = 0;   ///< of those, slowed down for torque (torque_policy slow_down)
    std::size_t flagged = 0;  ///< results reported not within (the motors cannot follow even slowed down)
    std::size_t refused = 0;  ///< tasks the method refused (exit 2: no timing exists, path leaves a range)
    double cycle = 0;         ///< Σ cycles of the results within [s]
  };
  std::map<std::string, PerMethod> methods;
  std::size_t samples = 0;            ///< dense samples checked
  std::vector<std::string> failures;  ///< a sample over a limit of a result reported within, or a disagreement
};

/// The robot of task i: the paper arm (even i) or the UR5e (odd i), each with its published or assumed masses.
inline robot::Robot study_robot(std::size_t i) {
  static const robot::Robot ur5e = io::load_urdf(std::string(ARMTRAJ_SOURCE_DIR) + "/examples/robots/ur5e.urdf");
  return i % 2 ? ur5e : plan::paper_task().robot;
}

/// Task i: 3–5 random waypoints, a random payload (≤ 5 kg on the UR5e, ≤ 2 kg on the paper arm), torque limits
/// between 1.2 and 3.6 times what holds the arm at its waypoints (at most the robot's own).
inline plan::Task study_task(std::size_t i) {
  std::mt19937 rng(static_cast<std::mt19937::result_type>(1000003 * i + 17));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  plan::Task t = plan::with_robot(plan::paper_task(), study_robot(i));
  t.name = fmt::format("torque study task {}", i);
  t.waypoints.clear();
  const int n = 3 + static_cast<int>(rng() % 3);
  for (int k = 0; k < n; ++k) {
    std::vector<double> w(6);
    for (std::size_t j = 0; j < 6; ++j) {
      const auto& L = t.limits[j];
      const double lo = std::max(L.lower, -2.5), hi = std::min(L.upper, 2.5);
      w[j] = lo + (hi - lo) * (0.15 + 0.7 * u(rng));
    }
    t.waypoints.push_back(w);
  }
  t.baseline_durations.clear();
  const double mass = (i % 2 ? 5.0 : 2.0) * u(rng);
  t.payload.mass = mass;
  t.payload.com = Eigen::Vector3d(0.02 * (u(rng) - 0.5), 0.02 * (u(rng) - 0.5), 0.08 * u(rng));
  t.payload.inertia = robot::cylinder_inertia(mass, 0.04, 0.1, Eigen::Vector3d::UnitZ());
  const robot::Kinematics kin(t.robot);
  const robot::Dynamics dyn(kin, t.gravity, t.payload);
  std::vector<double> hold(6, 0.0);
  for (const auto& w : t.waypoints) {
    const Eigen::VectorXd g = dyn.gravity(Eigen::Map<const Eigen::VectorXd>(w.data(), 6));
    for (std::size_t j = 0; j < 6; ++j) hold[j] = std::max(hold[j], std::abs(g[static_cast<Eigen::Index>(j)]));
  }
  const auto own = t.torque_limit();
  for (std::size_t j = 0; j < 6; ++j)
    t.torque_limits.push_back(std::min(own[j], std::max(1.2 * hold[j], 0.05 * own[j]) * (1 + 2 * u(rng))));
  t.optimizers = {"gkso"};
  t.settings.population = 10;
  t.settings.iterations = 10;
  t.certify = false;
  return t;
}

/// Checks one result against dense samples; returns a failure text or "".
inline std::string check_dense(const plan::Task& t, const plan::MethodResult& r, std::size_t& samples) {
  const robot::Kinematics kin(t.robot);
  const robot::Dynamics dyn(kin, t.gravity, t.payload);
  const auto limit = t.torque_limit();
  const auto L = plan::effective_limits(t);
  bool torque_over = false;
  std::string kinematic;
  std::vector<double> tau(6);
  const double T = r.trajectory.duration();
  for (double time = 0; time <= T + 1e-12; time += 1e-4) {
    const auto s = r.trajectory.at(std::min(time, T));
    ++samples;
    dyn.inverse_dynamics(s.q.data(), s.qd.data(), s.qdd.data(), tau.data());
    for (std::size_t j = 0; j < 6; ++j) {
      if (std::abs(tau[j]) > limit[j] * (1 + 1e-9)) torque_over = true;
      if (kinematic.empty() && (std::abs(s.qd[j]) > L[j].max_velocity * (1 + 1e-9) ||
                                std::abs(s.qdd[j]) > L[j].max_acceleration * (1 + 1e-9) ||
                                s.q[j] < L[j].lower - 1e-12 || s.q[j] > L[j].upper + 1e-12))
        kinematic = fmt::format("joint {} state at t = {:.4f} s outside its box", j + 1, time);
    }
  }
  if (r.within_limits && (torque_over || !kinematic.empty()))
    return fmt::format("{}: {} reported within but {}", t.name, r.method,
                       torque_over ? "a torque sample is over its limit" : kinematic);
  if (torque_over && r.torque && r.torque->within)
    return fmt::format("{}: {}: the torque certificate holds but a sample is over", t.name, r.method);
  return "";
}

/// Plans tasks [begin, begin + count) with every registered method and checks every result.
inline TorqueStudy torque_study(std::size_t begin, std::size_t count) {
  TorqueStudy study;
  for (std::size_t i = begin; i < begin + count; ++i) {
    const plan::Task base = study_task(i);
    for (const auto& e : scheme::schemes()) {
      plan::Task t = base;
      t.method = e.name;
      auto& m = study.methods[e.name];
      plan::PlanOutput out;
      try {
        out = plan::run_plan(t);
      } catch (const InputError&) {
        ++m.refused;
        continue;
      }
      for (const auto& r : out.results) {
        const auto failure = check_dense(t, r, study.samples);
        if (!failure.empty()) study.failures.push_back(failure);
        if (r.within_limits) {
          ++m.within;
          m.cycle += r.total_time;
          if (r.torque_slowdown > 1) ++m.slowed;
        } else {
          ++m.flagged;
        }
      }
    }
  }
  return study;
}

}  // namespace armtraj::test
