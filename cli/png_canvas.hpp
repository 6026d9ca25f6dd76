#pragma once
// A white cairo picture that ends as a PNG file, and its text: what every picture command draws with.

#include <cairo.h>

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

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

/// Black sans-serif text with its baseline starting at (x, y).
inline void text(cairo_t* cr, double x, double y, const std::string& s, double size = 13) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, s.c_str());
}

}  // namespace herbert::cli
