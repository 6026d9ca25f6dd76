#pragma once
// An 8-bit RGB picture with its first row at the top, written as PNG (libpng): striper
// pictures now, video frames later.

#include <cstdint>
#include <string>
#include <vector>

namespace herbert::render {

struct RgbImage {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> rgb;  ///< (3 x width x height), row 0 at the top

  RgbImage() = default;
  RgbImage(int width, int height, std::uint8_t grey = 255)
      : width_px(width), height_px(height), rgb(static_cast<std::size_t>(width) * height * 3, grey) {}
  void set(int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b);
  /// Copies `other` with its top-left corner at (x, y), clipped.
  void paste(const RgbImage& other, int x, int y);
};

/// Writes the picture; throws std::runtime_error if the file cannot be written.
void writePng(const RgbImage& image, const std::string& path);

}  // namespace herbert::render
