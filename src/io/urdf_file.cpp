#include "armtraj/io/urdf_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <vector>

#include <console_bridge/console.h>
#include <fmt/format.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include "armtraj/error.hpp"
#include "armtraj/io/mesh_file.hpp"
#include "armtraj/util/names.hpp"
#include "io/text_file.hpp"

namespace armtraj::io {

namespace {
/// urdfdom reports through console_bridge; the last error is kept for our one-line message instead of printed.
class Capture : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first.empty()) first = text;
  }
  std::string first;
};

[[noreturn]] void fail(const std::string& path, int row, const std::string& what) {
  if (row > 0) throw InputError(fmt::format("{}:{}: {}", path, row, what));
  throw InputError(fmt::format("{}: {}", path, what));
}

/// Line of each <joint name=…> and <link name=…>, for messages; also the checks urdfdom does not make clearly.
struct Outline {
  std::map<std::string, int> joint_row, link_row;
};

/// A URDF nests three levels (robot, joint, origin); TinyXML parses recursively, so a file nested thousands
/// of levels deep would overflow the stack. Nothing deeper than this is parsed.
constexpr std::size_t kMaxXmlDepth = 64;

/// The line of the first element nested deeper than kMaxXmlDepth, or 0. A conservative scan of the text: it
/// skips comments, CDATA, processing instructions and declarations, and quoted attribute values, and counts
/// every other `<name` as an opening and `</` or `/>` as a closing, so it never counts fewer levels than a
/// parser would reach.
int too_deep(const std::string& xml) {
  std::size_t depth = 0;
  int row = 1;
  const auto skip_to = [&](std::size_t from, const char* end) {
    const std::size_t e = xml.find(end, from);
    const std::size_t stop = e == std::string::npos ? xml.size() : e + std::strlen(end);
    row += static_cast<int>(std::count(xml.begin() + static_cast<std::ptrdiff_t>(from),
                                       xml.begin() + static_cast<std::ptrdiff_t>(stop), '\n'));
    return stop;
  };
  for (std::size_t i = 0; i < xml.size();) {
    if (xml[i] == '\n') ++row;
    if (xml[i] != '<') {
      ++i;
      continue;
    }
    if (xml.compare(i, 4, "<!--") == 0)
      i = skip_to(i, "-->");
    else if (xml.compare(i, 9, "<![CDATA[") == 0)
      i = skip_to(i, "]]>");
    else if (xml.compare(i, 2, "<?") == 0)
      i = skip_to(i, "?>");
    else if (xml.compare(i, 2, "<!") == 0)
      i = skip_to(i, ">");
    else if (xml.compare(i, 2, "</") == 0) {
      depth -= depth > 0 ? 1 : 0;
      i = skip_to(i, ">");
    } else {
      if (++depth > kMaxXmlDepth) return row;
      for (++i; i < xml.size() && xml[i] != '>'; ++i) {  // to the end of the tag, over quoted values
        if (xml[i] == '\n') ++row;
        if (xml[i] == '"' || xml[i] == '\'') i = skip_to(i + 1, std::string(1, xml[i]).c_str()) - 1;
      }
      if (i < xml.size() && xml[i - 1] == '/') --depth;
      ++i;
    }
  }
  return 0;
}

/// Every link's chain of parents ends at a root: a link its own ancestor is a closed loop. Linear time: each
/// link is walked once (a walk stops at a link already known to reach a root).
void check_acyclic(const std::map<std::string, std::string>& parent_link,
                   const std::map<std::string, std::string>& parent_of, const Outline& o, const std::string& path) {
  std::set<std::string> rooted;
  for (const auto& [child, joint] : parent_of) {
    std::vector<std::string> walk;
    std::set<std::string> on_walk;
    std::string l = child;
    while (!rooted.count(l)) {
      if (!on_walk.insert(l).second) {
        const std::string& j = parent_of.at(l);
        fail(path, o.joint_row.at(j),
             fmt::format("joint '{}': link '{}' is its own ancestor: a closed loop, expected a tree", j, l));
      }
      walk.push_back(l);
      const auto it = parent_link.find(l);
      if (it == parent_link.end()) break;
      l = it->second;
    }
    rooted.insert(walk.begin(), walk.end());
  }
}

void check_xacro_free(const TiXmlElement* e, const std::string& path) {
  for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (std::string(c->Value()).rfind("xacro:", 0) == 0)
      fail(path, c->Row(), "a xacro element: expand the file with xacro first, then give the .urdf");
    check_xacro_free(c, path);  // at most kMaxXmlDepth deep
  }
}

