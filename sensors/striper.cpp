#include "sensors/striper.hpp"

#include <algorithm>
#include <cmath>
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

}  // namespace

struct LightStriper::Views {
  render::GlContext context;
  render::Renderer renderer{context};
  StriperScene scene;
  render::Camera camera, laser_view;
  Eigen::Isometry3d laser = Eigen::Isometry3d::Identity();  ///< laser frame at the last render
  std::vector<Eigen::Isometry3d> rendered_poses;
  Eigen::Isometry3d rendered_camera = Eigen::Isometry3d::Identity();
  bool rendered = false;
  render::Frame shadow;     ///< depth from the laser
  std::vector<float> filter;  ///< transmission per camera pixel (column-major)
  double threshold = 0.0;   ///< smallest brightness that is a spot
  // Per camera pixel, column-major (scan line c, pixel r at c * height + r):
  std::vector<float> along, up, side;   ///< point in the laser frame: x, z, y (m)
  /// Camera-side part of the return: rho_d cos(view) T / r_camera, zero when too oblique. With the
  /// laser side cos(incidence) / r_laser it makes the spot's brightness (chosen model: Lambert's
  /// cosine at the laser, the patch's foreshortening at the camera, each path's spreading).
  std::vector<float> brightness;
  std::vector<std::int32_t> object;
  std::vector<std::uint8_t> joined;     ///< pixel and the next one up lie on one surface
  std::vector<Eigen::Vector3f> position, normal;
  std::vector<int> highlight_row;       ///< per scan line: first narrow highlight, -1 none
  std::vector<std::int32_t> highlight_object;

  Views(const Simulation& sim, const robot::RobotDescription& robot) : scene(renderer, sim, robot) {}
};

LightStriper::LightStriper(const Simulation& sim, const robot::RobotDescription& robot, const StriperDef& def)
    : def_(def), views_(std::make_unique<Views>(sim, robot)) {
  Views& v = *views_;
  v.camera.fov_x_rad = def_.fov_across_rad;
  v.camera.fov_y_rad = def_.fov_along_rad;
  v.camera.width_px = vision::kScanLines;
  v.camera.height_px = def_.pixels_per_line;
  v.camera.near_m = 0.02;
  v.camera.far_m = 2 * def_.max_range_m + 10;
  v.laser_view.fov_x_rad = kShadowFovXRad;
  v.laser_view.fov_y_rad = def_.sweep_span_rad + 2 * kShadowMarginRad;
  v.laser_view.width_px = def_.shadow_map_width_px;
  v.laser_view.height_px = def_.shadow_map_height_px;
  v.laser_view.near_m = 0.02;
  v.laser_view.far_m = v.camera.far_m;
  const int h = def_.pixels_per_line;
  v.filter.resize(static_cast<std::size_t>(vision::kScanLines) * h);
  render::Camera axis = v.camera;
  axis.pose = Eigen::Isometry3d::Identity();
  for (int c = 0; c < vision::kScanLines; ++c)
    for (int r = 0; r < h; ++r)
      v.filter[static_cast<std::size_t>(c) * h + r] =
          static_cast<float>(filterTransmission(def_, std::acos(axis.rayDirection(c + 0.5, r + 0.5).x())));
  v.threshold = def_.reference_reflectance * filterTransmission(def_, 0.0) / (def_.max_range_m * def_.max_range_m);
}

LightStriper::~LightStriper() = default;

const StriperScene& LightStriper::scene() const { return views_->scene; }

render::Frame LightStriper::cameraView(const Simulation& sim) {
  Views& v = *views_;
  v.context.makeCurrent();
  render::Camera camera = v.camera;
  camera.pose = sim.body().linkFrame("striper_camera") * Eigen::AngleAxisd(def_.scan_tilt_rad, Eigen::Vector3d::UnitX());
  return v.renderer.render(v.scene.update(sim), camera, render::Passes{true, false, false});
}

double LightStriper::declination(int row) const {
  return def_.top_declination_rad + def_.sweep_span_rad * row / (vision::kDeflections - 1);
}

std::optional<Eigen::Vector3d> LightStriper::triangulate(const Simulation& sim, int row, int x, int disparity) const {
  if (disparity < 0 || disparity >= vision::kNoReturn) return std::nullopt;
  render::Camera camera = views_->camera;
  camera.pose = sim.body().linkFrame("striper_camera") * Eigen::AngleAxisd(def_.scan_tilt_rad, Eigen::Vector3d::UnitX());
  const Eigen::Isometry3d laser = sim.body().linkFrame("laser_emitter");
  const double a = declination(row);
  const Eigen::Vector3d normal = laser.linear() * Eigen::Vector3d(std::sin(a), 0, std::cos(a));
  const Eigen::Vector3d ray = camera.rayDirection(x + 0.5, disparity + 0.5), eye = camera.pose.translation();
  const double along = normal.dot(ray);
  if (std::abs(along) < 1e-9) return std::nullopt;
  return eye + ray * (normal.dot(laser.translation() - eye) / along);
}

