#include "cli/plot_figures.hpp"

#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "cli/png_canvas.hpp"
#include "controller/arm_space.hpp"

namespace herbert::cli {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;
/// Herbert's base: 18" across, about 4 ft tall (report 1).
constexpr double kBaseRadius_m = 9 * 0.0254;
constexpr double kBodyHeight_m = 48 * 0.0254;
/// Parts whose underside is higher than this do not obstruct the base and stay off the floor
/// plan (chosen: just above the body's 4 ft; lintels over doorways).
constexpr double kPlanCeiling_m = 1.3;
/// The floor plan's longer side and the arm plot's scale (chosen: legible on a laptop screen).
constexpr double kPlanSize_px = 900;
constexpr double kArmScale_px_per_m = 550;
constexpr double kMargin_px = 40, kTitle_px = 50;

double textWidth(cairo_t* cr, const std::string& s) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

using Point = std::pair<double, double>;

void polyline(cairo_t* cr, const std::vector<Point>& points) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i == 0) cairo_move_to(cr, points[i].first, points[i].second);
    else cairo_line_to(cr, points[i].first, points[i].second);
  }
}

/// A part's footprint on the floor (its pose turns only about z) and its underside height.
std::pair<std::vector<Eigen::Vector2d>, double> footprint(const world::StaticPart& part) {
  const world::Shape& s = part.shape;
  Eigen::AlignedBox3d box;
  switch (s.kind) {
    case world::ShapeKind::Box: box = Eigen::AlignedBox3d(-s.box_size_m / 2, s.box_size_m / 2); break;
    case world::ShapeKind::Cylinder: {
      const Eigen::Vector3d half(s.radius_m, s.radius_m, s.height_m / 2);
      box = Eigen::AlignedBox3d(-half, half);
      break;
    }
    case world::ShapeKind::Mesh: box = s.mesh_bounds_m; break;
  }
  std::vector<Eigen::Vector2d> corners;
  if (s.kind == world::ShapeKind::Cylinder) {
    constexpr int kSides = 24;
    for (int i = 0; i < kSides; ++i) {
      const double a = 2 * kPi * i / kSides;
      corners.push_back((part.pose * Eigen::Vector3d(s.radius_m * std::cos(a), s.radius_m * std::sin(a), 0)).head<2>());
    }
  } else {
    for (const auto c : {Eigen::AlignedBox3d::BottomLeftFloor, Eigen::AlignedBox3d::BottomRightFloor,
                         Eigen::AlignedBox3d::TopRightFloor, Eigen::AlignedBox3d::TopLeftFloor})
      corners.push_back((part.pose * box.corner(c)).head<2>());
  }
  return {corners, part.pose.translation().z() + box.min().z()};
}

/// Round tick spacing: 1, 2 or 5 times a power of ten, giving about `ticks` ticks over `span`.
double tickStep(double span, int ticks) {
  const double raw = span / ticks, decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * decade >= raw) return m * decade;
  return 10 * decade;
}

/// A run's path colour: blue, or red for a failed run; translucent when many runs overlap.
void pathColour(cairo_t* cr, const PlottedRun& run, std::size_t runs) {
  const double alpha = runs > 1 ? 0.6 : 1.0;
  if (run.failed) cairo_set_source_rgba(cr, 0.85, 0.1, 0.1, alpha);
  else cairo_set_source_rgba(cr, 0.1, 0.2, 0.85, alpha);
}

void strokePath(cairo_t* cr, const std::vector<Point>& path) {
  cairo_set_line_width(cr, 2);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  polyline(cr, path);
  cairo_stroke(cr);
}

/// Green and red dots at a path's start and end.
void endDots(cairo_t* cr, const std::vector<Point>& path, double radius_px) {
  for (const auto& [p, green] : {std::pair{path.front(), true}, std::pair{path.back(), false}}) {
    cairo_set_source_rgb(cr, green ? 0.1 : 0.85, green ? 0.7 : 0.1, 0.1);
    cairo_new_sub_path(cr);
    cairo_arc(cr, p.first, p.second, radius_px, 0, 2 * kPi);
    cairo_fill(cr);
  }
}

