#include "sim/video_recorder.hpp"

#include <cairo.h>
#include <urdf_model/model.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "render/gl_context.hpp"
#include "render/renderer.hpp"
#include "sensors/striper.hpp"
#include "sensors/striper_scene.hpp"
#include "sim/robot_description.hpp"
#include "sim/simulation.hpp"

namespace herbert {
namespace {

constexpr double kPi = std::numbers::pi;

/// Overhead camera height above the floor and the floor width it sees (chosen: the whole 5 m lab).
constexpr double kOverheadHeight_m = 8.0;
constexpr double kOverheadFloorWidth_m = 5.0;
/// The overhead camera slides only when the robot is farther than this from the frame's
/// middle (chosen: a still floor is easier to watch than one that swims with every wobble).
constexpr double kOverheadSlackX_m = 1.0, kOverheadSlackY_m = 0.7;
/// Chase camera, in the robot's frame: where it sits and what it looks at (chosen: behind, off
/// to the right and high enough to see the hand past the body).
const Eigen::Vector3d kChaseEye_m{-1.9, -1.1, 2.4}, kChaseTarget_m{0.8, 0.0, 0.6};
constexpr double kChaseFovX_rad = 60 * kPi / 180;
/// Hand camera: off the robot's right side of the fingertips, a little above them (chosen).
const Eigen::Vector3d kHandEye_m{0.0, -0.45, 0.08};
constexpr double kHandFovX_rad = 50 * kPi / 180;
/// Pixels this close to the current deflection's sheet plane are drawn lit (chosen: a line 3-6 px
/// thick at 1-2 m, which stays red through the video's half-resolution colour).
constexpr double kSheetHalfThickness_m = 0.01;
/// The robot's body in the video (chosen: a saturated blue no world material uses, so it
/// stands out against any floor).
const Eigen::Vector3f kBodyColour{0.15f, 0.35f, 0.90f};

render::Camera lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, double fov_x_rad, int width,
                      int height) {
  render::Camera c;
  const Eigen::Vector3d forward = (target - eye).normalized();
  const Eigen::Vector3d left = Eigen::Vector3d::UnitZ().cross(forward).normalized();
  c.pose.linear().col(0) = forward;
  c.pose.linear().col(1) = left;
  c.pose.linear().col(2) = forward.cross(left);
  c.pose.translation() = eye;
  c.width_px = width;
  c.height_px = height;
  c.fov_x_rad = fov_x_rad;
  c.fov_y_rad = 2 * std::atan(std::tan(fov_x_rad / 2) * height / width);
  c.near_m = 0.05;
  c.far_m = 40;
  return c;
}

/// Text on a translucent panel, white, top-left corner at (x, y); returns the panel's bottom.
double panel(cairo_t* cr, double x, double y, const std::vector<std::string>& lines) {
  constexpr double kSize = 13, kLine = 16, kPad = 5;
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(cr, kSize);
  double width = 0;
  for (const auto& l : lines) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, l.c_str(), &e);
    width = std::max(width, e.x_advance);
  }
  const double height = kLine * static_cast<double>(lines.size()) + 2 * kPad;
  cairo_set_source_rgba(cr, 0, 0, 0, 0.6);
  cairo_rectangle(cr, x, y, width + 2 * kPad, height);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 1, 1, 1);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    cairo_move_to(cr, x + kPad, y + kPad + kLine * static_cast<double>(i + 1) - 4);
    cairo_show_text(cr, lines[i].c_str());
  }
  return y + height;
}

/// One ring as dots round (cx, cy), travel up: sensor i counter-clockwise from just left of
/// straight ahead, evenly spaced (the diagram's spacing, not the mounts'). Red: detected;
/// grey: clear; hollow: dead, blocked or not yet sampled.
template <int N>
void ringDots(cairo_t* cr, double cx, double cy, double radius, const body::IrRingReading<N>& ring) {
  for (int i = 0; i < N; ++i) {
    const double a = (i + 0.5) * 2 * kPi / N;  // from ahead, counter-clockwise
    const double x = cx - radius * std::sin(a), y = cy - radius * std::cos(a);
    const auto& s = ring.sensors[static_cast<std::size_t>(i)];
    cairo_new_sub_path(cr);
    cairo_arc(cr, x, y, 4, 0, 2 * kPi);
    if (s.status != body::SensorStatus::Good) {
      cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
      cairo_set_line_width(cr, 1);
      cairo_stroke(cr);
    } else {
      if (s.detected) cairo_set_source_rgb(cr, 1.0, 0.15, 0.1);
      else cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
      cairo_fill(cr);
    }
  }
}

