#pragma once
/// @file robot.hpp
/// The robot model: a serial chain of joints, each a fixed placement followed by a motion about or along a unit
/// axis (as in Pinocchio or KDL), then a fixed tool frame. Denavit–Hartenberg tables (robot/dh.hpp) and URDF files
/// (io/urdf_file.hpp) are two descriptions that fill this one model. SI units (REP 103): lengths in metres,
/// angles in radians, time in seconds.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "armtraj/geometry/shape.hpp"
#include "armtraj/util/names.hpp"

namespace armtraj::robot {

using Frame = Eigen::Isometry3d;

enum class JointType {
  Revolute,    ///< rotation about the axis, finite range [rad]
  Continuous,  ///< rotation about the axis, no range (lower = −∞, upper = +∞)
  Prismatic,   ///< translation along the axis [m]
};

/// Which DH convention a parameter table uses (robot/dh.hpp).
enum class DhConvention {
  Standard,  ///< frame i = Rz(θ_i)·Tz(d_i)·Tx(a_i)·Rx(α_i); row i holds α_i, a_i, d_i.
  Modified,  ///< Craig's: frame i = Rx(α_{i−1})·Tx(a_{i−1})·Rz(θ_i)·Tz(d_i) (paper eq. 1).
};

/// One DH row. For prismatic joints `offset` is added to d, for revolute ones to θ.
struct DhParameters {
  double alpha = 0.0;   ///< link twist [rad] (α_i standard, α_{i−1} modified)
  double a = 0.0;       ///< link length [m] (a_i standard, a_{i−1} modified)
  double d = 0.0;       ///< joint distance [m] (variable for prismatic joints)
  double offset = 0.0;  ///< θ (revolute, [rad]) or d (prismatic, [m]) at q = 0
};

/// The DH table a robot was built from (kept so that robot files round-trip).
struct DhTable {
  DhConvention convention = DhConvention::Standard;
  std::vector<DhParameters> rows;
};

/// The mass properties of one rigid body (URDF <inertial>), in the frame it is fixed to. SI units.
struct Inertial {
  double mass = 0.0;                                  ///< [kg], ≥ 0
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< centre of mass in the frame [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the centre of mass, frame axes [kg·m²]

  /// Throws std::invalid_argument naming `what` and the field: a mass that is negative or not finite, a centre of
  /// mass that is not finite, an inertia that is not finite, not symmetric, not positive semi-definite, or whose
  /// principal moments break the triangle inequality (I₁ + I₂ ≥ I₃: no physical body has them).
  void validate(const std::string& what) const;
  /// This body and `other` (given in the same frame) as one body.
  [[nodiscard]] Inertial combined(const Inertial& other) const;
  /// The same body described in the frame `f` is given in: f maps this body's frame into that frame.
  [[nodiscard]] Inertial moved(const Eigen::Isometry3d& f) const;
};

/// One joint of a serial arm: where it sits on its parent, how it moves, its range and limits.
struct Joint {
  std::string name;  ///< e.g. "joint1"
  JointType type = JointType::Revolute;
  /// Parent joint's frame (after the parent's motion; the base for the first joint) → this joint's frame [m].
  Frame placement = Frame::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit motion axis in this joint's frame
  double lower = -3.141592653589793;                ///< position range lower end [rad] or [m]
  double upper = 3.141592653589793;                 ///< position range upper end [rad] or [m]
  double max_velocity = 1.0;                        ///< [rad/s] or [m/s], > 0
  std::optional<double> max_acceleration;           ///< [rad/s²] or [m/s²], > 0 when given
  std::optional<double> max_jerk;                   ///< [rad/s³] or [m/s³], > 0 when given
  /// The link this joint moves, in this joint's frame after its motion (Body::frame numbering): links fixed to it
  /// by fixed joints are merged in. Zero mass when the description gives none.
  Inertial inertial;
  std::optional<double> max_torque;  ///< [N·m] or [N], > 0 when given (URDF <limit effort>, 0 there = none)
  double armature = 0.0;             ///< rotor inertia × gear ratio² reflected to the joint [kg·m²] or [kg], ≥ 0
  double viscous = 0.0;              ///< viscous friction [N·m·s/rad] or [N·s/m], ≥ 0 (URDF <dynamics damping>)
  double coulomb = 0.0;              ///< Coulomb friction [N·m] or [N], ≥ 0 (URDF <dynamics friction>)

