#pragma once
// Counting a PNG's pixels by colour (cairo), for the tests of drawn figures.

#include <cairo.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace herbert::test_support {

/// The number of pixels (8-bit r, g, b) of the PNG for which `keep(r, g, b)` holds; throws
/// std::runtime_error if the file is not a PNG.
template <class Keep>
int countPixels(const std::filesystem::path& png, Keep keep) {
  const std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> s(
      cairo_image_surface_create_from_png(png.string().c_str()), cairo_surface_destroy);
  if (cairo_surface_status(s.get()) != CAIRO_STATUS_SUCCESS) throw std::runtime_error(png.string() + ": not a PNG");
  const int w = cairo_image_surface_get_width(s.get()), h = cairo_image_surface_get_height(s.get());
  const int stride = cairo_image_surface_get_stride(s.get());
  const unsigned char* data = cairo_image_surface_get_data(s.get());
  int n = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint32_t p = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride)[x];
      n += keep(static_cast<int>(p >> 16 & 255), static_cast<int>(p >> 8 & 255), static_cast<int>(p & 255)) ? 1 : 0;
    }
  return n;
}

}  // namespace herbert::test_support
