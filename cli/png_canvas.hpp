#pragma once
// A white cairo picture that ends as a PNG file: what every picture command draws on.

#include <cairo.h>

#include <filesystem>
#include <memory>
#include <stdexcept>

namespace herbert::cli {

struct PngCanvas {
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface;
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr;
  PngCanvas(int w, int h)
      : surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h), cairo_surface_destroy),
        cr(cairo_create(surface.get()), cairo_destroy) {
    cairo_set_source_rgb(cr.get(), 1, 1, 1);
    cairo_paint(cr.get());
  }
  cairo_t* operator*() const { return cr.get(); }
  /// Throws std::runtime_error naming the file if it cannot be written.
  void write(const std::filesystem::path& path) const {
    if (cairo_surface_write_to_png(surface.get(), path.string().c_str()) != CAIRO_STATUS_SUCCESS)
      throw std::runtime_error(path.string() + ": cannot be written");
  }
};

}  // namespace herbert::cli
