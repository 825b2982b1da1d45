#include "armtraj/io/cell_file.hpp"

#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "armtraj/io/mesh_file.hpp"
#include "armtraj/robot/kinematics.hpp"
#include "io/parse.hpp"
#include "io/yaml_reader.hpp"

namespace armtraj::io {

namespace {
Eigen::Isometry3d parse_pose(const YamlReader& r, const YAML::Node& n, const std::string& path) {
  if (!n) return Eigen::Isometry3d::Identity();
  r.check_keys(n, path, {"xyz", "rpy"});
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
  if (n["xyz"]) {
    const auto v = r.numbers(n["xyz"], path + ".xyz", 3);
    xyz = {v[0], v[1], v[2]};
    for (int k = 0; k < 3; ++k)
      if (std::abs(v[k]) > 1e4) r.fail(n["xyz"][k], fmt::format("{}.xyz[{}]", path, k), "expected at most 1e4 m");
  }
  if (n["rpy"]) {
    const auto v = r.numbers(n["rpy"], path + ".rpy", 3);
    rpy = {v[0], v[1], v[2]};
  }
  return robot::pose_from_xyz_rpy(xyz, rpy);
}

/// One solid: its shape keys and pose. `tool`: a half-space is refused; `held`: the part's waypoint keys are allowed.
robot::Body parse_solid(const YamlReader& r, const YAML::Node& n, const std::string& path, const std::string& dir,
                        bool tool, bool held = false) {
  r.require_map(n, path);
  if (held)
    r.check_keys(
        n, path,
        {"name", "shape", "size", "radius", "length", "file", "scale", "pose", "from_waypoint", "to_waypoint"});
  else
    r.check_keys(n, path, {"name", "shape", "size", "radius", "length", "file", "scale", "pose"});
  robot::Body b;
  b.name = r.name(r.required(n, path, "name"), path + ".name");
  const std::string who = fmt::format("{} ('{}')", path, b.name);
  const std::string kind = r.string(r.required(n, path, "shape"), path + ".shape");
  const auto type = util::from_string<geometry::ShapeType>(kind);
  if (!type) r.fail(n["shape"], who + ".shape", util::not_a_name<geometry::ShapeType>(kind));
  if (tool && *type == geometry::ShapeType::HalfSpace)
    r.fail(n["shape"], who + ".shape", "a half-space cannot be part of the tool, expected a bounded shape");
  b.shape.type = *type;
  using geometry::ShapeType;
  const auto need = [&](const char* key, bool wanted) {
    if (!wanted && n[key]) r.fail(n[key], fmt::format("{}.{}", who, key), fmt::format("not a key of a {}", kind));
    return wanted ? std::optional<YAML::Node>(r.required(n, who, key)) : std::nullopt;
  };
  const bool round = *type == ShapeType::Sphere || *type == ShapeType::Cylinder || *type == ShapeType::Capsule;
  const bool along = *type == ShapeType::Cylinder || *type == ShapeType::Capsule;
  if (const auto s = need("size", *type == ShapeType::Box)) {
    const auto v = r.numbers(*s, who + ".size", 3);
    b.shape.size = {v[0], v[1], v[2]};
  }
  if (const auto s = need("radius", round)) b.shape.radius = r.number(*s, who + ".radius");
  if (const auto s = need("length", along)) b.shape.length = r.number(*s, who + ".length");
  need("scale", *type == ShapeType::Mesh && n["scale"]);
  if (const auto s = need("file", *type == ShapeType::Mesh)) {
    auto file = std::filesystem::path(r.string(*s, who + ".file"));
    if (file.is_relative()) file = std::filesystem::path(dir) / file;
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
    if (n["scale"]) {
      if (n["scale"].IsSequence()) {
        const auto v = r.numbers(n["scale"], who + ".scale", 3);
        scale = {v[0], v[1], v[2]};
      } else {
        scale.setConstant(r.positive(n["scale"], who + ".scale"));
      }
      if (!(scale.minCoeff() > 0)) r.fail(n["scale"], who + ".scale", "expected factors > 0");
    }
    try {
      b.shape.mesh = load_mesh(file.string(), scale);
    } catch (const InputError& e) {
      r.fail(*s, who + ".file", e.what());
    }
  }
  try {
    b.shape.validate();
  } catch (const std::invalid_argument& e) {
    r.fail(n, who, e.what());
  }
  b.pose = parse_pose(r, n["pose"], who + ".pose");
  return b;
}

std::vector<std::array<std::string, 2>> parse_pairs(const YamlReader& r, const YAML::Node& n, const std::string& path) {
  std::vector<std::array<std::string, 2>> out;
  if (!n) return out;
  r.require_sequence(n, path);
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string p = fmt::format("{}[{}]", path, i);
    r.require_sequence(n[i], p);
    if (n[i].size() != 2) r.fail(n[i], p, fmt::format("{} names, expected a pair [a, b]", n[i].size()));
    out.push_back({r.string(n[i][0], p + "[0]"), r.string(n[i][1], p + "[1]")});
  }
  return out;
}
}  // namespace