/// urdfdom needs <limit effort velocity> on a revolute or prismatic joint (and lower/upper on no continuous one),
/// but its message names no joint.
void check_limit_element(const TiXmlElement* joint, const char* name, const std::string& path) {
  const char* type = joint->Attribute("type");
  const std::string t = type ? type : "";
  const TiXmlElement* limit = joint->FirstChildElement("limit");
  if (!limit && (t == "revolute" || t == "prismatic"))
    fail(path, joint->Row(),
         fmt::format("joint '{}': a {} joint without <limit>, expected <limit lower upper effort velocity>", name, t));
  if (!limit) return;
  for (const char* a : {"effort", "velocity"})
    if (!limit->Attribute(a))
      fail(path, limit->Row(),
           fmt::format(
               "joint '{}': <limit> without {}, expected {} [{}]", name, a, a,
               std::string(a) == "effort" ? (t == "prismatic" ? "N" : "N·m") : (t == "prismatic" ? "m/s" : "rad/s")));
}

void check_name_at(const std::string& path, int row, const char* what, const std::string& name) {
  if (const auto p = util::name_problem(name); !p.empty()) fail(path, row, fmt::format("{} name: {}", what, p));
}

Outline outline(const std::string& xml, const std::string& path) {
  if (const auto nul = xml.find('\0'); nul != std::string::npos)
    fail(path, 0, fmt::format("a NUL byte at offset {}, expected XML text", nul));
  // TinyXML's UTF-8 scanner steps over a truncated sequence's missing bytes, past the end of the text.
  if (const auto bad = util::invalid_utf8(xml); bad != std::string::npos)
    fail(path, 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + static_cast<std::ptrdiff_t>(bad), '\n')),
         fmt::format("not valid UTF-8 text (byte 0x{:02x} at offset {}); save the file as UTF-8",
                     static_cast<unsigned char>(xml[bad]), bad));
  if (const int row = too_deep(xml))
    fail(path, row, fmt::format("elements nested more than {} levels deep, expected a URDF", kMaxXmlDepth));
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error())
    fail(path, doc.ErrorRow(), fmt::format("malformed XML: {} (column {})", doc.ErrorDesc(), doc.ErrorCol()));
  const TiXmlElement* robot = doc.RootElement();
  if (!robot) fail(path, 0, "no XML element, expected <robot>");
  if (const TiXmlElement* second = robot->NextSiblingElement())
    fail(path, second->Row(), fmt::format("a second root element <{}>, expected one <robot>", second->Value()));
  if (std::string(robot->Value()).rfind("xacro:", 0) == 0 || robot->Attribute("xmlns:xacro"))
    fail(path, robot->Row(), "a xacro file: expand it first (xacro arm.urdf.xacro > arm.urdf), then give the .urdf");
  if (std::string(robot->Value()) != "robot")
    fail(path, robot->Row(), fmt::format("root element <{}>, expected <robot>", robot->Value()));
  check_xacro_free(robot, path);
  if (const char* n = robot->Attribute("name")) check_name_at(path, robot->Row(), "robot", n);
  Outline o;
  std::map<std::string, std::string> parent_of;    // child link → joint
  std::map<std::string, std::string> parent_link;  // child link → parent link
  for (const TiXmlElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const char* name = e->Attribute("name");
    const std::string tag = e->Value();
    if ((tag == "link" || tag == "joint") && name) check_name_at(path, e->Row(), tag.c_str(), name);
    if (tag == "link" && name) o.link_row.emplace(name, e->Row());
    if (tag != "joint" || !name) continue;
    o.joint_row.emplace(name, e->Row());
    check_limit_element(e, name, path);
    const TiXmlElement* child = e->FirstChildElement("child");
    const char* link = child ? child->Attribute("link") : nullptr;
    if (!link) continue;  // urdfdom reports the missing child
    if (const auto it = parent_of.find(link); it != parent_of.end())
      fail(path, e->Row(),
           fmt::format("joint '{}': link '{}' is already the child of joint '{}': a closed loop, expected a tree", name,
                       link, it->second));
    parent_of.emplace(link, name);
    const TiXmlElement* parent = e->FirstChildElement("parent");
    if (parent && parent->Attribute("link")) parent_link.emplace(link, parent->Attribute("link"));
  }
  check_acyclic(parent_link, parent_of, o, path);
  return o;
}

