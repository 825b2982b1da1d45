#pragma once
/// @file shape.hpp
/// Solid shapes of the cell and of the robot's links, each in its own local frame (SI: metres). Plain data with
/// validate(); distances between placed shapes come from FCL (geometry/distance.hpp).
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "armtraj/util/names.hpp"

namespace armtraj::geometry {

enum class ShapeType {
  Box,        ///< edge lengths `size` (x, y, z), centred on the origin
  Sphere,     ///< `radius`, centred on the origin
  Cylinder,   ///< `radius`, `length` along local z, centred on the origin (FCL's convention)
  Capsule,    ///< a cylinder of `radius` and `length` along z with hemispherical caps (total length + 2·radius)
  HalfSpace,  ///< the solid {z ≤ 0} of the local frame: its boundary plane is local xy, the normal +z points out
  Mesh,       ///< triangles (`mesh`), vertices in the local frame; a surface, as FCL treats it
};

/// A triangle mesh: vertices [m] in the shape's frame and vertex indices, three per triangle.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

struct Shape {
  ShapeType type = ShapeType::Sphere;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box edge lengths [m]
  double radius = 0;                               ///< sphere, cylinder, capsule radius [m]
  double length = 0;                               ///< cylinder, capsule length along local z [m]
  std::shared_ptr<const TriangleMesh> mesh;        ///< the mesh's triangles (Mesh only)

  /// Throws std::invalid_argument naming the field ("radius", "size", "length", "mesh") and the value: sizes must be
  /// finite and > 0 (a capsule's length ≥ 0), a mesh needs at least one triangle with finite vertices and indices in
  /// range.
  void validate() const;
  /// Radius of a sphere about the local origin holding the whole shape [m] (+∞ for a half-space).
  [[nodiscard]] double bounding_radius() const;
  /// The lowest value of local coordinate `direction`·p over the shape's points p, in the frame where the shape is
  /// placed by (R, p0): min over the shape of n·(R x + p0), n = `normal` (a unit vector). Exact for every shape but
  /// the half-space (−∞).
  [[nodiscard]] double support_min(const Eigen::Matrix3d& R, const Eigen::Vector3d& p0,
                                   const Eigen::Vector3d& normal) const;
};

Shape box(double x, double y, double z);
Shape sphere(double radius);
Shape cylinder(double radius, double length);
Shape capsule(double radius, double length);
Shape half_space();

}  // namespace armtraj::geometry

template <>
struct armtraj::util::EnumNames<armtraj::geometry::ShapeType> {
  static constexpr std::string_view what = "a shape";
  static constexpr std::array<std::pair<geometry::ShapeType, std::string_view>, 6> table{
      {{geometry::ShapeType::Box, "box"},
       {geometry::ShapeType::Sphere, "sphere"},
       {geometry::ShapeType::Cylinder, "cylinder"},
       {geometry::ShapeType::Capsule, "capsule"},
       {geometry::ShapeType::HalfSpace, "half_space"},
       {geometry::ShapeType::Mesh, "mesh"}}};
};
