#pragma once
/// @file smooth.hpp
/// The smooth planner (docs/method.md §9): synchronized quintic segments through N ≥ 2 waypoints whose
/// interior velocities and accelerations are decision variables, optimised with the durations under
/// position, velocity, acceleration and jerk limits, rest at both ends, every limit verified exactly.
///
/// Time scaling reduces the problem: write the trajectory in normalised time σ = t/T with segment
/// fractions r (Σr = 1) and normalised interior states w = q̇·T, α = q̈·T². The path's σ-derivative
/// peaks V, A, J (exact, from roots) do not depend on T, and q̇ = q'/T, q̈ = q''/T², jerk = q'''/T³, so
/// the shortest T for a shape is the closed form T = max_j max(V_j/v_j, √(A_j/a_j), ∛(J_j/j_j)).
/// For fixed r the joints decouple; each joint's states are refined by Nelder–Mead on its T_j, and r by
/// an outer Nelder–Mead on max_j T_j. The search starts from the optimal 3-5-3 / N-waypoint timing of
/// the same task (a member of the quintic family), so the result is never slower than it.
#include "armtraj/plan/planner.hpp"

namespace armtraj::plan {

struct SmoothOptions {
  int outer_evaluations = 160;  ///< Nelder–Mead evaluations over the segment fractions
  int inner_evaluations = 500;  ///< Nelder–Mead evaluations per joint per outer evaluation
  int polish_rounds = 3;        ///< alternations of inner and outer refinement per family
  int refinements = 1;          ///< times every piece is split in two (richer C2 family) after the first pass
};

/// The task's limits with the smooth method's jerk default (task.smooth_jerk) applied.
std::vector<trajectory::JointLimits> smooth_limits(const Task& task);

/// Plans the task with the smooth method (synchronized). The MethodResult's optimizer is "smooth";
/// `optimum` holds the certified 3-5-3 optimum it started from (when available).
MethodResult plan_smooth(const Task& task, const SmoothOptions& opt = {});

/// The study of issue 7: random tasks (4–8 waypoints uniform in 80 % of each joint's range,
/// |q̇| ≤ U(0.5, 3), |q̈| ≤ U(0.5, 4) per joint, jerk U(5, 40) rad/s³), task i drawn from seed + i.
struct SmoothStudyOptions {
  std::size_t tasks = 1000;
  std::uint64_t seed = 1;
  unsigned jobs = 1;
  SmoothOptions smooth{80, 300, 2, 1};
};
struct SmoothStudyRow {
  std::size_t task = 0, waypoints = 0;
  double cycle = 0, reference = 0, bound = 0, runtime_ms = 0;
  bool within_limits = false;
};
/// Task i of the study.
Task random_smooth_task(std::uint64_t seed);
std::vector<SmoothStudyRow> smooth_study(const SmoothStudyOptions& opt,
                                         const std::function<void(const std::string&)>& progress = {});

}  // namespace armtraj::plan
