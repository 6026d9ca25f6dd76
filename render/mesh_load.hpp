#pragma once
// Mesh files (OBJ, STL, ...) read through assimp into renderer meshes.

#include <Eigen/Core>
#include <string>

#include "render/mesh.hpp"

namespace herbert::render {

/// Every mesh of the file, triangulated and scaled per axis, in the file's frame; normals are
/// the file's or smoothed up to a crease angle. Throws std::runtime_error if unreadable.
MeshData loadMesh(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace herbert::render
