#include "sim/world_mesh.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "render/mesh_file.hpp"
#include "render/mesh_file_cache.hpp"

namespace herbert::world {
namespace {

/// Appends the triangles of `node` and its children, each vertex moved by the accumulated
/// node transform (assimp matrices are row-major with the translation in the last column).
void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, TriangleMesh& out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
    const auto first = static_cast<unsigned>(out.vertices_m.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out.vertices_m.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices == 3)
        out.triangles.push_back({first + face.mIndices[0], first + face.mIndices[1], first + face.mIndices[2]});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], transform, out);
}

TriangleMesh importTriangleMesh(const std::string& path) {
  Assimp::Importer importer;
  // ValidateDataStructure makes assimp refuse a scene whose face indices run past its vertices.
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_ValidateDataStructure);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw MeshError("cannot read the mesh '" + path + "' (assimp: " + importer.GetErrorString() + ")");
  TriangleMesh mesh;
  collect(*scene, *scene->mRootNode, aiMatrix4x4(), mesh);
  if (mesh.triangles.empty()) throw MeshError("the mesh '" + path + "' holds no triangles");
  // OBJ numbers are read as floats: "1e39" becomes infinity and "nan" NaN, which Bullet would
  // take into its bounding volume tree.
  for (const Eigen::Vector3d& v : mesh.vertices_m)
    if (!v.allFinite()) throw MeshError("the mesh '" + path + "' has a vertex that is not a finite number");
  return mesh;
}

}  // namespace

TriangleMesh readTriangleMesh(const std::string& path) {
  if (const std::string problem = render::meshFileProblem(path); !problem.empty()) throw MeshError(problem);
  static render::MeshFileCache<TriangleMesh> files;
  return files.get(path, importTriangleMesh);
}

}  // namespace herbert::world
