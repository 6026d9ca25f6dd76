#include "render/mesh_load.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <stdexcept>

#include "render/mesh_file.hpp"

namespace herbert::render {
namespace {

/// Normals are averaged across edges sharper than this only (chosen: boxes keep flat faces,
/// 32-sided cylinders come out smooth).
constexpr float kCreaseAngleDeg = 60.0f;

void addNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, const Eigen::Vector3f& scale,
             MeshData& out) {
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
        out.positions.emplace_back(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
        Eigen::Vector3f ns(n.x / scale.x(), n.y / scale.y(), n.z / scale.z());
        out.normals.push_back(ns.normalized());
      }
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) addNode(scene, *node.mChildren[c], transform, scale, out);
}

}  // namespace

MeshData loadMesh(const std::string& path, const Eigen::Vector3d& scale) {
  if (const std::string problem = meshFileProblem(path); !problem.empty()) throw std::runtime_error(problem);
  Assimp::Importer importer;
  importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, kCreaseAngleDeg);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                                                     aiProcess_SortByPType | aiProcess_ValidateDataStructure);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw std::runtime_error(path + ": cannot read mesh: " + importer.GetErrorString());
  MeshData out;
  addNode(*scene, *scene->mRootNode, aiMatrix4x4(), scale.cast<float>(), out);
  return out;
}

}  // namespace herbert::render
