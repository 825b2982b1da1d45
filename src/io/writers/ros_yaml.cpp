// The ros output: trajectory_msgs/JointTrajectory YAML by yaml-cpp's emitter.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "io/writers/writers.hpp"

namespace armtraj::io {

std::vector<trajectory::Sample> ros_points(const trajectory::Trajectory& traj, double ros_period) {
  std::vector<double> times = traj.knots();
  if (ros_period > 0) {
    for (const auto& s : traj.sample(ros_period)) times.push_back(s.t);
    std::sort(times.begin(), times.end());
    std::vector<double> unique;
    for (double t : times)
      if (unique.empty() || t - unique.back() > 1e-9) unique.push_back(t);  // 1 ns: the file's time resolution
    unique.back() = traj.duration();
    times = std::move(unique);
  }
  std::vector<trajectory::Sample> out;
  for (double t : times) out.push_back(traj.at(t));
  return out;
}

std::string ros_trajectory_yaml(const robot::Robot& robot, const std::vector<trajectory::Sample>& samples,
                                const std::string& warning) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e.SetOutputCharset(YAML::EscapeNonAscii);
  e << YAML::BeginMap;
  e << YAML::Key << "header" << YAML::Value << YAML::BeginMap << YAML::Key << "frame_id" << YAML::Value
    << YAML::DoubleQuoted << robot.base_frame << YAML::EndMap;
  e << YAML::Key << "joint_names" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const auto& j : robot.joints) e << YAML::DoubleQuoted << j.name;
  e << YAML::EndSeq;
  e << YAML::Key << "points" << YAML::Value << YAML::BeginSeq;
  for (const auto& s : samples) {
    const auto ns_total = static_cast<long long>(std::llround(s.t * 1e9));
    e << YAML::BeginMap;
    e << YAML::Key << "positions" << YAML::Value << YAML::Flow << s.q;
    e << YAML::Key << "velocities" << YAML::Value << YAML::Flow << s.qd;
    e << YAML::Key << "accelerations" << YAML::Value << YAML::Flow << s.qdd;
    e << YAML::Key << "effort" << YAML::Value << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
    e << YAML::Key << "time_from_start" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "sec"
      << YAML::Value << ns_total / 1000000000LL << YAML::Key << "nanosec" << YAML::Value << ns_total % 1000000000LL
      << YAML::EndMap;
    e << YAML::EndMap;
  }
  e << YAML::EndSeq << YAML::EndMap;
  if (!e.good()) throw std::runtime_error(fmt::format("ROS trajectory YAML: {}", e.GetLastError()));
  std::string out;
  if (!warning.empty()) out += "# " + warning + "\n";
  const auto positions = writers::joint_units(robot, 0);
  out += fmt::format(
      "# trajectory_msgs/JointTrajectory (ROS 2 layout), SI units{}: positions {}; velocities {}; "
      "accelerations {}\n",
      positions.find(' ') == std::string::npos ? "" : " per joint in joint_names order", positions,
      writers::joint_units(robot, 1), writers::joint_units(robot, 2));
  return out + e.c_str() + "\n";
}

namespace writers {
void write_ros_yaml(const Context& c, std::size_t r, OutputFolder& f) {
  const auto& res = *c.results[r];
  f.write(fmt::format("ros_joint_trajectory_{}.yaml", res.optimizer),
          ros_trajectory_yaml(c.out.task.robot, ros_points(res.trajectory, c.out.task.ros_period), c.warnings[r]));
}
}  // namespace writers

}  // namespace armtraj::io