urdf::ModelInterfaceSharedPtr parse(const std::string& xml, const std::string& path) {
  static std::mutex m;  // console_bridge's handler is process-wide
  const std::lock_guard<std::mutex> lock(m);
  Capture capture;
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    capture.first = capture.first.empty() ? e.what() : capture.first;
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model)
    fail(path, 0, fmt::format("not a valid URDF: {}", capture.first.empty() ? "urdfdom rejected it" : capture.first));
  return model;
}

robot::Frame frame_of(const urdf::Pose& p) {
  robot::Frame f = robot::Frame::Identity();
  f.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  f.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return f;
}

/// The links without children in the subtree of `l`.
std::vector<urdf::LinkConstSharedPtr> leaves_below(const urdf::LinkConstSharedPtr& l) {
  std::vector<urdf::LinkConstSharedPtr> out, todo{l};
  while (!todo.empty()) {
    const auto x = todo.back();
    todo.pop_back();
    if (x->child_links.empty()) out.push_back(x);
    for (const auto& c : x->child_links) todo.push_back(c);
  }
  return out;
}

urdf::LinkConstSharedPtr find_link(const urdf::ModelInterface& model, const std::string& name, const std::string& path,
                                   const char* what) {
  auto l = model.getLink(name);
  if (!l) fail(path, 0, fmt::format("{} link '{}' is not in the file", what, name));
  return l;
}

/// The single leaf below `base`; with several, an error listing them.
urdf::LinkConstSharedPtr choose_tip(const urdf::LinkConstSharedPtr& base, const std::string& path) {
  const auto leaves = leaves_below(base);
  if (leaves.size() == 1) return leaves.front();
  std::vector<std::string> names;
  for (const auto& l : leaves) names.push_back("'" + l->name + "'");
  std::sort(names.begin(), names.end());
  fail(path, 0,
       fmt::format("{} leaf links below '{}', expected one; choose the tip (--tip, or robot.tip in a task file): {}",
                   leaves.size(), base->name, util::or_list(names)));
}

/// One joint of the path from base to tip: passed from parent to child (down the tree) or from child to parent (up).
struct Step {
  urdf::JointConstSharedPtr joint;
  bool up = false;
};

/// The joints from base to tip, base first, through their lowest common ancestor (as KDL's Tree::getChain): up from
/// the base to that link, then down to the tip. Any two links of the tree are joined.
std::vector<Step> chain(const urdf::LinkConstSharedPtr& base, const urdf::LinkConstSharedPtr& tip) {
  std::set<std::string> above_base;  // the base and its ancestors
  for (auto l = base; l; l = l->getParent()) above_base.insert(l->name);
  std::vector<Step> down;
  auto meet = tip;
  for (; !above_base.count(meet->name); meet = meet->getParent()) down.push_back({meet->parent_joint, false});
  std::vector<Step> steps;
  for (auto l = base; l->name != meet->name; l = l->getParent()) steps.push_back({l->parent_joint, true});
  steps.insert(steps.end(), down.rbegin(), down.rend());
  return steps;
}

robot::Joint make_joint(const urdf::Joint& u, const std::string& path, int row) {
  const auto bad = [&](const std::string& what) { fail(path, row, fmt::format("joint '{}': {}", u.name, what)); };
  if (u.mimic) bad("a mimic joint (its motion follows another joint), not supported; make it fixed or remove it");
  robot::Joint j;
  j.name = u.name;
  switch (u.type) {
    case urdf::Joint::REVOLUTE:
      j.type = robot::JointType::Revolute;
      break;
    case urdf::Joint::CONTINUOUS:
      j.type = robot::JointType::Continuous;
      break;
    case urdf::Joint::PRISMATIC:
      j.type = robot::JointType::Prismatic;
      break;
    default:
      bad("type floating, planar or unknown, expected revolute, continuous, prismatic or fixed");
  }
  const Eigen::Vector3d axis(u.axis.x, u.axis.y, u.axis.z);
  if (!axis.allFinite() || axis.norm() < 1e-12) bad("<axis> is zero, expected a direction");
  j.axis = axis.normalized();
  if (!u.limits) bad("no <limit> element, expected one with velocity (and lower/upper unless continuous)");
  if (!(u.limits->velocity > 0) || !std::isfinite(u.limits->velocity))
    bad(fmt::format("<limit velocity> is {}, expected a number > 0", u.limits->velocity));
  j.max_velocity = u.limits->velocity;
  if (j.type == robot::JointType::Continuous) {
    j.lower = -std::numeric_limits<double>::infinity();
    j.upper = std::numeric_limits<double>::infinity();
  } else {
    if (!(u.limits->lower <= u.limits->upper) || !std::isfinite(u.limits->lower) || !std::isfinite(u.limits->upper))
      bad(fmt::format("<limit lower=\"{}\" upper=\"{}\">, expected finite lower <= upper", u.limits->lower,
                      u.limits->upper));
    j.lower = u.limits->lower;
    j.upper = u.limits->upper;
  }
  return j;
}
}  // namespace

