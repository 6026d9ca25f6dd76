#include "render/mesh_load.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <stdexcept>

#include "render/mesh_file.hpp"
#include "render/mesh_file_cache.hpp"

namespace herbert::render {
namespace {

/// Normals are averaged across edges sharper than this only (chosen: boxes keep flat faces,
/// 32-sided cylinders come out smooth).
constexpr float kCreaseAngleDeg = 60.0f;

/// Appends the triangles of `node` and its children in the file's frame and units: positions
/// moved by the accumulated node transform, normals by its inverse transpose, normalised.
void addNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, MeshData& out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  aiMatrix3x3 rotation(transform);
  rotation.Inverse().Transpose();
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
      for (unsigned k = 0; k < 3; ++k) {
        const aiVector3D p = transform * mesh.mVertices[face.mIndices[k]];
        aiVector3D n = rotation * mesh.mNormals[face.mIndices[k]];
        n.Normalize();
        out.positions.emplace_back(p.x, p.y, p.z);
        out.normals.emplace_back(n.x, n.y, n.z);
      }
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) addNode(scene, *node.mChildren[c], transform, out);
}

MeshData importMesh(const std::string& path) {
  Assimp::Importer importer;
  importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, kCreaseAngleDeg);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                                                     aiProcess_SortByPType | aiProcess_ValidateDataStructure);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw std::runtime_error(path + ": cannot read mesh: " + importer.GetErrorString());
  MeshData out;
  addNode(*scene, *scene->mRootNode, aiMatrix4x4(), out);
  return out;
}

}  // namespace

MeshData loadMesh(const std::string& path, const Eigen::Vector3d& scale) {
  if (const std::string problem = meshFileProblem(path); !problem.empty()) throw std::runtime_error(problem);
  static MeshFileCache<MeshData> files;
  const MeshData& file = files.get(path, importMesh);
  const Eigen::Vector3f s = scale.cast<float>();
  MeshData out;
  out.positions.reserve(file.positions.size());
  out.normals.reserve(file.normals.size());
  for (const Eigen::Vector3f& p : file.positions) out.positions.push_back(p.cwiseProduct(s));
  // A normal scales by the inverse of the scale, then back to unit length.
  for (const Eigen::Vector3f& n : file.normals) out.normals.push_back(n.cwiseQuotient(s).normalized());
  return out;
}

}  // namespace herbert::render
