// Rigid-body dynamics against Orocos KDL (ChainIdSolver_RNE, ChainDynParam) on chains built in this test — from the
// example URDFs through urdfdom, the way kdl_parser builds them, and from random chains with general axes and
// prismatic joints — plus an energy balance along a simulated motion and the interval enclosure against samples.
#include <gtest/gtest.h>

#include <urdf_parser/urdf_parser.h>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/frames.hpp>

#include <fmt/format.h>
#include <Eigen/Cholesky>
#include <random>

#include "armtraj/io/urdf_file.hpp"
#include "armtraj/robot/dynamics.hpp"

using namespace armtraj;

namespace {

KDL::Frame kdl_frame(const robot::Frame& f) {
  const Eigen::Matrix3d& R = f.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                    KDL::Vector(f.translation().x(), f.translation().y(), f.translation().z()));
}

KDL::Frame kdl_frame(const urdf::Pose& p) {
  return KDL::Frame(KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
                    KDL::Vector(p.position.x, p.position.y, p.position.z));
}

/// kdl_parser's conversion: URDF gives the inertia about the centre of mass in the <inertial> origin's axes; KDL wants
/// it about the centre of mass in the link's axes.
KDL::RigidBodyInertia kdl_inertia(const urdf::LinkConstSharedPtr& link) {
  if (!link->inertial) return KDL::RigidBodyInertia::Zero();
  const auto& u = *link->inertial;
  const KDL::Frame origin = kdl_frame(u.origin);
  const KDL::RotationalInertia I(u.ixx, u.iyy, u.izz, u.ixy, u.ixz, u.iyz);
  const KDL::RigidBodyInertia rotated = origin.M * KDL::RigidBodyInertia(0, KDL::Vector::Zero(), I);
  return KDL::RigidBodyInertia(u.mass, origin.p, rotated.getRotationalInertia());
}

/// The URDF's root → single leaf as KDL segments with their inertias.
KDL::Chain kdl_chain(const std::string& file) {
  const auto model = urdf::parseURDFFile(file);
  if (!model) throw std::runtime_error("urdfdom could not read " + file);
  auto link = model->getRoot();
  while (!link->child_links.empty()) link = link->child_links.front();
  std::vector<urdf::LinkConstSharedPtr> links;
  for (auto l = link; l->parent_joint; l = l->getParent()) links.push_back(l);
  KDL::Chain c;
  for (auto it = links.rbegin(); it != links.rend(); ++it) {
    const auto& u = *(*it)->parent_joint;
    const KDL::Frame F = kdl_frame(u.parent_to_joint_origin_transform);
    const KDL::Vector axis = F.M * KDL::Vector(u.axis.x, u.axis.y, u.axis.z);
    const KDL::Joint j = u.type == urdf::Joint::FIXED       ? KDL::Joint(u.name, KDL::Joint::None)
                         : u.type == urdf::Joint::PRISMATIC ? KDL::Joint(u.name, F.p, axis, KDL::Joint::TransAxis)
                                                            : KDL::Joint(u.name, F.p, axis, KDL::Joint::RotAxis);
    c.addSegment(KDL::Segment((*it)->name, j, F, kdl_inertia(*it)));
  }
  return c;
}

