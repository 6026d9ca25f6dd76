#pragma once
// Draws a Scene from a Camera into off-screen buffers and reads back what Passes asks for:
// shaded colour, depth, and per pixel the world position, normal and object id (one raster pass
// into a float and an 8-bit colour attachment and depth; positions from depth and the pixel's
// ray). Meshes are uploaded once (VBOs) and drawn by instance, leaving out those wholly outside
// the camera's view (render/view_volume.hpp). Needs a current GlContext for its whole life.

#include <memory>

#include "render/camera.hpp"
#include "render/frame.hpp"
#include "render/gl_context.hpp"
#include "render/mesh.hpp"
#include "render/scene.hpp"

namespace herbert::render {

class Renderer {
 public:
  /// Compiles the shaders; throws std::runtime_error if GL lacks what they need.
  explicit Renderer(GlContext& context);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Uploads a mesh; returns the id instances name it by.
  int addMesh(const MeshData& mesh);

  /// One frame. Same scene and camera give bit-identical buffers.
  Frame render(const Scene& scene, const Camera& camera, const Passes& passes);
  /// The same into `frame`, reusing its buffers: no allocation when the size is unchanged.
  void render(const Scene& scene, const Camera& camera, const Passes& passes, Frame& frame);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace herbert::render
