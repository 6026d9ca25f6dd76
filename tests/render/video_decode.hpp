#pragma once
// Reads an MP4 back through libavformat/libavcodec, as a player would: its video stream's
// codec, size and rate, how many frames decode, and the RGB pixels of the frames asked for.

#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace herbert::test_support {

struct DecodedVideo {
  std::string codec;  ///< libavcodec's name of the stream's codec, "h264" for H.264
  int width_px = 0, height_px = 0;
  double frames_per_s = 0.0;
  int frames = 0;     ///< frames that decoded
  /// The frames asked for by index: RGB, 3 bytes a pixel, top row first.
  std::vector<std::pair<int, std::vector<std::uint8_t>>> kept;
  const std::vector<std::uint8_t>& frame(int index) const;
};

/// Throws std::runtime_error if the file does not open or has no video stream.
DecodedVideo decodeVideo(const std::string& path, const std::set<int>& keep = {});

}  // namespace herbert::test_support
