// The view volume the renderer leaves instances out by: closed-form pinhole geometry, and a
// cube at the image's edge still drawn.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render/renderer.hpp"
#include "render/view_volume.hpp"

namespace herbert::render {
namespace {

/// A 90 x 60 degree camera at the origin looking along +x, seeing 0.1 to 10 m.
Camera wideCamera() {
  Camera c;
  c.fov_x_rad = std::numbers::pi / 2;
  c.fov_y_rad = std::numbers::pi / 3;
  c.near_m = 0.1;
  c.far_m = 10;
  return c;
}

TEST(ViewVolume, KeepsWhatMayBeSeenAndLeavesOutWhatIsPlainlyOutside) {
  const ViewVolume v(wideCamera());
  EXPECT_TRUE(v.mayContain({2, 0, 0}, 0.1));
  EXPECT_FALSE(v.mayContain({-1, 0, 0}, 0.1));   // behind
  EXPECT_FALSE(v.mayContain({11, 0, 0}, 0.1));   // beyond the far plane
  EXPECT_TRUE(v.mayContain({10.05, 0, 0}, 0.1)); // straddles it
  // The left edge is the line y = x (45 degrees): a sphere of 0.1 m centred 0.1 m beyond it,
  // along the plane's normal, touches it and is kept; 0.2 m beyond, it is left out.
  const Eigen::Vector3d edge(2, 2, 0), out = Eigen::Vector3d(-1, 1, 0).normalized();
  EXPECT_TRUE(v.mayContain(edge + 0.1 * out, 0.1));
  EXPECT_FALSE(v.mayContain(edge + 0.2 * out, 0.1));
  // The top edge: z = tan(30 degrees) x.
  const double top = 2 * std::tan(std::numbers::pi / 6);
  EXPECT_TRUE(v.mayContain({2, 0, top + 0.1}, 0.1));
  EXPECT_FALSE(v.mayContain({2, 0, top + 0.5}, 0.1));
}

TEST(ViewVolume, FollowsTheCamerasPose) {
  Camera c = wideCamera();
  c.pose = Eigen::Translation3d(5, 5, 0) * Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ());
  const ViewVolume v(c);
  EXPECT_TRUE(v.mayContain({3, 5, 0}, 0.1));
  EXPECT_FALSE(v.mayContain({7, 5, 0}, 0.1));
}

TEST(ViewVolume, BoundingSphereHoldsEveryVertex) {
  const MeshData box = boxMesh({0.2, 0.4, 0.6});
  const BoundingSphere s = boundingSphere(box);
  EXPECT_LT(s.centre_m.norm(), 1e-9);
  EXPECT_NEAR(s.radius_m, std::sqrt(0.01 + 0.04 + 0.09), 1e-6);
}

TEST(ViewVolume, ACubeAcrossTheImagesEdgeIsStillDrawn) {
  GlContext context;
  Renderer renderer{context};
  Scene scene;
  scene.materials.push_back(Material{});
  Instance cube;
  cube.mesh = renderer.addMesh(boxMesh({0.1, 0.1, 0.1}));
  // Its centre 1 m ahead on the left edge (y = x): half of it is in the image.
  cube.pose.translation() = Eigen::Vector3d(1, 1, 0);
  scene.instances.push_back(cube);
  Camera c = wideCamera();
  c.width_px = c.height_px = 64;
  const Frame f = renderer.render(scene, c, Passes{false, false, true});
  EXPECT_EQ(f.object[f.index(0, 32)], 0);
  EXPECT_EQ(f.object[f.index(63, 32)], -1);
}

}  // namespace
}  // namespace herbert::render
