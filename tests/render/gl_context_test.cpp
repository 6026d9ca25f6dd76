// Two OSMesa contexts on one thread: KeepCurrentContext hands the thread back to the context
// that was current before, as the video recorder does for the light-striper.

#include <gtest/gtest.h>

#include <numbers>

#include "render/renderer.hpp"

namespace herbert::render {
namespace {

/// A box of edge `edge_m` 1 m in front of a 64 x 64 camera at the origin looking along +x.
struct BoxView {
  GlContext context;
  Renderer renderer{context};
  Scene scene;
  Camera camera;
  explicit BoxView(double edge_m) {
    scene.materials.push_back(Material{});
    Instance box;
    box.mesh = renderer.addMesh(boxMesh({edge_m, edge_m, edge_m}));
    box.pose.translation() = Eigen::Vector3d(1 + edge_m / 2, 0, 0);
    scene.instances.push_back(box);
    camera.fov_x_rad = camera.fov_y_rad = std::numbers::pi / 3;
    camera.width_px = camera.height_px = 64;
  }
  Frame render() { return renderer.render(scene, camera, Passes{true, false, false}); }
};

TEST(KeepCurrentContext, GivesTheThreadBackToTheContextBefore) {
  // Both contexts name their first mesh alike: drawn in the wrong context, the small box's
  // renderer would draw the large box.
  BoxView small(0.1), large(0.4);
  small.context.makeCurrent();
  const Frame before = small.render();
  {
    const KeepCurrentContext keep;
    large.context.makeCurrent();
    const Frame other = large.render();
    EXPECT_FALSE(other.colour_rgb == before.colour_rgb);
  }
  const Frame after = small.render();  // no makeCurrent: the small box's context is back
  EXPECT_TRUE(after.colour_rgb == before.colour_rgb);
}

}  // namespace
}  // namespace herbert::render
