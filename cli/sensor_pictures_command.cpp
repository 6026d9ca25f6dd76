#include "cli/sensor_pictures_command.hpp"

#include <cairo.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>

#include "cli/png_canvas.hpp"
#include "cli/exit_status.hpp"
#include "sensors/sensor_faults.hpp"
#include "sensors/sensor_maps.hpp"
#include "sim/input_error.hpp"
#include "sim/robot_description.hpp"
#include "sim/world_def.hpp"

namespace herbert::cli {
namespace {

namespace fs = std::filesystem;
using sensors::CrossedIrMap;

constexpr double kPi = std::numbers::pi;
/// Herbert's base radius, 9" (report 1).
constexpr double kBaseRadius_m = 9 * 0.0254;
constexpr double kFoot_m = 0.3048;
/// Grab zone of the fingers, 1.5" wide (3.2, figure 3-5).
constexpr double kGrabZone_m = 1.5 * 0.0254;

/// Figure 5-3: the robot seen from above, travel direction up; each ring's detection points
/// for the white sheet along each sensor's real axis, joined into a perimeter; dead and
/// blocked sensors (the real robot's, 5.1) left out.
void ringPerimeter(const sensors::SensorGeometry& g, std::uint64_t unit_seed, const fs::path& out) {
  constexpr int kSize = 640;
  constexpr double kScale = 240.0;  // px per m
  PngCanvas s(kSize, kSize);
  cairo_t* cr = *s;
  const double cx = kSize / 2.0, cy = kSize / 2.0 + 20;
  const auto px = [&](const Eigen::Vector3d& p) { return std::pair{cx - p.y() * kScale, cy - p.x() * kScale}; };
  cairo_set_line_width(cr, 1);
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  for (double r : {kFoot_m, 2 * kFoot_m}) {
    cairo_arc(cr, cx, cy, r * kScale, 0, 2 * kPi);
    cairo_stroke(cr);
  }
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_arc(cr, cx, cy, kBaseRadius_m * kScale, 0, 2 * kPi);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_set_line_width(cr, 3);
  cairo_move_to(cr, cx, cy + 30);
  cairo_line_to(cr, cx, cy - 40);
  cairo_move_to(cr, cx - 12, cy - 26);
  cairo_line_to(cr, cx, cy - 42);
  cairo_line_to(cr, cx + 12, cy - 26);
  cairo_stroke(cr);

  Rng calibration = stream(unit_seed, "unit_calibration");
  const sensors::SensorFaults faults = sensors::realHerbertFaults();
  struct RingStyle {
    sensors::IrRingDef def;
    const std::vector<Eigen::Isometry3d>* mounts;
    double r, g, b;
  };
  const RingStyle rings[] = {{sensors::bottomRingDef(), &g.bottom_mounts, 0.1, 0.3, 0.9},
                             {sensors::topRingDef(), &g.top_mounts, 0.85, 0.15, 0.1}};
  for (const auto& style : rings) {
    const sensors::IrRing ring(style.def, sensors::drawCalibration(style.def, calibration), *style.mounts, faults);
    const auto ranges = sensors::detectionRanges(ring, sensors::whitePaper(), {sensors::kSheetWidth_m, sensors::kSheetHeight_m});
    const Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    cairo_set_source_rgb(cr, style.r, style.g, style.b);
    cairo_set_line_width(cr, 2);
    bool first = true;
    std::vector<std::pair<double, double>> points;
    for (int i = 0; i < style.def.count; ++i) {
      if (ranges[i] <= 0.0) continue;
      const Eigen::Vector3d p = ring.origin(i, base) + ranges[i] * ring.axis(i, base);
      points.push_back(px(p));
      const auto [ox, oy] = px(ring.origin(i, base));
      cairo_move_to(cr, ox, oy);
      cairo_line_to(cr, points.back().first, points.back().second);
      cairo_stroke(cr);
    }
    for (const auto& [x, y] : points) {
      if (first) cairo_move_to(cr, x, y); else cairo_line_to(cr, x, y);
      first = false;
    }
    cairo_close_path(cr);
    cairo_stroke(cr);
    for (const auto& [x, y] : points) {
      cairo_arc(cr, x, y, 4, 0, 2 * kPi);
      cairo_fill(cr);
    }
  }
  text(cr, 12, 22, "IR ring detection perimeter, white 8.5x11\" sheet (report figure 5-3), unit " + std::to_string(unit_seed));
  cairo_set_source_rgb(cr, 0.1, 0.3, 0.9);
  text(cr, 12, 42, "blue: bottom ring (16, two near 4 o'clock dead)");
  text(cr, 12, 60, "red: top ring (14, front two blocked by the hand)");
  text(cr, 12, kSize - 14, "grey circles: 1 ft and 2 ft from the body's centre; arrow: direction of travel");
  s.write(out);
}

/// Figure 3-5: where a can's centre must be for the left (blue), right (red) or both (purple)
/// crossed IRs to see it, from above with the hand's travel up, at the figure's three hand
/// heights; the grab zone between the jaws.
void crossedIr(const sensors::SensorGeometry& g, const fs::path& out) {
  // Each panel spans 0.20 m: from just behind the fingertips to past the IRs' reach, and as
  // wide; the fields lie well inside it.
  constexpr double kStep_m = 0.0025, kScale = 1350.0, kSpan_m = 0.20, kBehind_m = 0.05;
  constexpr int kPanels = static_cast<int>(sensors::kFigure3_5Heights_m.size());
  const int panel = static_cast<int>(kSpan_m * kScale) + 20;
  PngCanvas s(panel * kPanels + 20, panel + 105);
  cairo_t* cr = *s;
  for (int k = 0; k < kPanels; ++k) {
    const double height = sensors::kFigure3_5Heights_m[k];
    const CrossedIrMap map = sensors::crossedIrMap({}, g, height, kStep_m);
    const double ox = 10 + k * panel + 10, oy = 50;
    const auto px = [&](double x, double y) {
      return std::pair{ox + (kSpan_m / 2 - y) * kScale, oy + (kSpan_m - kBehind_m - x) * kScale};
    };
    cairo_save(cr);
    cairo_rectangle(cr, ox, oy, kSpan_m * kScale, kSpan_m * kScale);
    cairo_clip(cr);
    for (int iy = 0; iy < map.ny; ++iy)
      for (int ix = 0; ix < map.nx; ++ix) {
        const bool l = map.leftAt(ix, iy), r = map.rightAt(ix, iy);
        if (!l && !r) continue;
        cairo_set_source_rgb(cr, l && r ? 0.55 : (r ? 0.9 : 0.2), l && r ? 0.2 : 0.3, l && r ? 0.7 : (r ? 0.2 : 0.9));
        const auto [x, y] = px(map.x(ix) + kStep_m / 2, map.y(iy) + kStep_m / 2);
        cairo_rectangle(cr, x, y, kStep_m * kScale, kStep_m * kScale);
        cairo_fill(cr);
      }
    cairo_restore(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1);
    const auto [gx, gy] = px(0.04, kGrabZone_m / 2);
    cairo_rectangle(cr, gx, gy, kGrabZone_m * kScale, 0.08 * kScale);  // grab zone: 1.5" wide between the jaws
    cairo_stroke(cr);
    for (double side : {-1.0, 1.0}) {  // the open jaws, 108 mm apart, 50 mm long
      const auto [jx, jy] = px(0.025, side * 0.054 + 0.006);
      cairo_rectangle(cr, jx, jy, 0.012 * kScale, 0.05 * kScale);
      cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0.5, 0.5, 0.5);
    const auto [lx, ly] = px(kSpan_m - kBehind_m, 0.0);
    cairo_move_to(cr, lx, ly);
    cairo_line_to(cr, lx, ly + kSpan_m * kScale);  // the centreline
    cairo_stroke(cr);
    cairo_rectangle(cr, ox, oy, kSpan_m * kScale, kSpan_m * kScale);
    cairo_stroke(cr);
    char label[64];
    std::snprintf(label, sizeof label, "fingertips %.2f\" (%.0f mm) above the table", height / 0.0254, height * 1000);
    text(cr, ox, oy - 8, label);
  }
  text(cr, 12, 22, "Crossed-IR detection regions for a can's centre (report figure 3-5)");
  text(cr, 12, panel + 72, "Blue: left sensor, red: right, purple: both; box: the 1.5\" grab zone; 20 cm square panels, travel up.");
  text(cr, 12, panel + 92, "The side fields cross over the centreline below about 1\" (report 3.6) and shrink as the hand rises.");
  s.write(out);
}

/// Figure 5-4: at points over the office floor, a robot-sized circle with a heavy line toward
/// perceived north and thin lines toward perceived east, south and west; iron stippled.
void compassNorth(const world::WorldDef& world, const sensors::SensorGeometry& g, std::uint64_t unit_seed,
                  const fs::path& out) {
  constexpr double kScale = 60.0, kSpacing_m = 0.5, kMargin = 30;
  Eigen::Vector2d lo = world.rooms.front().min_m, hi = world.rooms.front().max_m;
  for (const auto& r : world.rooms) {
    lo = lo.cwiseMin(r.min_m);
    hi = hi.cwiseMax(r.max_m);
  }
  const int w = static_cast<int>((hi.x() - lo.x()) * kScale + 2 * kMargin);
  const int h = static_cast<int>((hi.y() - lo.y()) * kScale + 2 * kMargin + 40);
  PngCanvas s(w, h);
  cairo_t* cr = *s;
  const auto px = [&](double x, double y) { return std::pair{kMargin + (x - lo.x()) * kScale, h - kMargin - (y - lo.y()) * kScale}; };
  cairo_set_source_rgb(cr, 0.7, 0.7, 0.7);
  for (const auto& part : world.parts) {
    if (part.shape.kind != world::ShapeKind::Box) continue;
    const Eigen::Vector3d half = part.shape.box_size_m / 2;
    bool first = true;
    for (const auto& c : {Eigen::Vector3d(-half.x(), -half.y(), 0), Eigen::Vector3d(half.x(), -half.y(), 0),
                          Eigen::Vector3d(half.x(), half.y(), 0), Eigen::Vector3d(-half.x(), half.y(), 0)}) {
      const Eigen::Vector3d p = part.pose * c;
      const auto [x, y] = px(p.x(), p.y());
      if (first) cairo_move_to(cr, x, y); else cairo_line_to(cr, x, y);
      first = false;
    }
    cairo_close_path(cr);
    cairo_fill(cr);
  }
  for (const auto& iron : world.iron) {  // stippled regions
    const auto [x, y] = px(iron.at_m.x(), iron.at_m.y());
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    for (int k = 0; k < 40; ++k) {
      const double a = k * 2.4, r = 0.35 * kScale * std::sqrt((k + 0.5) / 40.0);
      cairo_arc(cr, x + r * std::cos(a), y + r * std::sin(a), 1.5, 0, 2 * kPi);
      cairo_fill(cr);
    }
  }
  Rng calibration = stream(unit_seed, "unit_calibration");
  // The compass is drawn after both rings, as in a SensorSet.
  sensors::drawCalibration(sensors::bottomRingDef(), calibration);
  sensors::drawCalibration(sensors::topRingDef(), calibration);
  const sensors::FluxGateCompass compass({}, sensors::MagneticField(world), calibration);
  const double height = g.compass_mount.translation().z();
  for (const auto& p : sensors::freeFloor(world, kSpacing_m, kBaseRadius_m)) {
    const auto c = sensors::perceivedCardinals(compass, {p.x(), p.y(), height});
    const auto [x, y] = px(p.x(), p.y());
    const double r = kBaseRadius_m * kScale;
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1);
    cairo_arc(cr, x, y, r, 0, 2 * kPi);
    cairo_stroke(cr);
    for (const double a : {c.east_rad, c.south_rad, c.west_rad}) {
      cairo_move_to(cr, x, y);
      cairo_line_to(cr, x + r * std::cos(a), y - r * std::sin(a));
    }
    cairo_stroke(cr);
    cairo_set_line_width(cr, 3.5);
    cairo_move_to(cr, x, y);
    cairo_line_to(cr, x + r * std::cos(c.north_rad), y - r * std::sin(c.north_rad));
    cairo_stroke(cr);
  }
  text(cr, 12, 22, "Perceived north over " + world.name + " (report figure 5-4): heavy line north, thin lines east, south, "
                   "west; dots: iron; true north up; unit " + std::to_string(unit_seed));
  s.write(out);
}

}  // namespace

