#include "armtraj/robot/robot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>

#include "armtraj/util/names.hpp"

namespace armtraj::robot {

namespace {
void require_finite(const Joint& j, const char* field, double v) {
  if (!std::isfinite(v))
    throw std::invalid_argument(
        fmt::format("joint '{}': field '{}' is {}, expected a finite number", j.name, field, v));
}
void require_positive(const Joint& j, const char* field, double v) {
  if (!std::isfinite(v) || v <= 0.0)
    throw std::invalid_argument(
        fmt::format("joint '{}': field '{}' is {}, expected a finite number > 0", j.name, field, v));
}
bool finite(const Frame& f) {
  return f.matrix().allFinite();
}
bool rotation(const Frame& f) {
  return (f.linear() * f.linear().transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-9 &&
         f.linear().determinant() > 0;
}

Frame rot_x(double a) {
  return Frame(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()));
}
Frame rot_z(double a) {
  return Frame(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()));
}
Frame trans(double x, double y, double z) {
  return Frame(Eigen::Translation3d(x, y, z));
}

/// Link i of a DH table as Pre · motion(q) · Post with the motion about or along z.
std::pair<Frame, Frame> dh_split(DhConvention c, bool prismatic, const DhParameters& p) {
  if (c == DhConvention::Standard) {
    if (prismatic) return {trans(0, 0, p.d + p.offset), trans(p.a, 0, 0) * rot_x(p.alpha)};
    return {Frame::Identity(), rot_z(p.offset) * trans(0, 0, p.d) * trans(p.a, 0, 0) * rot_x(p.alpha)};
  }
  if (prismatic) return {rot_x(p.alpha) * trans(p.a, 0, 0) * trans(0, 0, p.d + p.offset), Frame::Identity()};
  return {rot_x(p.alpha) * trans(p.a, 0, 0) * rot_z(p.offset), trans(0, 0, p.d)};
}
}  // namespace

/// Heaviest body Inertial::validate() accepts [kg]: beyond it a mass is in the wrong unit (and torques stay far from
/// overflow).
constexpr double kMaxMass = 1e6;

void Inertial::validate(const std::string& what) const {
  const auto bad = [&](const char* field, const std::string& expected) {
    throw std::invalid_argument(fmt::format("{}: field '{}' {}", what, field, expected));
  };
  if (!std::isfinite(mass) || mass < 0) bad("mass", fmt::format("is {}, expected a finite number >= 0 [kg]", mass));
  if (mass > kMaxMass)
    bad("mass", fmt::format("is {:g}, expected at most {:g} kg (a mass in the wrong unit?)", mass, kMaxMass));
  if (!com.allFinite() || com.norm() > kMaxReach)
    bad("com", fmt::format("is not a finite point within {:g} m, expected a point [m]", kMaxReach));
  if (!inertia.allFinite() || inertia.cwiseAbs().maxCoeff() > kMaxMass * kMaxReach * kMaxReach)
    bad("inertia", "is not finite (or beyond any arm), expected a tensor [kg m^2]");
  const double scale = inertia.cwiseAbs().maxCoeff();
  if ((inertia - inertia.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) bad("inertia", "is not symmetric");
  const Eigen::Vector3d l =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia, Eigen::EigenvaluesOnly).eigenvalues();
  const double tol = 1e-9 * scale;
  if (l[0] < -tol)
    bad("inertia", fmt::format("has principal moment {:g}, expected positive semi-definite [kg m^2]", l[0]));
  if (l[0] + l[1] < l[2] - tol)
    bad("inertia", fmt::format("has principal moments {:g}, {:g}, {:g}: the two smaller add up to less than the "
                               "largest, which no body has (triangle inequality)",
                               l[0], l[1], l[2]));
}

Inertial Inertial::combined(const Inertial& o) const {
  Inertial out;
  out.mass = mass + o.mass;
  if (out.mass <= 0) return out;
  out.com = (mass * com + o.mass * o.com) / out.mass;
  // Each inertia moved from its own centre to the common one (parallel-axis theorem).
  const auto shift = [&](const Inertial& b) {
    const Eigen::Vector3d d = b.com - out.com;
    return (b.inertia + b.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose())).eval();
  };
  out.inertia = shift(*this) + shift(o);
  return out;
}

Inertial Inertial::moved(const Eigen::Isometry3d& f) const {
  Inertial out = *this;
  out.com = f * com;
  out.inertia = f.linear() * inertia * f.linear().transpose();
  return out;
}

bool Robot::has_dynamics() const {
  return std::any_of(joints.begin(), joints.end(), [](const Joint& j) { return j.inertial.mass > 0; });
}

Frame dh_link_frame(const Robot& robot, std::size_t i) {
  if (!robot.dh || i >= robot.dh->rows.size()) throw std::invalid_argument("dh_link_frame: no such DH row");
  return dh_split(robot.dh->convention, robot.joints[i].type == JointType::Prismatic, robot.dh->rows[i]).second;
}