cell::Cell parse_cell(const YamlReader& r, const YAML::Node& n, const std::string& path, const std::string& dir,
                      const robot::Robot& robot) {
  const auto field = [&](const char* k) { return path.empty() ? std::string(k) : path + "." + k; };
  r.require_map(n, path.empty() ? "cell" : path);
  r.check_keys(n, path, {"objects", "tool", "part", "allowed_contacts", "ignored_self_pairs"});
  cell::Cell c;
  for (const char* key : {"objects", "tool"}) {
    const YAML::Node list = n[key];
    if (!list) continue;
    r.require_sequence(list, field(key));
    for (std::size_t i = 0; i < list.size(); ++i) {
      auto b = parse_solid(r, list[i], fmt::format("{}[{}]", field(key), i), dir, key[0] == 't');
      if (key[0] == 't') {
        c.tool.push_back(std::move(b));
      } else {
        c.objects.push_back({b.name, b.pose, b.shape});
      }
    }
  }
  if (const YAML::Node p = n["part"]) {
    cell::Part part;
    part.body = parse_solid(r, p, field("part"), dir, true, true);
    const std::string who = fmt::format("{} ('{}')", field("part"), part.body.name);
    part.from = static_cast<std::size_t>(r.integer(r.required(p, who, "from_waypoint"), who + ".from_waypoint", 0,
                                                   static_cast<long long>(plan::kMaxWaypoints) - 2));
    part.to = static_cast<std::size_t>(r.integer(r.required(p, who, "to_waypoint"), who + ".to_waypoint", 1,
                                                 static_cast<long long>(plan::kMaxWaypoints) - 1));
    if (part.to <= part.from)
      r.fail(p["to_waypoint"], who + ".to_waypoint",
             fmt::format("{}, expected a waypoint after from_waypoint {}", part.to, part.from));
    c.part = std::move(part);
  }
  c.allowed_contacts = parse_pairs(r, n["allowed_contacts"], field("allowed_contacts"));
  c.ignored_self_pairs = parse_pairs(r, n["ignored_self_pairs"], field("ignored_self_pairs"));
  try {
    c.validate(robot);
  } catch (const std::invalid_argument& e) {
    r.fail(n, path.empty() ? "cell" : path, e.what());
  }
  return c;
}

cell::Cell load_cell(const std::string& path, const robot::Robot& robot) {
  const auto r = YamlReader::from_file(path);
  return parse_cell(r, r.root(), "", std::filesystem::path(path).parent_path().string(), robot);
}

cell::Cell load_cell_text(const std::string& text, const std::string& path, const robot::Robot& robot) {
  const auto r = YamlReader::from_text(text, path);
  return parse_cell(r, r.root(), "", std::filesystem::path(path).parent_path().string(), robot);
}

}  // namespace armtraj::io