/// The figure's title, with how many runs it overlays when there are several.
std::string titled(const std::string& title, const std::vector<PlottedRun>& runs) {
  if (runs.size() < 2) return title;
  std::size_t failed = 0;
  for (const PlottedRun& r : runs) failed += r.failed ? 1 : 0;
  return title + " (" + std::to_string(runs.size()) + " runs overlaid, " + std::to_string(failed) + " failed: red)";
}

}  // namespace

void plotBasePaths(const world::WorldDef& world, const std::vector<PlottedRun>& runs, const std::string& title,
                   const fs::path& out) {
  Eigen::AlignedBox2d bounds;
  for (const world::Room& r : world.rooms) bounds.extend(r.min_m).extend(r.max_m);
  for (const PlottedRun& run : runs)
    for (std::size_t i = 0; i < run.trace.time_s.size(); ++i)
      bounds.extend(Eigen::Vector2d(run.trace.base_x_m[i], run.trace.base_y_m[i]));
  bounds.extend(bounds.min() - Eigen::Vector2d::Constant(0.3)).extend(bounds.max() + Eigen::Vector2d::Constant(0.3));
  const double scale = kPlanSize_px / bounds.sizes().maxCoeff();
  const int w = static_cast<int>(bounds.sizes().x() * scale + 2 * kMargin_px);
  const int h = static_cast<int>(bounds.sizes().y() * scale + 2 * kMargin_px + kTitle_px);
  PngCanvas canvas(w, h);
  cairo_t* cr = *canvas;
  const auto px = [&](double x, double y) {
    return Point{kMargin_px + (x - bounds.min().x()) * scale, kTitle_px + kMargin_px + (bounds.max().y() - y) * scale};
  };

  // The home area, the rooms' outlines, then the parts: walls dark, the rest translucent so a
  // table's legs show through its top.
  const auto [hx0, hy0] = px(world.home_min_m.x(), world.home_max_m.y());
  cairo_set_source_rgb(cr, 0.80, 0.93, 0.80);
  cairo_rectangle(cr, hx0, hy0, (world.home_max_m.x() - world.home_min_m.x()) * scale,
                  (world.home_max_m.y() - world.home_min_m.y()) * scale);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
  cairo_set_line_width(cr, 1);
  for (const world::Room& r : world.rooms) {
    const auto [x0, y0] = px(r.min_m.x(), r.max_m.y());
    cairo_rectangle(cr, x0, y0, (r.max_m.x() - r.min_m.x()) * scale, (r.max_m.y() - r.min_m.y()) * scale);
    cairo_stroke(cr);
  }
  for (const world::StaticPart& part : world.parts) {
    const auto [corners, underside_m] = footprint(part);
    if (underside_m > kPlanCeiling_m) continue;
    std::vector<Point> points;
    for (const Eigen::Vector2d& c : corners) points.push_back(px(c.x(), c.y()));
    polyline(cr, points);
    cairo_close_path(cr);
    if (part.object.rfind("wall_", 0) == 0) cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
    else cairo_set_source_rgba(cr, 0.55, 0.42, 0.30, 0.45);
    cairo_fill(cr);
  }
  for (const PlottedRun& run : runs)
    for (const RunTrace::CanPath& can : run.trace.cans) {
      cairo_set_source_rgb(cr, 0.95, 0.55, 0.05);
      cairo_set_line_width(cr, 1.5);
      const auto [fx, fy] = px(can.x_m.front(), can.y_m.front());
      cairo_new_sub_path(cr);
      cairo_arc(cr, fx, fy, 0.033 * scale + 2, 0, 2 * kPi);
      cairo_stroke(cr);
      const auto [lx, ly] = px(can.x_m.back(), can.y_m.back());
      cairo_new_sub_path(cr);
      cairo_arc(cr, lx, ly, 0.033 * scale, 0, 2 * kPi);
      cairo_fill(cr);
    }

  for (const PlottedRun& run : runs) {
    const RunTrace& trace = run.trace;
    // The robot at the start (outline) and the end (filled), each with its heading.
    const std::size_t last = trace.time_s.size() - 1;
    for (const std::size_t i : {std::size_t{0}, last}) {
      const auto [cx, cy] = px(trace.base_x_m[i], trace.base_y_m[i]);
      const double yaw = trace.base_yaw_rad[i];
      cairo_set_source_rgba(cr, 0.15, 0.35, 0.90, i == 0 ? 0.9 : 0.35 / static_cast<double>(runs.size()));
      cairo_new_sub_path(cr);
      cairo_arc(cr, cx, cy, kBaseRadius_m * scale, 0, 2 * kPi);
      cairo_set_line_width(cr, runs.size() > 1 ? 1 : 2);
      if (i == 0) cairo_stroke(cr);
      else cairo_fill(cr);
      cairo_set_source_rgb(cr, 0.05, 0.15, 0.5);
      cairo_move_to(cr, cx, cy);
      cairo_line_to(cr, cx + kBaseRadius_m * scale * std::cos(yaw), cy - kBaseRadius_m * scale * std::sin(yaw));
      cairo_stroke(cr);
    }
  }
  for (const PlottedRun& run : runs) {
    std::vector<Point> path;
    for (std::size_t i = 0; i < run.trace.time_s.size(); ++i) path.push_back(px(run.trace.base_x_m[i], run.trace.base_y_m[i]));
    pathColour(cr, run, runs.size());
    strokePath(cr, path);
  }

  // A 1 m scale bar.
  const double bar_y = h - kMargin_px / 2;
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 2);
  cairo_move_to(cr, kMargin_px, bar_y);
  cairo_line_to(cr, kMargin_px + scale, bar_y);
  cairo_stroke(cr);
  text(cr, kMargin_px + scale + 8, bar_y + 4, "1 m");
  text(cr, kMargin_px, 24, titled(title, runs), 15);
  text(cr, kMargin_px, 42,
       "base path blue, robot at start (ring) and end (disc); walls dark, furniture brown, home green; "
       "cans: first place ring, last disc",
       11);
  canvas.write(out);
}

