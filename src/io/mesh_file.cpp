#include "armtraj/io/mesh_file.hpp"

#include <filesystem>
#include <system_error>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>
#include <assimp/Importer.hpp>

#include "armtraj/io/error.hpp"

namespace armtraj::io {

namespace {
/// Appends the triangles of `node` and its children, each vertex through the node's accumulated transform.
void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, const Eigen::Vector3d& scale,
             geometry::TriangleMesh& out) {
  const aiMatrix4x4 T = parent * node.mTransformation;
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& m = *scene.mMeshes[node.mMeshes[i]];
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned v = 0; v < m.mNumVertices; ++v) {
      const aiVector3D p = T * m.mVertices[v];
      out.vertices.emplace_back(scale.x() * p.x, scale.y() * p.y, scale.z() * p.z);
    }
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      const aiFace& face = m.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
      out.triangles.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], T, scale, out);
}
}  // namespace

std::shared_ptr<const geometry::TriangleMesh> load_mesh(const std::string& path, const Eigen::Vector3d& scale) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(fmt::format("{}: mesh file not found (or not a regular file)", path));
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode)
    throw InputError(
        fmt::format("{}: cannot read the mesh ({}), expected STL, OBJ or DAE", path, importer.GetErrorString()));
  auto mesh = std::make_shared<geometry::TriangleMesh>();
  collect(*scene, *scene->mRootNode, aiMatrix4x4(), scale, *mesh);
  if (mesh->triangles.empty())
    throw InputError(fmt::format("{}: the mesh has no triangles, expected at least one", path));
  return mesh;
}

}  // namespace armtraj::io
