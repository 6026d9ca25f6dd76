#pragma once
// Triangle meshes as the renderer takes them: three vertices per triangle, each with a normal,
// in the mesh's own frame (metres). Box and cylinder primitives match the world's shapes
// (sim/world_def.hpp: centred on their pose, a cylinder's axis along z).

#include <Eigen/Core>
#include <vector>

namespace herbert::render {

struct MeshData {
  std::vector<Eigen::Vector3f> positions;  ///< m, (3 x triangles), three per triangle
  std::vector<Eigen::Vector3f> normals;    ///< unit, one per position
  std::size_t triangles() const { return positions.size() / 3; }
};

/// A box of full extents `size_m`, centred on the origin; flat faces.
MeshData boxMesh(const Eigen::Vector3d& size_m);
/// A closed cylinder along z, centred on the origin: smooth side, flat caps.
MeshData cylinderMesh(double radius_m, double height_m, int segments);

}  // namespace herbert::render
