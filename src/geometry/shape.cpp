#include "armtraj/geometry/shape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace armtraj::geometry {

namespace {
void positive(double x, const char* field, bool zero_ok = false) {
  if (!std::isfinite(x) || x < 0 || (!zero_ok && x == 0))
    throw std::invalid_argument(
        fmt::format("{} is {}, expected a finite number {} 0 [m]", field, x, zero_ok ? ">=" : ">"));
}
}  // namespace

void Shape::validate() const {
  switch (type) {
    case ShapeType::Box:
      for (int k = 0; k < 3; ++k)
        if (!std::isfinite(size[k]) || !(size[k] > 0))
          throw std::invalid_argument(fmt::format("size[{}] is {}, expected a finite edge length > 0 [m]", k, size[k]));
      return;
    case ShapeType::Sphere:
      return positive(radius, "radius");
    case ShapeType::Cylinder:
      positive(radius, "radius");
      return positive(length, "length");
    case ShapeType::Capsule:
      positive(radius, "radius");
      return positive(length, "length", true);
    case ShapeType::HalfSpace:
      return;
    case ShapeType::Mesh:
      break;
  }
  if (!mesh || mesh->triangles.empty()) throw std::invalid_argument("mesh has no triangles, expected at least one");
  for (const auto& v : mesh->vertices)
    if (!v.allFinite() || v.cwiseAbs().maxCoeff() > 1e6)
      throw std::invalid_argument(
          fmt::format("mesh has a vertex ({}, {}, {}), expected finite coordinates within "
                      "1e6 m",
                      v.x(), v.y(), v.z()));
  for (const auto& t : mesh->triangles)
    for (const auto i : t)
      if (i >= mesh->vertices.size())
        throw std::invalid_argument(fmt::format("mesh has a vertex index {}, expected < {}", i, mesh->vertices.size()));
}

double Shape::bounding_radius() const {
  switch (type) {
    case ShapeType::Box:
      return 0.5 * size.norm();
    case ShapeType::Sphere:
      return radius;
    case ShapeType::Cylinder:
      return std::hypot(radius, 0.5 * length);
    case ShapeType::Capsule:
      return radius + 0.5 * length;
    case ShapeType::HalfSpace:
      return std::numeric_limits<double>::infinity();
    case ShapeType::Mesh:
      break;
  }
  double r = 0;
  for (const auto& v : mesh->vertices) r = std::max(r, v.norm());
  return r;
}

double Shape::support_min(const Eigen::Matrix3d& R, const Eigen::Vector3d& p0, const Eigen::Vector3d& n) const {
  const Eigen::Vector3d m = R.transpose() * n;  // the direction in the shape's own frame
  const double c = n.dot(p0);
  switch (type) {
    case ShapeType::Box:
      return c - 0.5 * (std::abs(m.x()) * size.x() + std::abs(m.y()) * size.y() + std::abs(m.z()) * size.z());
    case ShapeType::Sphere:
      return c - radius;
    case ShapeType::Cylinder:  // the rim: axis end lowest along m, then the radius across the axis
      return c - 0.5 * length * std::abs(m.z()) - radius * std::sqrt(std::max(0.0, 1 - m.z() * m.z()));
    case ShapeType::Capsule:
      return c - 0.5 * length * std::abs(m.z()) - radius;
    case ShapeType::HalfSpace:
      return -std::numeric_limits<double>::infinity();
    case ShapeType::Mesh:
      break;
  }
  double lo = std::numeric_limits<double>::infinity();
  for (const auto& v : mesh->vertices) lo = std::min(lo, m.dot(v));
  return c + lo;
}

Shape box(double x, double y, double z) {
  Shape s;
  s.type = ShapeType::Box;
  s.size = {x, y, z};
  return s;
}

Shape sphere(double radius) {
  Shape s;
  s.type = ShapeType::Sphere;
  s.radius = radius;
  return s;
}

Shape cylinder(double radius, double length) {
  Shape s;
  s.type = ShapeType::Cylinder;
  s.radius = radius;
  s.length = length;
  return s;
}

Shape capsule(double radius, double length) {
  Shape s = cylinder(radius, length);
  s.type = ShapeType::Capsule;
  return s;
}

Shape half_space() {
  Shape s;
  s.type = ShapeType::HalfSpace;
  return s;
}

}  // namespace armtraj::geometry