/// A mesh file name of the URDF as a path: "package://pkg/rest" through the package folders (then the folders above
/// the URDF), "file://" absolute, anything else relative to the URDF's folder. "" when a package is not found.
std::string mesh_path(const std::string& name, const std::string& urdf, const ChainEnds& ends) {
  namespace fs = std::filesystem;
  const fs::path here = fs::path(urdf).parent_path();
  if (name.rfind("file://", 0) == 0) return name.substr(7);
  if (name.rfind("package://", 0) != 0) return fs::path(name).is_absolute() ? name : (here / name).string();
  const std::string rest = name.substr(10);
  std::vector<fs::path> roots(ends.package_path.begin(), ends.package_path.end());
  for (fs::path p = fs::absolute(here); !p.empty() && p != p.parent_path(); p = p.parent_path()) roots.push_back(p);
  std::error_code ec;
  for (const auto& r : roots)
    if (fs::is_regular_file(r / rest, ec)) return (r / rest).string();
  return "";
}

/// The <collision> (or <visual>) elements `elements` of `link` as bodies on robot frame `frame`, the link placed at
/// `offset` in that frame.
/// `drawn_only` (visuals): an element whose geometry is invalid is left out instead of refusing the file.
template <class Element>
void add_elements(const urdf::Link& link, const std::vector<std::shared_ptr<Element>>& elements, const char* tag,
                  bool drawn_only, std::size_t frame, const robot::Frame& offset, const std::string& path,
                  const ChainEnds& ends, std::vector<robot::Body>& out) {
  for (const auto& c : elements) {
    if (!c || !c->geometry) continue;
    robot::Body b;
    b.name = link.name;
    b.frame = frame;
    b.pose = offset * frame_of(c->origin);
    const auto& g = *c->geometry;
    if (g.type == urdf::Geometry::SPHERE) {
      b.shape = geometry::sphere(static_cast<const urdf::Sphere&>(g).radius);
    } else if (g.type == urdf::Geometry::BOX) {
      const auto& d = static_cast<const urdf::Box&>(g).dim;
      b.shape = geometry::box(d.x, d.y, d.z);
    } else if (g.type == urdf::Geometry::CYLINDER) {
      const auto& y = static_cast<const urdf::Cylinder&>(g);
      b.shape = geometry::cylinder(y.radius, y.length);
    } else {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      const std::string file = mesh_path(m.filename, path, ends);
      try {
        if (file.empty()) throw InputError(fmt::format("{}: package not found", m.filename));
        b.shape.type = geometry::ShapeType::Mesh;
        b.shape.mesh = load_mesh(file, Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z));
      } catch (const InputError&) {
        b.missing = file.empty() ? m.filename : file;
      }
    }
    try {
      if (b.missing.empty()) b.shape.validate();
    } catch (const std::invalid_argument& e) {
      if (drawn_only) continue;
      fail(path, 0, fmt::format("link '{}' <{}>: {}", link.name, tag, e.what()));
    }
    out.push_back(std::move(b));
  }
}

/// The collision bodies and the visual elements of `link` (add_elements).
void add_bodies(const urdf::Link& link, std::size_t frame, const robot::Frame& offset, const std::string& path,
                const ChainEnds& ends, robot::Robot& r) {
  add_elements(link, link.collision_array, "collision", false, frame, offset, path, ends, r.bodies);
  add_elements(link, link.visual_array, "visual", true, frame, offset, path, ends, r.visuals);
}

