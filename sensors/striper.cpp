#include "sensors/striper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "render/gl_context.hpp"
#include "render/renderer.hpp"

namespace herbert::sensors {
namespace {

/// Neighbouring pixels of a scan line farther apart than this (m) straddle a depth jump: the
/// sheet is not looked for between them (chosen: a can's curvature at 0.5 m is under 5 mm).
constexpr float kMaxPixelGapM = 0.03f;
/// The laser's depth map reaches this far beyond the sweep on each side (chosen).
constexpr double kShadowMarginRad = 4 * kDeg;
/// Its width: the sheet's 90 degrees seen along the sweep's mean declination need 98 (chosen 100).
constexpr double kShadowFovXRad = 100 * kDeg;
/// Depth-map bias: a constant and a multiple of a texel's depth change on a slope (chosen).
constexpr double kShadowBiasM = 0.01;
constexpr double kShadowSlopeBias = 1.5;
constexpr double kMaxShadowSlope = 10.0;

/// The interference filter's transmission at the laser's wavelength for light arriving at
/// `angle_rad` off the optical axis (figure 4-3): the pass band shifts to shorter wavelengths as
/// lambda_c sqrt(1 - (sin(angle) / n)^2); a Gaussian band of the given width.
double filterTransmission(const StriperDef& d, double angle_rad) {
  const double s = std::sin(angle_rad) / d.filter_index;
  const double centre = d.filter_centre_nm * std::sqrt(1 - s * s);
  const double off = (d.laser_wavelength_nm - centre) / d.filter_width_nm;
  return std::exp(-4 * std::log(2.0) * off * off);
}

/// Diffuse share of a surface's reflectance (chosen: a finish keeps most of its diffuse body
/// until it is nearly a mirror, so painted cans at specularity 0.85 still return and a mirror
/// at 1 does not).
double diffuseShare(double specularity) { return 1 - std::pow(specularity, 8); }

/// A lamp's glare below this is left out of a pixel's sum (chosen): a sum that matters is 1 or
/// more, whose double cannot hold a part below 1e-16 of it, so the result is the same.
constexpr double kNegligibleGlare = 1e-30;

/// The first glare test's slack on the squared least lobe: float rounding (about 1e-6 of the
/// cosines) must never fail a pixel the exact double test passes.
constexpr float kLobeSlack = 1e-3f;

/// The first glare test of one frame row, its pixels side by side (scratch, reused).
struct GlareLanes {
  std::vector<float> x, y, z;     ///< the point
  std::vector<float> mx, my, mz;  ///< the eye's direction mirrored in the surface there
  std::vector<float> least2;      ///< the material's least lobe squared, less kLobeSlack; +inf: none
  std::vector<float> ex, ey, ez, length;  ///< toward the eye
  std::vector<float> twice;               ///< twice the normal's cosine to the eye
  std::vector<std::int32_t> any;
};

/// For every pixel of frame row `row`, whether some lamp (at lx, ly, lz) might lie within its
/// material's least lobe (a cosine, `least2_of` per instance as in GlareLanes::least2) of the
/// eye's direction mirrored in the surface: (m.L)^2 >= least^2 |L|^2 with m.L > 0, in float and
/// with kLobeSlack, so it holds wherever the exact test does (which also asks n.L > 0). The
/// lamps are the outer loop and the pixels the inner, so the compiler tests four pixels at once.
void mayGlare(const render::Frame& f, int row, const Eigen::Vector3f& eye, const std::vector<float>& least2_of,
              const std::vector<float>& lx, const std::vector<float>& ly, const std::vector<float>& lz, GlareLanes& g,
              std::uint8_t* out) {
  const auto w = static_cast<std::size_t>(f.width_px);
  for (auto* lane : {&g.x, &g.y, &g.z, &g.mx, &g.my, &g.mz, &g.least2, &g.ex, &g.ey, &g.ez, &g.length, &g.twice})
    lane->resize(w);
  g.any.assign(w, 0);
  for (std::size_t c = 0; c < w; ++c) {
    const std::size_t p = f.index(static_cast<int>(c), row);
    g.x[c] = f.position_m[p].x();
    g.y[c] = f.position_m[p].y();
    g.z[c] = f.position_m[p].z();
    g.mx[c] = f.normal[p].x();  // the normal, until it is mirrored below
    g.my[c] = f.normal[p].y();
    g.mz[c] = f.normal[p].z();
    g.least2[c] = f.object[p] < 0 ? std::numeric_limits<float>::infinity() : least2_of[static_cast<std::size_t>(f.object[p])];
  }
  // The eye's direction, mirrored: Eigen's arrays run it four pixels at a time (roots included).
  using Lanes = Eigen::Map<Eigen::ArrayXf>;
  const auto lanes = [&](std::vector<float>& v) { return Lanes(v.data(), static_cast<Eigen::Index>(w)); };
  Lanes ex = lanes(g.ex), ey = lanes(g.ey), ez = lanes(g.ez), length = lanes(g.length), twice = lanes(g.twice);
  Lanes mx = lanes(g.mx), my = lanes(g.my), mz = lanes(g.mz);
  ex = eye.x() - lanes(g.x);
  ey = eye.y() - lanes(g.y);
  ez = eye.z() - lanes(g.z);
  length = (ex * ex + ey * ey + ez * ez).sqrt();
  ex /= length;
  ey /= length;
  ez /= length;
  twice = 2 * (mx * ex + my * ey + mz * ez);
  mx = twice * mx - ex;
  my = twice * my - ey;
  mz = twice * mz - ez;
  for (std::size_t k = 0; k < lx.size(); ++k) {
    const float at_x = lx[k], at_y = ly[k], at_z = lz[k];
    for (std::size_t c = 0; c < w; ++c) {
      const float dx = at_x - g.x[c], dy = at_y - g.y[c], dz = at_z - g.z[c];
      const float ml = g.mx[c] * dx + g.my[c] * dy + g.mz[c] * dz;
      g.any[c] |= static_cast<int>(ml > 0) & static_cast<int>(ml * ml >= g.least2[c] * (dx * dx + dy * dy + dz * dz));
    }
  }
  for (std::size_t c = 0; c < w; ++c) out[c] = static_cast<std::uint8_t>(g.any[c] != 0);
}

/// A run's pieces span at most this many steps between neighbouring pixels (chosen: a test of
/// a piece's bounds costs about what two of its steps do, and most pieces are clear of a sheet).
constexpr int kRunSteps = 16;

/// A deflection's sheet in one instance's frame, in double for sheetClear: the float plane
/// deflect measures distances with, n.x x + n.y y + n.z z + w, and the magnitudes of its terms.
struct SheetBound {
  Eigen::Vector3d normal, magnitude;  ///< n and |n|
  double offset = 0, offset_magnitude = 0;  ///< w and |w|
  explicit SheetBound(const Eigen::Vector4f& plane)
      : normal(plane.head<3>().cast<double>()),
        magnitude(normal.cwiseAbs()),
        offset(plane.w()),
        offset_magnitude(std::abs(offset)) {}
};

/// Whether every point in the box `centre` +- `half` (an object's frame) lies strictly on one
/// side of the sheet as deflect computes it, in float. Exactly, over the box, the plane is its
/// value at the centre plus or minus |n| times the half extents; the float sum is off from it by
/// under 2.4e-7 (4 units of 2^-24) of its terms' magnitudes, so with a margin of 1e-6 of those
/// every point's float distance has the box's sign, and no step between two of them crosses.
bool sheetClear(const SheetBound& sheet, const Eigen::Vector3d& centre, const Eigen::Vector3d& half) {
  const double at_centre = sheet.normal.dot(centre) + sheet.offset, spread = sheet.magnitude.dot(half);
  const double margin = 1e-6 * (sheet.magnitude.dot(centre.cwiseAbs() + half) + sheet.offset_magnitude);
  return at_centre - spread > margin || at_centre + spread < -margin;
}

}  // namespace

/// The OpenGL side: its own context, the renderer and the world mirrored into it. Built at the
/// first render, so that a striper only asked for its geometry (a colony whose Seek level is
/// off: the workspace calibration alone) costs no context, shader compile or mesh upload.
struct LightStriper::Gl {
  render::GlContext context;
  render::Renderer renderer{context};
  StriperScene scene;

