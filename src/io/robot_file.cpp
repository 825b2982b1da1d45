#include "armtraj/io/robot_file.hpp"

#include <fmt/format.h>

namespace armtraj::io {

robot::Robot parse_robot(const YamlReader& r, const YAML::Node& n, const std::string& path) {
  r.check_keys(n, path, {"name", "convention", "joints"});
  const auto p = [&](const std::string& k) { return path.empty() ? k : path + "." + k; };
  robot::Robot rb;
  if (n["name"]) rb.name = r.string(n["name"], p("name"));
  const auto conv = r.string(r.required(n, path, "convention"), p("convention"));
  if (conv == "standard") rb.convention = robot::DhConvention::Standard;
  else if (conv == "modified") rb.convention = robot::DhConvention::Modified;
  else r.fail(n["convention"], p("convention"), fmt::format("value '{}' is not a DH convention, expected 'standard' or 'modified'", conv));
  const YAML::Node joints = r.required(n, path, "joints");
  r.require_sequence(joints, p("joints"));
  if (joints.size() == 0) r.fail(joints, p("joints"), "no joints, expected at least 1");
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const YAML::Node j = joints[i];
    const std::string jp = fmt::format("{}[{}]", p("joints"), i);
    r.check_keys(j, jp, {"name", "type", "alpha", "a", "d", "offset", "range", "max_velocity", "max_acceleration", "max_jerk"});
    robot::Joint jt;
    jt.name = j["name"] ? r.string(j["name"], jp + ".name") : fmt::format("joint{}", i + 1);
    if (j["type"]) {
      const auto t = r.string(j["type"], jp + ".type");
      if (t == "revolute") jt.type = robot::JointType::Revolute;
      else if (t == "prismatic") jt.type = robot::JointType::Prismatic;
      else r.fail(j["type"], jp + ".type", fmt::format("value '{}' is not a joint type, expected 'revolute' or 'prismatic'", t));
    }
    jt.alpha = r.number(r.required(j, jp, "alpha"), jp + ".alpha");
    jt.a = r.number(r.required(j, jp, "a"), jp + ".a");
    jt.d = r.number(r.required(j, jp, "d"), jp + ".d");
    if (j["offset"]) jt.offset = r.number(j["offset"], jp + ".offset");
    const auto range = r.numbers(r.required(j, jp, "range"), jp + ".range", 2);
    if (range[0] > range[1]) r.fail(j["range"], jp + ".range", fmt::format("lower {} > upper {}, expected lower <= upper", range[0], range[1]));
    jt.lower = range[0];
    jt.upper = range[1];
    jt.max_velocity = r.positive(r.required(j, jp, "max_velocity"), jp + ".max_velocity");
    jt.max_acceleration = r.positive(r.required(j, jp, "max_acceleration"), jp + ".max_acceleration");
    if (j["max_jerk"]) jt.max_jerk = r.positive(j["max_jerk"], jp + ".max_jerk");
    rb.joints.push_back(jt);
  }
  try {
    rb.validate();
  } catch (const std::invalid_argument& e) {
    r.fail(n, path.empty() ? "robot" : path, e.what());
  }
  return rb;
}

robot::Robot load_robot(const std::string& path) {
  const auto r = YamlReader::from_file(path);
  return parse_robot(r, r.root(), "");
}

std::string robot_to_yaml(const robot::Robot& rb) {
  std::string s = fmt::format("name: {}\nconvention: {}\njoints:\n", rb.name, robot::to_string(rb.convention));
  for (const auto& j : rb.joints) {
    s += fmt::format("  - name: {}\n    type: {}\n    alpha: {}\n    a: {}\n    d: {}\n    offset: {}\n    range: [{}, {}]\n"
                     "    max_velocity: {}\n    max_acceleration: {}\n",
                     j.name, j.type == robot::JointType::Revolute ? "revolute" : "prismatic", j.alpha, j.a, j.d, j.offset,
                     j.lower, j.upper, j.max_velocity, j.max_acceleration);
    if (j.max_jerk) s += fmt::format("    max_jerk: {}\n", *j.max_jerk);
  }
  return s;
}

}  // namespace armtraj::io