double LightStriper::nextDeflectionTime() const {
  return def_.phase_s + def_.sweep_period_s * (sweep_ + static_cast<double>(row_) / vision::kDeflections);
}

bool LightStriper::sceneMoved() const {
  const Views& v = *views_;
  const auto moved = [&](const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    return (a.translation() - b.translation()).norm() > def_.motion_tolerance_m ||
           Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() > def_.motion_tolerance_rad;
  };
  if (!v.rendered || moved(v.camera.pose, v.rendered_camera)) return true;
  const auto& instances = v.scene.scene().instances;
  for (std::size_t i = 0; i < instances.size(); ++i)
    if (moved(instances[i].pose, v.rendered_poses[i])) return true;
  return false;
}

void LightStriper::renderViews(const Simulation& sim) {
  Views& v = *views_;
  v.context.makeCurrent();
  ++renders_;
  v.laser = sim.body().linkFrame("laser_emitter");
  const double mid = def_.top_declination_rad + def_.sweep_span_rad / 2;
  v.laser_view.pose = v.laser * Eigen::AngleAxisd(mid, Eigen::Vector3d::UnitY());
  const render::Scene& scene = v.scene.scene();
  v.shadow = v.renderer.render(scene, v.laser_view, render::Passes{false, true, false});
  const render::Frame f = v.renderer.render(scene, v.camera, render::Passes{false, false, true});
  v.rendered_camera = v.camera.pose;
  v.rendered_poses.clear();
  for (const render::Instance& i : scene.instances) v.rendered_poses.push_back(i.pose);
  v.rendered = true;

  const int h = def_.pixels_per_line;
  const std::size_t n = static_cast<std::size_t>(vision::kScanLines) * h;
  v.along.assign(n, 0);
  v.up.assign(n, 0);
  v.side.assign(n, 0);
  v.brightness.assign(n, 0);
  v.object.assign(n, -1);
  v.joined.assign(n, 0);
  v.position.assign(n, Eigen::Vector3f::Zero());
  v.normal.assign(n, Eigen::Vector3f::Zero());
  v.highlight_row.assign(vision::kScanLines, -1);
  v.highlight_object.assign(vision::kScanLines, -1);
  const Eigen::Isometry3d laser_inverse = v.laser.inverse();
  const Eigen::Vector3d eye = v.camera.pose.translation();
  const double min_view_cos = std::cos(def_.max_view_angle_rad);
  const auto& lights = sim.world().def().lights;
  std::vector<float> glare(static_cast<std::size_t>(h));
  for (int c = 0; c < vision::kScanLines; ++c) {
    for (int r = 0; r < h; ++r) {
      const std::size_t src = f.index(c, r), i = static_cast<std::size_t>(c) * h + r;
      glare[static_cast<std::size_t>(r)] = 0;
      v.object[i] = f.object[src];
      if (f.object[src] < 0) continue;
      const Eigen::Vector3d x = f.position_m[src].cast<double>(), normal = f.normal[src].cast<double>();
      v.position[i] = f.position_m[src];
      v.normal[i] = f.normal[src];
      const Eigen::Vector3d in_laser = laser_inverse * x;
      v.along[i] = static_cast<float>(in_laser.x());
      v.up[i] = static_cast<float>(in_laser.z());
      v.side[i] = static_cast<float>(in_laser.y());
      const render::Material& m =
          scene.materials[static_cast<std::size_t>(scene.instances[static_cast<std::size_t>(f.object[src])].material)];
      const Eigen::Vector3d to_eye = eye - x;
      const double r_camera = to_eye.norm();
      const double view_cos = normal.dot(to_eye) / r_camera;
      if (view_cos >= min_view_cos)
        v.brightness[i] =
            static_cast<float>(m.laser_reflectance * diffuseShare(m.specularity) * view_cos * v.filter[i] / r_camera);
      // A lamp mirrored toward the camera (in units of the detection threshold).
      double g = 0;
      for (const world::LightDef& lamp : lights) {
        const Eigen::Vector3d to_lamp = (lamp.at_m - x).normalized();
        const double n_l = normal.dot(to_lamp);
        if (n_l <= 0) continue;
        const Eigen::Vector3d mirrored = 2 * n_l * normal - to_lamp;
        const double lobe = mirrored.dot(to_eye / r_camera);
        if (lobe > 0) g += lamp.intensity * std::pow(lobe, def_.highlight_shininess);
      }
      glare[static_cast<std::size_t>(r)] =
          static_cast<float>(m.specularity * def_.lamp_highlight_gain * g * v.filter[i] / filterTransmission(def_, 0));
    }
    for (int r = 0; r + 1 < h; ++r) {
      const std::size_t i = static_cast<std::size_t>(c) * h + r;
      v.joined[i] = v.object[i] >= 0 && v.object[i] == v.object[i + 1] &&
                    (v.position[i] - v.position[i + 1]).norm() < kMaxPixelGapM;
    }
    // The first narrow highlight up the line (a wide glare is ambient light, 4.1).
    for (int r = 0; r < h;) {
      if (glare[static_cast<std::size_t>(r)] < 1) {
        ++r;
        continue;
      }
      int end = r;
      while (end < h && glare[static_cast<std::size_t>(end)] >= 1) ++end;
      if (end - r <= def_.narrow_spot_px) {
        v.highlight_row[static_cast<std::size_t>(c)] = r;
        v.highlight_object[static_cast<std::size_t>(c)] = v.object[static_cast<std::size_t>(c) * h + r];
        break;
      }
      r = end;
    }
  }
}