std::string fixed(double v, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

}  // namespace

std::string_view toString(VideoCamera camera) {
  switch (camera) {
    case VideoCamera::Overhead: return "overhead";
    case VideoCamera::Chase: return "chase";
    case VideoCamera::Hand: return "hand";
    case VideoCamera::Striper: return "striper";
  }
  return "unknown";
}

std::optional<VideoCamera> videoCameraNamed(std::string_view name) {
  for (VideoCamera c : {VideoCamera::Overhead, VideoCamera::Chase, VideoCamera::Hand, VideoCamera::Striper})
    if (toString(c) == name) return c;
  return std::nullopt;
}

std::vector<std::string> videoCameraNames() {
  std::vector<std::string> names;
  for (VideoCamera c : {VideoCamera::Overhead, VideoCamera::Chase, VideoCamera::Hand, VideoCamera::Striper})
    names.emplace_back(toString(c));
  return names;
}

struct VideoRecorder::Impl {
  VideoCamera kind;
  render::VideoEncoder encoder;
  robot::RobotDescription robot;
  sensors::StriperDef striper;  ///< the striper's geometry as built by default
  // Made by begin(), in this order (the renderer needs the context, the scene the renderer).
  std::unique_ptr<render::GlContext> context;
  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<sensors::StriperScene> mirror;
  render::Scene scene;  ///< the mirror's poses with the video's own body colour
  Eigen::Vector2d overhead_centre{0, 0};
  render::Camera camera;
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface{nullptr, cairo_surface_destroy};
  std::int64_t next_frame = 0;

  Impl(const std::string& path, VideoCamera k, const std::string& robot_file, const render::VideoSettings& s)
      : kind(k), encoder(path, s), robot(robot::loadRobot(robot_file)) {}

  ~Impl() {
    if (!context) return;
    // The renderer frees its buffers in whatever context is current: make that its own, then
    // give the thread back.
    const render::KeepCurrentContext keep;
    context->makeCurrent();
    mirror.reset();
    renderer.reset();
  }

  render::Camera cameraFor(const Simulation& sim);
  void drawLaserSheet(const Simulation& sim, const render::Frame& f, std::vector<std::uint8_t>& rgb) const;
  /// The rendered image and its overlays, into the cairo surface.
  void compose(const Simulation& sim, const render::Frame& f, const LoopView& view);
};

render::Camera VideoRecorder::Impl::cameraFor(const Simulation& sim) {
  const int w = encoder.settings().width_px, h = encoder.settings().height_px;
  const robot::PlanarPose base = sim.body().basePose();
  const Eigen::Isometry3d heading =
      Eigen::Translation3d(base.x_m, base.y_m, 0) * Eigen::AngleAxisd(base.yaw_rad, Eigen::Vector3d::UnitZ());
  switch (kind) {
    case VideoCamera::Overhead: {
      const Eigen::Vector2d off = Eigen::Vector2d(base.x_m, base.y_m) - overhead_centre;
      const Eigen::Vector2d slack(kOverheadSlackX_m, kOverheadSlackY_m);
      overhead_centre += off - off.cwiseMax(-slack).cwiseMin(slack);
      render::Camera c;
      // Looking straight down, north (+y) up the image, east (+x) to its right.
      c.pose.linear().col(0) = -Eigen::Vector3d::UnitZ();
      c.pose.linear().col(1) = -Eigen::Vector3d::UnitX();
      c.pose.linear().col(2) = Eigen::Vector3d::UnitY();
      c.pose.translation() << overhead_centre, kOverheadHeight_m;
      c.width_px = w;
      c.height_px = h;
      c.fov_x_rad = 2 * std::atan(kOverheadFloorWidth_m / 2 / kOverheadHeight_m);
      c.fov_y_rad = 2 * std::atan(std::tan(c.fov_x_rad / 2) * h / w);
      c.near_m = 1.0;
      c.far_m = kOverheadHeight_m + 1;
      return c;
    }
    case VideoCamera::Chase:
      return lookAt(heading * kChaseEye_m, heading * kChaseTarget_m, kChaseFovX_rad, w, h);
    case VideoCamera::Hand: {
      const Eigen::Vector3d tips = sim.fingertipCentre();
      render::Camera c = lookAt(tips + heading.linear() * kHandEye_m, tips, kHandFovX_rad, w, h);
      c.near_m = 0.02;
      return c;
    }
    case VideoCamera::Striper: {
      // The striper's own camera (sensors/striper.cpp): its fields of view, full height, as wide
      // as they make it.
      render::Camera c;
      c.pose = sim.body().linkFrame("striper_camera") * Eigen::AngleAxisd(striper.scan_tilt_rad, Eigen::Vector3d::UnitX());
      c.fov_x_rad = striper.fov_across_rad;
      c.fov_y_rad = striper.fov_along_rad;
      c.height_px = h;
      c.width_px = std::min(w, 2 * static_cast<int>(std::lround(h * std::tan(c.fov_x_rad / 2) / std::tan(c.fov_y_rad / 2) / 2)));
      c.near_m = 0.02;
      c.far_m = 40;
      return c;
    }
  }
  return camera;
}

