#pragma once
// Triangle meshes of world objects, read through assimp. loadWorld reads each mesh to check it
// and take its bounds, BuiltWorld to make its Bullet shape; a file is parsed once per process
// (render/mesh_file_cache.hpp).

#include <Eigen/Core>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace herbert::world {

/// Every triangle of a mesh file, in the file's own units (metres, z up, by convention of
/// worlds/README.md), with the transforms of the file's node tree applied.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices_m;
  std::vector<std::array<unsigned, 3>> triangles;  ///< indices into vertices_m
};

/// Why a mesh file cannot be used: not a format or size assimp is trusted with
/// (render/mesh_file.hpp), assimp could not read or validate it, or it holds no triangles.
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads `path`; throws MeshError.
TriangleMesh readTriangleMesh(const std::string& path);

}  // namespace herbert::world
