#include "armtraj/plan/bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "armtraj/trajectory/scurve.hpp"

namespace armtraj::plan {

double rest_to_rest_time(double D, double v, double a) {
  return trajectory::rest_to_rest_time(D, v, a, std::numeric_limits<double>::infinity());
}

namespace {
/// Per joint: the monotone runs of the waypoints; each run is bounded by the bang-bang time (the joint stops
/// where its motion reverses, with any acceleration), and a joint whose waypoints form one run — at rest with
/// zero acceleration at both ends — by the third-order time when `jerk` is set.
LowerBound runs_bound(const Task& task, const std::vector<trajectory::JointLimits>& limits, bool jerk) {
  LowerBound lb;
  for (std::size_t j = 0; j < task.joints(); ++j) {
    const double v = limits[j].max_velocity, a = limits[j].max_acceleration;
    double total = 0, run = 0;
    int runs = 1;
    int dir = 0;  // sign of the current monotone run
    for (std::size_t k = 0; k + 1 < task.waypoints.size(); ++k) {
      const double d = task.waypoints[k + 1][j] - task.waypoints[k][j];
      const int s = d > 0 ? 1 : (d < 0 ? -1 : 0);
      if (s == 0) continue;
      if (dir != 0 && s != dir) {  // reversal: the joint must stop here
        total += rest_to_rest_time(run, v, a);
        run = 0;
        ++runs;
      }
      dir = s;
      run += std::abs(d);
    }
    total +=
        runs == 1 && jerk ? trajectory::rest_to_rest_time(run, v, a, limits[j].max_jerk) : rest_to_rest_time(run, v, a);
    lb.joint.push_back(total);
    lb.cycle = std::max(lb.cycle, total);
  }
  return lb;
}
}  // namespace

LowerBound physical_lower_bound(const Task& task) {
  return runs_bound(task, task.limits, false);
}

LowerBound jerk_aware_lower_bound(const Task& task) {
  return runs_bound(task, effective_limits(task), true);
}

}  // namespace armtraj::plan
