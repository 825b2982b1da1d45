// The clearance certificate (cell/clearance.hpp): a thin plate crossed between two control samples is found; on
// 1,000 random cells and motions every "free" is confirmed by dense sampling with closed-form distances (an oracle
// independent of FCL and of the advancement); the model's pair bookkeeping.
#include "armtraj/cell/clearance.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "armtraj/error.hpp"
#include "support.hpp"

namespace armtraj::cell {
namespace {

using trajectory::JointTrack;
using trajectory::Trajectory;

Eigen::Isometry3d at(const Eigen::Vector3d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = p;
  return T;
}

robot::Body body(std::string name, std::size_t frame, const Eigen::Isometry3d& pose, geometry::Shape shape) {
  robot::Body b;
  b.name = std::move(name);
  b.frame = frame;
  b.pose = pose;
  b.shape = std::move(shape);
  return b;
}

/// One joint about z carrying a 1-m arm with a 0.5-mm sphere at its tip.
robot::Robot swing_arm() {
  robot::Robot r;
  r.name = "swing";
  robot::Joint j;
  j.name = "j1";
  j.lower = -4, j.upper = 4;
  j.max_velocity = 10;
  r.joints = {j};
  r.tool = at({1, 0, 0});
  r.bodies = {body("tip", 1, at({1, 0, 0}), geometry::sphere(0.0005))};
  return r;
}

// The tip moves 6 mm per millisecond through a 2-mm plate: every 1-ms sample sees it clear, the certificate does not.
TEST(Clearance, ThinPlateBetweenTwoSamplesIsFound) {
  const robot::Robot arm = swing_arm();
  const Trajectory traj({JointTrack{{trajectory::cubic(0, 1, 0, 0, 0.25)}}});
  const double crossing = 0.1255;  // between the samples at 125 and 126 ms
  const double angle = traj.joint(0).derivative(crossing, 0);
  Cell cell;
  Object plate;
  plate.name = "plate";
  plate.pose.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  plate.pose.translation() = Eigen::Vector3d(std::cos(angle), std::sin(angle), 0);
  plate.shape = geometry::box(0.05, 0.002, 0.05);  // thin along the tip's path (the tangent, local y)
  cell.objects = {plate};
  const CollisionModel model(arm, cell);
  ASSERT_EQ(model.pairs().size(), 1u);
  // Checking the 1-ms samples alone: clear at every one.
  double sampled = INFINITY;
  for (const auto& s : traj.sample(0.001))
    sampled = std::min(sampled, model.min_distance(robot::JointVector::Constant(1, s.q[0])).first);
  EXPECT_GT(sampled, 0.0005);
  const ClearanceReport r = certify_clearance(model, traj);
  EXPECT_EQ(r.status, ClearanceStatus::Colliding)
      << util::name_of(r.status) << " at " << r.time << " s, " << r.min_distance << " m";
  EXPECT_GT(r.time, 0.125);
  EXPECT_LT(r.time, 0.126);
  EXPECT_EQ(r.a, "tip");
  EXPECT_EQ(r.b, "plate");
  // The same plate moved off the path: proven free, the certified bound below the closest approach.
  cell.objects[0].pose.translation().z() = 0.03;
  const ClearanceReport f = certify_clearance(CollisionModel(arm, cell), traj);
  EXPECT_EQ(f.status, ClearanceStatus::Free);
  EXPECT_GT(f.certified, 0);
  EXPECT_LE(f.certified, f.min_distance);
  EXPECT_NEAR(f.min_distance, 0.03 - 0.025 - 0.0005, 2e-4);
}

// A held part is checked only while held: the plate in the tip's path is hit by the part when the part is held over
// the crossing, and ignored when the span ends before it.
TEST(Clearance, HeldPartCountsOnlyWhileHeld) {
  robot::Robot arm = swing_arm();
  arm.bodies.clear();
  const Trajectory traj({JointTrack{{trajectory::cubic(0, 1, 0, 0, 0.25)}}});
  const double angle = traj.joint(0).derivative(0.2, 0);
  Cell cell;
  Object plate;
  plate.name = "plate";
  plate.pose.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  plate.pose.translation() = Eigen::Vector3d(std::cos(angle), std::sin(angle), 0);
  plate.shape = geometry::box(0.05, 0.002, 0.05);
  cell.objects = {plate};
  Part part;
  part.body = body("casting", 0, Eigen::Isometry3d::Identity(), geometry::sphere(0.005));
  part.from = 0, part.to = 1;
  cell.part = part;
  const CollisionModel model(arm, cell);
  ASSERT_EQ(model.pairs().size(), 1u);
  EXPECT_TRUE(model.pairs()[0].held);
  ClearanceOptions o;
  o.held = {0.0, 0.25};
  EXPECT_EQ(certify_clearance(model, traj, o).status, ClearanceStatus::Colliding);
  o.held = {0.0, 0.15};  // released before the crossing at about 0.19 s
  EXPECT_EQ(certify_clearance(model, traj, o).status, ClearanceStatus::Free);
  o.held = {0.22, 0.25};  // picked after it
  EXPECT_EQ(certify_clearance(model, traj, o).status, ClearanceStatus::Free);
}

/// Three revolute joints (z, then two about y) with capsule links and a sphere at the tool.
robot::Robot three_link() {
  robot::Robot r;
  r.name = "three";
  for (int i = 0; i < 3; ++i) {
    robot::Joint j;
    j.name = fmt::format("j{}", i + 1);
    j.lower = -6, j.upper = 6;
    j.max_velocity = 100;
    j.axis = i == 0 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
    j.placement = at(i == 0   ? Eigen::Vector3d(0, 0, 0)
                     : i == 1 ? Eigen::Vector3d(0, 0, 0.3)
                              : Eigen::Vector3d(0.4, 0, 0));
    r.joints.push_back(j);
  }
  r.tool = at({0.3, 0, 0});
  const Eigen::Isometry3d along_x(Eigen::AngleAxisd(EIGEN_PI / 2, Eigen::Vector3d::UnitY()));
  r.bodies = {body("upper", 2, at({0.2, 0, 0}) * along_x, geometry::capsule(0.03, 0.4)),
              body("fore", 3, at({0.15, 0, 0}) * along_x, geometry::capsule(0.02, 0.3)),
              body("grip", 4, Eigen::Isometry3d::Identity(), geometry::sphere(0.015))};
  return r;
}

/// Closed-form distance from a body (capsule: its segment; sphere: its centre) to an object (sphere or half-space).
struct Oracle {
  const robot::Robot& robot;
  robot::Kinematics kin{robot};
  std::vector<robot::Frame> frames = std::vector<robot::Frame>(robot.dof() + 2);