void VideoRecorder::Impl::drawLaserSheet(const Simulation& sim, const render::Frame& f,
                                         std::vector<std::uint8_t>& rgb) const {
  // The deflection being imaged now, as the striper steps it (sensors/striper.hpp); the laser's
  // shadow is not drawn.
  const int rows = vision::kDeflections;
  const double sweeps = (sim.time_s() - striper.phase_s) / striper.sweep_period_s;
  const int row = static_cast<int>(std::floor((sweeps - std::floor(sweeps)) * rows)) % rows;
  const double a = striper.top_declination_rad + striper.sweep_span_rad * row / (rows - 1);
  const Eigen::Isometry3d laser = sim.body().linkFrame("laser_emitter");
  const Eigen::Vector3d normal = laser.linear() * Eigen::Vector3d(std::sin(a), 0, std::cos(a));
  const Eigen::Vector3d along = laser.linear() * Eigen::Vector3d(std::cos(a), 0, -std::sin(a));
  const Eigen::Vector3d side = laser.linear() * Eigen::Vector3d::UnitY();
  const double fan = std::tan(striper.sheet_fan_rad / 2);
  for (std::size_t p = 0; p < f.object.size(); ++p) {
    if (f.object[p] < 0) continue;
    const Eigen::Vector3d d = f.position_m[p].cast<double>() - laser.translation();
    const double forward = along.dot(d);
    if (std::abs(normal.dot(d)) > kSheetHalfThickness_m || forward <= 0 || std::abs(side.dot(d)) > fan * forward)
      continue;
    rgb[3 * p] = 255;
    rgb[3 * p + 1] = 30;
    rgb[3 * p + 2] = 20;
  }
}

void VideoRecorder::Impl::compose(const Simulation& sim, const render::Frame& f, const LoopView& view) {
  cairo_surface_t* s = surface.get();
  cairo_surface_flush(s);
  const int w = encoder.settings().width_px, h = encoder.settings().height_px;
  const int stride = cairo_image_surface_get_stride(s);
  unsigned char* data = cairo_image_surface_get_data(s);
  std::vector<std::uint8_t> rgb = f.colour_rgb;
  if (kind == VideoCamera::Striper) drawLaserSheet(sim, f, rgb);
  // Centred, the frame's bottom row last; black round a narrower image.
  const int left = (w - f.width_px) / 2;
  for (int r = 0; r < h; ++r) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(r) * stride);
    for (int c = 0; c < w; ++c) {
      const int fc = c - left;
      std::uint32_t pixel = 0;
      if (fc >= 0 && fc < f.width_px) {
        const std::size_t i = 3 * f.index(fc, h - 1 - r);
        pixel = static_cast<std::uint32_t>(rgb[i]) << 16 | static_cast<std::uint32_t>(rgb[i + 1]) << 8 | rgb[i + 2];
      }
      row[c] = pixel;
    }
  }
  cairo_surface_mark_dirty(s);

  const std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cairo(cairo_create(s), cairo_destroy);
  cairo_t* cr = cairo.get();
  std::vector<std::string> lines = {"t " + fixed(sim.time_s(), 2) + " s   " + std::string(toString(kind))};
  if (view.in_charge.empty()) lines.emplace_back("every actuator: script");
  for (const InCharge& c : view.in_charge) lines.push_back(c.wire + ": " + (c.module.empty() ? "-" : c.module));
  panel(cr, 8, 8, lines);

  std::string lovp = "LOVP: no sweep yet";
  if (view.last_can)
    lovp = view.last_can->seen ? "LOVP: can at x " + std::to_string(view.last_can->x) + ", y " +
                                     std::to_string(view.last_can->y) + ", disparity " +
                                     std::to_string(view.last_can->disparity)
                               : "LOVP: no can";
  panel(cr, 8, h - 34, {lovp});

  // The rings from above, travel up: bottom ring outside, top ring inside.
  constexpr double kRingPanel = 110;
  const double cx = w - 8 - kRingPanel / 2, cy = 8 + kRingPanel / 2 + 8;
  cairo_set_source_rgba(cr, 0, 0, 0, 0.6);
  cairo_rectangle(cr, w - 8 - kRingPanel, 8, kRingPanel, kRingPanel + 16);
  cairo_fill(cr);
  ringDots(cr, cx, cy, 38, view.readings.ir_bottom);
  ringDots(cr, cx, cy, 24, view.readings.ir_top);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_set_font_size(cr, 10);
  cairo_move_to(cr, w - 8 - kRingPanel + 5, 19);
  cairo_show_text(cr, "IR rings (ahead up)");
  cairo_surface_flush(s);
}

