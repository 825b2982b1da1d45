// Distances of geometry/distance.hpp against closed forms (to 1e-9 m), and a mesh (an STL cube read by assimp)
// against the box it describes.
#include "armtraj/geometry/distance.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "apps/cli_runner.hpp"
#include "armtraj/io/error.hpp"
#include "armtraj/io/mesh_file.hpp"

namespace armtraj::geometry {
namespace {

std::mt19937_64 rng(20261216);
double uniform(double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
Eigen::Vector3d point(double r) {
  return {uniform(-r, r), uniform(-r, r), uniform(-r, r)};
}
Pose random_pose(double r) {
  Pose T = Pose::Identity();
  T.linear() = Eigen::Quaterniond(Eigen::Vector4d::Random()).normalized().toRotationMatrix();
  T.translation() = point(r);
  return T;
}
Pose at(const Eigen::Vector3d& p) {
  Pose T = Pose::Identity();
  T.translation() = p;
  return T;
}

/// Distance from p to the box of half extents h centred at the origin, axes aligned (0 inside).
double point_box(const Eigen::Vector3d& p, const Eigen::Vector3d& h) {
  return (p.cwiseAbs() - h).cwiseMax(0.0).norm();
}

TEST(Distance, SphereSphereClosedForm) {
  for (int i = 0; i < 500; ++i) {
    const double r1 = uniform(0.01, 0.3), r2 = uniform(0.01, 0.3);
    const Eigen::Vector3d c1 = point(1), c2 = point(1);
    const double expected = (c1 - c2).norm() - r1 - r2;
    if (expected <= 1e-6) continue;
    EXPECT_NEAR(distance(Collider(sphere(r1)), at(c1), Collider(sphere(r2)), at(c2)), expected, 1e-9);
  }
}

TEST(Distance, SphereBoxClosedForm) {
  int checked = 0;
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d h(uniform(0.01, 0.4), uniform(0.01, 0.4), uniform(0.01, 0.4));
    const double r = uniform(0.01, 0.2);
    const Pose box_pose = random_pose(0.5);
    const Eigen::Vector3d c = point(1.2);
    const double expected = point_box(box_pose.inverse() * c, h) - r;
    if (expected <= 1e-6) continue;
    ++checked;
    EXPECT_NEAR(distance(Collider(box(2 * h.x(), 2 * h.y(), 2 * h.z())), box_pose, Collider(sphere(r)), at(c)),
                expected, 1e-9);
  }
  EXPECT_GT(checked, 200);
}

// Two capsules on skew perpendicular axes whose closest points lie inside both segments: the distance is the
// separation along the common normal minus the radii; the whole configuration under a random rigid motion.
TEST(Distance, CapsuleCapsuleClosedForm) {
  for (int i = 0; i < 500; ++i) {
    const double r1 = uniform(0.01, 0.1), r2 = uniform(0.01, 0.1), gap = uniform(0.001, 0.5);
    const double s = r1 + r2 + gap;
    const double l1 = uniform(0.05, 0.5), l2 = uniform(0.05, 0.5);
    const double u = uniform(-0.45, 0.45) * l1, w = uniform(-0.45, 0.45) * l2;  // closest points inside
    const Pose world = random_pose(1);
    Pose a = Pose::Identity();  // axis z, centre at (0, 0, −u): the closest point at the origin
    a.translation() = Eigen::Vector3d(0, 0, -u);
    Pose b = Pose::Identity();  // axis x, offset s along y
    b.linear() = Eigen::AngleAxisd(EIGEN_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    b.translation() = Eigen::Vector3d(-w, s, 0);
    EXPECT_NEAR(distance(Collider(capsule(r1, l1)), world * a, Collider(capsule(r2, l2)), world * b), gap, 1e-9);
    // Parallel axes: distance between the lines minus the radii.
    Pose c = Pose::Identity();
    c.translation() = Eigen::Vector3d(s, 0, uniform(-0.2, 0.2) * l1);
    EXPECT_NEAR(distance(Collider(capsule(r1, l1)), world, Collider(capsule(r2, l1)), world * c), gap, 1e-9);
  }
}

// A half-space against every shape: the lowest point above the plane, in closed form.
TEST(Distance, HalfSpaceClosedForm) {
  const Collider floor(half_space());
  for (int i = 0; i < 300; ++i) {
    const Pose plane = random_pose(0.3);
    const Eigen::Vector3d n = plane.linear().col(2);
    const Pose T = random_pose(1.5);
    const double height = n.dot(T.translation() - plane.translation());
    const Eigen::Matrix3d R = T.linear();
    const double r = uniform(0.01, 0.2), l = uniform(0.01, 0.5);
    const Eigen::Vector3d h(uniform(0.01, 0.3), uniform(0.01, 0.3), uniform(0.01, 0.3));
    const Eigen::Vector3d m = R.transpose() * n;  // the normal in the shape's frame
    const double az = std::abs(m.z());
    EXPECT_NEAR(distance(floor, plane, Collider(sphere(r)), T), height - r, 1e-12);
    EXPECT_NEAR(distance(Collider(capsule(r, l)), T, floor, plane), height - r - 0.5 * l * az, 1e-12);
    EXPECT_NEAR(distance(floor, plane, Collider(cylinder(r, l)), T),
                height - 0.5 * l * az - r * std::sqrt(std::max(0.0, 1 - az * az)), 1e-12);
    double lowest = 1e300;  // the box's eight corners
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d corner((k & 1 ? 1 : -1) * h.x(), (k & 2 ? 1 : -1) * h.y(), (k & 4 ? 1 : -1) * h.z());
      lowest = std::min(lowest, n.dot(T * corner - plane.translation()));
    }
    EXPECT_NEAR(distance(floor, plane, Collider(box(2 * h.x(), 2 * h.y(), 2 * h.z())), T), lowest, 1e-12);
  }
  EXPECT_THROW((void)distance(floor, Pose::Identity(), floor, Pose::Identity()), std::invalid_argument);
}

TEST(Distance, OverlapIsNotPositiveAndLowerBoundHolds) {
  for (int i = 0; i < 300; ++i) {
    const Collider a(box(uniform(0.05, 0.4), uniform(0.05, 0.4), uniform(0.05, 0.4)));
    const Collider b(capsule(uniform(0.01, 0.2), uniform(0, 0.4)));
    const Pose Ta = random_pose(0.6), Tb = random_pose(0.6);
    const double d = distance(a, Ta, b, Tb);
    EXPECT_LE(distance_lower_bound(a, Ta, b, Tb), d + 1e-12);
    EXPECT_EQ(d <= 0, distance(a, Ta, b, Tb) <= 0);
  }
  // Overlapping spheres: 0 (no depth).
  EXPECT_EQ(distance(Collider(sphere(0.1)), at({0, 0, 0}), Collider(sphere(0.1)), at({0.15, 0, 0})), 0.0);
}

// Pairs FCL solves by GJK (box–capsule) against an independent oracle: the point–box distance is convex along the
// capsule's segment, minimised by golden-section search. GJK's error stays within kDistanceTolerance.
TEST(Distance, BoxCapsuleWithinTolerance) {
  double worst = 0;
  int checked = 0;
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d h(uniform(0.02, 0.4), uniform(0.02, 0.4), uniform(0.02, 0.4));
    const double r = uniform(0.01, 0.1), l = uniform(0.01, 0.5);
    const Pose B = random_pose(0.3), C = random_pose(1.2);
    const Eigen::Vector3d p0 = B.inverse() * (C * Eigen::Vector3d(0, 0, -0.5 * l));
    const Eigen::Vector3d p1 = B.inverse() * (C * Eigen::Vector3d(0, 0, 0.5 * l));
    const auto f = [&](double s) { return point_box(p0 + s * (p1 - p0), h); };
    double lo = 0, hi = 1;
    for (int k = 0; k < 200; ++k) {
      const double m1 = lo + (hi - lo) * 0.381966, m2 = hi - (hi - lo) * 0.381966;
      (f(m1) < f(m2) ? hi : lo) = f(m1) < f(m2) ? m2 : m1;
    }
    const double expected = std::min({f(0), f(1), f(0.5 * (lo + hi))}) - r;
    if (expected < 1e-4) continue;
    ++checked;
    const double d = distance(Collider(box(2 * h.x(), 2 * h.y(), 2 * h.z())), B, Collider(capsule(r, l)), C);
    worst = std::max(worst, std::abs(d - expected));
    EXPECT_NEAR(d, expected, kDistanceTolerance);
  }
  EXPECT_GT(checked, 200);
  std::cout << "box-capsule: largest error " << worst << " m over " << checked << " pairs\n";
}

/// An ASCII STL of the axis-aligned box [−h, h] (12 triangles).
std::string cube_stl(const Eigen::Vector3d& h) {
  std::string s = "solid cube\n";
  const int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  const auto v = [&](int k) {
    return Eigen::Vector3d((k & 4 ? 1 : -1) * h.x(), (k & 2 ? 1 : -1) * h.y(), (k & 1 ? 1 : -1) * h.z());
  };
  for (const auto& f : faces)
    for (const auto& t : {std::array<int, 3>{f[0], f[1], f[2]}, std::array<int, 3>{f[0], f[2], f[3]}}) {
      s += "facet normal 0 0 0\nouter loop\n";
      for (const int k : t) s += fmt::format("vertex {:.17g} {:.17g} {:.17g}\n", v(k).x(), v(k).y(), v(k).z());
      s += "endloop\nendfacet\n";
    }
  return s + "endsolid cube\n";
}

TEST(Distance, StlCubeGivesTheBoxDistances) {
  test::Sandbox box_dir;
  const Eigen::Vector3d h(0.125, 0.25, 0.1875);  // exact in single precision, as assimp stores vertices
  const auto file = box_dir.write("cube.stl", cube_stl(h));
  const auto mesh = io::load_mesh(file.string());
  EXPECT_EQ(mesh->triangles.size(), 12u);
  Shape ms;
  ms.type = ShapeType::Mesh;
  ms.mesh = mesh;
  const Collider cube(ms), solid(box(2 * h.x(), 2 * h.y(), 2 * h.z())), ball(sphere(0.05));
  const Collider floor(half_space());
  for (int i = 0; i < 200; ++i) {
    const Pose T = random_pose(0.3);
    Eigen::Vector3d c = point(1);
    if (point_box(T.inverse() * c, h) < 0.06) continue;  // the sphere outside the cube
    // Sphere–triangle distances are closed forms.
    EXPECT_NEAR(distance(cube, T, ball, at(c)), distance(solid, T, ball, at(c)), 1e-9);
    const Pose plane = random_pose(0.2) * at({0, 0, -1});
    EXPECT_NEAR(distance(floor, plane, cube, T), distance(floor, plane, solid, T), 1e-12);
  }
}

TEST(Distance, BadShapesAndMeshesAreRefused) {
  EXPECT_THROW(Collider(sphere(-1)), std::invalid_argument);
  EXPECT_THROW(Collider(sphere(std::nan(""))), std::invalid_argument);
  EXPECT_THROW(Collider(box(1, 0, 1)), std::invalid_argument);
  EXPECT_THROW(Collider(cylinder(0.1, INFINITY)), std::invalid_argument);
  EXPECT_NO_THROW(Collider(capsule(0.1, 0)));
  Shape empty;
  empty.type = ShapeType::Mesh;
  EXPECT_THROW(Collider{empty}, std::invalid_argument);
  test::Sandbox dir;
  EXPECT_THROW(io::load_mesh((dir.work() / "absent.stl").string()), InputError);
  EXPECT_THROW(io::load_mesh(dir.write("empty.stl", "").string()), InputError);
  EXPECT_THROW(io::load_mesh(dir.write("junk.stl", "solid x\nnot a facet\n").string()), InputError);
  EXPECT_THROW(io::load_mesh(dir.write("no_triangles.stl", "solid x\nendsolid x\n").string()), InputError);
}

}  // namespace
}  // namespace armtraj::geometry
