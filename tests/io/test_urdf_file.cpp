// URDF import: the example arms against an independent Orocos KDL chain built in this test from urdfdom's data (no
// armtraj kinematics involved), units, joint types, and one test per kind of bad URDF.
#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/tree.hpp>

#include "apps/cli_runner.hpp"
#include "armtraj/error.hpp"
#include "armtraj/io/robot_file.hpp"
#include "armtraj/io/task_file.hpp"
#include "armtraj/io/urdf_file.hpp"
#include "armtraj/plan/task.hpp"
#include "armtraj/robot/kinematics.hpp"
#include "armtraj/util/names.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace armtraj;

namespace {
fs::path example(const std::string& name) {
  return fs::path(ARMTRAJ_SOURCE_DIR) / "examples/robots" / (name + ".urdf");
}

KDL::Frame kdl_frame(const urdf::Pose& p) {
  return KDL::Frame(KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
                    KDL::Vector(p.position.x, p.position.y, p.position.z));
}

/// A URDF joint as kdl_parser builds it: at its origin F in the parent link's frame, its axis rotated into that frame.
KDL::Joint kdl_joint(const urdf::Joint& u, const KDL::Frame& F) {
  const KDL::Vector axis = F.M * KDL::Vector(u.axis.x, u.axis.y, u.axis.z);
  if (u.type == urdf::Joint::REVOLUTE || u.type == urdf::Joint::CONTINUOUS)
    return KDL::Joint(u.name, F.p, axis, KDL::Joint::RotAxis);
  if (u.type == urdf::Joint::PRISMATIC) return KDL::Joint(u.name, F.p, axis, KDL::Joint::TransAxis);
  return KDL::Joint(u.name, KDL::Joint::None);
}

/// Largest difference between our FK and KDL's at q: {position [m], rotation matrix entry}.
std::array<double, 2> fk_gap(const robot::Kinematics& kin, KDL::ChainFkSolverPos_recursive& fk,
                             const robot::JointVector& q) {
  KDL::JntArray jq(kin.dof());
  for (std::size_t i = 0; i < kin.dof(); ++i) jq(i) = q[static_cast<Eigen::Index>(i)];
  KDL::Frame K;
  if (fk.JntToCart(jq, K) < 0) throw std::runtime_error("KDL forward kinematics failed");
  const auto T = kin.forward(q);
  std::array<double, 2> gap{0, 0};
  for (int r = 0; r < 3; ++r) {
    gap[0] = std::max(gap[0], std::abs(T.translation()[r] - K.p[r]));
    for (int c = 0; c < 3; ++c) gap[1] = std::max(gap[1], std::abs(T.linear()(r, c) - K.M(r, c)));
  }
  return gap;
}

/// The chain root → single leaf as KDL segments, the way kdl_parser builds them: each joint at its origin in the
/// parent link's frame, its axis rotated into that frame (metres).
KDL::Chain kdl_chain(const std::string& file) {
  const auto model = urdf::parseURDFFile(file);
  if (!model) throw std::runtime_error("urdfdom could not read " + file);
  auto link = model->getRoot();
  while (!link->child_links.empty()) link = link->child_links.front();
  std::vector<urdf::JointConstSharedPtr> joints;
  for (auto l = link; l->parent_joint; l = l->getParent()) joints.push_back(l->parent_joint);
  KDL::Chain c;
  for (auto it = joints.rbegin(); it != joints.rend(); ++it) {
    const auto& u = **it;
    const KDL::Frame F = kdl_frame(u.parent_to_joint_origin_transform);
    c.addSegment(KDL::Segment(u.child_link_name, kdl_joint(u, F), F));
  }
  return c;
}

/// The whole file as a KDL tree, built from urdfdom's data the way kdl_parser does (metres); KDL's own
/// Tree::getChain then joins any two links, up and down the tree.
KDL::Tree kdl_tree(const std::string& file) {
  const auto model = urdf::parseURDFFile(file);
  if (!model) throw std::runtime_error("urdfdom could not read " + file);
  KDL::Tree tree(model->getRoot()->name);
  std::vector<urdf::LinkConstSharedPtr> todo{model->getRoot()};
  while (!todo.empty()) {
    const auto link = todo.back();
    todo.pop_back();
    for (const auto& child : link->child_links) {
      const auto& u = *child->parent_joint;
      const KDL::Frame F = kdl_frame(u.parent_to_joint_origin_transform);
      if (!tree.addSegment(KDL::Segment(child->name, kdl_joint(u, F), F), link->name))
        throw std::runtime_error("KDL tree");
      todo.push_back(child);
    }
  }
  return tree;
}

robot::JointVector random_q(const robot::Robot& r, std::mt19937_64& g) {
  robot::JointVector q(static_cast<Eigen::Index>(r.dof()));
  for (std::size_t i = 0; i < r.dof(); ++i) {
    const auto [lo, hi] = r.joints[i].sampling_range();
    q[static_cast<Eigen::Index>(i)] = std::uniform_real_distribution<double>(lo, hi)(g);
  }
  return q;
}

/// The InputError message of loading `xml` as a URDF file named bad.urdf ("" when it loads).
std::string urdf_error(const std::string& xml, const io::ChainEnds& ends = {}) {
  try {
    (void)io::load_urdf_text(xml, "bad.urdf", ends);
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent, const std::string& child,
                  const std::string& extra = "") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/><origin xyz=\"0.1 0 0.2\" rpy=\"0 0.3 0\"/><axis xyz=\"0 1 0\"/>" + extra + "</joint>\n";
}
const std::string kLimit = "<limit lower=\"-1\" upper=\"1\" velocity=\"2\" effort=\"1\"/>";
std::string links(std::initializer_list<const char*> names) {
  std::string s;
  for (const char* n : names) s += std::string("<link name=\"") + n + "\"/>\n";
  return s;
}
}  // namespace

