#pragma once
// An OSMesa off-screen OpenGL context (llvmpipe on the CPU): no display, no GPU. Rendering goes
// to framebuffer objects (renderer.hpp); the context's own buffer is a 1 x 1 placeholder.
// One context per thread that renders; it is made current on construction.

#include <memory>

namespace herbert::render {

class GlContext {
 public:
  /// Throws std::runtime_error when OSMesa cannot make a context.
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Makes this context current on the calling thread.
  void makeCurrent();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace herbert::render
