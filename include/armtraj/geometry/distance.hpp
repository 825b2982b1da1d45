#pragma once
/// @file distance.hpp
/// Distances between placed shapes. FCL (Debian's libfcl-dev) computes every pair but those with a half-space: FCL
/// 0.7 has no distance to a half-space (its libccd support function is missing and the query crashes), so a body's
/// distance to a half-space is its exact support value (Shape::support_min), the closed form for every shape.
#include <memory>

#include <Eigen/Geometry>

#include "armtraj/geometry/shape.hpp"

namespace fcl {
template <typename S>
class CollisionGeometry;
}  // namespace fcl

namespace armtraj::geometry {

using Pose = Eigen::Isometry3d;

/// FCL's distances are exact for sphere, box and capsule pairs and converge to this absolute tolerance [m] otherwise
/// (GJK on convex pairs, triangle distances on meshes); certificates subtract it.
inline constexpr double kDistanceTolerance = 1e-7;

/// A validated shape with its FCL geometry, built once (copies share it). Cheap to pass by reference.
class Collider {
 public:
  /// Throws std::invalid_argument as Shape::validate().
  explicit Collider(Shape shape);
  [[nodiscard]] const Shape& shape() const { return shape_; }
  /// Shape::bounding_radius(), computed once [m].
  [[nodiscard]] double bounding_radius() const { return radius_; }
  [[nodiscard]] bool half_space() const { return shape_.type == ShapeType::HalfSpace; }
  [[nodiscard]] const fcl::CollisionGeometry<double>* fcl() const { return fcl_.get(); }

 private:
  Shape shape_;
  double radius_ = 0;
  std::shared_ptr<const fcl::CollisionGeometry<double>> fcl_;  // null for a half-space
};

/// Distance between shape a placed at Ta and shape b placed at Tb [m]: > 0 separated; 0 touching or overlapping (FCL's
/// unsigned query: no depth), a half-space gives minus the depth. Two half-spaces: std::invalid_argument.
double distance(const Collider& a, const Pose& Ta, const Collider& b, const Pose& Tb);

/// A lower bound of distance() from the bounding spheres alone [m] (no FCL call): |c_a − c_b| − r_a − r_b, or the
/// support value against a half-space.
double distance_lower_bound(const Collider& a, const Pose& Ta, const Collider& b, const Pose& Tb);

}  // namespace armtraj::geometry