  [[nodiscard]] bool rotates() const { return type != JointType::Prismatic; }
  /// The SI unit of the joint's `order`-th derivative (0 position … 3 jerk): rad, rad/s, rad/s^2, rad/s^3 for a joint
  /// that rotates, m, m/s, m/s^2, m/s^3 for a prismatic one.
  [[nodiscard]] const char* unit(int order = 0) const {
    static constexpr const char* rad[] = {"rad", "rad/s", "rad/s^2", "rad/s^3"};
    static constexpr const char* m[] = {"m", "m/s", "m/s^2", "m/s^3"};
    const int k = order < 0 ? 0 : order > 3 ? 3 : order;
    return rotates() ? rad[k] : m[k];
  }
  /// The interval random configurations are drawn from: the range, or [−π, π] for a continuous joint.
  [[nodiscard]] std::pair<double, double> sampling_range() const {
    return type == JointType::Continuous ? std::pair{-3.141592653589793, 3.141592653589793} : std::pair{lower, upper};
  }
};

/// Collision geometry fixed to one frame of the chain (URDF <collision>, a DH link's capsule, the tool).
struct Body {
  std::string name;       ///< the link's name (URDF), "link<i>" (DH capsules), or the tool part's name
  std::size_t frame = 0;  ///< 0 the base, i ≥ 1 joint i's frame after its motion, dof()+1 the end-effector frame
  Frame pose = Frame::Identity();  ///< frame → shape [m]
  geometry::Shape shape;           ///< not a half-space
  /// The mesh file that could not be read ("" = the geometry is present): such a body keeps kinematics working and
  /// makes only a clearance check refuse, naming the body and the file.
  std::string missing;
};

/// Longest chain validate() accepts [m]: an arm longer than 10 km is a length in the wrong unit, and with it the
/// positions written stay far from overflow.
inline constexpr double kMaxReach = 1e4;

/// A serial arm. Plain data; call validate() before use.
struct Robot {
  std::string name = "robot";
  std::vector<Joint> joints;
  Frame tool = Frame::Identity();        ///< last joint's frame (after its motion) → end-effector frame [m]
  std::string base_frame = "base_link";  ///< the frame positions are given in (URDF: the chain's base link)
  std::optional<DhTable> dh;             ///< the DH table the chain was built from, if any
  std::string source = "chain";          ///< how the kinematics were given: "standard"/"modified" (DH), "urdf", "chain"
  /// Collision geometry (URDF <collision> elements, DH link capsules); empty = none given.
  std::vector<Body> bodies;
  /// What the robot looks like (URDF <visual> elements; the viewer draws these, else `bodies`); never checked for
  /// clearance. A visual mesh that could not be read keeps its file name in Body::missing and is not drawn.
  std::vector<Body> visuals;

  [[nodiscard]] std::size_t dof() const { return joints.size(); }
  /// True when some link has mass: the dynamics (robot/dynamics.hpp) can be computed.
  [[nodiscard]] bool has_dynamics() const;
  /// An upper bound of the distance from the base to the end-effector [m]: the lengths of every offset and of
  /// each prismatic joint's travel, added.
  [[nodiscard]] double reach_bound() const;
  /// Throws std::invalid_argument naming the joint, the field, the value and what is expected.
  void validate() const;
};

/// Builds the chain of a DH table: link i = Pre_i · motion(q_i) · Post_i, placement_i = Post_{i−1}·Pre_i, tool =
/// Post_n (docs/method.md §1). `joints` supply names, types, ranges and limits; their placement and axis are set.
Robot make_dh_robot(std::string name, DhConvention convention, std::vector<Joint> joints,
                    std::vector<DhParameters> rows);

/// The frame DH link i (0-based) is described in — the standard convention's frame i at the far end of the link,
/// the modified convention's frame i at joint i — relative to joint i's frame after its motion (its Body::frame).
/// Mass properties in DH robot files are given in that frame. Throws std::invalid_argument without a DH table.
Frame dh_link_frame(const Robot& robot, std::size_t i);

/// One capsule per link along the chain's fixed offsets (docs/method.md §14): link i (frame i, 0 the base) from its
/// frame's origin to the next joint's origin (the tool's for the last), radius radii[i]; radii has dof()+1 entries
/// (the base first). Offsets shorter than 1 µm give a sphere. Throws std::invalid_argument for a wrong count or a
/// radius that is not finite and > 0.
std::vector<Body> link_capsules(const Robot& robot, const std::vector<double>& radii);

/// The paper's 6-axis casting-sorting arm: Table 1 read as standard DH (see docs/decisions.md,
/// errata item 5), Table 2 ranges, velocity and acceleration limits. Its mass properties and torque limits are
/// assumed (the paper gives none; docs/method.md §16, paper_link_inertials). Its links are capsules of assumed radii
/// (the paper gives no geometry; link_capsules): 40 mm base, 30 mm shoulder and upper arm, 25 mm forearm, 20 mm wrist,
/// 15 mm flange.
Robot paper_robot();

/// The assumed mass properties of the paper arm's links, in each joint's frame (Joint::inertial): masses 1.2, 1.0, 0.6,
/// 0.5, 0.3, 0.1 kg, each a solid cylinder along its DH offset (radius the link capsule's), centred halfway along it.
std::vector<Inertial> paper_link_inertials(const Robot& robot);
/// The inertia of a solid cylinder of mass m [kg], radius r and length l [m], axis along the unit vector u, about its
/// centre [kg·m²].
Eigen::Matrix3d cylinder_inertia(double m, double r, double l, const Eigen::Vector3d& u);

const char* to_string(DhConvention c);

}  // namespace armtraj::robot

template <>
struct armtraj::util::EnumNames<armtraj::robot::JointType> {
  static constexpr std::string_view what = "a joint type";
  static constexpr std::array<std::pair<robot::JointType, std::string_view>, 3> table{
      {{robot::JointType::Revolute, "revolute"},
       {robot::JointType::Continuous, "continuous"},
       {robot::JointType::Prismatic, "prismatic"}}};
};

template <>
struct armtraj::util::EnumNames<armtraj::robot::DhConvention> {
  static constexpr std::string_view what = "a DH convention";
  static constexpr std::array<std::pair<robot::DhConvention, std::string_view>, 2> table{
      {{robot::DhConvention::Standard, "standard"}, {robot::DhConvention::Modified, "modified"}}};
};
