#pragma once
// Herbert's laser light-striper (report 4.1, figures 4-2, 4-3, 4-6, 4-7). A HeNe laser's
// 90-degree sheet, stepped by a mirror through 32 declinations per 1.1 s sweep, is watched by a
// camera below and beside it, tilted 20 degrees down and rolled so its 256 scan lines run from
// the image bottom to its top. For each deflection and scan line an 8-bit timer counts pixels
// from the start of the line to the first narrow bright spot: its disparity (larger = closer).
//
// A point of the scene is bright when it lies in the sheet, is seen by the laser (so vertical
// edges cast the one-sided shadow of figure 4-7), and returns enough light: reflectance at
// 633 nm less the specular share, the laser's incidence, both distances, and the interference
// filter that dims the image centre (figure 4-3). Specular surfaces mirroring a lamp give narrow
// highlights that every deflection sees at the same pixel: the constant-disparity streaks of
// figure 4-6. Too far, dark, specular and steep surfaces give nothing.
//
// How (shared/bullet-notes.md, "OSMesa"): positions, normals and object ids are rendered from
// the camera, and a depth map from the laser, at most once per short interval (StriperDef::
// views_interval_deflections) and only when something has moved relative to the camera. Each
// rendered point is kept in the frame of the object it lies on, so at every deflection's own
// time it is carried to where its object is then (the robot turning or driving, the arm
// swinging, a can falling); that deflection's sheet, from the laser as it is then, is met with
// every scan line's points, and the stripe found is projected into the camera as it is then.
// Only what is visible (and the laser's shadows) is as at the last render. The camera is
// rendered a margin wider than its field, so a turn within the interval loses no scan lines.

#include <array>
#include <cstdint>
#include <memory>
#include <numbers>
#include <optional>
#include <utility>

#include "controller/vision/disparity_line.hpp"
#include "sensors/striper_scene.hpp"
#include "sim/simulation.hpp"

namespace herbert::sensors {

inline constexpr double kDeg = std::numbers::pi / 180.0;

struct StriperDef {
  double sweep_period_s = 1.1;             ///< one full sweep (4.1)
  double phase_s = 0.0;                    ///< simulated time of sweep 0's first deflection
  double sheet_fan_rad = 90 * kDeg;        ///< width of the laser sheet (4.1)
  double top_declination_rad = 10 * kDeg; ///< the top deflection, below horizontal (chosen: clears a bench can at 3 m)
  double sweep_span_rad = 58 * kDeg;       ///< top to bottom deflection: "almost 60 degrees" (4.1)
  double fov_across_rad = 60 * kDeg;       ///< across the scan lines: "60 degrees wide" (4.1)
  double fov_along_rad = 75 * kDeg;        ///< along each scan line (4.1)
  int pixels_per_line = 256;               ///< the 8-bit timer's range (4.1)
  /// The scan lines are tipped this much (chosen): the narrow isolation band on the side away
  /// from the shadow (figure 4-7, right).
  double scan_tilt_rad = 2 * kDeg;
  /// A matte surface of reference reflectance facing the sensor returns a spot just bright enough
  /// at this range (chosen: an aluminium can 6 ft away returns 6 to 9 of its 9 px, near the "at
  /// least 8 pixels" of 4.2; white walls return to about this range, as behind figure 4-6's bench).
  double max_range_m = 3.5;
  double reference_reflectance = 0.8;      ///< white paper (chosen)
  /// Surfaces seen more obliquely than this from their normal return nothing (chosen: "a steep
  /// angle relative to the camera's line of sight", 4.2).
  double max_view_angle_rad = 80 * kDeg;
  double laser_wavelength_nm = 632.8;      ///< HeNe (4.1)
  double filter_centre_nm = 650.0;         ///< Oriel interference filter (4.1)
  double filter_width_nm = 70.0;           ///< its pass band, full width at half maximum (4.1)
  double filter_index = 2.0;               ///< effective index: how fast the band shifts off axis (chosen)
  /// A lamp mirrored by a perfect mirror is this many times the detection threshold (chosen).
  double lamp_highlight_gain = 20.0;
  double highlight_shininess = 300.0;      ///< Phong exponent of the specular lobe (chosen)
  /// The timer's "skinny line" circuit: brighter runs along the scan line longer than this are
  /// ambient light, not a spot (chosen; 4.1).
  int narrow_spot_px = 4;
  /// The views are rendered again at most once per this many deflections (chosen: 8, 0.275 s, in
  /// which the base turns at most 6.2 degrees and drives 69 mm; 4 cost a third more striper
  /// time for 1-2% more agreement with a render per deflection), and only when the camera has
  /// moved relative to some object, in that object's frame, by more than the tolerances since
  /// the last render (chosen: 1 cm or 1 degree, where what is hidden behind an edge changes by
  /// a pixel or two; smaller motions, such as the parked servos' hunting, are followed exactly
  /// by the rendered points themselves and need no render).
  int views_interval_deflections = 8;
  double motion_tolerance_m = 0.01;
  double motion_tolerance_rad = 1 * kDeg;
  /// Extra columns rendered on each side of the camera's field (chosen: 32 px, 7.5 degrees,
  /// more than the base turns in views_interval_deflections).
  int view_margin_px = 32;
  int shadow_map_width_px = 384;           ///< the laser's depth map (chosen: 9 mm at 2 m)
  int shadow_map_height_px = 256;
};

/// One sweep with where each reading came from (tests and pictures).
struct StriperSweep {
  vision::DisparityImage image;
  /// Scene instance (StriperScene::objects) whose spot each reading is; -1 none.
  std::array<std::array<std::int32_t, vision::kScanLines>, vision::kDeflections> object{};
  /// Whether the reading is a lamp's highlight rather than the laser.
  std::array<std::array<bool, vision::kScanLines>, vision::kDeflections> highlight{};
};

class LightStriper {
 public:
  /// Mirrors `sim`'s world (built from `robot`; both must outlive the striper) in its own OSMesa
  /// context, made at the first render: the geometry (declination, triangulate, pixelOf,
  /// sheetOnVertical) needs none. That first render throws std::runtime_error without OpenGL
  /// or a readable mesh.
  LightStriper(const Simulation& sim, const robot::RobotDescription& robot, const StriperDef& def = {});
  ~LightStriper();
  LightStriper(const LightStriper&) = delete;
  LightStriper& operator=(const LightStriper&) = delete;

