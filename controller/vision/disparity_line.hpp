#pragma once
// What the light-striper hands the vision processors (report 4.1): one line per mirror
// deflection, 256 raw disparities, the top deflection first. Plain data: the simulator fills
// it (sensors/striper.hpp), the LOVP chain (lovp_chain.hpp) reads it.

#include <array>
#include <cstdint>

namespace herbert::vision {

/// Scan lines per camera frame: one disparity reading each, the image's x (4.1).
inline constexpr int kScanLines = 256;
/// Mirror deflections per sweep: the image's lines, y = 0 the top one (4.1).
inline constexpr int kDeflections = 32;
/// The 8-bit timer ran to its end: no bright spot on the scan line.
inline constexpr std::uint8_t kNoReturn = 255;
/// Figure 4-6 restores the true aspect ratio by stretching the image this much vertically.
inline constexpr int kVerticalStretch = 8;

/// One deflection: for each scan line (x, left to right) the pixel count from the start of the
/// line (the image's bottom) to the first narrow bright spot; larger = closer.
struct DisparityLine {
  std::uint32_t sweep = 0;  ///< counts sweeps from 0
  int row = 0;              ///< deflection, 0 (top) .. kDeflections - 1
  std::array<std::uint8_t, kScanLines> disparity{};
};

/// A whole sweep, row-major: disparity[row][x].
struct DisparityImage {
  std::uint32_t sweep = 0;
  std::array<std::array<std::uint8_t, kScanLines>, kDeflections> disparity{};
};

}  // namespace herbert::vision