void plotFingertipPaths(const arm::ArmGeometry& arm, const std::vector<PlottedRun>& runs, const std::string& title,
                        const fs::path& out) {
  // Arm-plane coordinates: out along the heading from the robot's axis, and height.
  std::vector<std::vector<Eigen::Vector2d>> tips;
  for (const PlottedRun& run : runs) {
    const RunTrace& trace = run.trace;
    std::vector<Eigen::Vector2d>& tip = tips.emplace_back();
    for (std::size_t i = 0; i < trace.time_s.size(); ++i) {
      const Eigen::Vector2d heading(std::cos(trace.base_yaw_rad[i]), std::sin(trace.base_yaw_rad[i]));
      const Eigen::Vector2d rel(trace.hand_x_m[i] - trace.base_x_m[i], trace.hand_y_m[i] - trace.base_y_m[i]);
      tip.emplace_back(heading.dot(rel), trace.hand_z_m[i]);
    }
  }
  const double inner = arm.base_radius_m + arm::kWorkspaceCentreBeyondEdge_m - arm::kWorkspaceWidth_m / 2;
  Eigen::AlignedBox2d bounds(Eigen::Vector2d(0, 0), Eigen::Vector2d(inner + arm::kWorkspaceWidth_m + 0.15, kBodyHeight_m + 0.1));
  for (const auto& tip : tips)
    for (const Eigen::Vector2d& p : tip) bounds.extend(p);
  const double s = kArmScale_px_per_m;
  const int w = static_cast<int>(bounds.sizes().x() * s + 2 * kMargin_px);
  const int h = static_cast<int>(bounds.sizes().y() * s + 2 * kMargin_px + kTitle_px);
  PngCanvas canvas(w, h);
  cairo_t* cr = *canvas;
  const auto px = [&](double x, double z) {
    return Point{kMargin_px + (x - bounds.min().x()) * s, kTitle_px + kMargin_px + (bounds.max().y() - z) * s};
  };

  // The body up to its front edge, the floor, the logical workspace (3.1) and AT-HOME (3.5).
  const auto [bx, by] = px(0, kBodyHeight_m);
  cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
  cairo_rectangle(cr, bx, by, arm.base_radius_m * s, kBodyHeight_m * s);
  cairo_fill(cr);
  const auto [wx, wy] = px(inner, arm::kWorkspaceHeight_m);
  cairo_set_source_rgb(cr, 0.2, 0.6, 0.2);
  cairo_set_line_width(cr, 1.5);
  cairo_rectangle(cr, wx, wy, arm::kWorkspaceWidth_m * s, arm::kWorkspaceHeight_m * s);
  cairo_stroke(cr);
  namespace space = controller::arm_space;
  const auto [ax, ay] = px(arm.base_radius_m + space::kHome.x_m - space::kAtHomeHalf_m, space::kHome.z_m + space::kAtHomeHalf_m);
  cairo_set_source_rgb(cr, 0.6, 0.3, 0.7);
  cairo_rectangle(cr, ax, ay, 2 * space::kAtHomeHalf_m * s, 2 * space::kAtHomeHalf_m * s);
  cairo_stroke(cr);
  const auto [sx, sy] = px(arm.shoulder_m.x(), arm.shoulder_m.y());
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_arc(cr, sx, sy, 4, 0, 2 * kPi);
  cairo_fill(cr);
  const auto [f0x, f0y] = px(bounds.min().x(), 0);
  const auto [f1x, f1y] = px(bounds.max().x(), 0);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_move_to(cr, f0x, f0y);
  cairo_line_to(cr, f1x, f1y);
  cairo_stroke(cr);

  for (std::size_t r = 0; r < runs.size(); ++r) {
    std::vector<Point> path;
    for (const Eigen::Vector2d& p : tips[r]) path.push_back(px(p.x(), p.y()));
    pathColour(cr, runs[r], runs.size());
    strokePath(cr, path);
    endDots(cr, path, runs.size() > 1 ? 3 : 5);
  }
  const double bar_y = h - kMargin_px / 2;
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_move_to(cr, w - kMargin_px - 0.1 * s, bar_y);
  cairo_line_to(cr, w - kMargin_px, bar_y);
  cairo_stroke(cr);
  text(cr, w - kMargin_px - 0.1 * s - 50, bar_y + 4, "10 cm");
  text(cr, kMargin_px, 24, titled(title, runs), 15);
  text(cr, kMargin_px, 42,
       "fingertips in the arm's plane (blue, start green, end red); workspace green, AT-HOME purple",
       11);
  canvas.write(out);
}