KDL::RigidBodyInertia kdl_inertia(const robot::Inertial& in) {
  const auto& I = in.inertia;
  return KDL::RigidBodyInertia(in.mass, KDL::Vector(in.com.x(), in.com.y(), in.com.z()),
                               KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
}

/// Our robot's data as a KDL chain (each joint at its placement, its axis turned into the parent frame), the tool
/// with the payload as a last fixed segment.
KDL::Chain kdl_chain(const robot::Robot& r, const robot::Inertial& payload) {
  KDL::Chain c;
  for (const auto& j : r.joints) {
    const KDL::Frame F = kdl_frame(j.placement);
    const Eigen::Vector3d a = j.placement.linear() * j.axis;
    const KDL::Vector axis(a.x(), a.y(), a.z());
    const auto type = j.type == robot::JointType::Prismatic ? KDL::Joint::TransAxis : KDL::Joint::RotAxis;
    c.addSegment(KDL::Segment(j.name, KDL::Joint(j.name, F.p, axis, type), F, kdl_inertia(j.inertial)));
  }
  c.addSegment(KDL::Segment("tool", KDL::Joint(KDL::Joint::None), kdl_frame(r.tool), kdl_inertia(payload)));
  return c;
}

/// A physical rigid body: a few random point masses (always positive semi-definite and triangle-valid).
robot::Inertial random_body(std::mt19937& rng, double mass) {
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  robot::Inertial in;
  for (int k = 0; k < 4; ++k) {
    robot::Inertial point;
    point.mass = mass / 4;
    point.com = Eigen::Vector3d(u(rng), u(rng), u(rng));
    in = in.combined(point);
  }
  in.com += Eigen::Vector3d(u(rng), u(rng), u(rng)) * 2.0;
  return in;
}

robot::Robot random_chain(std::mt19937& rng, std::size_t n) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  robot::Robot r;
  r.name = "random";
  for (std::size_t i = 0; i < n; ++i) {
    robot::Joint j;
    j.name = fmt::format("j{}", i);
    j.type = u(rng) > 0.6 ? robot::JointType::Prismatic : robot::JointType::Revolute;
    j.lower = -2;
    j.upper = 2;
    j.placement = robot::Frame(Eigen::AngleAxisd(3 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()));
    j.placement.translation() = 0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    j.axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    j.inertial = random_body(rng, 0.5 + 3 * (u(rng) + 1));
    r.joints.push_back(j);
  }
  r.tool.translation() = Eigen::Vector3d(0.02, 0.0, 0.1);
  r.tool.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return r;
}

struct Gap {
  double tau = 0, mass = 0, gravity = 0, coriolis = 0;
};

/// Largest relative differences from KDL over `states` random states.
Gap compare_with_kdl(const robot::Robot& r, const KDL::Chain& chain, const robot::Inertial& payload, int states,
                     std::uint32_t seed) {
  const robot::Kinematics kin(r);
  const robot::Dynamics dyn(kin, robot::kStandardGravity, payload);
  const KDL::Vector g(0, 0, -9.80665);
  KDL::ChainIdSolver_RNE rne(chain, g);
  KDL::ChainDynParam param(chain, g);
  const auto n = static_cast<unsigned>(r.dof());
  EXPECT_EQ(chain.getNrOfJoints(), n);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  KDL::JntArray q(n), qd(n), qdd(n), tau(n), kg(n), kc(n);
  KDL::JntSpaceInertiaMatrix H(n);
  KDL::Wrenches none(chain.getNrOfSegments(), KDL::Wrench::Zero());
  Gap gap;
  Eigen::VectorXd eq(n), eqd(n), eqdd(n);
  for (int s = 0; s < states; ++s) {
    for (unsigned i = 0; i < n; ++i) {
      const auto [lo, hi] = r.joints[i].sampling_range();
      eq[i] = q(i) = lo + (hi - lo) * (u(rng) + 1) / 2;
      eqd[i] = qd(i) = 1.5 * r.joints[i].max_velocity * u(rng);
      eqdd[i] = qdd(i) = 5.0 * u(rng);
    }
    if (rne.CartToJnt(q, qd, qdd, none, tau) < 0) throw std::runtime_error("KDL inverse dynamics failed");
    param.JntToMass(q, H);
    param.JntToGravity(q, kg);
    param.JntToCoriolis(q, qd, kc);
    const Eigen::VectorXd ours = dyn.inverse_dynamics(eq, eqd, eqdd);
    const Eigen::MatrixXd M = dyn.mass_matrix(eq);
    const Eigen::VectorXd og = dyn.gravity(eq), oc = dyn.coriolis(eq, eqd);
    const double scale = std::max(1.0, tau.data.cwiseAbs().maxCoeff());
    gap.tau = std::max(gap.tau, (ours - tau.data).cwiseAbs().maxCoeff() / scale);
    gap.mass = std::max(gap.mass, (M - H.data).cwiseAbs().maxCoeff() / std::max(1.0, H.data.cwiseAbs().maxCoeff()));
    gap.gravity =
        std::max(gap.gravity, (og - kg.data).cwiseAbs().maxCoeff() / std::max(1.0, kg.data.cwiseAbs().maxCoeff()));
    gap.coriolis =
        std::max(gap.coriolis, (oc - kc.data).cwiseAbs().maxCoeff() / std::max(1.0, kc.data.cwiseAbs().maxCoeff()));
    // Symmetric positive definite.
    EXPECT_LE((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12 * M.cwiseAbs().maxCoeff());
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(M).info(), Eigen::Success) << "M(q) not positive definite at state " << s;
  }
  return gap;
}