  Gl(const Simulation& sim, const robot::RobotDescription& robot) : scene(renderer, sim, robot) {}
};

struct LightStriper::Views {
  render::Camera camera;      ///< the striper's camera, posed at the latest deflection
  render::Camera wide;        ///< the camera widened by the margin, posed at the last render
  render::Camera laser_view;  ///< the laser's depth map camera at the last render
  render::Frame geometry, shadow;  ///< the last render's buffers (shadow: depth from the laser)
  std::vector<Eigen::Isometry3d> rendered_poses;  ///< every instance in the world at the last render
  std::vector<Eigen::Isometry3d> rendered_camera_in;  ///< the camera in every instance's frame then
  std::vector<float> filter;  ///< transmission per wide pixel (column-major)
  double threshold = 0.0;     ///< smallest brightness that is a spot
  // Per wide pixel, column-major (scan line c, pixel r at c * height + r):
  std::vector<float> local_x, local_y, local_z;  ///< the point in its object's frame
  /// Per material: diffuse reflectance at 633 nm, rho_d. With the filter's transmission T, cos(view)
  /// / r_camera and cos(incidence) / r_laser, taken at the deflection's own time, it makes the
  /// spot's brightness (chosen model: Lambert's cosine at the laser, the patch's foreshortening
  /// at the camera, each path's spreading). Like the normal in the object's frame, it is worked
  /// out for a crossing's pixel only, not for every pixel at the render.
  std::vector<double> diffuse;
  std::vector<std::int32_t> object;
  std::vector<std::uint8_t> joined;     ///< pixel and the next one up lie on one surface
  std::vector<float> glare;             ///< a lamp's highlight, in units of the threshold
  std::vector<std::uint8_t> may_glare;  ///< per frame pixel (row-major): the first glare test passed
  GlareLanes glare_lanes;
  std::vector<Eigen::Isometry3f> to_local;  ///< world to each instance's frame at the last render
  /// Per wide scan line, bottom up: the runs of pixels joined into one surface (first and last
  /// pixel), those of line c at runs[first_run[c]] up to runs[first_run[c + 1]]. A long run is
  /// cut into pieces of at most kRunSteps steps, each beginning where the one before ends, so
  /// every step between neighbours is in one piece; with its points' bounds in the object's
  /// frame, a piece the sheet passes clear of is skipped whole.
  struct Run {
    int first = 0, last = 0;
    /// The box bounding its pixels' points in the object's frame: centre and half extents.
    Eigen::Vector3d centre = Eigen::Vector3d::Zero(), half = Eigen::Vector3d::Zero();
  };
  std::vector<Run> runs;
  std::vector<int> first_run;
  std::vector<float> distance;  ///< per pixel of a run: from this deflection's sheet (scratch)
  std::vector<int> highlight_row;       ///< per wide scan line: first narrow highlight, -1 none
  // Per deflection, reused: each instance's sheet plane in its own frame, and each wide scan
  // line's spot (the point now, its object, whether a highlight).
  std::vector<Eigen::Vector4f> plane;
  std::vector<SheetBound> sheet_bounds;  ///< the same planes for skipping whole pieces of runs
  struct Spot {
    Eigen::Vector3d at;
    Eigen::Vector2d pixel;  ///< in the camera now
    std::int32_t object = -1;
    bool highlight = false;
  };
  std::vector<Spot> spots;
};

LightStriper::LightStriper(const Simulation& sim, const robot::RobotDescription& robot, const StriperDef& def)
    : def_(def), sim_(sim), robot_(robot), views_(std::make_unique<Views>()) {
  Views& v = *views_;
  v.camera.fov_x_rad = def_.fov_across_rad;
  v.camera.fov_y_rad = def_.fov_along_rad;
  v.camera.width_px = vision::kScanLines;
  v.camera.height_px = def_.pixels_per_line;
  v.camera.near_m = 0.02;
  v.camera.far_m = 2 * def_.max_range_m + 10;
  // The same pixels, more of them: a pinhole's half-width grows with the tangent.
  v.wide = v.camera;
  v.wide.width_px = vision::kScanLines + 2 * def_.view_margin_px;
  v.wide.fov_x_rad = 2 * std::atan(std::tan(def_.fov_across_rad / 2) * v.wide.width_px / vision::kScanLines);
  v.laser_view.fov_x_rad = kShadowFovXRad;
  v.laser_view.fov_y_rad = def_.sweep_span_rad + 2 * kShadowMarginRad;
  v.laser_view.width_px = def_.shadow_map_width_px;
  v.laser_view.height_px = def_.shadow_map_height_px;
  v.laser_view.near_m = 0.02;
  v.laser_view.far_m = v.camera.far_m;
  const int h = def_.pixels_per_line;
  v.filter.resize(static_cast<std::size_t>(v.wide.width_px) * h);
  render::Camera axis = v.wide;
  axis.pose = Eigen::Isometry3d::Identity();
  for (int c = 0; c < v.wide.width_px; ++c)
    for (int r = 0; r < h; ++r)
      v.filter[static_cast<std::size_t>(c) * h + r] =
          static_cast<float>(filterTransmission(def_, std::acos(axis.rayDirection(c + 0.5, r + 0.5).x())));
  v.threshold = def_.reference_reflectance * filterTransmission(def_, 0.0) / (def_.max_range_m * def_.max_range_m);
}

// The renderer frees its buffers in whatever context is current: make it this one (a video
// recorder may have rendered in its own since).
LightStriper::~LightStriper() {
  if (gl_) gl_->context.makeCurrent();
}

LightStriper::Gl& LightStriper::gl() const {
  if (!gl_) gl_ = std::make_unique<Gl>(sim_, robot_);
  return *gl_;
}

const StriperScene& LightStriper::scene() const { return gl().scene; }

render::Frame LightStriper::cameraView(const Simulation& sim) {
  Gl& g = gl();
  g.context.makeCurrent();
  return g.renderer.render(g.scene.update(sim), cameraNow(sim), render::Passes{true, false, false});
}

double LightStriper::declination(int row) const {
  return def_.top_declination_rad + def_.sweep_span_rad * row / (vision::kDeflections - 1);
}

render::Camera LightStriper::cameraNow(const Simulation& sim) const {
  render::Camera camera = views_->camera;
  camera.pose = sim.body().linkFrame("striper_camera") * Eigen::AngleAxisd(def_.scan_tilt_rad, Eigen::Vector3d::UnitX());
  return camera;
}

Eigen::Vector3d LightStriper::sheetNormal(const Eigen::Isometry3d& laser, int row) const {
  const double a = declination(row);
  return laser.linear() * Eigen::Vector3d(std::sin(a), 0, std::cos(a));
}

std::optional<Eigen::Vector3d> LightStriper::triangulate(const Simulation& sim, int row, int x, int disparity) const {
  if (disparity < 0 || disparity >= vision::kNoReturn) return std::nullopt;
  const render::Camera camera = cameraNow(sim);
  const Eigen::Isometry3d laser = sim.body().linkFrame("laser_emitter");
  const Eigen::Vector3d normal = sheetNormal(laser, row);
  const Eigen::Vector3d ray = camera.rayDirection(x + 0.5, disparity + 0.5), eye = camera.pose.translation();
  const double along = normal.dot(ray);
  if (std::abs(along) < 1e-9) return std::nullopt;
  return eye + ray * (normal.dot(laser.translation() - eye) / along);
}

std::optional<Eigen::Vector3d> LightStriper::sheetOnVertical(const Simulation& sim, int row,
                                                             const Eigen::Vector2d& xy) const {
  const Eigen::Isometry3d laser = sim.body().linkFrame("laser_emitter");
  const Eigen::Vector3d normal = sheetNormal(laser, row), foot(xy.x(), xy.y(), 0);
  if (std::abs(normal.z()) < 1e-9) return std::nullopt;
  return foot + Eigen::Vector3d::UnitZ() * (normal.dot(laser.translation() - foot) / normal.z());
}

std::optional<std::pair<int, int>> LightStriper::pixelOf(const Simulation& sim, const Eigen::Vector3d& p) const {
  const std::optional<Eigen::Vector3d> pixel = cameraNow(sim).project(p);
  if (!pixel) return std::nullopt;
  const int x = static_cast<int>(std::floor(pixel->x())), d = static_cast<int>(std::floor(pixel->y()));
  if (x < 0 || x >= vision::kScanLines || d < 0 || d >= vision::kNoReturn) return std::nullopt;
  return std::pair{x, d};
}

double LightStriper::nextDeflectionTime() const {
  return def_.phase_s + def_.sweep_period_s * (sweep_ + static_cast<double>(row_) / vision::kDeflections);
}

bool LightStriper::viewsStale() const {
  if (views_age_ < 0) return true;
  if (views_age_ < def_.views_interval_deflections) return false;
  // What the camera sees of an object changes when the camera moves relative to that object
  // (its frame): in position (parallax, occlusion) or direction (the field's edges).
  const Views& v = *views_;
  const auto& instances = gl().scene.scene().instances;
  for (std::size_t i = 0; i < instances.size(); ++i) {
    const Eigen::Isometry3d now = instances[i].pose.inverse() * v.camera.pose, then = v.rendered_camera_in[i];
    if ((now.translation() - then.translation()).norm() > def_.motion_tolerance_m ||
        Eigen::AngleAxisd(now.linear().transpose() * then.linear()).angle() > def_.motion_tolerance_rad)
      return true;
  }
  return false;
}

void LightStriper::renderViews(const Simulation& sim) {
  Views& v = *views_;
  Gl& gl_side = gl();
  gl_side.context.makeCurrent();
  ++renders_;
  views_age_ = 0;
  const Eigen::Isometry3d laser = sim.body().linkFrame("laser_emitter");
  const double mid = def_.top_declination_rad + def_.sweep_span_rad / 2;
  v.laser_view.pose = laser * Eigen::AngleAxisd(mid, Eigen::Vector3d::UnitY());
  v.wide.pose = v.camera.pose;
  const render::Scene& scene = gl_side.scene.scene();
  gl_side.renderer.render(scene, v.laser_view, render::Passes{false, true, false}, v.shadow);
  gl_side.renderer.render(scene, v.wide, render::Passes{false, false, true}, v.geometry);
  const render::Frame& f = v.geometry;
  v.rendered_poses.clear();
  v.rendered_camera_in.clear();
  for (const render::Instance& i : scene.instances) {
    v.rendered_poses.push_back(i.pose);
    v.rendered_camera_in.push_back(i.pose.inverse() * v.wide.pose);
  }
  // Per material: diffuse reflectance at 633 nm, and the share of a lamp it mirrors.
  v.diffuse.clear();
  std::vector<double> mirrored;
  for (const render::Material& m : scene.materials) {
    v.diffuse.push_back(m.laser_reflectance * diffuseShare(m.specularity));
    mirrored.push_back(m.specularity * def_.lamp_highlight_gain / filterTransmission(def_, 0));
  }

  const int w = v.wide.width_px, h = def_.pixels_per_line;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  v.local_x.resize(n);
  v.local_y.resize(n);
  v.local_z.resize(n);
  v.runs.clear();
  v.first_run.assign(1, 0);
  v.object.resize(n);
  v.joined.assign(n, 0);
  v.highlight_row.assign(static_cast<std::size_t>(w), -1);
  const Eigen::Vector3d eye = v.wide.pose.translation();
  const auto& lights = sim.world().def().lights;
  // Only glare of 1 or more counts. A surface's glare is at most mirrored x filter x (sum of the
  // lamps' intensities) x (its best lobe)^shininess, so below a per-material lobe no lamp can
  // make a highlight and the costly powers are skipped (the same decisions, a fifth of a moving
  // office sweep's time saved); 1e-6 of margin keeps float rounding out of it.
  double lamps_intensity = 0, brightest_lamp = 0;
  for (const world::LightDef& lamp : lights) {
    lamps_intensity += lamp.intensity;
    brightest_lamp = std::max(brightest_lamp, lamp.intensity);
  }
  const double filter_max = v.filter.empty() ? 0.0 : *std::max_element(v.filter.begin(), v.filter.end());
  std::vector<double> min_lobe, negligible_lobe;
  for (double m : mirrored) {
    const double most = m * filter_max * lamps_intensity;
    min_lobe.push_back(most > 0 ? std::pow((1 - 1e-6) / most, 1 / def_.highlight_shininess) : 2.0);
    // Below this lobe a lamp adds under kNegligibleGlare: nothing to a sum that can reach 1.
    const double one = m * filter_max * brightest_lamp;
    negligible_lobe.push_back(one > 0 ? std::pow(kNegligibleGlare / one, 1 / def_.highlight_shininess) : 2.0);
  }
  // Every instance's pose, inverted once, in float: the rendered point in its object's frame.
  v.to_local.resize(scene.instances.size());
  for (std::size_t k = 0; k < scene.instances.size(); ++k) v.to_local[k] = v.rendered_poses[k].inverse().cast<float>();
  v.glare.assign(n, 0);
  std::vector<double> lobes(lights.size());
  // The lamps in float, for a cheap first test of every pixel (float, no branches); it passes
  // wherever the exact test below does (kLobeSlack), so the decisions stay the same.
  std::vector<float> lamp_x, lamp_y, lamp_z;
  for (const world::LightDef& lamp : lights) {
    lamp_x.push_back(static_cast<float>(lamp.at_m.x()));
    lamp_y.push_back(static_cast<float>(lamp.at_m.y()));
    lamp_z.push_back(static_cast<float>(lamp.at_m.z()));
  }
  const Eigen::Vector3f eye_f = eye.cast<float>();
  std::vector<float> least2_of(scene.instances.size());
  for (std::size_t k = 0; k < least2_of.size(); ++k) {
    const double least = min_lobe[static_cast<std::size_t>(scene.instances[k].material)];
    // A lobe is at most 1: where a material's least lobe to glare is above that, no lamp can
    // make a highlight on it.
    least2_of[k] = least > 1 ? std::numeric_limits<float>::infinity()
                             : static_cast<float>(least * least) * (1 - kLobeSlack);
  }
  v.may_glare.resize(n);
  for (int r = 0; r < h; ++r)
    mayGlare(f, r, eye_f, least2_of, lamp_x, lamp_y, lamp_z, v.glare_lanes, &v.may_glare[f.index(0, r)]);
  // The frame is row-major and the views column-major (a scan line a column): blocks of
  // kTile columns read the frame in runs and keep the columns they write in cache.
  constexpr int kTile = 16;
  for (int c0 = 0; c0 < w; c0 += kTile) {
    for (int r = 0; r < h; ++r) {
      for (int c = c0; c < std::min(c0 + kTile, w); ++c) {
        const std::size_t src = f.index(c, r), i = static_cast<std::size_t>(c) * h + r;
        v.object[i] = f.object[src];
        if (f.object[src] < 0) continue;
        const auto o = static_cast<std::size_t>(f.object[src]);
        const Eigen::Vector3f local = v.to_local[o] * f.position_m[src];
        v.local_x[i] = local.x();
        v.local_y[i] = local.y();
        v.local_z[i] = local.z();
        if (!v.may_glare[src]) continue;
        const auto material = static_cast<std::size_t>(scene.instances[o].material);
        const Eigen::Vector3d x = f.position_m[src].cast<double>(), normal = f.normal[src].cast<double>();
        const Eigen::Vector3d to_eye = (eye - x).normalized();
        // A lamp mirrored toward the camera (in units of the detection threshold). The lobe of
        // lamp direction l, (2 (n.l) n - l).e, is l.m with m the eye's direction mirrored in the
        // surface. Whether any lamp's lobe reaches min_lobe is tested without a root, as
        // (m.L)^2 >= min_lobe^2 |L|^2 on the unnormalised L: most pixels fail it for every lamp.
        const Eigen::Vector3d mirror = 2 * normal.dot(to_eye) * normal - to_eye;
        const double least = min_lobe[material];
        bool any = false;
        for (std::size_t k = 0; k < lights.size(); ++k) {
          const Eigen::Vector3d to_lamp = lights[k].at_m - x;
          const double m_l = mirror.dot(to_lamp);
          lobes[k] = normal.dot(to_lamp) > 0 && m_l > 0 ? m_l : 0.0;  // the lobe times |L|
          any = any || (lobes[k] > 0 && m_l * m_l >= least * least * to_lamp.squaredNorm());
        }
        if (!any) continue;  // no highlight can reach 1
        double g = 0;
        for (std::size_t k = 0; k < lights.size(); ++k) {
          if (lobes[k] <= 0) continue;
          const double lobe = lobes[k] / (lights[k].at_m - x).norm();
          if (lobe > negligible_lobe[material]) g += lights[k].intensity * std::pow(lobe, def_.highlight_shininess);
        }
        v.glare[i] = static_cast<float>(mirrored[material] * g * v.filter[i]);
      }
    }
  }
  for (int c = 0; c < w; ++c) {
    const std::size_t column = static_cast<std::size_t>(c) * h;
    // Neighbours on one object are compared in its frame, where the distance is the world's.
    for (int r = 0; r + 1 < h; ++r) {
      const std::size_t i = column + r;
      if (v.object[i] < 0 || v.object[i] != v.object[i + 1]) continue;
      const float dx = v.local_x[i] - v.local_x[i + 1], dy = v.local_y[i] - v.local_y[i + 1],
                  dz = v.local_z[i] - v.local_z[i + 1];
      v.joined[i] = dx * dx + dy * dy + dz * dz < kMaxPixelGapM * kMaxPixelGapM;
    }
    for (int r = 0; r + 1 < h; ++r) {
      const std::size_t i = column + r;
      if (!v.joined[i]) continue;
      if (r > 0 && v.joined[i - 1] && v.runs.back().last - v.runs.back().first < kRunSteps) {
        v.runs.back().last = r + 1;
      } else {
        v.runs.push_back({r, r + 1});
      }
    }
    for (std::size_t k = static_cast<std::size_t>(v.first_run.back()); k < v.runs.size(); ++k) {
      Views::Run& run = v.runs[k];
      const std::size_t first = column + run.first;
      Eigen::Vector3f lo(v.local_x[first], v.local_y[first], v.local_z[first]), hi = lo;
      for (std::size_t i = first + 1; i <= column + run.last; ++i) {
        lo = {std::min(lo.x(), v.local_x[i]), std::min(lo.y(), v.local_y[i]), std::min(lo.z(), v.local_z[i])};
        hi = {std::max(hi.x(), v.local_x[i]), std::max(hi.y(), v.local_y[i]), std::max(hi.z(), v.local_z[i])};
      }
      run.centre = 0.5 * (lo.cast<double>() + hi.cast<double>());
      run.half = 0.5 * (hi.cast<double>() - lo.cast<double>());
    }
    v.first_run.push_back(static_cast<int>(v.runs.size()));
    // The first narrow highlight up the line (a wide glare is ambient light, 4.1).
    for (int r = 0; r < h;) {
      if (v.glare[column + r] < 1) {
        ++r;
        continue;
      }
      int end = r;
      while (end < h && v.glare[column + end] >= 1) ++end;
      if (end - r <= def_.narrow_spot_px) {
        v.highlight_row[static_cast<std::size_t>(c)] = r;
        break;
      }
      r = end;
    }
  }
}

vision::DisparityLine LightStriper::deflect(const Simulation& sim) {
  Views& v = *views_;
  const render::Scene& scene = gl().scene.update(sim);
  v.camera.pose = cameraNow(sim).pose;
  if (viewsStale()) renderViews(sim);
  ++views_age_;

  // This deflection's sheet from the laser as it is now: its plane in every instance's frame.
  const Eigen::Isometry3d laser = sim.body().linkFrame("laser_emitter");
  const double a = declination(row_);
  const Eigen::Vector3d origin = laser.translation();
  const Eigen::Vector3d sheet_normal = sheetNormal(laser, row_);
  const Eigen::Vector3d sheet_forward = laser.linear() * Eigen::Vector3d(std::cos(a), 0, -std::sin(a));
  const Eigen::Vector3d sheet_side = laser.linear().col(1);
  const double fan = std::tan(def_.sheet_fan_rad / 2);
  const Eigen::Vector3d eye = v.camera.pose.translation();
  const double min_view_cos = std::cos(def_.max_view_angle_rad);
  v.plane.resize(scene.instances.size());
  v.sheet_bounds.clear();
  for (std::size_t k = 0; k < scene.instances.size(); ++k) {
    const Eigen::Isometry3d& pose = scene.instances[k].pose;
    v.plane[k] << (pose.linear().transpose() * sheet_normal).cast<float>(),
        static_cast<float>(sheet_normal.dot(pose.translation() - origin));
    v.sheet_bounds.emplace_back(v.plane[k]);
  }
  const double texel = kShadowFovXRad / def_.shadow_map_width_px;
  const render::Projector to_laser_view(v.laser_view), to_camera(v.camera);
  // Seen by the laser: tested as at the last render, where the depth map was made.
  const auto lit = [&](const Eigen::Vector3d& x, double cos_incidence) {
    const std::optional<Eigen::Vector3d> p = to_laser_view(x);
    if (!p) return false;
    const int u = static_cast<int>(std::floor(p->x())), w = static_cast<int>(std::floor(p->y()));
    if (u < 0 || w < 0 || u >= v.shadow.width_px || w >= v.shadow.height_px) return false;
    const double slope = std::min(std::sqrt(1 - cos_incidence * cos_incidence) / cos_incidence, kMaxShadowSlope);
    const double bias = kShadowBiasM + kShadowSlopeBias * p->z() * texel * slope;
    return p->z() <= v.shadow.depth_m[v.shadow.index(u, w)] + bias;
  };

  // Each rendered scan line's spot: the first sheet crossing up the line that is bright and lit,
  // or the first narrow highlight if that comes first.
  const int width = v.wide.width_px, h = def_.pixels_per_line;
  v.spots.assign(static_cast<std::size_t>(width), Views::Spot{});
  v.distance.resize(static_cast<std::size_t>(h));
  for (int c = 0; c < width; ++c) {
    const int glint = v.highlight_row[static_cast<std::size_t>(c)];
    const int last = glint >= 0 ? glint : h - 1;
    const std::size_t column = static_cast<std::size_t>(c) * h;
    Views::Spot& spot = v.spots[static_cast<std::size_t>(c)];
    int spot_row = h;
    for (int k = v.first_run[static_cast<std::size_t>(c)]; k < v.first_run[static_cast<std::size_t>(c) + 1] && spot_row == h; ++k) {
      const Views::Run run = v.runs[static_cast<std::size_t>(k)];
      if (run.first >= last) break;
      const int end = std::min(run.last, last);
      const auto o = static_cast<std::size_t>(v.object[column + static_cast<std::size_t>(run.first)]);
      const Eigen::Vector4f& plane = v.plane[o];
      if (sheetClear(v.sheet_bounds[o], run.centre, run.half)) continue;
      for (int r = run.first; r <= end; ++r) {
        const std::size_t i = column + r;
        v.distance[static_cast<std::size_t>(r)] =
            plane.x() * v.local_x[i] + plane.y() * v.local_y[i] + plane.z() * v.local_z[i] + plane.w();
      }
      for (int r = run.first; r < end; ++r) {
        const float s0 = v.distance[static_cast<std::size_t>(r)], s1 = v.distance[static_cast<std::size_t>(r) + 1];
        if ((s0 > 0) == (s1 > 0)) continue;  // the sheet does not cross between these two pixels
        const std::size_t i = column + r, j = i + 1;
        const float t = s0 / (s0 - s1);
        const Eigen::Vector3f local(v.local_x[i] + t * (v.local_x[j] - v.local_x[i]),
                                    v.local_y[i] + t * (v.local_y[j] - v.local_y[i]),
                                    v.local_z[i] + t * (v.local_z[j] - v.local_z[i]));
        const Eigen::Vector3d x = scene.instances[o].pose * local.cast<double>();
        const double forward = sheet_forward.dot(x - origin), lateral = sheet_side.dot(x - origin);
        if (forward <= 0 || std::abs(lateral) > fan * forward) continue;  // outside the sheet's fan
        const int nearer_row = t < 0.5f ? r : r + 1;
        const std::size_t nearer = column + nearer_row, rendered = v.geometry.index(c, nearer_row);
        const Eigen::Vector3f local_normal = v.to_local[o].linear() * v.geometry.normal[rendered];
        const Eigen::Vector3d normal = scene.instances[o].pose.linear() * local_normal.cast<double>();
        const auto reflectance = static_cast<float>(
            v.diffuse[static_cast<std::size_t>(scene.instances[o].material)] * v.filter[nearer]);
        const Eigen::Vector3d to_laser = origin - x, to_eye = eye - x;
        const double r_laser = to_laser.norm(), r_camera = to_eye.norm();
        const double cos_incidence = std::abs(normal.dot(to_laser)) / r_laser, view_cos = normal.dot(to_eye) / r_camera;
        if (view_cos < min_view_cos || reflectance * view_cos / r_camera * cos_incidence / r_laser < v.threshold)
          continue;
        if (!lit(v.rendered_poses[o] * local.cast<double>(), std::max(cos_incidence, 1e-3))) continue;
        spot = {x, Eigen::Vector2d::Zero(), static_cast<std::int32_t>(o), false};
        spot_row = r;
        break;
      }
    }
    if (glint >= 0 && glint < spot_row) {
      const std::size_t i = column + static_cast<std::size_t>(glint);
      const Eigen::Vector3d local(v.local_x[i], v.local_y[i], v.local_z[i]);
      spot = {scene.instances[static_cast<std::size_t>(v.object[i])].pose * local, Eigen::Vector2d::Zero(), v.object[i], true};
    }
    if (spot.object < 0) continue;
    const std::optional<Eigen::Vector3d> p = to_camera(spot.at);
    if (p) spot.pixel = p->head<2>();
    else spot.object = -1;
  }

  // Into the camera as it is now: each spot on the scan line it falls on, the first up the
  // line winning; where neighbouring spots on one surface fall more than a scan line apart
  // (the scene nearing or turning since the render) the lines between get the surface too.
  vision::DisparityLine line;
  line.sweep = sweep_;
  line.row = row_;
  line.disparity.fill(vision::kNoReturn);
  auto& objects = current_.object[static_cast<std::size_t>(row_)];
  auto& highlights = current_.highlight[static_cast<std::size_t>(row_)];
  objects.fill(-1);
  highlights.fill(false);
  const auto put = [&](double u, double pixel, const Views::Spot& spot) {
    const int x = static_cast<int>(std::floor(u)), d = static_cast<int>(std::floor(pixel));
    if (x < 0 || x >= vision::kScanLines || d < 0 || d >= vision::kNoReturn) return;
    if (d >= line.disparity[static_cast<std::size_t>(x)]) return;
    line.disparity[static_cast<std::size_t>(x)] = static_cast<std::uint8_t>(d);
    objects[static_cast<std::size_t>(x)] = spot.object;
    highlights[static_cast<std::size_t>(x)] = spot.highlight;
  };
  for (int c = 0; c < width; ++c) {
    const Views::Spot& spot = v.spots[static_cast<std::size_t>(c)];
    if (spot.object < 0) continue;
    put(spot.pixel.x(), spot.pixel.y(), spot);
    if (c + 1 == width) continue;
    const Views::Spot& next = v.spots[static_cast<std::size_t>(c) + 1];
    if (next.object != spot.object || next.highlight != spot.highlight || (next.at - spot.at).norm() > kMaxPixelGapM)
      continue;
    const double from = std::floor(spot.pixel.x()), to = std::floor(next.pixel.x());
    for (double x = std::min(from, to) + 1; x < std::max(from, to); ++x) {
      const double k = (x + 0.5 - spot.pixel.x()) / (next.pixel.x() - spot.pixel.x());
      put(x, spot.pixel.y() + k * (next.pixel.y() - spot.pixel.y()), spot);
    }
  }
  current_.image.sweep = sweep_;
  current_.image.disparity[static_cast<std::size_t>(row_)] = line.disparity;
  if (++row_ == vision::kDeflections) {
    last_ = current_;
    current_ = StriperSweep{};
    row_ = 0;
    ++sweep_;
  }
  return line;
}

}  // namespace herbert::sensors
