#pragma once
/// @file mesh_file.hpp
/// Triangle meshes from STL, OBJ, DAE (COLLADA) and the other formats Debian's assimp reads. Vertices are taken in
/// metres (STL and OBJ carry no unit; scale a millimetre file by 0.001), times `scale` per axis.
#include <memory>
#include <string>

#include <Eigen/Core>

#include "armtraj/geometry/shape.hpp"

namespace armtraj::io {

/// Reads every triangle of every mesh in the file (node transforms applied). Throws InputError naming the file for a
/// missing or unreadable file, a format assimp cannot read, or a file without triangles.
std::shared_ptr<const geometry::TriangleMesh> load_mesh(const std::string& path,
                                                        const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace armtraj::io