std::string example(const char* name) {
  return std::string(ARMTRAJ_SOURCE_DIR) + "/examples/robots/" + name + ".urdf";
}

constexpr int kStates = ARMTRAJ_SANITIZED ? 500 : 10000;

}  // namespace

TEST(Dynamics, ExampleUrdfsMatchKdlRecursiveNewtonEuler) {
  for (const char* name : {"ur5e", "paper_arm"}) {
    const auto r = io::load_urdf(example(name));
    ASSERT_TRUE(r.has_dynamics()) << name;
    const Gap gap = compare_with_kdl(r, kdl_chain(example(name)), {}, kStates, 7);
    EXPECT_LE(gap.tau, 1e-9) << name;
    EXPECT_LE(gap.mass, 1e-9) << name;
    EXPECT_LE(gap.gravity, 1e-9) << name;
    EXPECT_LE(gap.coriolis, 1e-9) << name;
  }
}

TEST(Dynamics, RandomChainsWithPayloadsMatchKdl) {
  std::mt19937 rng(11);
  for (int c = 0; c < 20; ++c) {
    const auto r = random_chain(rng, 2 + static_cast<std::size_t>(c % 7));
    const robot::Inertial payload = random_body(rng, 2.5);
    const Gap gap = compare_with_kdl(r, kdl_chain(r, payload), payload, kStates / 20, 100 + c);
    EXPECT_LE(gap.tau, 1e-9) << "chain " << c;
    EXPECT_LE(gap.mass, 1e-9) << "chain " << c;
  }
}

