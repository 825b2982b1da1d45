// FK and Jacobian against Orocos KDL, an independent implementation of both DH conventions.
#include <gtest/gtest.h>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>

#include <Eigen/SVD>

#include "armtraj/robot/kinematics.hpp"
#include "support.hpp"

using namespace armtraj;
using armtraj::test::kPi;

namespace {

KDL::Frame kdl_fk(const robot::Robot& r, const robot::JointVector& q) {
  KDL::Frame T = KDL::Frame::Identity();
  for (std::size_t i = 0; i < r.dof(); ++i) {
    const auto& j = r.dh->rows[i];
    const double th = q[static_cast<Eigen::Index>(i)] + j.offset;
    T = T * (r.dh->convention == robot::DhConvention::Standard ? KDL::Frame::DH(j.a, j.alpha, j.d, th)
                                                               : KDL::Frame::DH_Craig1989(j.a, j.alpha, j.d, th));
  }
  return T;
}

/// A KDL chain for standard DH: each segment rotates about its z then applies DH(a, α, d, offset).
KDL::Chain kdl_chain_standard(const robot::Robot& r) {
  KDL::Chain c;
  for (const auto& j : r.dh->rows)
    c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(j.a, j.alpha, j.d, j.offset)));
  return c;
}

robot::JointVector random_q(const robot::Robot& r, std::mt19937_64& g) {
  robot::JointVector q(static_cast<Eigen::Index>(r.dof()));
  for (std::size_t i = 0; i < r.dof(); ++i)
    q[static_cast<Eigen::Index>(i)] = std::uniform_real_distribution<double>(r.joints[i].lower, r.joints[i].upper)(g);
  return q;
}

std::vector<robot::Robot> arms() {
  auto paper = robot::paper_robot();
  return {paper,
          test::reread(paper),
          test::puma_standard(),
          test::reread(test::puma_standard()),
          test::ur5_standard(),
          test::reread(test::ur5_standard()),
          test::puma_modified()};
}

}  // namespace

TEST(Kinematics, ForwardMatchesKdlInBothConventions) {
  std::mt19937_64 g(42);
  for (const auto& arm : arms()) {
    robot::Kinematics kin(arm);
    double worst = 0;
    for (int n = 0; n < test::cases(10000); ++n) {
      const auto q = random_q(arm, g);
      const auto T = kin.forward(q);
      const auto K = kdl_fk(arm, q);
      for (int r = 0; r < 3; ++r) {
        worst = std::max(worst, std::abs(T.translation()[r] - K.p[r]));
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(T.linear()(r, c), K.M(r, c), 1e-12) << arm.name;
      }
    }
    EXPECT_LT(worst, 1e-12) << arm.name << " max position difference [m]";
  }
}

TEST(Kinematics, EveryFrameMatchesKdlChain) {
  std::mt19937_64 g(7);
  const auto arm = robot::paper_robot();
  robot::Kinematics kin(arm);
  const auto chain = kdl_chain_standard(arm);
  KDL::ChainFkSolverPos_recursive fk(chain);
  for (int n = 0; n < test::cases(1000); ++n) {
    const auto q = random_q(arm, g);
    KDL::JntArray jq(6);
    for (int i = 0; i < 6; ++i) jq(i) = q[i];
    const auto frames = kin.frames(q);
    ASSERT_EQ(frames.size(), 8u);
    for (int seg = 1; seg <= 6; ++seg) {
      // KDL segment seg ends where joint seg+1 sits (the end effector for seg 6): a rotation about a joint's own
      // axis leaves its origin in place.
      KDL::Frame K;
      ASSERT_GE(fk.JntToCart(jq, K, seg), 0);
      for (int r = 0; r < 3; ++r)
        ASSERT_NEAR(frames[static_cast<std::size_t>(seg) + 1].translation()[r], K.p[r], 1e-12);
    }
  }
}

