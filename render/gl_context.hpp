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

/// Notes which context is current on this thread (none included) and makes it current again
/// when it goes, so that one renderer can borrow the thread without disturbing another's: the
/// video recorder renders beside the light-striper, whose renderer keeps using (and at the end
/// frees its buffers in) whatever context is current.
class KeepCurrentContext {
 public:
  KeepCurrentContext();
  ~KeepCurrentContext();
  KeepCurrentContext(const KeepCurrentContext&) = delete;
  KeepCurrentContext& operator=(const KeepCurrentContext&) = delete;

 private:
  void* context_ = nullptr;  ///< the OSMesa context, null for none
  void* buffer_ = nullptr;   ///< its bound colour buffer
  int width_ = 0, height_ = 0;
};

}  // namespace herbert::render
