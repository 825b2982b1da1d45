// Plans the paper task's joint 1 through the installed library and prints its certified optimum.
#include <cstdio>

#include <armtraj/optim/certify.hpp>
#include <armtraj/plan/task.hpp>

int main() {
  const auto t = armtraj::plan::paper_task();
  std::vector<double> q;
  for (const auto& w : t.waypoints) q.push_back(w[0]);
  armtraj::trajectory::TimeObjective obj({q}, {t.limits[0]});
  const auto box = armtraj::optim::default_duration_box(obj);
  const auto c = armtraj::optim::certify_optimum(obj, box.lower, box.upper);
  std::printf("%.6f\n", c.upper);
  return c.certified() ? 0 : 1;
}