/// The <inertial> of `link` merged into the link joint `frame` moves (frame 0, the base, carries no joint: skipped),
/// the link placed at `offset` in that frame. Also checks the mass properties, naming the link.
void add_inertial(const urdf::Link& link, std::size_t frame, const robot::Frame& offset, const std::string& path,
                  int row, robot::Robot& r) {
  if (!link.inertial) return;
  const auto& u = *link.inertial;
  robot::Inertial in;
  in.mass = u.mass;
  in.inertia << u.ixx, u.ixy, u.ixz, u.ixy, u.iyy, u.iyz, u.ixz, u.iyz, u.izz;
  try {
    in.validate(fmt::format("link '{}' <inertial>", link.name));
  } catch (const std::invalid_argument& e) {
    fail(path, row, e.what());
  }
  if (frame == 0) return;
  auto& target = r.joints[frame - 1].inertial;
  target = target.combined(in.moved(offset * frame_of(u.origin)));
}

/// <limit effort> (> 0: the torque limit; URDF files often write 0 for none) and <dynamics damping friction>.
void add_joint_dynamics(const urdf::Joint& u, const std::string& path, int row, robot::Joint& j) {
  const auto bad = [&](const char* what, double v) {
    fail(path, row, fmt::format("joint '{}': {} is {}, expected a finite number >= 0", u.name, what, v));
  };
  const double effort = u.limits->effort;
  if (!std::isfinite(effort) || effort < 0) bad("<limit effort>", effort);
  if (effort > 0) j.max_torque = effort;
  if (!u.dynamics) return;
  if (!std::isfinite(u.dynamics->damping) || u.dynamics->damping < 0) bad("<dynamics damping>", u.dynamics->damping);
  if (!std::isfinite(u.dynamics->friction) || u.dynamics->friction < 0)
    bad("<dynamics friction>", u.dynamics->friction);
  j.viscous = u.dynamics->damping;
  j.coulomb = u.dynamics->friction;
}

robot::Robot load_urdf_text(const std::string& xml, const std::string& path, const ChainEnds& ends) {
  const Outline o = outline(xml, path);
  const auto model = parse(xml, path);
  const auto base = ends.base.empty() ? model->getRoot() : find_link(*model, ends.base, path, "base");
  const auto tip = ends.tip.empty() ? choose_tip(base, path) : find_link(*model, ends.tip, path, "tip");
  robot::Robot r;
  r.name = model->getName();
  r.source = "urdf";
  r.base_frame = base->name;
  // Down the tree a joint is origin · motion(q); up it, (origin · motion(q))⁻¹ = motion(−axis, q) · origin⁻¹
  robot::Frame fixed = robot::Frame::Identity();
  add_bodies(*base, 0, fixed, path, ends, r);
  add_inertial(*base, 0, fixed, path, o.link_row.count(base->name) ? o.link_row.at(base->name) : 0, r);
  for (const auto& [u, up] : chain(base, tip)) {
    const auto row = o.joint_row.count(u->name) ? o.joint_row.at(u->name) : 0;
    const robot::Frame origin = frame_of(u->parent_to_joint_origin_transform);
    const auto reached = model->getLink(up ? u->parent_link_name : u->child_link_name);
    const auto link_row = [&] { return reached && o.link_row.count(reached->name) ? o.link_row.at(reached->name) : 0; };
    if (u->type == urdf::Joint::FIXED) {
      fixed = fixed * (up ? origin.inverse() : origin);
      if (reached) add_bodies(*reached, r.joints.size(), fixed, path, ends, r);
      if (reached) add_inertial(*reached, r.joints.size(), fixed, path, link_row(), r);
      continue;
    }
    robot::Joint j = make_joint(*u, path, row);
    add_joint_dynamics(*u, path, row, j);
    if (up) {
      j.placement = fixed;
      j.axis = -j.axis;
      fixed = origin.inverse();
    } else {
      j.placement = fixed * origin;
      fixed = robot::Frame::Identity();
    }
    r.joints.push_back(std::move(j));
    if (reached) add_bodies(*reached, r.joints.size(), fixed, path, ends, r);
    if (reached) add_inertial(*reached, r.joints.size(), fixed, path, link_row(), r);
  }
  if (r.joints.empty())
    fail(path, 0,
         fmt::format("no moving joint between base '{}' and tip '{}', expected at least 1", base->name, tip->name));
  r.tool = fixed;
  try {
    r.validate();
  } catch (const std::invalid_argument& e) {
    fail(path, 0, e.what());
  }
  return r;
}

robot::Robot load_urdf(const std::string& path, const ChainEnds& ends) {
  return load_urdf_text(read_input_file(path), path, ends);
}

}  // namespace armtraj::io