Eigen::Matrix3d cylinder_inertia(double m, double r, double l, const Eigen::Vector3d& u) {
  const double axial = m * r * r / 2, across = m * (3 * r * r + l * l) / 12;
  return axial * u * u.transpose() + across * (Eigen::Matrix3d::Identity() - u * u.transpose());
}

double Robot::reach_bound() const {
  double r = tool.translation().norm();
  for (const auto& j : joints) {
    r += j.placement.translation().norm();
    if (j.type == JointType::Prismatic) r += std::max(std::abs(j.lower), std::abs(j.upper));
  }
  return r;
}

static void validate_body(const Body& b, std::size_t dof) {
  if (const auto p = util::name_problem(b.name); !p.empty())
    throw std::invalid_argument(fmt::format("body name: {}", p));
  if (b.frame > dof + 1)
    throw std::invalid_argument(fmt::format("body '{}': frame {}, expected 0 … {}", b.name, b.frame, dof + 1));
  if (!finite(b.pose) || !rotation(b.pose))
    throw std::invalid_argument(fmt::format("body '{}': pose is not a finite rigid transform", b.name));
  if (!b.missing.empty()) return;
  if (b.shape.type == geometry::ShapeType::HalfSpace)
    throw std::invalid_argument(fmt::format("body '{}': a half-space cannot move with the robot", b.name));
  try {
    b.shape.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("body '{}': {}", b.name, e.what()));
  }
}

void Robot::validate() const {
  if (joints.empty()) throw std::invalid_argument("robot has no joints, expected at least 1");
  if (const auto p = util::name_problem(name); !p.empty())
    throw std::invalid_argument(fmt::format("robot name: {}", p));
  if (!finite(tool) || !rotation(tool)) throw std::invalid_argument("robot tool frame is not a finite rigid transform");
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (const auto p = util::name_problem(joints[i].name); !p.empty())
      throw std::invalid_argument(fmt::format("joint {} name: {}", i + 1, p));
  for (const auto& j : joints) {
    if (!finite(j.placement) || !rotation(j.placement))
      throw std::invalid_argument(fmt::format("joint '{}': placement is not a finite rigid transform", j.name));
    if (!j.axis.allFinite() || std::abs(j.axis.norm() - 1.0) > 1e-9)
      throw std::invalid_argument(fmt::format("joint '{}': axis [{}, {}, {}] is not a unit vector", j.name, j.axis.x(),
                                              j.axis.y(), j.axis.z()));
    if (j.type == JointType::Continuous) {
      if (j.lower != -INFINITY || j.upper != INFINITY)
        throw std::invalid_argument(fmt::format("joint '{}': a continuous joint has no range", j.name));
    } else {
      require_finite(j, "lower", j.lower);
      require_finite(j, "upper", j.upper);
    }
    if (j.lower > j.upper)
      throw std::invalid_argument(
          fmt::format("joint '{}': range lower {} > upper {}, expected lower <= upper", j.name, j.lower, j.upper));
    require_positive(j, "max_velocity", j.max_velocity);
    if (j.max_acceleration) require_positive(j, "max_acceleration", *j.max_acceleration);
    if (j.max_jerk) require_positive(j, "max_jerk", *j.max_jerk);
    if (j.max_torque) require_positive(j, "max_torque", *j.max_torque);
    for (const auto& [field, v] : {std::pair{"armature", j.armature}, {"viscous", j.viscous}, {"coulomb", j.coulomb}})
      if (!std::isfinite(v) || v < 0)
        throw std::invalid_argument(
            fmt::format("joint '{}': field '{}' is {}, expected a finite number >= 0", j.name, field, v));
    j.inertial.validate(fmt::format("joint '{}' link inertial", j.name));
  }
  if (reach_bound() > kMaxReach)
    throw std::invalid_argument(
        fmt::format("the chain's offsets add up to {:g} m, expected at most {:g} m (a length in the wrong unit?)",
                    reach_bound(), kMaxReach));
  if (dh && dh->rows.size() != joints.size())
    throw std::invalid_argument(fmt::format("DH table has {} rows for {} joints", dh->rows.size(), joints.size()));
  for (const auto& b : bodies) validate_body(b, dof());
}

Robot make_dh_robot(std::string name, DhConvention convention, std::vector<Joint> joints,
                    std::vector<DhParameters> rows) {
  if (rows.size() != joints.size())
    throw std::invalid_argument(fmt::format("DH table has {} rows for {} joints", rows.size(), joints.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& p = rows[i];
    for (const double v : {p.alpha, p.a, p.d, p.offset})
      if (!std::isfinite(v))
        throw std::invalid_argument(
            fmt::format("joint '{}': DH parameter {}, expected a finite number", joints[i].name, v));
  }
  Robot r;
  r.name = std::move(name);
  r.source = to_string(convention);
  Frame post = Frame::Identity();
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const auto [pre, next] = dh_split(convention, joints[i].type == JointType::Prismatic, rows[i]);
    joints[i].placement = post * pre;
    joints[i].axis = Eigen::Vector3d::UnitZ();
    post = next;
  }
  r.tool = post;
  r.joints = std::move(joints);
  r.dh = DhTable{convention, std::move(rows)};
  return r;
}