void plotCenteringPaths(const arm::ArmGeometry& arm, const std::vector<PlottedRun>& runs, const std::string& title,
                        const fs::path& out) {
  // The grab zone (4.4): 3" across the arm's line by 12" along it, centred in the workspace.
  constexpr double kZoneAcross_m = 3 * 0.0254, kZoneAlong_m = 12 * 0.0254;
  // The frame reaches at most this far from the axis; farther parts of a path are clipped
  // (chosen: a room's width; more would shrink the grab zone to a few pixels).
  constexpr double kReach_m = 2.0;
  constexpr double kScale_px_per_m = 400;  // chosen: the grab zone's 3" are 30 px
  const double centre_m = arm.base_radius_m + arm::kWorkspaceCentreBeyondEdge_m;
  // Each run's can in the robot's frame: (left of the arm's line, forward of the axis).
  std::vector<std::vector<Eigen::Vector2d>> paths;
  for (const PlottedRun& run : runs) {
    const RunTrace& t = run.trace;
    std::vector<Eigen::Vector2d> best;
    double best_miss_m = std::numeric_limits<double>::infinity();
    for (const RunTrace::CanPath& can : t.cans) {
      std::vector<Eigen::Vector2d> path;
      double miss_m = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < t.time_s.size(); ++i) {
        const Eigen::Vector2d heading(std::cos(t.base_yaw_rad[i]), std::sin(t.base_yaw_rad[i]));
        const Eigen::Vector2d rel(can.x_m[i] - t.base_x_m[i], can.y_m[i] - t.base_y_m[i]);
        const Eigen::Vector2d p(heading.x() * rel.y() - heading.y() * rel.x(), heading.dot(rel));
        path.push_back(p);
        miss_m = std::min(miss_m, (p - Eigen::Vector2d(0, centre_m)).norm());
      }
      if (miss_m < best_miss_m) best_miss_m = miss_m, best = std::move(path);
    }
    paths.push_back(std::move(best));
  }
  // Wide enough for the legend, deep enough for the body, and symmetric about the arm's line.
  Eigen::AlignedBox2d bounds(Eigen::Vector2d(-0.8, -arm.base_radius_m), Eigen::Vector2d(0.8, centre_m + 0.4));
  for (const auto& path : paths)
    for (const Eigen::Vector2d& p : path) {
      const Eigen::Vector2d kept = p.cwiseMax(Eigen::Vector2d(-kReach_m, 0)).cwiseMin(Eigen::Vector2d(kReach_m, kReach_m));
      bounds.extend(Eigen::Vector2d(std::abs(kept.x()), kept.y())).extend(Eigen::Vector2d(-std::abs(kept.x()), kept.y()));
    }
  bounds.extend(bounds.min() - Eigen::Vector2d::Constant(0.05)).extend(bounds.max() + Eigen::Vector2d::Constant(0.05));
  const double s = kScale_px_per_m;
  const int w = static_cast<int>(bounds.sizes().x() * s + 2 * kMargin_px);
  const int h = static_cast<int>(bounds.sizes().y() * s + 2 * kMargin_px + kTitle_px);
  PngCanvas canvas(w, h);
  cairo_t* cr = *canvas;
  // Seen from above with the robot's heading up: its left is the picture's left.
  const auto px = [&](const Eigen::Vector2d& p) {
    return Point{kMargin_px + (bounds.max().x() - p.x()) * s, kTitle_px + kMargin_px + (bounds.max().y() - p.y()) * s};
  };
  const auto [ox, oy] = px(Eigen::Vector2d::Zero());
  cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
  cairo_arc(cr, ox, oy, arm.base_radius_m * s, 0, 2 * kPi);
  cairo_fill(cr);
  // The arm's line across the workspace, and the grab zone around its centre.
  const auto [ix, iy] = px({0, centre_m - arm::kWorkspaceWidth_m / 2});
  const auto [jx, jy] = px({0, centre_m + arm::kWorkspaceWidth_m / 2});
  cairo_set_source_rgb(cr, 0.2, 0.6, 0.2);
  cairo_set_line_width(cr, 1.5);
  cairo_move_to(cr, ix, iy);
  cairo_line_to(cr, jx, jy);
  cairo_stroke(cr);
  const auto [zx, zy] = px({kZoneAcross_m / 2, centre_m + kZoneAlong_m / 2});
  cairo_rectangle(cr, zx, zy, kZoneAcross_m * s, kZoneAlong_m * s);
  cairo_stroke(cr);
  cairo_save(cr);
  cairo_rectangle(cr, kMargin_px, kTitle_px + kMargin_px, bounds.sizes().x() * s, bounds.sizes().y() * s);
  cairo_clip(cr);
  for (std::size_t r = 0; r < runs.size(); ++r) {
    if (paths[r].empty()) continue;
    std::vector<Point> path;
    for (const Eigen::Vector2d& p : paths[r]) path.push_back(px(p));
    pathColour(cr, runs[r], runs.size());
    strokePath(cr, path);
    endDots(cr, path, runs.size() > 1 ? 3 : 5);
  }
  cairo_restore(cr);
  const double bar_y = h - kMargin_px / 2;
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_move_to(cr, kMargin_px, bar_y);
  cairo_line_to(cr, kMargin_px + 0.1 * s, bar_y);
  cairo_stroke(cr);
  text(cr, kMargin_px + 0.1 * s + 8, bar_y + 4, "10 cm");
  text(cr, kMargin_px, 24, titled(title, runs), 15);
  text(cr, kMargin_px, 42, "the can from above in the robot's frame, heading up (start green, end red)", 11);
  text(cr, kMargin_px, 56, "the arm's line across the workspace and the 3\" x 12\" grab zone green; the body grey", 11);
  canvas.write(out);
}