vision::DisparityLine LightStriper::deflect(const Simulation& sim) {
  Views& v = *views_;
  v.scene.update(sim);
  v.camera.pose = sim.body().linkFrame("striper_camera") * Eigen::AngleAxisd(def_.scan_tilt_rad, Eigen::Vector3d::UnitX());
  if (sceneMoved()) renderViews(sim);

  const double a = declination(row_);
  const double sin_a = std::sin(a), cos_a = std::cos(a);
  const double fan = std::tan(def_.sheet_fan_rad / 2);
  const Eigen::Vector3d origin = v.laser.translation();
  const double texel = kShadowFovXRad / def_.shadow_map_width_px;
  const int h = def_.pixels_per_line;
  const auto lit = [&](const Eigen::Vector3d& x, double cos_incidence) {
    const std::optional<Eigen::Vector3d> p = v.laser_view.project(x);
    if (!p) return false;
    const int u = static_cast<int>(std::floor(p->x())), w = static_cast<int>(std::floor(p->y()));
    if (u < 0 || w < 0 || u >= v.shadow.width_px || w >= v.shadow.height_px) return false;
    const double slope = std::min(std::sqrt(1 - cos_incidence * cos_incidence) / cos_incidence, kMaxShadowSlope);
    const double bias = kShadowBiasM + kShadowSlopeBias * p->z() * texel * slope;
    return p->z() <= v.shadow.depth_m[v.shadow.index(u, w)] + bias;
  };

  vision::DisparityLine line;
  line.sweep = sweep_;
  line.row = row_;
  auto& objects = current_.object[static_cast<std::size_t>(row_)];
  auto& highlights = current_.highlight[static_cast<std::size_t>(row_)];
  for (int c = 0; c < vision::kScanLines; ++c) {
    const int glint = v.highlight_row[static_cast<std::size_t>(c)];
    const int last = glint >= 0 ? glint : h - 1;
    int spot = vision::kNoReturn;
    std::int32_t spot_object = -1;
    const std::size_t column = static_cast<std::size_t>(c) * h;
    for (int r = 0; r < last; ++r) {
      const std::size_t i = column + r, j = i + 1;
      if (!v.joined[i]) continue;
      const double s0 = sin_a * v.along[i] + cos_a * v.up[i], s1 = sin_a * v.along[j] + cos_a * v.up[j];
      if ((s0 > 0) == (s1 > 0)) continue;  // the sheet does not cross between these two pixels
      const double t = s0 / (s0 - s1);
      const double forward = cos_a * (v.along[i] + t * (v.along[j] - v.along[i])) - sin_a * (v.up[i] + t * (v.up[j] - v.up[i]));
      const double lateral = v.side[i] + t * (v.side[j] - v.side[i]);
      if (forward <= 0 || std::abs(lateral) > fan * forward) continue;  // outside the sheet's fan
      const Eigen::Vector3d x = (v.position[i] + static_cast<float>(t) * (v.position[j] - v.position[i])).cast<double>();
      const std::size_t nearer = t < 0.5 ? i : j;
      const Eigen::Vector3d to_laser = origin - x;
      const double r_laser = to_laser.norm();
      const double cos_incidence = std::abs(v.normal[nearer].cast<double>().dot(to_laser)) / r_laser;
      if (v.brightness[nearer] * cos_incidence / r_laser < v.threshold) continue;
      if (!lit(x, std::max(cos_incidence, 1e-3))) continue;
      spot = r + (t < 0.5 ? 0 : 1);
      spot_object = v.object[nearer];
      break;
    }
    bool is_glint = false;
    if (glint >= 0 && glint < spot) {
      spot = glint;
      spot_object = v.highlight_object[static_cast<std::size_t>(c)];
      is_glint = true;
    }
    if (spot >= vision::kNoReturn) {
      spot = vision::kNoReturn;
      spot_object = -1;
      is_glint = false;
    }
    line.disparity[static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(spot);
    objects[static_cast<std::size_t>(c)] = spot_object;
    highlights[static_cast<std::size_t>(c)] = is_glint;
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
