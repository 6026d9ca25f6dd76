#include "render/gl_context.hpp"

#include <GL/osmesa.h>

#include <array>
#include <stdexcept>

namespace herbert::render {

struct GlContext::Impl {
  OSMesaContext context = nullptr;
  std::array<unsigned char, 4> placeholder{};  ///< the 1 x 1 RGBA buffer OSMesa needs bound
};

GlContext::GlContext() : impl_(std::make_unique<Impl>()) {
  // Compatibility profile, 24-bit depth, no stencil or accumulation buffer.
  impl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (impl_->context == nullptr) throw std::runtime_error("OSMesa: cannot create a GL context");
  makeCurrent();
}

GlContext::~GlContext() { OSMesaDestroyContext(impl_->context); }

void GlContext::makeCurrent() {
  if (!OSMesaMakeCurrent(impl_->context, impl_->placeholder.data(), GL_UNSIGNED_BYTE, 1, 1))
    throw std::runtime_error("OSMesa: cannot make the context current");
}

KeepCurrentContext::KeepCurrentContext() : context_(OSMesaGetCurrentContext()) {
  GLint width = 0, height = 0, format = 0;
  if (context_ && OSMesaGetColorBuffer(static_cast<OSMesaContext>(context_), &width, &height, &format, &buffer_)) {
    width_ = width;
    height_ = height;
  }
}

KeepCurrentContext::~KeepCurrentContext() {
  // Every GlContext binds an RGBA byte buffer; null for both releases the thread's context.
  if (context_) OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_, GL_UNSIGNED_BYTE, width_, height_);
  else OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
}

}  // namespace herbert::render
