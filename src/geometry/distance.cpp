#include "armtraj/geometry/distance.hpp"

#include <stdexcept>

#include <fcl/fcl.h>

namespace armtraj::geometry {

namespace {
std::shared_ptr<const fcl::CollisionGeometryd> make_fcl(const Shape& s) {
  switch (s.type) {
    case ShapeType::Box:
      return std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z());
    case ShapeType::Sphere:
      return std::make_shared<fcl::Sphered>(s.radius);
    case ShapeType::Cylinder:
      return std::make_shared<fcl::Cylinderd>(s.radius, s.length);
    case ShapeType::Capsule:
      return std::make_shared<fcl::Capsuled>(s.radius, s.length);
    case ShapeType::HalfSpace:
      return nullptr;
    case ShapeType::Mesh:
      break;
  }
  auto m = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Triangle> tris;
  tris.reserve(s.mesh->triangles.size());
  for (const auto& t : s.mesh->triangles) tris.emplace_back(t[0], t[1], t[2]);
  m->beginModel();
  m->addSubModel(s.mesh->vertices, tris);
  m->endModel();
  m->computeLocalAABB();
  return m;
}

/// Distance of shape b (placed at Tb) to the half-space placed at Th: its lowest point above the boundary plane.
double to_half_space(const Pose& Th, const Collider& b, const Pose& Tb) {
  const Pose rel = Th.inverse() * Tb;
  return b.shape().support_min(rel.linear(), rel.translation(), Eigen::Vector3d::UnitZ());
}
}  // namespace

Collider::Collider(Shape shape) : shape_(std::move(shape)) {
  shape_.validate();
  radius_ = shape_.bounding_radius();
  fcl_ = make_fcl(shape_);
}

double distance(const Collider& a, const Pose& Ta, const Collider& b, const Pose& Tb) {
  if (a.half_space() && b.half_space()) throw std::invalid_argument("distance between two half-spaces");
  if (a.half_space()) return to_half_space(Ta, b, Tb);
  if (b.half_space()) return to_half_space(Tb, a, Ta);
  fcl::DistanceRequestd request;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  request.distance_tolerance =
      1e-12;  // GJK's own stopping tolerance; its measured error stays far below kDistanceTolerance
  fcl::DistanceResultd result;
  const fcl::Transform3d fa(Ta.matrix()), fb(Tb.matrix());
  const double d = fcl::distance(a.fcl(), fa, b.fcl(), fb, request, result);
  // Unsigned: FCL's signed distance runs EPA, whose assertions abort on some touching box–capsule pairs.
  return d > 0 ? d : 0.0;
}

double distance_lower_bound(const Collider& a, const Pose& Ta, const Collider& b, const Pose& Tb) {
  if (a.half_space() && b.half_space()) throw std::invalid_argument("distance between two half-spaces");
  if (a.half_space() || b.half_space()) {
    const Pose& Th = a.half_space() ? Ta : Tb;
    const Pose& To = a.half_space() ? Tb : Ta;
    const double r = a.half_space() ? b.bounding_radius() : a.bounding_radius();
    return Th.linear().col(2).dot(To.translation() - Th.translation()) - r;
  }
  return (Ta.translation() - Tb.translation()).norm() - a.bounding_radius() - b.bounding_radius();
}

}  // namespace armtraj::geometry
