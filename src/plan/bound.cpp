#include "armtraj/plan/bound.hpp"

#include <algorithm>
#include <cmath>

namespace armtraj::plan {

double rest_to_rest_time(double D, double v, double a) {
  D = std::abs(D);
  return D >= v * v / a ? D / v + v / a : 2 * std::sqrt(D / a);
}

LowerBound physical_lower_bound(const Task& task) {
  LowerBound lb;
  for (std::size_t j = 0; j < task.joints(); ++j) {
    const double v = task.limits[j].max_velocity, a = task.limits[j].max_acceleration;
    double total = 0, run = 0;
    int dir = 0;  // sign of the current monotone run
    for (std::size_t k = 0; k + 1 < task.waypoints.size(); ++k) {
      const double d = task.waypoints[k + 1][j] - task.waypoints[k][j];
      const int s = d > 0 ? 1 : (d < 0 ? -1 : 0);
      if (s == 0) continue;
      if (dir != 0 && s != dir) {  // reversal: the joint must stop here
        total += rest_to_rest_time(run, v, a);
        run = 0;
      }
      dir = s;
      run += std::abs(d);
    }
    total += rest_to_rest_time(run, v, a);
    lb.joint.push_back(total);
    lb.cycle = std::max(lb.cycle, total);
  }
  return lb;
}

}  // namespace armtraj::plan
