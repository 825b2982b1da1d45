#include "armtraj/io/robot_file.hpp"

#include "armtraj/error.hpp"
#include "armtraj/io/urdf_file.hpp"
#include "io/parse.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

namespace armtraj::io {

robot::Inertial parse_inertial(const YamlReader& r, const YAML::Node& n, const std::string& path, double length_unit,
                               bool waypoint_span) {
  r.require_map(n, path);
  if (waypoint_span)  // a task's payload: also when it is picked and placed (read by the task parser)
    r.check_keys(n, path, {"mass", "com", "inertia", "from_waypoint", "to_waypoint"});
  else
    r.check_keys(n, path, {"mass", "com", "inertia"});
  robot::Inertial in;
  if (n["mass"]) {
    in.mass = r.number(n["mass"], path + ".mass");
    if (in.mass < 0)
      r.fail(n["mass"], path + ".mass", fmt::format("{} is negative, expected a mass >= 0 [kg]", in.mass));
  }
  if (n["com"]) {
    const auto c = r.numbers(n["com"], path + ".com", 3);
    in.com = length_unit * Eigen::Vector3d(c[0], c[1], c[2]);
  }
  if (const YAML::Node t = n["inertia"]) {
    const std::string tp = path + ".inertia";
    r.require_map(t, tp);
    r.check_keys(t, tp, {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"});
    const auto v = [&](const char* k) { return t[k] ? r.number(t[k], tp + "." + k) : 0.0; };
    in.inertia << v("ixx"), v("ixy"), v("ixz"), v("ixy"), v("iyy"), v("iyz"), v("ixz"), v("iyz"), v("izz");
  }
  try {
    in.validate(path);
  } catch (const std::invalid_argument& e) {
    r.fail(n, path, e.what());
  }
  return in;
}

robot::Robot parse_robot(const YamlReader& r, const YAML::Node& n, const std::string& path) {
  r.check_keys(n, path, {"name", "convention", "length_unit", "joints", "link_radius"});
  const auto p = [&](const std::string& k) { return path.empty() ? k : path + "." + k; };
  // Lengths of the table (a, d, a prismatic joint's offset, range and limits) in metres unless `length_unit: mm`.
  double unit = 1.0;  // [m per file unit]
  if (n["length_unit"]) {
    const auto u = r.string(n["length_unit"], p("length_unit"));
    if (u == "mm")
      unit = 1e-3;
    else if (u != "m")
      r.fail(n["length_unit"], p("length_unit"), fmt::format("'{}' is not a length unit, expected m or mm", u));
  }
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
    r.check_keys(j, jp,
                 {"name", "type", "alpha", "a", "d", "offset", "range", "max_velocity", "max_acceleration", "max_jerk",
                  "inertial", "max_torque", "armature", "viscous", "coulomb"});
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
    dh.a = unit * r.number(r.required(j, jp, "a"), jp + ".a");
    dh.d = unit * r.number(r.required(j, jp, "d"), jp + ".d");
    const bool slides = jt.type == robot::JointType::Prismatic;
    const double q_unit = slides ? unit : 1.0;  // a prismatic joint's values are lengths
    if (j["offset"]) dh.offset = q_unit * r.number(j["offset"], jp + ".offset");
    if (jt.type == robot::JointType::Continuous) {
      if (j["range"]) r.fail(j["range"], jp + ".range", "a continuous joint has no range; remove the key");
      jt.lower = -std::numeric_limits<double>::infinity();
      jt.upper = std::numeric_limits<double>::infinity();
    } else {
      const auto range = r.numbers(r.required(j, jp, "range"), jp + ".range", 2);
      if (range[0] > range[1])
        r.fail(j["range"], jp + ".range",
               fmt::format("lower {} > upper {}, expected lower <= upper", range[0], range[1]));
      jt.lower = q_unit * range[0];
      jt.upper = q_unit * range[1];
    }
    jt.max_velocity = q_unit * r.positive(r.required(j, jp, "max_velocity"), jp + ".max_velocity");
    if (j["max_acceleration"])
      jt.max_acceleration = q_unit * r.positive(j["max_acceleration"], jp + ".max_acceleration");
    if (j["max_jerk"]) jt.max_jerk = q_unit * r.positive(j["max_jerk"], jp + ".max_jerk");
    if (j["max_torque"]) jt.max_torque = r.positive(j["max_torque"], jp + ".max_torque");
    for (auto [key, field] : {std::pair{"armature", &robot::Joint::armature},
                              {"viscous", &robot::Joint::viscous},
                              {"coulomb", &robot::Joint::coulomb}}) {
      if (!j[key]) continue;
      jt.*field = r.number(j[key], jp + "." + key);
      if (jt.*field < 0)
        r.fail(j[key], jp + "." + key, fmt::format("{} is negative, expected a value >= 0", jt.*field));
    }
    if (j["inertial"]) jt.inertial = parse_inertial(r, j["inertial"], jp + ".inertial", unit);
    js.push_back(jt);
    rows.push_back(dh);
  }
  robot::Robot rb;
  try {
    rb = robot::make_dh_robot(name, *convention, std::move(js), std::move(rows));
    for (std::size_t i = 0; i < rb.dof(); ++i)  // mass properties are given in the DH link frame
      rb.joints[i].inertial = rb.joints[i].inertial.moved(robot::dh_link_frame(rb, i));
    rb.validate();
  } catch (const std::invalid_argument& e) {
    r.fail(n, path.empty() ? "robot" : path, e.what());
  }
  // link_radius: the capsule radius of every link (one value, or the base's and one per joint) in the file's unit.
  if (const YAML::Node lr = n["link_radius"]) {
    const std::size_t links = rb.dof() + 1;
    std::vector<double> radii = lr.IsSequence() ? r.numbers(lr, p("link_radius"), links)
                                                : std::vector<double>(links, r.positive(lr, p("link_radius")));
    for (std::size_t i = 0; i < links; ++i) {
      if (!(radii[i] > 0))
        r.fail(lr.IsSequence() ? lr[i] : lr, fmt::format("{}[{}]", p("link_radius"), i),
               fmt::format("value {} must be > 0", radii[i]));
      radii[i] *= unit;
    }
    rb.bodies = robot::link_capsules(rb, radii);
  }
  return rb;
}

namespace {
std::vector<RobotFormat>& formats() {
  static std::vector<RobotFormat> f = {
      {"yaml",
       {".yaml", ".yml"},
       false,
       [](const std::string& path, const ChainEnds&) {
         const auto r = YamlReader::from_file(path);
         return parse_robot(r, r.root(), "");
       }},
      {"urdf", {".urdf"}, true, [](const std::string& path, const ChainEnds& e) { return load_urdf(path, e); }},
      {"xacro",
       {".xacro"},
       false,
       [](const std::string& path, const ChainEnds&) -> robot::Robot {
         throw InputError(fmt::format("{}: a xacro file: expand it first (xacro {} > arm.urdf), then give the .urdf",
                                      path, std::filesystem::path(path).filename().string()));
       }},
  };
  return f;
}

bool ends_with(const std::string& s, const std::string& tail) {
  if (tail.size() > s.size()) return false;
  return std::equal(tail.rbegin(), tail.rend(), s.rbegin(),
                    [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == b; });
}

const RobotFormat& format_of(const std::string& path) {
  for (const auto& f : formats())
    for (const auto& e : f.extensions)
      if (ends_with(path, e)) return f;
  // Another name: URDF when the text starts with '<', YAML otherwise.
  std::ifstream in(path, std::ios::binary);
  char c = 0;
  while (in.get(c) && std::isspace(static_cast<unsigned char>(c))) {
  }
  return formats()[in && c == '<' ? 1 : 0];
}
}  // namespace

const std::vector<RobotFormat>& robot_formats() {
  return formats();
}

void add_robot_format(RobotFormat format) {
  const bool taken =
      std::any_of(formats().begin(), formats().end(), [&](const auto& f) { return f.name == format.name; });
  util::check_new_entry("robot format", format.name, taken, static_cast<bool>(format.load));
  formats().push_back(std::move(format));
}

robot::Robot load_robot(const std::string& path, const ChainEnds& ends) {
  const RobotFormat& f = format_of(path);
  if (!ends.empty() && !f.takes_chain_ends)
    throw InputError(fmt::format("{}: base/tip links apply to URDF files only, this is a {} file", path, f.name));
  return f.load(path, ends);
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
  e << YAML::Key << "length_unit" << YAML::Value << "m";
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
    if (j.max_torque) e << YAML::Key << "max_torque" << YAML::Value << *j.max_torque;
    for (const auto& [key, v] : {std::pair{"armature", j.armature}, {"viscous", j.viscous}, {"coulomb", j.coulomb}})
      if (v > 0) e << YAML::Key << key << YAML::Value << v;
    if (j.inertial.mass > 0) {
      const robot::Inertial in = j.inertial.moved(robot::dh_link_frame(rb, i).inverse());
      const auto& I = in.inertia;
      e << YAML::Key << "inertial" << YAML::Value << YAML::BeginMap << YAML::Key << "mass" << YAML::Value << in.mass;
      e << YAML::Key << "com" << YAML::Value << YAML::Flow << YAML::BeginSeq << in.com.x() << in.com.y() << in.com.z()
        << YAML::EndSeq << YAML::Key << "inertia" << YAML::Value << YAML::Flow << YAML::BeginMap;
      const std::pair<const char*, double> entries[] = {{"ixx", I(0, 0)}, {"ixy", I(0, 1)}, {"ixz", I(0, 2)},
                                                        {"iyy", I(1, 1)}, {"iyz", I(1, 2)}, {"izz", I(2, 2)}};
      for (const auto& [k, v] : entries) e << YAML::Key << k << YAML::Value << v;
      e << YAML::EndMap << YAML::EndMap;
    }
    e << YAML::EndMap;
  }
  e << YAML::EndSeq << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace armtraj::io
