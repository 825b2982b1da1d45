// The csv output: sampled trajectories, end-effector path, waypoint arrivals and convergence logs.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "armtraj/util/escape.hpp"
#include "io/writers/writers.hpp"

namespace armtraj::io {

namespace {
std::string comment(const std::string& w) {
  return w.empty() ? std::string() : "# " + w + "\n";
}

}  // namespace

std::string trajectory_csv(const robot::Robot& robot, const std::vector<trajectory::Sample>& samples,
                           const std::string& warning) {
  std::string out;
  if (!warning.empty()) out += "# " + warning + "\n";
  const std::size_t n = robot.dof();
  std::string units = "# units: t [s]", h = "t";
  for (int order = 0; order < 3; ++order) {
    const char* p = order == 0 ? "q" : order == 1 ? "qd" : "qdd";
    for (std::size_t j = 0; j < n; ++j)
      h.append(1, ',').append(util::csv_field(fmt::format("{}_{}", p, robot.joints[j].name)));
    units += fmt::format(", {}_<joint> [{}]", p, writers::joint_units(robot, order));
  }
  out += units + "\n" + h + '\n';
  fmt::memory_buffer b;
  for (const auto& s : samples) {
    fmt::format_to(std::back_inserter(b), "{}", s.t);
    for (double x : s.q) fmt::format_to(std::back_inserter(b), ",{}", x);
    for (double x : s.qd) fmt::format_to(std::back_inserter(b), ",{}", x);
    for (double x : s.qdd) fmt::format_to(std::back_inserter(b), ",{}", x);
    b.push_back('\n');
  }
  out.append(b.data(), b.size());
  return out;
}

namespace writers {

std::string joint_units(const robot::Robot& robot, int order) {
  const auto same = [&](const robot::Joint& j) { return j.rotates() == robot.joints.front().rotates(); };
  if (std::all_of(robot.joints.begin(), robot.joints.end(), same)) return robot.joints.front().unit(order);
  std::string out;
  for (const auto& j : robot.joints) out.append(out.empty() ? "" : " ").append(j.unit(order));
  return out;
}

void write_trajectory_csv(const Context& c, std::size_t r, OutputFolder& f) {
  const auto& res = *c.results[r];
  f.write(fmt::format("trajectory_{}.csv", res.optimizer),
          trajectory_csv(c.out.task.robot, res.samples, c.warnings[r]));
}

void write_ee_path_csv(const Context& c, std::size_t r, OutputFolder& f) {
  const auto& res = *c.results[r];
  std::string ee =
      comment(c.warnings[r]) + "# end-effector origin from FK at the control samples: t [s], x, y, z [m]\nt,x,y,z\n";
  for (std::size_t k = 0; k < res.samples.size(); ++k) {
    const auto& p = res.tool_path[k];
    ee += fmt::format("{},{},{},{}\n", res.samples[k].t, p[0], p[1], p[2]);
  }
  f.write(fmt::format("ee_path_{}.csv", res.optimizer), ee);
}

void write_waypoints_csv(const Context& c, std::size_t r, OutputFolder& f) {
  const auto& res = *c.results[r];
  const auto& t = c.out.task;
  std::string wp =
      comment(c.warnings[r]) +
      "# arrival time of each joint at each waypoint: t_j [s], q_j [rad, or m for a prismatic joint] pairs per joint\n";
  for (std::size_t k = 0; k < t.waypoints.size(); ++k) {
    std::string line;
    for (std::size_t j = 0; j < t.joints(); ++j) {
      double tk = 0;
      for (std::size_t m = 0; m < k; ++m) tk += res.joints[j].segment_times[m];
      line += fmt::format("{}{},{}", j == 0 ? "" : ",", tk, t.waypoints[k][j]);
    }
    wp += line + '\n';
  }
  f.write(fmt::format("waypoints_{}.csv", res.optimizer), wp);
}

void write_ee_waypoints_csv(const Context& c, OutputFolder& f, WriteReport&) {
  std::string ew = "# waypoints in Cartesian space: k, x, y, z [m]\n";
  for (std::size_t k = 0; k < c.out.tool_waypoints.size(); ++k) {
    const auto& p = c.out.tool_waypoints[k];
    ew += fmt::format("{},{},{},{}\n", k, p[0], p[1], p[2]);
  }
  f.write("ee_waypoints.csv", ew);
}

void write_convergence_csv(const Context& c, OutputFolder& f, WriteReport&) {
  const auto& results = c.out.results;
  if (results.empty() || results.front().convergence.empty()) return;
  std::string h = "iteration";
  const std::size_t curves = results.front().convergence.size();
  for (const auto& r : results)
    for (std::size_t k = 0; k < curves; ++k) {
      h.push_back(',');
      h.append(util::csv_field(curves == 1 ? r.optimizer : fmt::format("{}_{}", r.optimizer, c.names[k])));
    }
  std::string out = "# best total time [s] after each iteration\n" + h + '\n';
  std::size_t iters = 0;
  for (const auto& r : results)
    for (const auto& v : r.convergence) iters = std::max(iters, v.size());
  for (std::size_t i = 0; i < iters; ++i) {
    std::string line = fmt::format("{}", i + 1);
    for (const auto& r : results)
      for (const auto& v : r.convergence) line += i < v.size() ? fmt::format(",{}", v[i]) : std::string(",");
    out += line + '\n';
  }
  f.write("convergence.csv", out);
}

}  // namespace writers
}  // namespace armtraj::io
