// The csv output: sampled trajectories, end-effector path, waypoint arrivals and convergence logs.
#include <algorithm>
#include <cmath>
#include <string_view>

#include <fmt/format.h>

#include "armtraj/util/escape.hpp"
#include "io/writers/writers.hpp"

namespace armtraj::io {

namespace {
std::string comment(const std::string& w) {
  return w.empty() ? std::string() : "# " + w + "\n";
}

int order_of(std::string_view quantity) {
  return quantity == "q" ? 0 : quantity == "qd" ? 1 : 2;
}

/// The unit of `quantity` (q, qd, qdd) shared by every joint: m… when all are prismatic, rad… when none is.
const char* unit_name(bool prismatic, std::string_view quantity) {
  robot::Joint j;
  j.type = prismatic ? robot::JointType::Prismatic : robot::JointType::Revolute;
  return j.unit(order_of(quantity));
}
}  // namespace

std::string trajectory_csv(const robot::Robot& robot, const std::vector<trajectory::Sample>& samples,
                           const std::string& warning) {
  std::string out;
  if (!warning.empty()) out += "# " + warning + "\n";
  const std::size_t n = robot.dof();
  const bool all_rotate = std::all_of(robot.joints.begin(), robot.joints.end(), [](auto& j) { return j.rotates(); });
  const bool none_rotate = std::none_of(robot.joints.begin(), robot.joints.end(), [](auto& j) { return j.rotates(); });
  std::string units = "# units: t [s]", h = "t";
  for (const char* p : {"q", "qd", "qdd"}) {
    for (std::size_t j = 0; j < n; ++j)
      h.append(1, ',').append(util::csv_field(fmt::format("{}_{}", p, robot.joints[j].name)));
    if (all_rotate || none_rotate) {
      units += fmt::format(", {}_<joint> [{}]", p, unit_name(none_rotate, p));
      continue;
    }
    units += fmt::format(", {}_<joint> [", p);  // mixed joints: one unit per joint, in column order
    for (std::size_t j = 0; j < n; ++j) units += fmt::format("{}{}", j ? " " : "", robot.joints[j].unit(order_of(p)));
    units += "]";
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
