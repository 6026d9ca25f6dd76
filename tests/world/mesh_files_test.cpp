// Mesh files are parsed once per process (render/mesh_file_cache.hpp): what comes back must be
// what the file holds now, whatever was read before.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "render/mesh_load.hpp"
#include "sim/temp_dir.hpp"
#include "sim/world_mesh.hpp"

namespace herbert {
namespace {

constexpr char kOneTriangle[] = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
constexpr char kTwoTriangles[] = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n";
/// kOneTriangle with its second corner moved: the same size, written within the same clock tick.
constexpr char kOneWiderTriangle[] = "v 0 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\n";

void write(const std::string& path, const char* text) {
  std::ofstream(path) << text;
}

TEST(MeshFiles, ARewrittenFileIsReadAgain) {
  const TempDir dir("herbert-mesh");
  const std::string path = dir / "m.obj";
  write(path, kOneTriangle);
  EXPECT_EQ(world::readTriangleMesh(path).triangles.size(), 1u);
  EXPECT_EQ(render::loadMesh(path).positions.size(), 3u);  // three corners per triangle
  EXPECT_EQ(world::readTriangleMesh(path).triangles.size(), 1u);
  write(path, kTwoTriangles);
  EXPECT_EQ(world::readTriangleMesh(path).triangles.size(), 2u);
  EXPECT_EQ(render::loadMesh(path).positions.size(), 6u);
  write(path, kOneTriangle);
  EXPECT_EQ(render::loadMesh(path).positions[1], Eigen::Vector3f(1, 0, 0));
  write(path, kOneWiderTriangle);
  EXPECT_EQ(render::loadMesh(path).positions[1], Eigen::Vector3f(2, 0, 0));
  EXPECT_EQ(world::readTriangleMesh(path).vertices_m[1], Eigen::Vector3d(2, 0, 0));
}

TEST(MeshFiles, EachReadIsScaledAsAsked) {
  const TempDir dir("herbert-mesh");
  const std::string path = dir / "m.obj";
  write(path, kOneTriangle);
  const render::MeshData unit = render::loadMesh(path);
  const render::MeshData stretched = render::loadMesh(path, {2.0, 3.0, 1.0});
  ASSERT_EQ(stretched.positions.size(), 3u);
  // The corner (1, 0, 0) and (0, 1, 0), scaled per axis: exact in floats.
  EXPECT_EQ(stretched.positions[1], Eigen::Vector3f(2, 0, 0));
  EXPECT_EQ(stretched.positions[2], Eigen::Vector3f(0, 3, 0));
  EXPECT_EQ(render::loadMesh(path).positions[1], unit.positions[1]);  // the cached file is not scaled
  // The triangle lies in z = 0 whatever the scale: its normal stays +z, unit length.
  EXPECT_NEAR(stretched.normals[0].z(), 1.0f, 1e-6f);
}

TEST(MeshFiles, AFileThatGoesMissingIsAnError) {
  const TempDir dir("herbert-mesh");
  const std::string path = dir / "m.obj";
  write(path, kOneTriangle);
  EXPECT_EQ(world::readTriangleMesh(path).triangles.size(), 1u);
  std::filesystem::remove(path);
  EXPECT_THROW(world::readTriangleMesh(path), world::MeshError);
  EXPECT_THROW(render::loadMesh(path), std::runtime_error);
}

}  // namespace
}  // namespace herbert