  /// The smallest over the robot's bodies, or body `only`'s.
  double operator()(const robot::JointVector& q, const Object& o, const std::string& only = "") {
    kin.body_frames(q, frames);
    double best = INFINITY;
    for (const auto& b : robot.bodies) {
      if (!only.empty() && b.name != only) continue;
      const Eigen::Isometry3d T = frames[b.frame] * b.pose;
      const double half = b.shape.type == geometry::ShapeType::Capsule ? 0.5 * b.shape.length : 0.0;
      const Eigen::Vector3d p0 = T * Eigen::Vector3d(0, 0, -half), p1 = T * Eigen::Vector3d(0, 0, half);
      double d;
      if (o.shape.type == geometry::ShapeType::Sphere) {
        const Eigen::Vector3d c = o.pose.translation(), u = p1 - p0;
        const double s = u.squaredNorm() > 0 ? std::clamp((c - p0).dot(u) / u.squaredNorm(), 0.0, 1.0) : 0.0;
        d = (p0 + s * u - c).norm() - o.shape.radius;
      } else {  // half-space {z ≤ 0} of its pose
        const Eigen::Vector3d n = o.pose.linear().col(2);
        d = std::min(n.dot(p0 - o.pose.translation()), n.dot(p1 - o.pose.translation()));
      }
      best = std::min(best, d - b.shape.radius);
    }
    return best;
  }
};

TEST(Clearance, RandomCellsHaveNoFalseFree) {
  std::mt19937_64 rng(7);
  const auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  const robot::Robot arm = three_link();
  Oracle oracle{arm};
  std::map<ClearanceStatus, int> count;
  const int cells = test::cases(1000);
  for (int c = 0; c < cells; ++c) {
    Cell cell;
    cell.ignored_self_pairs = {{"upper", "grip"}};  // the oracle knows the world pairs only
    const int n = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < n; ++k) {
      Object o;
      o.name = fmt::format("o{}", k);
      if (k == 0 && rng() % 3 == 0) {  // a tilted floor below the arm's base
        o.shape = geometry::half_space();
        o.pose.linear() = Eigen::AngleAxisd(u(-0.3, 0.3), Eigen::Vector3d::UnitX()).toRotationMatrix();
        o.pose.translation() = Eigen::Vector3d(0, 0, u(-0.6, 0.1));
      } else {
        o.shape = geometry::sphere(u(0.02, 0.25));
        o.pose.translation() = Eigen::Vector3d(u(-0.9, 0.9), u(-0.9, 0.9), u(-0.5, 1.0));
      }
      cell.objects.push_back(o);
    }
    // A random motion: per joint two quintic segments through a random via point, 20–120 ms each.
    std::vector<JointTrack> tracks(3);
    const double h1 = u(0.02, 0.12), h2 = u(0.02, 0.12);
    for (auto& t : tracks) {
      const double a = u(-2, 2), b = u(-2, 2), e = u(-2, 2), v = u(-5, 5);
      t.segments = {trajectory::quintic(a, b, 0, v, 0, 0, h1), trajectory::quintic(b, e, v, 0, 0, 0, h2)};
    }
    const Trajectory traj(tracks);
    ClearanceOptions opt;
    opt.clearance = rng() % 2 ? 0.0 : 0.01;
    ClearanceReport r;
    try {
      r = certify_clearance(CollisionModel(arm, cell), traj, opt);
    } catch (const InputError&) {
      continue;  // a sphere overlapping the static base: refused at load (no base body here, so never)
    }
    ++count[r.status];
    // The oracle at 10-µs samples.
    double lowest = INFINITY, lowest_t = 0;
    robot::JointVector q(3);
    for (double t = 0; t <= traj.duration() + 1e-5; t += 1e-5) {
      for (int j = 0; j < 3; ++j) q[j] = traj.joint(j).derivative(t, 0);
      for (const auto& o : cell.objects)
        if (const double d = oracle(q, o); d < lowest) lowest = d, lowest_t = t;
    }
    if (r.free()) {
      EXPECT_GE(lowest, opt.clearance - 1e-9)
          << "cell " << c << ": certified free, the oracle finds " << lowest << " m at " << lowest_t << " s";
      EXPECT_GE(lowest, r.certified - 1e-9) << "cell " << c;
      for (int j = 0; j < 3; ++j) q[j] = traj.joint(j).derivative(r.time, 0);
      double at_time = INFINITY;
      for (const auto& o : cell.objects)
        if (o.name == r.b) at_time = oracle(q, o, r.a);
      EXPECT_NEAR(r.min_distance, at_time, 1e-6) << "cell " << c << ": the reported minimum is attained at its time";
    } else if (r.status != ClearanceStatus::Unproven) {
      for (int j = 0; j < 3; ++j) q[j] = traj.joint(j).derivative(r.time, 0);
      double at_time = INFINITY;
      for (const auto& o : cell.objects) at_time = std::min(at_time, oracle(q, o));
      EXPECT_LT(at_time, opt.clearance + 1e-6) << "cell " << c << ": a reported violation the oracle confirms";
    }
  }
  std::cout << "random cells: " << count[ClearanceStatus::Free] << " free, " << count[ClearanceStatus::Colliding]
            << " colliding, " << count[ClearanceStatus::TooClose] << " too close, " << count[ClearanceStatus::Unproven]
            << " unproven\n";
  EXPECT_GT(count[ClearanceStatus::Free], cells / 10);
  EXPECT_GT(count[ClearanceStatus::Colliding], cells / 10);
  EXPECT_LE(count[ClearanceStatus::Unproven], cells / 100);
}

TEST(CollisionModel, PairsOfThePaperArm) {
  const robot::Robot arm = robot::paper_robot();
  ASSERT_EQ(arm.bodies.size(), 7u);
  Cell cell;
  Object floor;
  floor.name = "floor";
  floor.shape = geometry::half_space();
  floor.pose = at({0, 0, -0.05});
  cell.objects = {floor};
  const CollisionModel model(arm, cell);
  std::size_t world = 0, self = 0;
  for (const auto& p : model.pairs()) (p.self ? self : world) += 1;
  EXPECT_EQ(world, 7u);  // every body with the floor
  // Adjacent pairs are never checked; every one of the 21 pairs is either checked or listed with its reason.
  std::size_t adjacent = 0;
  for (const auto& e : model.excluded()) adjacent += e.reason == SelfPairReason::Adjacent;
  EXPECT_EQ(adjacent, 6u);
  EXPECT_EQ(self + model.excluded().size(), 21u);
  for (const auto& p : model.pairs()) {
    if (!p.self) continue;
    const auto n = model.names(p);
    EXPECT_NE(n[0], n[1]);
  }
  // The base sphere (radius 40 mm at the origin) sits in a floor at z = 0: refused unless allowed.
  cell.objects[0].pose = Eigen::Isometry3d::Identity();
  EXPECT_THROW(CollisionModel(arm, cell), InputError);
  cell.allowed_contacts = {{"floor", "base"}};
  const CollisionModel allowed(arm, cell);
  world = 0;
  for (const auto& p : allowed.pairs()) world += !p.self;
  EXPECT_EQ(world, 6u);
}

TEST(CollisionModel, MissingMeshRefusesOnlyTheCheck) {
  robot::Robot arm = swing_arm();
  arm.bodies[0].missing = "meshes/tip.stl";
  EXPECT_NO_THROW(arm.validate());
  try {
    CollisionModel model(arm, Cell{});
    FAIL() << "a body without its mesh was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'tip'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("meshes/tip.stl"), std::string::npos) << e.what();
  }
}

TEST(Cell, ValidateNamesTheBadField) {
  const robot::Robot arm = robot::paper_robot();
  const auto message = [&](const Cell& c) {
    try {
      c.validate(arm);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  Cell c;
  Object o;
  o.name = "bin";
  o.shape = geometry::box(0.1, 0.1, 0.1);
  c.objects = {o};
  EXPECT_EQ(message(c), "");
  c.objects[0].shape.size.x() = -1;
  EXPECT_NE(message(c).find("object 'bin': size[0] is -1"), std::string::npos) << message(c);
  c.objects[0].shape.size.x() = 0.1;
  c.objects[0].pose.translation().x() = NAN;
  EXPECT_NE(message(c).find("object 'bin': pose"), std::string::npos) << message(c);
  c.objects[0].pose = Eigen::Isometry3d::Identity();
  c.allowed_contacts = {{"bin", "elbow"}};
  EXPECT_NE(message(c).find("allowed_contacts[0]: 'elbow'"), std::string::npos) << message(c);
  c.allowed_contacts = {{"bin", "link3"}};
  EXPECT_EQ(message(c), "");
  c.objects.push_back(o);
  EXPECT_NE(message(c).find("name is taken"), std::string::npos) << message(c);
}

}  // namespace
}  // namespace armtraj::cell