TEST(Kinematics, JacobianMatchesKdlAndFiniteDifferences) {
  std::mt19937_64 g(11);
  for (const auto& arm : arms()) {
    robot::Kinematics kin(arm);
    const auto chain = kdl_chain_standard(arm);
    KDL::ChainJntToJacSolver jsolver(chain);
    for (int n = 0; n < test::cases(200); ++n) {
      const auto q = random_q(arm, g);
      const auto J = kin.jacobian(q);
      if (arm.dh->convention == robot::DhConvention::Standard) {
        KDL::JntArray jq(6);
        for (int i = 0; i < 6; ++i) jq(i) = q[i];
        KDL::Jacobian K(6);
        jsolver.JntToJac(jq, K);
        for (int r = 0; r < 6; ++r)
          for (int c = 0; c < 6; ++c) ASSERT_NEAR(J(r, c), K(r, c), 1e-12) << arm.name;
      }
      // central differences of the position and of the rotation (both conventions)
      const double h = 1e-6;
      for (int c = 0; c < 6; ++c) {
        auto qp = q, qm = q;
        qp[c] += h;
        qm[c] -= h;
        const auto Tp = kin.forward(qp), Tm = kin.forward(qm);
        const Eigen::Vector3d dp = (Tp.translation() - Tm.translation()) / (2 * h);
        const Eigen::AngleAxisd aa(Tp.linear() * Tm.linear().transpose());
        const Eigen::Vector3d dw = aa.axis() * aa.angle() / (2 * h);
        for (int r = 0; r < 3; ++r) {
          ASSERT_NEAR(J(r, c), dp[r], 1e-5 * (1 + std::abs(dp[r]))) << arm.name;
          ASSERT_NEAR(J(r + 3, c), dw[r], 1e-6) << arm.name;
        }
      }
    }
  }
}

TEST(Kinematics, PaperArmIsRegularOnlyUnderTheStandardReading) {
  std::mt19937_64 g(3);
  const auto standard = robot::paper_robot();
  const auto modified = test::reread(standard);
  robot::Kinematics ks(standard), km(modified);
  // The modified reading is singular everywhere (σ6/σ1 at rounding level); the standard one only on
  // a measure-zero set, so a random configuration has rank 6 except for the rare near-singular draw.
  int full_rank = 0;
  const int n_cases = test::cases(1000);
  for (int n = 0; n < n_cases; ++n) {
    const auto q = random_q(standard, g);
    full_rank += robot::jacobian_rank(ks.jacobian(q), 1e-6) == 6;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(km.jacobian(q));
    const auto& sv = svd.singularValues();
    ASSERT_LT(sv[5] / sv[0], 1e-12);
    ASSERT_EQ(robot::jacobian_rank(km.jacobian(q), 1e-6), 5);
  }
  EXPECT_GE(full_rank, n_cases * 995 / 1000);
  // Standard reading: joint 1's axis is the vertical base z axis; modified: horizontal.
  const auto fs = ks.frames(robot::JointVector::Zero(6));
  EXPECT_NEAR(std::abs(fs[0].linear().col(2).z()), 1.0, 1e-12);
  EXPECT_NEAR(km.jacobian(robot::JointVector::Zero(6)).col(0).tail<3>().z(), 0.0, 1e-12);
}

TEST(Kinematics, RpyRoundTripIsFixedAxisXyz) {
  std::mt19937_64 g(5);
  for (int n = 0; n < 1000; ++n) {
    const Eigen::Vector3d rpy(std::uniform_real_distribution<double>(-kPi, kPi)(g),
                              std::uniform_real_distribution<double>(-1.5, 1.5)(g),
                              std::uniform_real_distribution<double>(-kPi, kPi)(g));
    const Eigen::Matrix3d R = robot::rpy_to_matrix(rpy);
    const Eigen::Matrix3d expect =
        (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    ASSERT_LT((R - expect).norm(), 1e-12);
    KDL::Rotation K = KDL::Rotation::RPY(rpy.x(), rpy.y(), rpy.z());
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(R(r, c), K(r, c), 1e-12);
    ASSERT_LT((robot::matrix_to_rpy(R) - rpy).norm(), 1e-9);
  }
}

TEST(Kinematics, WrongJointCountThrows) {
  robot::Kinematics kin(robot::paper_robot());
  EXPECT_THROW((void)kin.forward(robot::JointVector::Zero(5)), std::invalid_argument);
}