TEST(Dynamics, PaperRobotFilesDescribeTheSameMasses) {
  const robot::Kinematics built(robot::paper_robot());
  const robot::Kinematics urdf(io::load_urdf(example("paper_arm")));
  const robot::Dynamics a(built), b(urdf);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int s = 0; s < 200; ++s) {
    Eigen::VectorXd q(6), qd(6), qdd(6);
    for (int i = 0; i < 6; ++i) q[i] = u(rng), qd[i] = u(rng), qdd[i] = u(rng);
    EXPECT_LE((a.inverse_dynamics(q, qd, qdd) - b.inverse_dynamics(q, qd, qdd)).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(Dynamics, InverseDynamicsIsMassMatrixCoriolisGravityAndFriction) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto r = random_chain(rng, 6);
  for (auto& j : r.joints) {
    j.armature = 0.5 * (u(rng) + 1);
    j.viscous = 0.2 * (u(rng) + 1);
    j.coulomb = 0.3 * (u(rng) + 1);
  }
  const robot::Kinematics kin(r);
  const robot::Dynamics dyn(kin, Eigen::Vector3d(1.0, -2.0, -9.0));
  for (int s = 0; s < 500; ++s) {
    Eigen::VectorXd q(6), qd(6), qdd(6);
    for (int i = 0; i < 6; ++i) q[i] = 2 * u(rng), qd[i] = u(rng), qdd[i] = 3 * u(rng);
    const Eigen::VectorXd lhs = dyn.inverse_dynamics(q, qd, qdd);
    const Eigen::VectorXd rhs = dyn.mass_matrix(q) * qdd + dyn.coriolis(q, qd) + dyn.gravity(q) + dyn.friction(qd);
    EXPECT_LE((lhs - rhs).cwiseAbs().maxCoeff(), 1e-10 * std::max(1.0, lhs.cwiseAbs().maxCoeff()));
  }
}

namespace {
/// Kinetic plus potential energy [J]: ½q̇ᵀMq̇ − Σ m_i gᵀ c_i over the links (the payload included) [J].
double energy(const robot::Kinematics& kin, const robot::Dynamics& dyn, const robot::Inertial& payload,
              const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  std::vector<robot::Frame> frames(kin.dof() + 2);
  kin.body_frames(q, frames);
  double v = 0;
  for (std::size_t i = 0; i < kin.dof(); ++i) {
    const auto& in = kin.robot().joints[i].inertial;
    v -= in.mass * dyn.gravity_vector().dot(frames[i + 1] * in.com);
  }
  v -= payload.mass * dyn.gravity_vector().dot(frames.back() * payload.com);
  return 0.5 * qd.dot(dyn.mass_matrix(q) * qd) + v;
}
}  // namespace

TEST(Dynamics, ForwardSimulationConservesEnergyUpToTheAppliedWork) {
  const robot::Kinematics kin(io::load_urdf(example("ur5e")));
  robot::Inertial payload;
  payload.mass = 2.5;
  payload.com = Eigen::Vector3d(0.01, 0.0, 0.05);
  payload.inertia = Eigen::Vector3d(0.004, 0.004, 0.002).asDiagonal();
  const robot::Dynamics dyn(kin, robot::kStandardGravity, payload);
  const int n = 6;
  // State x = (q, q̇, W): q̈ = M⁻¹(τ − Cq̇ − g), Ẇ = q̇ᵀτ with τ(t) = a bounded torque pattern.
  const auto applied = [&](double t) {
    Eigen::VectorXd tau(n);
    for (int i = 0; i < n; ++i) tau[i] = (i < 3 ? 8.0 : 1.0) * std::sin(3.0 * t + i);
    return tau;
  };
  const auto deriv = [&](double t, const Eigen::VectorXd& x) {
    const Eigen::VectorXd q = x.head(n), qd = x.segment(n, n), tau = applied(t);
    Eigen::VectorXd dx(2 * n + 1);
    dx.head(n) = qd;
    dx.segment(n, n) = dyn.mass_matrix(q).ldlt().solve(tau - dyn.coriolis(q, qd) - dyn.gravity(q));
    dx[2 * n] = qd.dot(tau);
    return dx;
  };
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * n + 1);
  x.head(n) << 0.3, -1.2, 1.0, -1.4, -1.57, 0.2;
  const double e0 = energy(kin, dyn, payload, x.head(n), x.segment(n, n));
  const double h = 1e-4;
  double t = 0;
  for (int k = 0; k < 5000; ++k, t += h) {  // 0.5 s of classical Runge–Kutta
    const Eigen::VectorXd k1 = deriv(t, x), k2 = deriv(t + h / 2, x + h / 2 * k1),
                          k3 = deriv(t + h / 2, x + h / 2 * k2), k4 = deriv(t + h, x + h * k3);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  const double e1 = energy(kin, dyn, payload, x.head(n), x.segment(n, n));
  EXPECT_GT(x.segment(n, n).norm(), 0.5) << "the arm should have moved";
  EXPECT_NEAR(e1 - e0, x[2 * n], 1e-6) << "energy change " << e1 - e0 << " J, work " << x[2 * n] << " J";
}

TEST(Dynamics, IntervalBoundsEncloseEverySampledTorque) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int c = 0; c < 40; ++c) {
    auto r = random_chain(rng, 6);
    r.joints[c % 6].coulomb = 0.5;
    const robot::Kinematics kin(r);
    const robot::Dynamics dyn(kin, robot::kStandardGravity, random_body(rng, 1.0));
    const double w = std::pow(10.0, -4 + 3 * (u(rng) + 1) / 2);  // box half-widths 1e-4 … 3e-2
    Eigen::VectorXd c0(6), c1(6), c2(6), lo0(6), hi0(6), lo1(6), hi1(6), lo2(6), hi2(6), tlo(6), thi(6);
    for (int i = 0; i < 6; ++i) {
      c0[i] = 2 * u(rng), c1[i] = c % 3 == 0 ? 0.0 : u(rng), c2[i] = 3 * u(rng);
      lo0[i] = c0[i] - w, hi0[i] = c0[i] + w, lo1[i] = c1[i] - w, hi1[i] = c1[i] + w;
      lo2[i] = c2[i] - w, hi2[i] = c2[i] + w;
    }
    dyn.torque_bounds({lo0.data(), hi0.data()}, {lo1.data(), hi1.data()}, {lo2.data(), hi2.data()}, tlo.data(),
                      thi.data());
    for (int s = 0; s < 300; ++s) {
      Eigen::VectorXd q(6), qd(6), qdd(6);
      for (int i = 0; i < 6; ++i) q[i] = c0[i] + w * u(rng), qd[i] = c1[i] + w * u(rng), qdd[i] = c2[i] + w * u(rng);
      const Eigen::VectorXd tau = dyn.inverse_dynamics(q, qd, qdd);
      for (int i = 0; i < 6; ++i) {
        ASSERT_GE(tau[i], tlo[i]) << "chain " << c << " joint " << i;
        ASSERT_LE(tau[i], thi[i]) << "chain " << c << " joint " << i;
      }
    }
  }
}

