#pragma once
// `herbert run --video`: a TrialObserver that films the trial. Whenever simulated time reaches
// the next 1/30 s it mirrors the world into the OSMesa renderer (sensors/striper_scene.hpp),
// renders one of four cameras, burns in the overlays (simulated time, the module in charge of
// each actuator wire, which of the 30 body IRs fire, the last LOVP report) with cairo and hands
// the frame to the H.264 encoder (render/video_encoder.hpp). It only reads the simulation, so
// the trace digest is the same with and without it. It renders in its own GL context, made
// current for each frame and the thread's previous context restored after, so the
// light-striper's context on the same thread never notices it.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "render/camera.hpp"
#include "render/video_encoder.hpp"
#include "sim/trial.hpp"

namespace herbert {

/// The cameras a video can be filmed from.
enum class VideoCamera {
  Overhead,  ///< the room from straight above, sliding to keep the robot in the middle of the frame
  Chase,     ///< behind and above the robot, turning with it
  Hand,      ///< the fingers from the robot's right, the arm's plane face on (figure 3-14's view)
  Striper,   ///< the light-striper's camera, scan lines upright, the current laser sheet in red
};
std::string_view toString(VideoCamera camera);  ///< "overhead", "chase", "hand", "striper"
std::optional<VideoCamera> videoCameraNamed(std::string_view name);
std::vector<std::string> videoCameraNames();

class VideoRecorder final : public TrialObserver {
 public:
  /// Opens the video file (throws render::VideoError: file and reason) and loads the robot's
  /// meshes from `robot_file` (throws InputError). Nothing is rendered before begin().
  VideoRecorder(const std::string& path, VideoCamera camera, const std::string& robot_file,
                const render::VideoSettings& settings = {});
  ~VideoRecorder() override;
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  /// Makes the GL context and mirrors the world; throws std::runtime_error without OpenGL.
  void begin(const Simulation& sim) override;
  /// Renders a frame if simulated time has reached the next one.
  void afterStep(const Simulation& sim, const LoopView& view) override;
  /// Finishes the MP4 and puts it in place; throws render::VideoError if it cannot.
  void finish();

  std::int64_t frames() const;
  /// The camera the last frame was rendered from (the image is letterboxed into the video frame
  /// when the camera is narrower, as the striper's is).
  const render::Camera& lastCamera() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace herbert