CLI::App* addSensorPicturesCommand(CLI::App& app, SensorPicturesOptions& options) {
  CLI::App* cmd = app.add_subcommand("sensor-pictures", "Draw the report's sensor figures 5-3, 3-5 and 5-4 as PNG files");
  cmd->add_option("--out", options.out_dir, "Output directory (default: results/sensor-pictures)");
  cmd->add_option("--unit-seed", options.unit_seed, "Robot unit whose calibration is drawn (default 1)");
  cmd->add_option("--robot", options.robot_file, "Robot URDF (default: models/herbert.urdf)");
  cmd->add_option("--world", options.world_file, "World for the compass map (default: worlds/office.yaml)");
  cmd->footer("Writes ring_perimeter.png, crossed_ir.png and compass_north.png. Exit status: 0 written, 2 bad input, "
              "1 internal error.");
  return cmd;
}

int drawSensorPictures(const SensorPicturesOptions& options) {
  robot::RobotDescription robot;
  world::WorldDef world;
  try {
    robot = robot::loadRobot(options.robot_file);
    world = world::loadWorld(options.world_file);
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  }
  const fs::path out(options.out_dir);
  fs::create_directories(out);
  const sensors::SensorGeometry geometry = sensors::sensorGeometry(robot);
  ringPerimeter(geometry, options.unit_seed, out / "ring_perimeter.png");
  crossedIr(geometry, out / "crossed_ir.png");
  compassNorth(world, geometry, options.unit_seed, out / "compass_north.png");
  std::cout << "wrote " << (out / "ring_perimeter.png").string() << ", crossed_ir.png, compass_north.png\n";
  return kExitRan;
}

}  // namespace herbert::cli