TEST(Dynamics, IntervalBoundsShrinkToThePointLinearly) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int c = 0; c < 20; ++c) {
    const robot::Kinematics kin(random_chain(rng, 6));
    const robot::Dynamics dyn(kin);
    Eigen::VectorXd x(18);
    for (int i = 0; i < 18; ++i) x[i] = 2 * u(rng);
    const auto width = [&](double w) {
      Eigen::VectorXd lo = x.array() - w, hi = x.array() + w, tlo(6), thi(6);
      dyn.torque_bounds({lo.data(), hi.data()}, {lo.data() + 6, hi.data() + 6}, {lo.data() + 12, hi.data() + 12},
                        tlo.data(), thi.data());
      const Eigen::VectorXd tau = dyn.inverse_dynamics(x.head(6), x.segment(6, 6), x.tail(6));
      EXPECT_TRUE((tlo.array() <= tau.array()).all() && (tau.array() <= thi.array()).all()) << "chain " << c;
      return (thi - tlo).maxCoeff();
    };
    const double w3 = width(1e-3), w5 = width(1e-5), w9 = width(1e-9);
    EXPECT_LE(w5, 0.02 * w3) << "chain " << c << ": first-order convergence";
    EXPECT_LE(w9, 2e-6 * w3 + 1e-5) << "chain " << c << ": to the point (w3 " << w3 << ")";
  }
}

TEST(Dynamics, BadInertialsAreRejectedNamingTheField) {
  robot::Inertial in;
  in.mass = -1;
  EXPECT_THROW(in.validate("x"), std::invalid_argument);
  in.mass = 1;
  in.inertia = Eigen::Vector3d(1.0, 1.0, 3.0).asDiagonal();  // 1 + 1 < 3
  try {
    in.validate("link 'a' <inertial>");
    ADD_FAILURE() << "triangle inequality not checked";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("triangle"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("link 'a'"), std::string::npos) << e.what();
  }
  in.inertia = Eigen::Vector3d(1.0, -1.0, 1.0).asDiagonal();
  EXPECT_THROW(in.validate("x"), std::invalid_argument);
  in.inertia = Eigen::Matrix3d::Identity();
  in.inertia(0, 1) = 0.5;  // not symmetric
  EXPECT_THROW(in.validate("x"), std::invalid_argument);
  in.inertia = Eigen::Matrix3d::Identity();
  in.com.x() = std::nan("");
  EXPECT_THROW(in.validate("x"), std::invalid_argument);
}
