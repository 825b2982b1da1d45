// Plans the paper's task with every trajectory scheme and prints the cycle times, then samples the fastest
// trajectory at 10 ms. Build: part of the armtraj build (target armtraj_example_plan); run without arguments,
// or give a task file: armtraj_example_plan examples/paper_task.yaml
#include <cstdio>

#include <armtraj/armtraj.hpp>

int main(int argc, char** argv) try {
  using namespace armtraj;
  plan::Task task = argc > 1 ? io::load_task(argv[1]) : plan::paper_task();
  task.optimizers = {"gkso"};
  const plan::MethodResult* best = nullptr;
  std::vector<plan::PlanOutput> plans;
  for (const auto& s : scheme::schemes()) {
    task.method = s.name;
    plans.push_back(plan::run_plan(task));
    const auto& r = plans.back().results.front();
    std::printf("%-10s cycle %.4f s  (physical bound %.4f s, within limits: %s)\n", s.name.c_str(), r.total_time,
                r.lower_bound, r.within_limits ? "yes" : "no");
  }
  for (const auto& p : plans)
    if (!best || p.results.front().total_time < best->total_time) best = &p.results.front();
  for (const auto& x : best->trajectory.sample(0.01))
    if (static_cast<long>(x.t * 100 + 0.5) % 50 == 0)
      std::printf("t %.2f s  q1 %+.4f rad  q1' %+.4f rad/s\n", x.t, x.q[0], x.qd[0]);
  return 0;
} catch (const armtraj::InputError& e) {
  std::fprintf(stderr, "bad input: %s\n", e.what());
  return 2;
}
