// The ros output: trajectory_msgs/JointTrajectory YAML by yaml-cpp's emitter.
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "io/writers/writers.hpp"

namespace armtraj::io {

std::string ros_trajectory_yaml(const std::vector<std::string>& names, const std::vector<trajectory::Sample>& samples,
                                const std::string& warning) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e.SetOutputCharset(YAML::EscapeNonAscii);
  e << YAML::BeginMap;
  e << YAML::Key << "header" << YAML::Value << YAML::BeginMap << YAML::Key << "frame_id" << YAML::Value << "base_link"
    << YAML::EndMap;
  e << YAML::Key << "joint_names" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const auto& n : names) e << YAML::DoubleQuoted << n;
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
  out += "# trajectory_msgs/JointTrajectory (ROS 2 layout); positions rad, velocities rad/s, accelerations rad/s^2\n";
  return out + e.c_str() + "\n";
}

namespace writers {
void write_ros_yaml(const Context& c, std::size_t r, OutputFolder& f) {
  const auto& res = *c.results[r];
  f.write(fmt::format("ros_joint_trajectory_{}.yaml", res.optimizer),
          ros_trajectory_yaml(c.names, res.samples, c.warnings[r]));
}
}  // namespace writers

}  // namespace armtraj::io
