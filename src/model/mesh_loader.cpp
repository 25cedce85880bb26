#include "model/mesh_loader.h"

#include <filesystem>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>
#include <assimp/Importer.hpp>

namespace tilth::model {

TriangleMesh load_mesh(const std::string& path, const Vec3& scale,
                       const SourceLocation& referenced_from) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(referenced_from, fmt::format("mesh file '{}' does not exist", path));
  Assimp::Importer importer;
  // Why: STL loads as 3 vertices per triangle; corners merge only once normals are
  // stripped (STACK.md).
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_RemoveComponent | aiProcess_JoinIdenticalVertices | aiProcess_Triangulate);
  if (!scene || !scene->mRootNode || scene->mNumMeshes == 0)
    throw InputError({path, 0, 0}, fmt::format("cannot read mesh ({}); named at {}",
                                               importer.GetErrorString(), referenced_from.str()));
  TriangleMesh out;
  out.source = path;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    int base = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      out.vertices.emplace_back(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      out.triangles.push_back({base + static_cast<int>(face.mIndices[0]),
                               base + static_cast<int>(face.mIndices[1]),
                               base + static_cast<int>(face.mIndices[2])});
    }
  }
  if (out.triangles.empty())
    throw InputError({path, 0, 0},
                     fmt::format("mesh has no triangles; named at {}", referenced_from.str()));
  // A negative scale mirrors the mesh: flip the winding so normals stay outward.
  if (scale.x() * scale.y() * scale.z() < 0)
    for (auto& t : out.triangles) std::swap(t[1], t[2]);
  return out;
}

}  // namespace tilth::model