VideoRecorder::VideoRecorder(const std::string& path, VideoCamera camera, const std::string& robot_file,
                             const render::VideoSettings& settings)
    : impl_(std::make_unique<Impl>(path, camera, robot_file, settings)) {}

VideoRecorder::~VideoRecorder() = default;

void VideoRecorder::begin(const Simulation& sim) {
  Impl& s = *impl_;
  const render::KeepCurrentContext keep;  // the striper's, if it was made first
  s.context = std::make_unique<render::GlContext>();
  s.renderer = std::make_unique<render::Renderer>(*s.context);
  s.mirror = std::make_unique<sensors::StriperScene>(*s.renderer, sim, s.robot);
  s.scene = s.mirror->scene();
  const int body = static_cast<int>(s.scene.materials.size());
  render::Material paint = sensors::robotPaint();
  paint.colour_rgb = kBodyColour;
  s.scene.materials.push_back(paint);
  const std::string root = s.robot.model->getRoot()->name;
  for (std::size_t i = 0; i < s.mirror->objects().size(); ++i) {
    const sensors::SceneObject& o = s.mirror->objects()[i];
    if (o.kind == sensors::SceneObject::Kind::RobotLink && o.name == root) s.scene.instances[i].material = body;
  }
  const robot::PlanarPose base = sim.body().basePose();
  s.overhead_centre = {base.x_m, base.y_m};
  s.surface.reset(cairo_image_surface_create(CAIRO_FORMAT_RGB24, s.encoder.settings().width_px,
                                             s.encoder.settings().height_px));
  if (cairo_surface_status(s.surface.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("video: cannot make a cairo surface");
  s.next_frame = 0;
}

void VideoRecorder::afterStep(const Simulation& sim, const LoopView& view) {
  Impl& s = *impl_;
  const double fps = s.encoder.settings().frames_per_s;
  if (sim.time_s() + 0.5 * sim.step_s() < static_cast<double>(s.next_frame) / fps) return;
  const render::KeepCurrentContext keep;
  s.context->makeCurrent();
  // Only the poses change: the video's materials stay.
  const render::Scene& mirrored = s.mirror->update(sim);
  for (std::size_t i = 0; i < mirrored.instances.size(); ++i) s.scene.instances[i].pose = mirrored.instances[i].pose;
  s.camera = s.cameraFor(sim);
  const bool sheet = s.kind == VideoCamera::Striper;
  const render::Frame frame = s.renderer->render(s.scene, s.camera, render::Passes{true, false, sheet});
  // A physics step longer than a frame repeats the image, keeping the video's clock the simulation's.
  s.compose(sim, frame, view);
  cairo_surface_t* image = s.surface.get();
  do {
    s.encoder.addFrame(cairo_image_surface_get_data(image), cairo_image_surface_get_stride(image));
    ++s.next_frame;
  } while (sim.time_s() + 0.5 * sim.step_s() >= static_cast<double>(s.next_frame) / fps);
}

void VideoRecorder::finish() { impl_->encoder.finish(); }

std::int64_t VideoRecorder::frames() const { return impl_->encoder.frames(); }

const render::Camera& VideoRecorder::lastCamera() const { return impl_->camera; }

}  // namespace herbert
