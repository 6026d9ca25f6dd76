#pragma once
// What one render reads back, each buffer (width x height) row-major from the image's bottom
// row (row r, column c at index r * width + c), or empty when not asked for.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace herbert::render {

/// Which buffers to read back (the raster costs the same; the read-back does not).
struct Passes {
  bool colour = false;    ///< shaded RGB, for pictures and videos
  bool depth = false;     ///< forward distance along the optical axis (m)
  bool geometry = false;  ///< world position, world normal, object id
};

struct Frame {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> colour_rgb;       ///< (3 x pixels), 0..255
  std::vector<float> depth_m;                 ///< forward distance, +infinity where nothing
  std::vector<Eigen::Vector3f> position_m;    ///< world point seen by the pixel's centre
  std::vector<Eigen::Vector3f> normal;        ///< world, unit, turned toward the camera
  std::vector<std::int32_t> object;           ///< instance index, -1 where nothing
  std::size_t index(int column, int row) const { return static_cast<std::size_t>(row) * width_px + column; }
};

}  // namespace herbert::render