void plotTimeline(const ControlTimeline& control, double end_s, const std::string& title, const fs::path& out) {
  constexpr double kLabel_px = 130, kRow_px = 30, kWidth_px = 1100, kSwatchColumn_px = 180;
  // Twenty hues, given in order of first appearance (chosen: matplotlib's "tab10" and then its
  // light halves from "tab20"); past twenty they repeat and the bars' labels tell them apart.
  constexpr std::array<std::array<int, 3>, 20> kPalette = {{
      {31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40}, {148, 103, 189}, {140, 86, 75},
      {227, 119, 194}, {127, 127, 127}, {188, 189, 34}, {23, 190, 207}, {174, 199, 232}, {255, 187, 120},
      {152, 223, 138}, {255, 152, 150}, {197, 176, 213}, {196, 156, 148}, {247, 182, 210}, {199, 199, 199},
      {219, 219, 141}, {158, 218, 229}}};
  std::map<std::string, std::size_t> colour;
  std::vector<std::string> modules;
  for (const auto& row : control.rows)
    for (const std::string& m : row.module)
      if (!m.empty() && colour.emplace(m, modules.size()).second) modules.push_back(m);
  const int per_line = static_cast<int>((kWidth_px - 2 * kMargin_px) / kSwatchColumn_px);
  const double legend_rows = std::ceil(static_cast<double>(modules.size()) / per_line);
  const double axis_y = kTitle_px + kMargin_px + kRow_px * static_cast<double>(std::max<std::size_t>(control.wires.size(), 1));
  const int h = static_cast<int>(axis_y + 40 + legend_rows * 20 + kMargin_px);
  PngCanvas canvas(static_cast<int>(kWidth_px), h);
  cairo_t* cr = *canvas;
  const auto paint = [&](std::size_t index) {
    const auto& c = kPalette[index % kPalette.size()];
    cairo_set_source_rgb(cr, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
  };
  const double x0 = kMargin_px + kLabel_px, span_px = kWidth_px - kMargin_px - x0;
  const double span_s = std::max(end_s, control.rows.empty() ? 0.0 : control.rows.back().time_s);
  const auto px = [&](double t) { return x0 + (span_s > 0 ? t / span_s : 0) * span_px; };

  if (control.wires.empty())
    text(cr, x0, kTitle_px + kMargin_px + 18, "no module drove the body: a scripted trial");
  for (std::size_t w = 0; w < control.wires.size(); ++w) {
    const double y = kTitle_px + kMargin_px + kRow_px * static_cast<double>(w);
    text(cr, kMargin_px, y + kRow_px / 2 + 4, control.wires[w]);
    cairo_set_source_rgb(cr, 0.93, 0.93, 0.93);
    cairo_rectangle(cr, x0, y + 3, span_px, kRow_px - 6);
    cairo_fill(cr);
    // One bar per stretch of rows with the same module in charge.
    for (std::size_t i = 0; i < control.rows.size();) {
      const std::string& m = control.rows[i].module[w];
      std::size_t next = i + 1;
      while (next < control.rows.size() && control.rows[next].module[w] == m) ++next;
      const double a = px(control.rows[i].time_s), b = px(next < control.rows.size() ? control.rows[next].time_s : span_s);
      i = next;
      if (m.empty()) continue;
      paint(colour[m]);
      cairo_rectangle(cr, a, y + 3, std::max(b - a, 1.0), kRow_px - 6);
      cairo_fill(cr);
      cairo_set_font_size(cr, 10);
      if (textWidth(cr, m) + 6 < b - a) text(cr, a + 3, y + kRow_px / 2 + 4, m, 10);
    }
  }
  // The time axis.
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_move_to(cr, x0, axis_y);
  cairo_line_to(cr, x0 + span_px, axis_y);
  cairo_stroke(cr);
  if (span_s > 0) {
    const double step = tickStep(span_s, 10);
    for (double t = 0; t <= span_s + 1e-9; t += step) {
      cairo_move_to(cr, px(t), axis_y);
      cairo_line_to(cr, px(t), axis_y + 5);
      cairo_stroke(cr);
      char label[16];
      std::snprintf(label, sizeof label, "%g", t);
      text(cr, px(t) - 6, axis_y + 18, label, 11);
    }
  }
  text(cr, x0 + span_px - 90, axis_y + 32, "simulated time, s", 11);
  for (std::size_t i = 0; i < modules.size(); ++i) {
    const double x = kMargin_px + kSwatchColumn_px * static_cast<double>(static_cast<int>(i) % per_line);
    const double y = axis_y + 44 + 20 * static_cast<double>(static_cast<int>(i) / per_line);
    paint(i);
    cairo_rectangle(cr, x, y - 10, 14, 12);
    cairo_fill(cr);
    text(cr, x + 20, y, modules[i], 11);
  }
  text(cr, kMargin_px, 24, title, 15);
  text(cr, kMargin_px, 42, "which module's packets each drive wire acted on (report figure 2-2, over the whole run); "
                           "grey: none, the default applies", 11);
  canvas.write(out);
}

}  // namespace herbert::cli
