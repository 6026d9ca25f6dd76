#pragma once
// Writes frames to an H.264 MP4 through Debian's ffmpeg libraries (libavformat, libavcodec,
// libswscale). Frames come in as 8-bit BGRX rows from the image's top (cairo's RGB24 layout on
// a little-endian machine), are converted to YUV 4:2:0 and encoded at a constant frame rate.
// The file is written under `<path>.partial` and renamed into place by finish(), so a run that
// fails part-way leaves no half-written video. Knows nothing of the simulation.

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

namespace herbert::render {

struct VideoSettings {
  int width_px = 640;   ///< even
  int height_px = 480;  ///< even
  int frames_per_s = 30;
  /// x264's constant rate factor (chosen: 23 is its default, visually clean for flat-shaded scenes).
  int crf = 23;
};

/// The output cannot be opened or written, or no H.264 encoder is available.
class VideoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class VideoEncoder {
 public:
  /// Opens `<path>.partial` and the encoder; throws VideoError naming the file and the reason.
  VideoEncoder(const std::string& path, const VideoSettings& settings);
  /// Removes the temporary unless finish() succeeded.
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  const VideoSettings& settings() const { return settings_; }
  /// Encodes the next frame: height_px rows of width_px BGRX pixels, `stride_bytes` apart, top
  /// row first. Throws VideoError if encoding or writing fails.
  void addFrame(const std::uint8_t* bgrx, int stride_bytes);
  /// Frames given so far.
  std::int64_t frames() const { return frames_; }
  /// Flushes the encoder, writes the MP4 index and renames the file into place.
  void finish();

 private:
  struct Impl;
  VideoSettings settings_;
  std::unique_ptr<Impl> impl_;
  std::int64_t frames_ = 0;
};

}  // namespace herbert::render