class ExampleUrdf : public ::testing::TestWithParam<const char*> {};

TEST_P(ExampleUrdf, ForwardKinematicsAndJacobianMatchAnIndependentKdlChain) {
  const auto file = example(GetParam()).string();
  const robot::Kinematics kin(io::load_robot(file));
  ASSERT_EQ(kin.robot().source, "urdf");
  const KDL::Chain chain = kdl_chain(file);
  ASSERT_EQ(chain.getNrOfJoints(), kin.dof());
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jac(chain);
  std::mt19937_64 g(2024);
  double worst_m = 0, worst_rot = 0, worst_jac = 0;
  for (int n = 0; n < test::cases(10000); ++n) {
    const auto q = random_q(kin.robot(), g);
    const auto [dp, dr] = fk_gap(kin, fk, q);
    worst_m = std::max(worst_m, dp);
    worst_rot = std::max(worst_rot, dr);
    if (n % 10 == 0) {
      KDL::JntArray jq(kin.dof());
      for (std::size_t i = 0; i < kin.dof(); ++i) jq(i) = q[static_cast<Eigen::Index>(i)];
      KDL::Jacobian KJ(kin.dof());
      ASSERT_GE(jac.JntToJac(jq, KJ), 0);
      const auto J = kin.jacobian(q);
      for (int r = 0; r < 6; ++r)
        for (unsigned c = 0; c < kin.dof(); ++c) worst_jac = std::max(worst_jac, std::abs(J(r, c) - KJ(r, c)));
    }
  }
  EXPECT_LT(worst_m, 1e-12) << "position [m]";
  EXPECT_LT(worst_rot, 1e-12);
  EXPECT_LT(worst_jac, 1e-12) << "[m/s, rad/s per joint rate]";
}

