#include "armtraj/io/robot_file.hpp"

#include "io/parse.hpp"

#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

namespace armtraj::io {

robot::Robot parse_robot(const YamlReader& r, const YAML::Node& n, const std::string& path) {
  r.check_keys(n, path, {"name", "convention", "joints"});
  const auto p = [&](const std::string& k) { return path.empty() ? k : path + "." + k; };
  const std::string name = n["name"] ? r.name(n["name"], p("name")) : "robot";
  const auto conv = r.string(r.required(n, path, "convention"), p("convention"));
  const auto convention = util::from_string<robot::DhConvention>(conv);
  if (!convention) r.fail(n["convention"], p("convention"), util::not_a_name<robot::DhConvention>(conv));
  const YAML::Node joints = r.required(n, path, "joints");
  r.require_sequence(joints, p("joints"));
  if (joints.size() == 0) r.fail(joints, p("joints"), "no joints, expected at least 1");
  std::vector<robot::Joint> js;
  std::vector<robot::DhParameters> rows;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const YAML::Node j = joints[i];
    const std::string jp = fmt::format("{}[{}]", p("joints"), i);
    r.check_keys(
        j, jp, {"name", "type", "alpha", "a", "d", "offset", "range", "max_velocity", "max_acceleration", "max_jerk"});
    robot::Joint jt;
    jt.name = j["name"] ? r.name(j["name"], jp + ".name") : fmt::format("joint{}", i + 1);
    if (j["type"]) {
      const auto t = r.string(j["type"], jp + ".type");
      if (const auto type = util::from_string<robot::JointType>(t))
        jt.type = *type;
      else
        r.fail(j["type"], jp + ".type", util::not_a_name<robot::JointType>(t));
    }
    robot::DhParameters dh;
    dh.alpha = r.number(r.required(j, jp, "alpha"), jp + ".alpha");
    dh.a = r.number(r.required(j, jp, "a"), jp + ".a");
    dh.d = r.number(r.required(j, jp, "d"), jp + ".d");
    if (j["offset"]) dh.offset = r.number(j["offset"], jp + ".offset");
    if (jt.type == robot::JointType::Continuous) {
      if (j["range"]) r.fail(j["range"], jp + ".range", "a continuous joint has no range; remove the key");
      jt.lower = -std::numeric_limits<double>::infinity();
      jt.upper = std::numeric_limits<double>::infinity();
    } else {
      const auto range = r.numbers(r.required(j, jp, "range"), jp + ".range", 2);
      if (range[0] > range[1])
        r.fail(j["range"], jp + ".range",
               fmt::format("lower {} > upper {}, expected lower <= upper", range[0], range[1]));
      jt.lower = range[0];
      jt.upper = range[1];
    }
    jt.max_velocity = r.positive(r.required(j, jp, "max_velocity"), jp + ".max_velocity");
    if (j["max_acceleration"]) jt.max_acceleration = r.positive(j["max_acceleration"], jp + ".max_acceleration");
    if (j["max_jerk"]) jt.max_jerk = r.positive(j["max_jerk"], jp + ".max_jerk");
    js.push_back(jt);
    rows.push_back(dh);
  }
  robot::Robot rb;
  try {
    rb = robot::make_dh_robot(name, *convention, std::move(js), std::move(rows));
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

robot::Robot load_robot_text(const std::string& text, const std::string& path) {
  const auto r = YamlReader::from_text(text, path);
  return parse_robot(r, r.root(), "");
}

std::string robot_to_yaml(const robot::Robot& rb) {
  if (!rb.dh) throw std::invalid_argument(fmt::format("robot '{}' has no DH table to write", rb.name));
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << YAML::DoubleQuoted << rb.name;
  e << YAML::Key << "convention" << YAML::Value << robot::to_string(rb.dh->convention);
  e << YAML::Key << "joints" << YAML::Value << YAML::BeginSeq;
  for (std::size_t i = 0; i < rb.dof(); ++i) {
    const auto& j = rb.joints[i];
    const auto& dh = rb.dh->rows[i];
    e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << YAML::DoubleQuoted << j.name;
    e << YAML::Key << "type" << YAML::Value << util::name_of(j.type);
    e << YAML::Key << "alpha" << YAML::Value << dh.alpha << YAML::Key << "a" << YAML::Value << dh.a;
    e << YAML::Key << "d" << YAML::Value << dh.d << YAML::Key << "offset" << YAML::Value << dh.offset;
    if (j.type != robot::JointType::Continuous)
      e << YAML::Key << "range" << YAML::Value << YAML::Flow << YAML::BeginSeq << j.lower << j.upper << YAML::EndSeq;
    e << YAML::Key << "max_velocity" << YAML::Value << j.max_velocity;
    if (j.max_acceleration) e << YAML::Key << "max_acceleration" << YAML::Value << *j.max_acceleration;
    if (j.max_jerk) e << YAML::Key << "max_jerk" << YAML::Value << *j.max_jerk;
    e << YAML::EndMap;
  }
  e << YAML::EndSeq << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace armtraj::io
