// The light-striper in scenes built in code (report 4.1, 4.2; figures 4-6, 4-7).

#include <gtest/gtest.h>
#include <urdf_model/model.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "render/camera.hpp"
#include "striper_rig.hpp"

namespace herbert::test {
namespace {

using vision::kDeflections;
using vision::kNoReturn;
using vision::kScanLines;
constexpr double kDeg = std::numbers::pi / 180;
/// Placements of the coverage grid's 35 at which the can must be reported (see the test).
constexpr int kMinReported = 34;

/// Scene instance index of a part or can by name.
int instanceOf(const sensors::LightStriper& striper, const std::string& name) {
  const auto& objects = striper.scene().objects();
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (objects[i].name == name) return static_cast<int>(i);
  return -1;
}

/// A can on a bench at this range and bearing from the camera, nothing else.
world::WorldDef canOnBench(double range_m, double bearing_rad, int can_material = kAluminium) {
  world::WorldDef w = striperWorld();
  const Eigen::Vector2d at = fromCamera(range_m, bearing_rad);
  // The bench reaches 0.25 m behind the can, its long side square to the line of sight.
  const Eigen::Vector2d back = fromCamera(range_m + 0.2, bearing_rad);
  addBench(w, "bench", back, -bearing_rad);
  addCanOf(w, "can", {at.x(), at.y(), kBenchHeight}, can_material);
  return w;
}

int readingsOf(const sensors::StriperSweep& sweep, int instance) {
  int n = 0;
  for (const auto& row : sweep.object)
    for (const std::int32_t o : row) n += o == instance;
  return n;
}

// Figure 4-11, 4.1 and 4.4: a can on a bench 0.5 to 1.8 m (6 ft) away and within 30 degrees of
// the heading is reported. Grid: 5 ranges x 7 bearings from the camera, the bearings spread to
// where the whole can lies within 30 degrees (its centre 30 degrees less its half-width: 3.8
// degrees at 0.5 m, 1.1 at 1.8 m; a can straddling the field's edge has no second side).
// Reported: the LOVPs' can bottom (x, y) lies on the can's own readings (within their columns,
// on their lines or the one below). Along each range x grows with the bearing; along each
// bearing the range the report's disparity stands for on its deflection (figure 4-12, z(A, s))
// grows with the can's, and lies within 0.1 m of its near foot's (chosen: the bottom line's sheet
// meets the can up to a deflection, 1.9 degrees, above its foot). Deterministic: no odds.
//
// 95% (34 of 35) asserted, as the issue asks; measured 35. Denser grids miss only far off, near
// the heading, where the can (1.9 deflections tall at 1.8 m) has one line when the sheet misses
// its foot: 14 x 15 placements, 208 of 210 (both at 1.8 m); 9 x 13, 112 of 117 (four at 1.8 m,
// one at 1.64 m). With the benches' dark wood returning 0.08 of the red, not 0.06, a third of
// the 0.5 m bearings missed too: the bench top's returns just behind the can met its right side
// (figure 4-7: nothing isolates the lit side), so the sides ended more than kCoterminationRows
// apart (34 of 35, 203 of 210, 108 of 117).
TEST(StriperCanFinding, CanOnBenchIsReportedAcrossTheCoverage) {
  constexpr double kCanRadius = 0.033;
  const double ranges[] = {0.5, 0.825, 1.15, 1.475, 1.8};
  constexpr int kBearings = 7;
  int reported = 0, placements = 0;
  // Per range and bearing: x of a report on the can, or -1, and the range it triangulates to.
  std::array<std::array<int, kBearings>, 5> x_of{};
  std::array<std::array<double, kBearings>, 5> range_of{};
  for (std::size_t ri = 0; ri < std::size(ranges); ++ri)
    for (int k = 0; k < kBearings; ++k) {
      const double range = ranges[ri], edge = 30 * kDeg - std::asin(kCanRadius / range);
      const double bearing = -edge + 2 * edge * k / (kBearings - 1);
      const world::WorldDef w = canOnBench(range, bearing);
      Rig rig(w);
      sensors::LightStriper striper(*rig.sim, herbertUrdf());
      vision::LovpChain chain;
      vision::CanReport report;
      for (int row = 0; row < kDeflections; ++row)
        if (auto r = chain.push(striper.deflect(*rig.sim))) report = *r;
      const sensors::StriperSweep& sweep = *striper.lastSweep();
      const int can = instanceOf(striper, "can");
      int top = kDeflections, bottom = -1, left = kScanLines, right = -1;
      for (int row = 0; row < kDeflections; ++row)
        for (int x = 0; x < kScanLines; ++x)
          if (sweep.object[static_cast<std::size_t>(row)][static_cast<std::size_t>(x)] == can) {
            top = std::min(top, row);
            bottom = std::max(bottom, row);
            left = std::min(left, x);
            right = std::max(right, x);
          }
      const bool on_can = report.seen && report.y >= top && report.y <= bottom + 1 && report.x >= left && report.x <= right;
      ++placements;
      reported += on_can;
      x_of[ri][static_cast<std::size_t>(k)] = on_can ? report.x : -1;
      const auto at = on_can ? striper.triangulate(*rig.sim, report.y, report.x, report.disparity) : std::nullopt;
      range_of[ri][static_cast<std::size_t>(k)] = at ? (at->head<2>() - cameraFloorPoint()).norm() : -1;
      if (at) {
        EXPECT_NEAR(range_of[ri][static_cast<std::size_t>(k)], range - kCanRadius, 0.1) << "bearing " << bearing / kDeg;
      }
      std::printf("range %.3f m, bearing %+5.1f deg: %s (%d, %d, %d), triangulated %.2f m\n", range, bearing / kDeg,
                  on_can ? "can" : report.seen ? "elsewhere" : "none", report.x, report.y, report.disparity,
                  range_of[ri][static_cast<std::size_t>(k)]);
    }
  std::printf("can reported at %d of %d placements\n", reported, placements);
  EXPECT_GE(reported, kMinReported) << reported << " of " << placements;
  for (std::size_t ri = 0; ri < std::size(ranges); ++ri)
    for (std::size_t k = 0; k < kBearings; ++k)
      for (std::size_t k2 = k + 1; k2 < kBearings; ++k2)
        if (x_of[ri][k] >= 0 && x_of[ri][k2] >= 0) {
          EXPECT_LT(x_of[ri][k], x_of[ri][k2]) << "range " << ranges[ri];
        }
  for (std::size_t k = 0; k < kBearings; ++k)
    for (std::size_t ri = 0; ri < std::size(ranges); ++ri)
      for (std::size_t ri2 = ri + 1; ri2 < std::size(ranges); ++ri2)
        if (range_of[ri][k] >= 0 && range_of[ri2][k] >= 0) {
          EXPECT_LT(range_of[ri][k], range_of[ri2][k]) << "bearing " << k;
        }
}

/// Sample points of the parked arm (every 3 cm along its four bars; the hand's plate and jaw
/// tips) that the striper camera sees, and that the laser's sheet lights where the shadow they
/// cast on the floor or at bench height (0.75 m) lies in the camera's view. The camera and the
/// sheet are the striper's own (StriperDef: 60 by 75 degree field; 90 degree fan swept from 10 to
/// 68 degrees below the horizontal).
struct ArmInView {
  int seen = 0;
  int shadowing = 0;
};

ArmInView armInView(const HardwareDef& hardware) {
  Rig rig(striperWorld(), {}, 240.0, hardware);
  const auto& body = rig.sim->body();
  const sensors::StriperDef def;
  render::Camera camera;
  camera.pose = body.linkFrame("striper_camera") * Eigen::AngleAxisd(def.scan_tilt_rad, Eigen::Vector3d::UnitX());
  camera.fov_x_rad = def.fov_across_rad;
  camera.fov_y_rad = def.fov_along_rad;
  const auto in_view = [&](const Eigen::Vector3d& p) {
    const auto px = camera.project(p);
    return px && px->x() >= 0 && px->x() <= camera.width_px && px->y() >= 0 && px->y() <= camera.height_px;
  };
  std::vector<Eigen::Vector3d> points;
  for (const char* bar : {"upper_arm", "rod_upper", "forearm", "rod_fore"})
    for (int k = 0; k <= 20; ++k) points.push_back(body.linkFrame(bar) * Eigen::Vector3d(0.03 * k, 0, 0));
  for (double x : {-0.05, 0.0, 0.05})
    for (double y : {-0.07, 0.0, 0.07})
      for (double z : {-0.035, -0.136}) points.push_back(body.linkFrame("hand") * Eigen::Vector3d(x, y, z));
  const Eigen::Isometry3d laser = body.linkFrame("laser_emitter");
  ArmInView arm;
  for (const Eigen::Vector3d& p : points) {
    arm.seen += in_view(p);
    const Eigen::Vector3d d = laser.inverse() * p;
    const double declination = std::atan2(-d.z(), d.x());
    const double across = std::atan2(std::abs(d.y()), std::hypot(d.x(), d.z()));
    if (d.x() <= 0 || declination < def.top_declination_rad ||
        declination > def.top_declination_rad + def.sweep_span_rad || across > def.sheet_fan_rad / 2)
      continue;
    const Eigen::Vector3d ray = (p - laser.translation()).normalized();
    bool shadow_seen = false;
    for (double plane_z : {0.0, kBenchHeight}) {
      if (ray.z() >= 0 || p.z() <= plane_z) continue;
      const Eigen::Vector3d shadow = p + ray * ((plane_z - p.z()) / ray.z());
      shadow_seen = shadow_seen || in_view(shadow);
    }
    arm.shadowing += shadow_seen;
  }
  return arm;
}

// Report 3.5: the parked arm is folded "directly in front of the main body"
// (controller/arm_space.hpp, kHome), beside and above the striper (camera 0.21 m left of the
// arm's plane, 60 degrees across; laser 0.12 m left, sheet 90 degrees wide): the camera sees
// none of it, and where the sheet's edge grazes the front rod (43 degrees right of the laser) the
// shadow falls outside the camera's view (expected 0 and 0, exactly).
// The old park, tips 0.13 m out and 0.66 m up, threw the elbow 0.51 m out at camera height into
// the right part of the view: it must show here, or the test could not tell.
TEST(StriperGeometry, TheParkedArmIsOutOfTheCameraAndLaser) {
  const ArmInView parked = armInView({});
  EXPECT_EQ(parked.seen, 0);
  EXPECT_EQ(parked.shadowing, 0);
  HardwareDef old_park;
  old_park.park_beyond_edge_m = 0.13;
  old_park.park_height_m = 0.66;
  const ArmInView old = armInView(old_park);
  EXPECT_GT(old.seen, 0);
  EXPECT_GT(old.shadowing, 0);
  std::printf("old park: %d arm points in the camera's view, %d shadowing it\n", old.seen, old.shadowing);
}

/// Where one sweep's readings on Herbert's own links lie, his arm parked as `hardware` says.
struct OwnReadings {
  int count = 0;
  double mean_x = 0, mean_row = 0;  ///< scan line (0 left) and deflection (0 top)
};

OwnReadings ownReadings(const HardwareDef& hardware) {
  Rig rig(striperWorld(), {}, 240.0, hardware);
  sensors::LightStriper striper(*rig.sim, herbertUrdf());
  for (int row = 0; row < kDeflections; ++row) striper.deflect(*rig.sim);
  std::vector<int> own;
  for (const auto& [name, link] : herbertUrdf().model->links_)
    if (const int instance = instanceOf(striper, name); instance >= 0) own.push_back(instance);
  OwnReadings r;
  for (int row = 0; row < kDeflections; ++row)
    for (int x = 0; x < kScanLines; ++x)
      if (std::ranges::count(own, striper.lastSweep()->object[static_cast<std::size_t>(row)][static_cast<std::size_t>(x)])) {
        ++r.count;
        r.mean_x += x;
        r.mean_row += row;
      }
  if (r.count > 0) {
    r.mean_x /= r.count;
    r.mean_row /= r.count;
  }
  return r;
}

// Figure 4-6: "the lump in the lower right corner is not part of the exterior scene at all, but
// is the top of the robot's hand". Herbert's links are in the striper's scene: the hand held out
// 0.3 m beyond the base's front edge at 0.8 m (bench height) returns stripes like anything else,
// in the lower right quarter of the image (the arm is 0.21 m right of the camera); parked, the
// arm gives none (expected 0, exactly).
TEST(StriperGeometry, TheRobotsOwnHandAppearsWhenInView) {
  HardwareDef held_out;
  held_out.park_beyond_edge_m = 0.3;
  held_out.park_height_m = 0.8;
  const OwnReadings out = ownReadings(held_out), parked = ownReadings({});
  std::printf("readings on Herbert's own links: %d held out (mean scan line %.0f, deflection %.1f), %d parked\n",
              out.count, out.mean_x, out.mean_row, parked.count);
  EXPECT_GT(out.count, 0);
  EXPECT_GT(out.mean_x, kScanLines / 2);
  EXPECT_GT(out.mean_row, kDeflections / 2);
  EXPECT_EQ(parked.count, 0);
}

// Figure 4-7: the camera sits left of the laser, so a vertical edge's shadow shows on the left
// (camera) side of a tall box standing before a white wall; on the right the wall's readings
// come up to the box.
TEST(StriperGeometry, ShadowFallsOnTheCameraSide) {
  world::WorldDef w = striperWorld();
  addBoxOf(w, "post", {1.2, 0.2, 0.6}, {0.1, 0.1, 1.2}, kCardboard);
  addBoxOf(w, "wall", {2.4, 0.2, 1.0}, {0.1, 4.0, 2.0}, kWhitePaper);
  Rig rig(w);
  sensors::LightStriper striper(*rig.sim, herbertUrdf());
  for (int row = 0; row < kDeflections; ++row) striper.deflect(*rig.sim);
  const sensors::StriperSweep& sweep = *striper.lastSweep();
  const int post = instanceOf(striper, "post/box"), wall = instanceOf(striper, "wall/box");
  int left_gap = 0, right_gap = 0, rows = 0;
  for (int row = 0; row < kDeflections; ++row) {
    const auto& o = sweep.object[static_cast<std::size_t>(row)];
    int first = -1, last = -1;
    for (int x = 0; x < kScanLines; ++x)
      if (o[static_cast<std::size_t>(x)] == post) {
        if (first < 0) first = x;
        last = x;
      }
    if (first < 0) continue;
    int l = first - 1, r = last + 1;
    while (l >= 0 && o[static_cast<std::size_t>(l)] != wall) --l;
    while (r < kScanLines && o[static_cast<std::size_t>(r)] != wall) ++r;
    if (l < 0 || r >= kScanLines) continue;
    ++rows;
    left_gap += first - 1 - l;
    right_gap += r - last - 1;
  }
  ASSERT_GT(rows, 3);
  // Shadow width at the wall: 1.2 m behind the post with a 0.09 m baseline is about 0.09 m,
  // some 10 px; the right side keeps only the 2-degree scan-tilt band (about 2 px).
  EXPECT_GT(left_gap, 2 * right_gap + 2 * rows) << "left " << left_gap << " right " << right_gap << " rows " << rows;
}

// 4.2: dark and specular surfaces return nothing: a black can and a mirror-finish can give no
// reading at all, where an aluminium (painted) can in the same place gives many.
TEST(StriperReturns, BlackAndMirrorCansGiveNoReturn) {
  const auto readings = [](int material) {
    const world::WorldDef w = canOnBench(1.0, 0.0, material);
    Rig rig(w);
    sensors::LightStriper striper(*rig.sim, herbertUrdf());
    for (int row = 0; row < kDeflections; ++row) striper.deflect(*rig.sim);
    return readingsOf(*striper.lastSweep(), instanceOf(striper, "can"));
  };
  EXPECT_GT(readings(kAluminium), 20);
  EXPECT_EQ(readings(kBlackPlastic), 0);
  EXPECT_EQ(readings(kMirror), 0);
}

// 4.3: the top of a printer-sized box is longer than 40 px at any range the striper sees it, so
// it is never a can.
TEST(StriperCanFinding, PrinterSizedBoxIsRejected) {
  for (const double range : {0.8, 1.2, 1.6}) {
    world::WorldDef w = striperWorld();
    const Eigen::Vector2d at = fromCamera(range + 0.2, 0.0);
    addBench(w, "bench", fromCamera(range + 0.3, 0.0), 0.0);
    addBoxOf(w, "printer", {at.x(), at.y(), kBenchHeight + 0.12}, {0.4, 0.45, 0.24}, kCardboard);
    EXPECT_FALSE(sweepOnce(w).report.seen) << "range " << range;
  }
}

// A cluttered room with no can (figure 4-18, top): boxes, a bench, a wall, a pedestal. Seen from
// 20 headings at least 95% (19 of 20) of the views report no can.
TEST(StriperCanFinding, ClutterWithoutCanGivesNoReport) {
  world::WorldDef w = striperWorld();
  addBoxOf(w, "wall_n", {0, 2.6, 1.2}, {6, 0.1, 2.4}, kWhitePaper);
  addBoxOf(w, "wall_e", {2.6, 0, 1.2}, {0.1, 6, 2.4}, kWhitePaper);
  addBench(w, "bench", {1.6, 1.2}, 0.3);
  addBoxOf(w, "crate", {1.4, -0.8, 0.15}, {0.6, 0.4, 0.3}, kCardboard, 0.4);
  addBoxOf(w, "cabinet", {-1.5, 1.5, 0.66}, {0.46, 0.62, 1.32}, kWhitePaper, 0.2);
  addBoxOf(w, "printer", {1.6, 1.3, kBenchHeight + 0.12}, {0.4, 0.45, 0.24}, kCardboard, 0.3);
  addBoxOf(w, "books", {1.9, 1.0, kBenchHeight + 0.05}, {0.25, 0.2, 0.1}, kCardboard, 0.1);
  world::StaticPart pedestal;
  pedestal.name = "pedestal/body";
  pedestal.object = "pedestal";
  pedestal.shape.kind = world::ShapeKind::Cylinder;
  pedestal.shape.radius_m = 0.2;
  pedestal.shape.height_m = 0.7;
  pedestal.pose.translation() = Eigen::Vector3d(-1.0, -1.6, 0.35);
  pedestal.material = kBlackPlastic;
  w.parts.push_back(pedestal);
  int reports = 0;
  for (int k = 0; k < 20; ++k) {
    const SweepResult r = sweepOnce(w, {0, 0, k * 2 * std::numbers::pi / 20});
    reports += r.report.seen;
    if (r.report.seen) {
      const vision::CanCandidate& c = r.report.candidates[static_cast<std::size_t>(r.report.chosen)];
      const std::int32_t o = r.sweep.object[static_cast<std::size_t>(c.bottom_row)][static_cast<std::size_t>(c.left_x)];
      std::printf("heading %d deg: phantom can at (%d, %d, %d), rows %d..%d, x %d..%d, object %d\n", k * 18, r.report.x,
                  r.report.y, r.report.disparity, c.top_row, c.bottom_row, c.left_x, c.right_x, o);
    }
  }
  EXPECT_LE(reports, 1);
}

// Figure 4-6: a lamp mirrored in a shiny bar is a narrow bright spot at the same pixel of its scan
// lines whatever the mirror's deflection: constant-disparity streaks over every line it wins.
TEST(StriperReturns, HighlightsGiveConstantDisparityStreaks) {
  world::WorldDef w = striperWorld();
  world::StaticPart bar;  // a polished rail across the view, 1 m out, at the camera's height
  bar.name = "rail/bar";
  bar.object = "rail";
  bar.shape.kind = world::ShapeKind::Cylinder;
  bar.shape.radius_m = 0.02;
  bar.shape.height_m = 1.5;
  bar.pose.translation() = Eigen::Vector3d(1.2, 0.2, 1.0);
  bar.pose.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  bar.material = kMirror;
  w.parts.push_back(bar);
  world::LightDef lamp;
  lamp.name = "lamp";
  lamp.at_m = Eigen::Vector3d(0.2, 0.2, 2.4);
  w.lights.push_back(lamp);
  const SweepResult r = sweepOnce(w);
  int streak_columns = 0;
  for (int x = 0; x < kScanLines; ++x) {
    int lines = 0;
    bool constant = true;
    int first = -1;
    for (int row = 0; row < kDeflections; ++row) {
      if (!r.sweep.highlight[static_cast<std::size_t>(row)][static_cast<std::size_t>(x)]) continue;
      const int d = r.sweep.image.disparity[static_cast<std::size_t>(row)][static_cast<std::size_t>(x)];
      if (first < 0) first = d;
      constant = constant && d == first;
      ++lines;
    }
    streak_columns += lines >= kDeflections / 2 && constant;
  }
  // Where the lamp's reflection along the rail is narrow (a few pixels) and lies below every
  // laser stripe of the column, it wins at least half the lines at one disparity (measured: 15
  // columns; chosen bound 10).
  EXPECT_GE(streak_columns, 10);
}

// The same scene imaged twice, by two striper instances, gives identical images.
TEST(StriperDeterminism, SameSceneTwiceGivesIdenticalImages) {
  const world::WorldDef w = canOnBench(1.0, 10 * kDeg);
  const SweepResult a = sweepOnce(w), b = sweepOnce(w);
  EXPECT_EQ(a.sweep.image.disparity, b.sweep.image.disparity);
  EXPECT_EQ(a.sweep.object, b.sweep.object);
}

// Each deflection belongs to its own time (issue 4): rendering the views at most once per
// views_interval_deflections and carrying the rendered points along with their objects gives,
// while Herbert turns or drives before a can on a bench and a wall, nearly the image that
// rendering afresh at every deflection gives. Over 3 sweeps per motion, of the returns in
// either image at least 90% (chosen; measured 95.5% turning, 93.4% driving) are in both within a
// pixel of disparity. No reading moves by more: the rest are returns and gaps trading places
// where the brightness is at the threshold (4.2's "narrow spikes") and the two renders sample
// the surface at points a fraction of a pixel apart, or where an edge hid or bared something.
TEST(StriperTiming, RenderingOncePerIntervalMatchesRenderingEveryDeflection) {
  world::WorldDef w = canOnBench(1.0, 5 * kDeg);
  addBoxOf(w, "wall", {3.0, 0.0, 1.2}, {0.1, 6.0, 2.4}, kWhitePaper);
  sensors::StriperDef every;
  every.views_interval_deflections = 1;
  every.motion_tolerance_m = 0;
  every.motion_tolerance_rad = 0;
  for (const auto& [translate, rotate] : {std::pair{body::BaseDrive::Hold, body::BaseDrive::Increase},
                                          std::pair{body::BaseDrive::Decrease, body::BaseDrive::Hold}}) {
    Rig rig(w);
    sensors::LightStriper interval(*rig.sim, herbertUrdf()), fresh(*rig.sim, herbertUrdf(), every);
    body::ActuatorCommands commands;
    commands.translate = translate;
    commands.rotate = rotate;
    int returns = 0, agree = 0, moved = 0;
    while (!interval.lastSweep() || interval.lastSweep()->image.sweep < 3) {
      if (rig.sim->time_s() + 0.5 * rig.sim->step_s() < interval.nextDeflectionTime()) {
        rig.sim->step(commands);
        continue;
      }
      const vision::DisparityLine a = interval.deflect(*rig.sim), b = fresh.deflect(*rig.sim);
      if (a.sweep == 0) continue;  // the base is still gathering speed
      for (int x = 0; x < kScanLines; ++x) {
        const int da = a.disparity[static_cast<std::size_t>(x)], db = b.disparity[static_cast<std::size_t>(x)];
        if (da == kNoReturn && db == kNoReturn) continue;
        ++returns;
        agree += da != kNoReturn && db != kNoReturn && std::abs(da - db) <= 1;
        moved += da != kNoReturn && db != kNoReturn && std::abs(da - db) > 1;
      }
    }
    std::printf("%s: %d of %d returns agree, %d moved; %ld renders against %ld\n",
                rotate == body::BaseDrive::Hold ? "driving" : "turning", agree, returns, moved, interval.renders(),
                fresh.renders());
    EXPECT_GE(agree, 0.9 * returns);
    EXPECT_EQ(moved, 0);
    // 4 sweeps of 32 deflections: at most one render per interval, and the first.
    EXPECT_LE(interval.renders(), 4 * kDeflections / sensors::StriperDef{}.views_interval_deflections + 1);
  }
}

}  // namespace
}  // namespace herbert::test