  const StriperDef& def() const { return def_; }
  /// Makes the context and mirrors the world now, not at the first render: a trial that will
  /// sweep pays for it, and meets its errors, while it is being built.
  void openContext() { gl(); }
  /// Whether the context has been made (tests: a striper used for its geometry alone has none).
  bool hasContext() const { return gl_ != nullptr; }
  /// Simulated time (s) at which the next deflection is imaged.
  double nextDeflectionTime() const;
  /// Images the next deflection from the simulation as it is now (step it to
  /// nextDeflectionTime() first). The line goes to the vision processors. Meant to be called
  /// once each time the stepping loop's clock reaches nextDeflectionTime(): a fraction of a
  /// millisecond, plus a render at most once per views_interval_deflections while things move.
  vision::DisparityLine deflect(const Simulation& sim);
  /// The last complete sweep, if any.
  const std::optional<StriperSweep>& lastSweep() const { return last_; }
  /// Declination (rad below the laser frame's horizontal) of deflection `row`.
  double declination(int row) const;
  /// The world point a reading stands for, as the robot is now (figure 4-12, z(A, s)): the
  /// ray of pixel `disparity` on scan line `x` met with deflection `row`'s sheet. Nothing for
  /// no return or a ray parallel to the sheet.
  std::optional<Eigen::Vector3d> triangulate(const Simulation& sim, int row, int x, int disparity) const;
  /// Where deflection `row`'s sheet, from the laser as it is now, meets the vertical line through
  /// world point (x, y): the inverse of triangulate for a post. Nothing for a sheet parallel to it.
  std::optional<Eigen::Vector3d> sheetOnVertical(const Simulation& sim, int row, const Eigen::Vector2d& xy) const;
  /// The pixel (scan line, disparity) at which the camera as it is now sees world point `p`;
  /// nothing outside the image or behind the camera.
  std::optional<std::pair<int, int>> pixelOf(const Simulation& sim, const Eigen::Vector3d& p) const;

  const StriperScene& scene() const;
  /// A shaded colour picture from the striper's camera as the simulation is now (the scene's
  /// composition, figure 4-11); row 0 at the bottom, as render::Frame has it.
  render::Frame cameraView(const Simulation& sim);
  /// How many times the camera and laser views have been rendered (for the benchmark).
  long renders() const { return renders_; }

 private:
  struct Gl;
  struct Views;
  Gl& gl() const;
  void renderViews(const Simulation& sim);
  render::Camera cameraNow(const Simulation& sim) const;
  /// The unit normal of deflection `row`'s sheet in the world, as the laser is now.
  Eigen::Vector3d sheetNormal(const Eigen::Isometry3d& laser, int row) const;
  bool viewsStale() const;

  StriperDef def_;
  const Simulation& sim_;
  const robot::RobotDescription& robot_;
  mutable std::unique_ptr<Gl> gl_;  ///< built by gl() at the first render
  std::unique_ptr<Views> views_;
  std::uint32_t sweep_ = 0;
  int row_ = 0;
  long renders_ = 0;
  int views_age_ = -1;  ///< deflections imaged since the last render; -1 before the first
  StriperSweep current_;
  std::optional<StriperSweep> last_;
};

}  // namespace herbert::sensors
