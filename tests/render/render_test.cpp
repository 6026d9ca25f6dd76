// The OSMesa renderer: buffers against closed-form pinhole geometry.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render/mesh_load.hpp"
#include "render/renderer.hpp"

namespace herbert::render {
namespace {

/// A 0.1 m cube whose near face is 1 m in front of a camera at the origin looking along +x.
struct CubeScene {
  GlContext context;
  Renderer renderer{context};
  Scene scene;
  Camera camera;
  CubeScene() {
    scene.materials.push_back(Material{});
    Instance cube;
    cube.mesh = renderer.addMesh(boxMesh({0.1, 0.1, 0.1}));
    cube.pose.translation() = Eigen::Vector3d(1.05, 0, 0);
    scene.instances.push_back(cube);
    camera.fov_x_rad = camera.fov_y_rad = std::numbers::pi / 3;
    camera.width_px = camera.height_px = 64;
  }
};

TEST(Render, DepthPositionNormalAndObjectOfACube) {
  CubeScene s;
  const Frame f = s.renderer.render(s.scene, s.camera, Passes{true, true, true});
  const std::size_t centre = f.index(32, 32), corner = f.index(0, 0);
  // The pixel centre (32.5, 32.5) looks 0.5 px off axis: depth is the face's x, 1 m (float depth).
  EXPECT_NEAR(f.depth_m[centre], 1.0, 1e-4);
  EXPECT_TRUE(std::isinf(f.depth_m[corner]));
  EXPECT_EQ(f.object[centre], 0);
  EXPECT_EQ(f.object[corner], -1);
  // Where that pixel's ray meets the plane x = 1 (closed form from the pinhole).
  const Eigen::Vector3d ray = s.camera.rayDirection(32.5, 32.5);
  const Eigen::Vector3d expected = ray / ray.x();
  EXPECT_LT((f.position_m[centre].cast<double>() - expected).norm(), 1e-5);
  // The face's normal, turned toward the camera.
  EXPECT_LT((f.normal[centre] - Eigen::Vector3f(-1, 0, 0)).norm(), 1e-5f);
  EXPECT_LT(f.colour_rgb[3 * centre], 250);  // shaded, not the white background
  EXPECT_EQ(f.colour_rgb[3 * corner], 255);
}

TEST(Render, ProjectInvertsRayDirection) {
  Camera c;
  c.pose = Eigen::Translation3d(1, 2, 3) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ());
  c.width_px = 256;
  c.height_px = 200;
  const Eigen::Vector3d point = c.pose.translation() + 2.5 * c.rayDirection(40.25, 170.5);
  const auto p = c.project(point);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x(), 40.25, 1e-9);
  EXPECT_NEAR(p->y(), 170.5, 1e-9);
}

TEST(Render, SameSceneTwiceIsBitIdentical) {
  CubeScene s;
  s.camera.pose = Eigen::Isometry3d(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()));
  const Frame a = s.renderer.render(s.scene, s.camera, Passes{true, true, true});
  const Frame b = s.renderer.render(s.scene, s.camera, Passes{true, true, true});
  EXPECT_EQ(a.colour_rgb, b.colour_rgb);
  EXPECT_EQ(a.depth_m, b.depth_m);
  EXPECT_EQ(a.object, b.object);
}

// The geometry target is not cleared between frames: a pixel the cube covered in one frame and
// nothing covers in the next must read as no object (id -1, zero normal and position), not as
// the cube again. A depth-only frame (the striper's laser view) in between must not disturb it.
TEST(Render, APixelNothingCoversReadsAsNoObjectAfterAFrameThatCoveredIt) {
  CubeScene s;
  Frame f;
  s.renderer.render(s.scene, s.camera, Passes{false, false, true}, f);
  const std::size_t centre = f.index(32, 32);
  ASSERT_EQ(f.object[centre], 0);
  s.renderer.render(s.scene, s.camera, Passes{false, true, false}, f);
  s.scene.instances[0].pose.translation() = Eigen::Vector3d(1.05, 0.5, 0);  // out of the centre's ray
  s.renderer.render(s.scene, s.camera, Passes{false, false, true}, f);
  EXPECT_EQ(f.object[centre], -1);
  EXPECT_EQ(f.normal[centre], Eigen::Vector3f::Zero());
  EXPECT_EQ(f.position_m[centre], Eigen::Vector3f::Zero());
  EXPECT_TRUE(std::isinf(f.depth_m[centre]));
}

// Instances are drawn nearest first, but a pixel's id is its instance's index in the scene: a
// cube at 2 m listed first, half hidden by one at 1 m listed second. Expected on the axis: id 1
// at 0.95 m (the near face); 0.15 m to the side, only the far cube: id 0 at its face, 1.85 m.
TEST(Render, ObjectIdsAreInstanceIndicesWhateverTheDrawOrder) {
  CubeScene s;
  Instance near = s.scene.instances[0];
  near.pose = Eigen::Isometry3d(Eigen::Translation3d(1.0, 0, 0));
  s.scene.instances[0].mesh = s.renderer.addMesh(boxMesh({0.3, 0.3, 0.3}));
  s.scene.instances[0].pose.translation() = Eigen::Vector3d(2.0, 0.1, 0);
  s.scene.instances.push_back(near);
  const Frame f = s.renderer.render(s.scene, s.camera, Passes{false, true, true});
  const std::size_t axis = f.index(32, 32);
  EXPECT_EQ(f.object[axis], 1);
  EXPECT_NEAR(f.depth_m[axis], 0.95, 1e-4);
  const auto side = s.camera.project(Eigen::Vector3d(1.85, 0.15, 0));
  ASSERT_TRUE(side.has_value());
  const std::size_t beside = f.index(static_cast<int>(side->x()), static_cast<int>(side->y()));
  EXPECT_EQ(f.object[beside], 0);
  EXPECT_NEAR(f.depth_m[beside], 1.85, 1e-3);
}

TEST(Render, LoadsAMeshThroughAssimp) {
  const MeshData hand = loadMesh(std::string(HERBERT_SOURCE_DIR) + "/models/meshes/hand.obj");
  EXPECT_GT(hand.triangles(), 10u);
  EXPECT_EQ(hand.positions.size(), hand.normals.size());
  EXPECT_THROW(loadMesh("/nonexistent.obj"), std::runtime_error);
}

}  // namespace
}  // namespace herbert::render