const char* to_string(DhConvention c) {
  return util::name_of(c);
}

std::vector<Body> link_capsules(const Robot& robot, const std::vector<double>& radii) {
  if (radii.size() != robot.dof() + 1)
    throw std::invalid_argument(fmt::format("{} link radii for {} links (the base and one per joint), expected {}",
                                            radii.size(), robot.dof() + 1, robot.dof() + 1));
  std::vector<Body> out;
  for (std::size_t i = 0; i <= robot.dof(); ++i) {
    if (!std::isfinite(radii[i]) || !(radii[i] > 0))
      throw std::invalid_argument(fmt::format("link radius {} is {}, expected a finite number > 0 [m]", i, radii[i]));
    const Eigen::Vector3d p = i < robot.dof() ? robot.joints[i].placement.translation() : robot.tool.translation();
    Body b;
    b.name = i == 0 ? std::string("base") : fmt::format("link{}", i);
    b.frame = i;
    b.pose.translation() = 0.5 * p;
    if (p.norm() >= 1e-6)
      b.pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), p).toRotationMatrix();
    b.shape = geometry::capsule(radii[i], p.norm() >= 1e-6 ? p.norm() : 0.0);
    out.push_back(std::move(b));
  }
  return out;
}

Robot paper_robot() {
  constexpr double pi = std::numbers::pi;
  // Table 1 (α, a [mm], d [mm], θ-offset) with Table 2 (range, max speed, max acceleration).
  struct Row {
    double alpha, a, d, offset, lo, hi, v, acc;
  };
  const Row table[6] = {
      {-pi / 2, 32, 80, 0, -1.92, 2.79, 1.48, 0.87}, {0, 108, 0, -pi / 2, -1.75, 1.75, 1.05, 0.78},
      {-pi / 2, 20, 0, 0, -2.09, 1.05, 1.13, 0.78},  {pi / 2, 0, 175, 0, -3.14, 3.14, 3.49, 1.31},
      {-pi / 2, 0, 0, 0, -3.49, 2.09, 3.49, 1.31},   {0, 0, 20, 0, -6.28, 6.28, 7.85, 1.40},
  };
  constexpr double m_per_mm = 1e-3;  // Table 1 gives a and d in millimetres
  std::vector<Joint> joints;
  std::vector<DhParameters> rows;
  for (int i = 0; i < 6; ++i) {
    Joint j;
    j.name = fmt::format("joint{}", i + 1);
    j.lower = table[i].lo;
    j.upper = table[i].hi;
    j.max_velocity = table[i].v;
    j.max_acceleration = table[i].acc;
    joints.push_back(j);
    rows.push_back({table[i].alpha, m_per_mm * table[i].a, m_per_mm * table[i].d, table[i].offset});
  }
  Robot r = make_dh_robot("paper_casting_sorter", DhConvention::Standard, std::move(joints), std::move(rows));
  r.bodies = link_capsules(r, {0.040, 0.030, 0.030, 0.025, 0.020, 0.020, 0.015});
  const auto inertials = paper_link_inertials(r);
  constexpr double torque[6] = {12, 12, 6, 2, 2, 1};  // assumed motor limits [N·m]
  for (int i = 0; i < 6; ++i) {
    r.joints[i].inertial = inertials[i];
    r.joints[i].max_torque = torque[i];
  }
  return r;
}

std::vector<Inertial> paper_link_inertials(const Robot& robot) {
  constexpr double mass[6] = {1.2, 1.0, 0.6, 0.5, 0.3, 0.1};                // assumed [kg]
  constexpr double radius[6] = {0.030, 0.030, 0.025, 0.020, 0.020, 0.015};  // the link capsules' [m]
  std::vector<Inertial> out;
  for (std::size_t i = 0; i < robot.dof() && i < 6; ++i) {
    const Eigen::Vector3d p =
        i + 1 < robot.dof() ? robot.joints[i + 1].placement.translation() : robot.tool.translation();
    const double l = std::max(p.norm(), 2 * radius[i]);
    const Eigen::Vector3d u = p.norm() > 1e-9 ? Eigen::Vector3d(p.normalized()) : Eigen::Vector3d::UnitZ();
    out.push_back({mass[i], 0.5 * p, cylinder_inertia(mass[i], radius[i], l, u)});
  }
  return out;
}

}  // namespace armtraj::robot
