#pragma once
/// @file reliability.hpp
/// The property run behind `armtraj study`: random tasks (random DH arms of 1–7 joints, 2–12 waypoints,
/// random per-joint limits, both modes, both methods) planned end to end, each result checked for
/// finiteness, for its exact limit check, and against the limits at every control sample. Tasks whose
/// limits admit no trajectory end in an input error, which is counted apart. Task i is drawn from seed + i,
/// so shards (i mod n = k − 1) run the same tasks on any machine.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "armtraj/plan/task.hpp"

namespace armtraj::plan {

struct ReliabilityOptions {
  std::size_t tasks = 1000;
  std::uint64_t seed = 1;
  std::size_t shard_index = 1, shard_count = 1;
  unsigned jobs = 1;
  double smooth_share = 0.0;  ///< fraction of tasks planned with the smooth method (reduced effort)
};

/// Counts over the tasks of one shard (they add up over shards).
struct ReliabilityCounts {
  std::size_t tasks = 0;            ///< tasks run
  std::size_t planned = 0;          ///< plans returned
  std::size_t input_errors = 0;     ///< tasks rejected as input errors (e.g. limits no timing satisfies)
  std::size_t internal_errors = 0;  ///< any other exception: a defect
  std::size_t non_finite = 0;       ///< a result with a non-finite number: a defect
  std::size_t violations = 0;       ///< an optimized result failing its exact or sampled check: a defect
  std::size_t samples_checked = 0;  ///< control samples compared with the limits
  std::size_t smooth_tasks = 0, per_joint_tasks = 0;
  std::map<std::string, std::size_t> input_error_kinds;  ///< by the message's first field
  std::vector<std::string> defects;                      ///< "task i: what" (first 100)
  void add(const ReliabilityCounts& o);
};

/// Task i of the study.
Task random_reliability_task(std::uint64_t seed, double smooth_share);

ReliabilityCounts reliability_study(const ReliabilityOptions& opt,
                                    const std::function<void(const std::string&)>& progress = {});

}  // namespace armtraj::plan