TEST_P(ExampleUrdf, JacobianMatchesCentralDifferences) {
  const robot::Kinematics kin(io::load_robot(example(GetParam()).string()));
  std::mt19937_64 g(5);
  for (int n = 0; n < test::cases(200); ++n) {
    const auto q = random_q(kin.robot(), g);
    const auto J = kin.jacobian(q);
    for (Eigen::Index c = 0; c < J.cols(); ++c) {
      auto qp = q, qm = q;
      qp[c] += 1e-6;
      qm[c] -= 1e-6;
      const auto Tp = kin.forward(qp), Tm = kin.forward(qm);
      const Eigen::Vector3d dp = (Tp.translation() - Tm.translation()) / 2e-6;
      const Eigen::AngleAxisd aa(Tp.linear() * Tm.linear().transpose());
      const Eigen::Vector3d dw = aa.axis() * aa.angle() / 2e-6;
      for (int r = 0; r < 3; ++r) {
        ASSERT_NEAR(J(r, c), dp[r], 1e-5 * (1 + std::abs(dp[r])));
        ASSERT_NEAR(J(r + 3, c), dw[r], 1e-6);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Arms, ExampleUrdf, ::testing::Values("ur5e", "irb120", "paper_arm"));

TEST(Urdf, PaperArmUrdfHasTheForwardKinematicsOfItsDhTable) {
  const robot::Kinematics urdf(io::load_robot(example("paper_arm").string())), dh(robot::paper_robot());
  ASSERT_EQ(urdf.dof(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(urdf.robot().joints[i].lower, dh.robot().joints[i].lower);
    EXPECT_EQ(urdf.robot().joints[i].upper, dh.robot().joints[i].upper);
    EXPECT_EQ(urdf.robot().joints[i].max_velocity, dh.robot().joints[i].max_velocity);
    EXPECT_FALSE(urdf.robot().joints[i].max_acceleration.has_value());  // URDF has no acceleration limits
  }
  std::mt19937_64 g(3);
  double worst = 0;
  for (int n = 0; n < test::cases(10000); ++n) {
    const auto q = random_q(dh.robot(), g);
    const auto a = urdf.forward(q), b = dh.forward(q);
    worst = std::max(worst, (a.translation() - b.translation()).norm());
    ASSERT_LT((a.linear() - b.linear()).norm(), 1e-12);
  }
  EXPECT_LT(worst, 1e-12) << "[m]";
}

TEST(Urdf, SiUnitsStayAndJointTypesMap) {
  const std::string xml =
      "<robot name=\"t\">" + links({"a", "b", "c", "d", "e"}) +
      joint("slide", "prismatic", "a", "b", "<limit lower=\"-0.1\" upper=\"0.25\" velocity=\"0.5\" effort=\"1\"/>") +
      joint("fix", "fixed", "b", "c") + joint("spin", "continuous", "c", "d", "<limit velocity=\"3\" effort=\"1\"/>") +
      joint("tool", "fixed", "d", "e") + "</robot>";
  const auto r = io::load_urdf_text(xml, "t.urdf");
  ASSERT_EQ(r.dof(), 2u);
  EXPECT_EQ(r.joints[0].type, robot::JointType::Prismatic);
  EXPECT_EQ(r.joints[0].lower, -0.1) << "prismatic range in metres, as the file gives it";
  EXPECT_EQ(r.joints[0].upper, 0.25);
  EXPECT_EQ(r.joints[0].max_velocity, 0.5) << "[m/s]";
  EXPECT_EQ(r.base_frame, "a") << "the chain's base link names the frame";
  EXPECT_EQ(r.joints[1].type, robot::JointType::Continuous);
  EXPECT_EQ(r.joints[1].lower, -INFINITY);
  EXPECT_EQ(r.joints[1].upper, INFINITY);
  EXPECT_DOUBLE_EQ(r.joints[1].max_velocity, 3);
  EXPECT_TRUE(r.joints[1].axis.isApprox(Eigen::Vector3d::UnitY()));
  // the fixed joints are folded into the next placement and the tool: four origins in all
  const robot::Kinematics kin(r);
  const auto T = kin.forward(robot::JointVector::Zero(2));
  const Eigen::Isometry3d step = Eigen::Translation3d(0.1, 0, 0.2) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY());
  EXPECT_TRUE(T.isApprox(step * step * step * step, 1e-12)) << T.matrix();
  // a prismatic move of 0.01 m along the first joint's y axis
  robot::JointVector q(2);
  q << 0.01, 0;
  EXPECT_NEAR((kin.forward(q).translation() - T.translation() - step.linear() * Eigen::Vector3d(0, 0.01, 0)).norm(), 0,
              1e-15);
}

TEST(Urdf, ChainEndsChooseTheBranch) {
  const std::string xml = "<robot name=\"y\">" + links({"root", "m", "left", "right"}) +
                          joint("j0", "revolute", "root", "m", kLimit) + joint("jl", "revolute", "m", "left", kLimit) +
                          joint("jr", "revolute", "m", "right", kLimit) + "</robot>";
  const auto e = urdf_error(xml);
  EXPECT_NE(e.find("bad.urdf: 2 leaf links below 'root', expected one"), std::string::npos) << e;
  EXPECT_NE(e.find("'left' or 'right'"), std::string::npos) << e;
  const auto r = io::load_urdf_text(xml, "y.urdf", {"", "right"});
  ASSERT_EQ(r.dof(), 2u);
  EXPECT_EQ(r.joints[1].name, "jr");
  EXPECT_EQ(io::load_urdf_text(xml, "y.urdf", {"m", "left"}).dof(), 1u);
  const auto across = io::load_urdf_text(xml, "y.urdf", {"left", "right"});  // up from left to m, down to right
  ASSERT_EQ(across.dof(), 2u);
  EXPECT_EQ(across.joints[0].name, "jl");
  EXPECT_EQ(across.joints[1].name, "jr");
  EXPECT_EQ(across.base_frame, "left");
  EXPECT_NE(urdf_error(xml, {"", "nope"}).find("tip link 'nope' is not in the file"), std::string::npos);
  EXPECT_NE(urdf_error(xml, {"nope", ""}).find("base link 'nope' is not in the file"), std::string::npos);
}

// Chains between any two links (up to the common ancestor, then down), against KDL's Tree::getChain.
TEST(Urdf, ChainsUpAndDownTheTreeMatchKdlTreeGetChain) {
  const std::string file = example("ur5e_on_rail").string();
  const KDL::Tree tree = kdl_tree(file);
  std::mt19937_64 g(77);
  const std::vector<std::pair<std::string, std::string>> ends = {
      {"world", "tool0"}, {"base", "tool0"}, {"tool0", "world"}, {"link3", "base"}, {"base", "world"}};
  for (const auto& [base, tip] : ends) {
    const robot::Kinematics kin(io::load_urdf(file, {base, tip}));
    EXPECT_EQ(kin.robot().base_frame, base);
    KDL::Chain chain;
    ASSERT_TRUE(tree.getChain(base, tip, chain)) << base << " → " << tip;
    ASSERT_EQ(chain.getNrOfJoints(), kin.dof()) << base << " → " << tip;
    KDL::ChainFkSolverPos_recursive fk(chain);
    double worst = 0;
    for (int n = 0; n < test::cases(2000); ++n) {
      const auto gap = fk_gap(kin, fk, random_q(kin.robot(), g));
      worst = std::max({worst, gap[0], gap[1]});
    }
    EXPECT_LT(worst, 1e-12) << base << " → " << tip << " [m and rotation entries]";
  }
}

// Every example task, in metres: its waypoints' FK against a KDL chain read by urdfdom from the URDF the task names
// (the DH-table tasks against paper_arm.urdf, the same arm), 1e-12 m; the Cartesian targets reached to 1e-9 m.
TEST(Urdf, EveryExampleTaskMatchesItsUrdfOracleInMetres) {
  const fs::path dir = fs::path(ARMTRAJ_SOURCE_DIR) / "examples";
  const std::map<std::string, std::string> oracle = {
      {"paper_task.yaml", "paper_arm"}, {"cartesian_task.yaml", "paper_arm"},  {"paper_arm_task.yaml", "paper_arm"},
      {"ur5e_task.yaml", "ur5e"},       {"ur5e_cell_task.yaml", "ur5e"},       {"irb120_task.yaml", "irb120"},
      {"ur5e_pick_place.yaml", "ur5e"}, {"paper_task_zones.yaml", "paper_arm"}};
  std::size_t tasks = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".yaml" || e.path().filename() == "paper_robot.yaml") continue;
    const std::string name = e.path().filename().string();
    ASSERT_TRUE(oracle.count(name)) << name << ": a new example task needs its oracle here";
    auto task = io::load_task(e.path().string());
    (void)plan::solve_waypoints(task);
    const robot::Kinematics kin(task.robot);
    const KDL::Chain chain = kdl_chain(example(oracle.at(name)).string());
    KDL::ChainFkSolverPos_recursive fk(chain);
    ASSERT_EQ(chain.getNrOfJoints(), kin.dof()) << name;
    for (std::size_t k = 0; k < task.waypoints.size(); ++k) {
      KDL::JntArray q(kin.dof());
      for (std::size_t j = 0; j < kin.dof(); ++j) q(j) = task.waypoints[k][j];
      KDL::Frame K;
      ASSERT_GE(fk.JntToCart(q, K), 0);
      const auto T = kin.forward(Eigen::Map<const Eigen::VectorXd>(task.waypoints[k].data(), kin.dof()));
      for (int r = 0; r < 3; ++r) EXPECT_NEAR(T.translation()[r], K.p[r], 1e-12) << name << " waypoint " << k << " [m]";
      if (!task.cartesian.empty()) {
        EXPECT_LT((T.translation() - task.cartesian[k].xyz).norm(), 1e-9) << name << " waypoint " << k << " [m]";
      }
    }
    ++tasks;
  }
  EXPECT_EQ(tasks, oracle.size());
}

TEST(Urdf, BadFilesNameTheFileAndTheElement) {
  const std::string two = links({"a", "b"}), three = links({"a", "b", "c"});
  struct Case {
    std::string xml, expect;
  };
  const std::vector<Case> cases = {
      {"<robot name=\"x\"><link name=\"a\"></robot>", "bad.urdf:1: malformed XML"},
      {"", "bad.urdf: malformed XML"},
      {"<robot name=\"x\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\"><xacro:macro name=\"m\"/></robot>",
       "a xacro file: expand it first"},
      {"<model name=\"x\"/>", "root element <model>, expected <robot>"},
      {"<robot name=\"x\">" + three + joint("j1", "revolute", "a", "b", kLimit) +
           joint("j2", "revolute", "c", "b", kLimit) + "</robot>",
       "joint 'j2': link 'b' is already the child of joint 'j1': a closed loop"},
      {"<robot name=\"x\">" + two + joint("j1", "revolute", "a", "b", kLimit) +
           joint("j2", "revolute", "b", "b", kLimit) + "</robot>",
       "joint 'j2': link 'b' is already the child of joint 'j1'"},
      {"<robot name=\"x\">" + three + joint("j1", "revolute", "a", "a", kLimit) + "</robot>",
       "joint 'j1': link 'a' is its own ancestor: a closed loop"},
      {"<robot name=\"x\">" + three + joint("j1", "revolute", "b", "c", kLimit) +
           joint("j2", "revolute", "c", "b", kLimit) + "</robot>",
       "is its own ancestor: a closed loop"},
      {"<robot name=\"x\">" + three + joint("j1", "revolute", "a", "b", kLimit) +
           joint("j2", "revolute", "b", "c", kLimit + "<mimic joint=\"j1\"/>") + "</robot>",
       "joint 'j2': a mimic joint"},
      {"<robot name=\"x\">" + two + joint("j1", "revolute", "a", "b") + "</robot>", "j1"},
      {"<robot name=\"x\">" + two + joint("j1", "continuous", "a", "b") + "</robot>", "joint 'j1': no <limit> element"},
      {"<robot name=\"x\">" + two + joint("j1", "floating", "a", "b") + "</robot>", "joint 'j1': type floating"},
      {"<robot name=\"x\">" + two + joint("j1", "fixed", "a", "b") + "</robot>", "no moving joint between base 'a'"},
      {"<robot name=\"x\">" + two + joint("j1", "revolute", "a", "b", kLimit) +
           joint("j2", "revolute", "b", "nowhere", kLimit) + "</robot>",
       "not a valid URDF"},
  };
  for (const auto& c : cases) {
    const auto e = urdf_error(c.xml);
    EXPECT_EQ(e.rfind("bad.urdf", 0), 0u) << e;
    EXPECT_NE(e.find(c.expect), std::string::npos) << "expected '" << c.expect << "' in: " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

TEST(Urdf, RobotFilesAreReadByTheirFormat) {
  const auto dir = fs::temp_directory_path() / ("armtraj_urdf_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string xml =
      "<robot name=\"x\">" + links({"a", "b"}) + joint("j1", "revolute", "a", "b", kLimit) + "</robot>";
  std::ofstream(dir / "arm.xacro") << xml;
  std::ofstream(dir / "arm.xml") << "  \n" << xml;
  std::ofstream(dir / "arm.yaml") << "convention: standard\njoints:\n  - {alpha: 0, a: 1, d: 0, range: [-1, 1], "
                                     "max_velocity: 1}\n";
  try {
    (void)io::load_robot((dir / "arm.xacro").string());
    ADD_FAILURE() << "a .xacro file was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("arm.xacro: a xacro file: expand it first"), std::string::npos) << e.what();
  }
  EXPECT_EQ(io::load_robot((dir / "arm.xml").string()).source, "urdf");  // sniffed: starts with '<'
  EXPECT_EQ(io::load_robot((dir / "arm.yaml").string()).source, "standard");
  try {
    (void)io::load_robot((dir / "arm.yaml").string(), {"a", ""});
    ADD_FAILURE() << "base/tip accepted for a YAML robot";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("apply to URDF files only"), std::string::npos) << e.what();
  }
  EXPECT_GE(io::robot_formats().size(), 3u);
  fs::remove_all(dir);
}

// URDF <collision> against the DH link capsules of the same arm: paper_arm.urdf's spheres sit at the joints and its
// cylinders along the DH offsets, exactly where paper_robot()'s capsules start and are centred, at random
// configurations (two loaders, one geometry).
TEST(UrdfCollision, PaperArmSolidsSitWhereTheDhCapsulesAre) {
  const robot::Robot urdf = io::load_urdf(std::string(ARMTRAJ_SOURCE_DIR) + "/examples/robots/paper_arm.urdf");
  const robot::Robot dh = robot::paper_robot();
  ASSERT_EQ(urdf.bodies.size(), 11u);  // link1..link6: a sphere each, a cylinder where the offset is not zero (not 5)
  const robot::Kinematics ku(urdf), kd(dh);
  std::vector<robot::Frame> fu(8), fd(8);
  std::mt19937_64 g(3);
  for (int n = 0; n < 200; ++n) {
    robot::JointVector q(6);
    for (int j = 0; j < 6; ++j)
      q[j] = std::uniform_real_distribution<double>(dh.joints[j].lower, dh.joints[j].upper)(g);
    ku.body_frames(q, fu);
    kd.body_frames(q, fd);
    for (const auto& b : urdf.bodies) {
      const auto& cap = dh.bodies[b.frame];  // link k's capsule is body k of the DH arm (the base is body 0)
      const Eigen::Vector3d centre = (fu[b.frame] * b.pose).translation();
      if (b.shape.type == geometry::ShapeType::Sphere) {
        const Eigen::Vector3d start = (fd[cap.frame] * cap.pose * Eigen::Vector3d(0, 0, -0.5 * cap.shape.length));
        EXPECT_LT((centre - start).norm(), 1e-12) << b.name;
      } else {
        ASSERT_EQ(b.shape.type, geometry::ShapeType::Cylinder);
        EXPECT_LT((centre - (fd[cap.frame] * cap.pose).translation()).norm(), 1e-12) << b.name;
        EXPECT_NEAR(b.shape.length, cap.shape.length, 1e-12);
        const Eigen::Vector3d au = (fu[b.frame] * b.pose).linear().col(2),
                              ad = (fd[cap.frame] * cap.pose).linear().col(2);
        EXPECT_LT(au.cross(ad).norm(), 1e-12) << b.name << ": the axes are parallel";
      }
    }
  }
}

// Meshes: package:// through a package folder, relative paths, a missing file (the robot still loads; the body
// names the file), and a bad primitive (an input error naming the link).
TEST(UrdfCollision, MeshesResolveAndMissingOnesAreRecorded) {
  test::Sandbox sb;
  fs::create_directories(sb.work() / "pkgs" / "cell_description" / "meshes");
  std::ofstream(sb.work() / "pkgs" / "cell_description" / "meshes" / "link.stl")
      << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0.1 0 0\nvertex 0 0.1 0\nendloop\nendfacet\n"
         "endsolid t\n";
  const auto xml = [](const std::string& mesh) {
    return "<robot name='r'><link name='base'/><link name='arm'><collision><geometry><mesh filename='" + mesh +
           "'/></geometry></collision><collision><geometry><box size='0.1 0.1 0.1'/></geometry></collision></link>"
           "<joint name='j' type='revolute'><parent link='base'/><child link='arm'/><axis xyz='0 0 1'/>"
           "<limit lower='-1' upper='1' velocity='1' effort='1'/></joint></robot>";
  };
  io::ChainEnds ends;
  ends.package_path = {(sb.work() / "pkgs").string()};
  const auto file = sb.write("r.urdf", xml("package://cell_description/meshes/link.stl"));
  const auto r = io::load_urdf(file.string(), ends);
  ASSERT_EQ(r.bodies.size(), 2u);
  EXPECT_EQ(r.bodies[0].shape.type, geometry::ShapeType::Mesh);
  EXPECT_EQ(r.bodies[0].shape.mesh->triangles.size(), 1u);
  EXPECT_EQ(r.bodies[0].frame, 1u);
  EXPECT_EQ(r.bodies[1].shape.type, geometry::ShapeType::Box);
  // Without the package folder the mesh is missing: kinematics load, the body names what it needs.
  const auto missing = io::load_urdf(file.string());
  EXPECT_EQ(missing.bodies[0].missing, "package://cell_description/meshes/link.stl");
  EXPECT_NO_THROW(robot::Kinematics{missing});
  // Relative to the URDF's folder.
  const auto rel = sb.write("rel.urdf", xml("pkgs/cell_description/meshes/link.stl"));
  EXPECT_TRUE(io::load_urdf(rel.string()).bodies[0].missing.empty());
  // A box of zero size: an input error naming the link.
  std::string bad = xml("x.stl");
  bad.replace(bad.find("0.1 0.1 0.1"), 11, "0.1 0 0.1");
  try {
    (void)io::load_urdf_text(bad, "bad.urdf");
    FAIL() << "a zero box was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("link 'arm' <collision>: size[1] is 0"), std::string::npos) << e.what();
  }
}

namespace armtraj {
namespace {
// Text that is not UTF-8 (here a lead byte cut off at the end, which TinyXML's scanner would step past) is an input
// error naming the file, line and byte before any XML parser sees it.
TEST(Urdf, TextThatIsNotUtf8IsAnInputError) {
  const std::string xml = "<robot name=\"r\">\n  <link name=\"a\"/>\n</robot>\n  \xc4";
  try {
    (void)io::load_urdf_text(xml, "cut.urdf");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.urdf:4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not valid UTF-8 text (byte 0xc4"), std::string::npos) << e.what();
  }
  EXPECT_EQ(util::invalid_utf8("caf\xc3\xa9"), std::string::npos);
  EXPECT_EQ(util::invalid_utf8("caf\xc3"), 3u);
  EXPECT_EQ(util::invalid_utf8("\xe0\x80\x80"), 0u);  // overlong
}
}  // namespace
}  // namespace armtraj
