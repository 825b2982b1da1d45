#include "armtraj/cell/cell.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "armtraj/util/names.hpp"

namespace armtraj::cell {

namespace {
bool rigid(const Eigen::Isometry3d& T) {
  return T.matrix().allFinite() &&
         (T.linear().transpose() * T.linear() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-9 &&
         T.linear().determinant() > 0 && T.translation().cwiseAbs().maxCoeff() <= 1e6;
}

void check_pairs(const std::vector<std::array<std::string, 2>>& pairs, const std::set<std::string>& known,
                 const char* field) {
  for (std::size_t i = 0; i < pairs.size(); ++i)
    for (const auto& n : pairs[i])
      if (!known.count(n))
        throw std::invalid_argument(
            fmt::format("{}[{}]: '{}' is not an object, a tool solid or a robot body, "
                        "expected one of {}",
                        field, i, n, util::or_list({known.begin(), known.end()})));
}
}  // namespace

void Cell::validate(const robot::Robot& robot) const {
  std::set<std::string> names;
  for (const auto& b : robot.bodies) names.insert(b.name);  // a URDF link may hold several solids
  std::set<std::string> own;
  const auto add = [&](const std::string& name, const std::string& what) {
    if (const auto p = util::name_problem(name); !p.empty())
      throw std::invalid_argument(fmt::format("{}: {}", what, p));
    if (names.count(name) || own.count(name))
      throw std::invalid_argument(
          fmt::format("{} '{}': the name is taken (objects, tool solids and the robot's "
                      "links need distinct names)",
                      what, name));
    own.insert(name);
  };
  // One check for every solid: objects, tool solids and the held part (only objects may be half-spaces).
  const auto solid = [&](const char* kind, const std::string& name, const Eigen::Isometry3d& pose,
                         const geometry::Shape& shape, bool moves) {
    if (moves && shape.type == geometry::ShapeType::HalfSpace)
      throw std::invalid_argument(fmt::format("{} '{}': a half-space cannot move with the robot", kind, name));
    if (!rigid(pose))
      throw std::invalid_argument(fmt::format("{} '{}': pose is not a finite rigid transform", kind, name));
    try {
      shape.validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("{} '{}': {}", kind, name, e.what()));
    }
  };
  for (std::size_t i = 0; i < objects.size(); ++i) {
    add(objects[i].name, fmt::format("objects[{}]", i));
    solid("object", objects[i].name, objects[i].pose, objects[i].shape, false);
  }
  for (std::size_t i = 0; i < tool.size(); ++i) {
    add(tool[i].name, fmt::format("tool[{}]", i));
    solid("tool solid", tool[i].name, tool[i].pose, tool[i].shape, true);
  }
  if (part) {
    add(part->body.name, "part");
    solid("part", part->body.name, part->body.pose, part->body.shape, true);
    if (part->from >= part->to)
      throw std::invalid_argument(fmt::format("part '{}': held from waypoint {} to {}, expected from < to",
                                              part->body.name, part->from, part->to));
  }
  names.insert(own.begin(), own.end());
  check_pairs(allowed_contacts, names, "allowed_contacts");
  check_pairs(ignored_self_pairs, names, "ignored_self_pairs");
}

robot::Robot attach_tool(robot::Robot robot, const Cell& cell) {
  for (robot::Body b : cell.tool) {
    b.frame = robot.dof() + 1;
    robot.bodies.push_back(std::move(b));
  }
  return robot;
}

}  // namespace armtraj::cell
