#include "sensors/sensor_maps.hpp"

#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sensors/sensor_names.hpp"
#include "sim/physics_world.hpp"
#include "sim/simulation.hpp"
#include "sim/world_build.hpp"

namespace herbert::sensors {
namespace {

constexpr double kPi = std::numbers::pi;
/// Bisection steps for a detection range: 1 m / 2^24, far below anything that matters.
constexpr int kBisections = 24;
/// Parts whose bottom is higher than this are over Herbert's head (4 ft tall, report 1; door
/// lintels): they do not take floor from him.
constexpr double kOverheadClearance_m = 1.3;
/// Figure 3-5's table: a dark wooden top (worlds/office.yaml's dark_wood), 0.72 m high.
constexpr double kTableTop_m = 0.72;

/// A world of one big room and nothing in it but the floor, made of `materials[0]`.
world::WorldDef bareWorld(std::vector<world::Material> materials) {
  world::WorldDef w;
  w.file = "in-memory";
  w.name = "sensor-bench";
  w.materials = std::move(materials);
  w.rooms.push_back({"room", {-50, -50}, {50, 50}});
  w.home_min_m = {-1, -50};
  w.home_max_m = {1, -49};
  return w;
}

world::StaticPart box(const std::string& name, const Eigen::Vector3d& size, const Eigen::Isometry3d& pose, int material) {
  world::StaticPart part;
  part.name = name + "/box";
  part.object = name;
  part.shape.kind = world::ShapeKind::Box;
  part.shape.box_size_m = size;
  part.pose = pose;
  part.material = material;
  return part;
}

/// A built bench world that owns everything it needs.
struct Bench {
  world::WorldDef def;
  PhysicsWorld physics;
  Rng placements{stream(0, "placements")};
  std::unique_ptr<world::BuiltWorld> built;
  explicit Bench(world::WorldDef d) : def(std::move(d)) {
    built = std::make_unique<world::BuiltWorld>(def, physics.dynamics(), placements);
  }
};

/// Crossed-IR detections over a grid of can positions at one hand height.
CrossedIrMap scan(const HandSensorsDef& def, const SensorGeometry& g, double tip_height_m, double x0, double y0,
                  double step, int nx, int ny) {
  world::WorldDef w = bareWorld({material("dark_wood", 0.30, 0.35), material("aluminium", 0.90, 0.85)});
  Eigen::Isometry3d top = Eigen::Isometry3d::Identity();
  top.translation() = Eigen::Vector3d(0.1, 0.0, kTableTop_m - 0.02);
  w.parts.push_back(box("table", {1.2, 1.2, 0.04}, top, 0));
  world::CanDef can;
  can.name = "can";
  can.material = 1;
  can.at_m = Eigen::Vector3d(0.1, 0.0, kTableTop_m);
  w.cans.push_back(can);
  Bench bench(std::move(w));
  btRigidBody& body = *bench.built->cans().front().body;
  const double half_height = bench.built->cans().front().height_m / 2;

  Eigen::Isometry3d tips = Eigen::Isometry3d::Identity();
  tips.translation() = Eigen::Vector3d(0, 0, kTableTop_m + tip_height_m);
  const Eigen::Isometry3d left = tips * g.hand_ir_left, right = tips * g.hand_ir_right;
  const CrossedIr ir(def, {});
  CrossedIrMap map;
  map.tip_height_m = tip_height_m;
  map.x0_m = x0;
  map.y0_m = y0;
  map.step_m = step;
  map.nx = nx;
  map.ny = ny;
  const auto& materials = bench.def.materials;
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      btTransform t = body.getWorldTransform();
      t.setOrigin(btVector3(map.x(ix), map.y(iy), kTableTop_m + half_height));
      body.setWorldTransform(t);
      bench.physics.dynamics().updateSingleAabb(&body);
      map.left.push_back(ir.detects(bench.physics.dynamics(), materials, {}, left, true, nullptr));
      map.right.push_back(ir.detects(bench.physics.dynamics(), materials, {}, right, false, nullptr));
    }
  return map;
}

/// Distance (m) in the plane from `p` to a part's footprint.
double footprintDistance(const world::StaticPart& part, const Eigen::Vector2d& p) {
  const Eigen::Vector3d local3 = part.pose.inverse() * Eigen::Vector3d(p.x(), p.y(), part.pose.translation().z());
  const Eigen::Vector2d local = local3.head<2>();
  const auto& s = part.shape;
  if (s.kind == world::ShapeKind::Cylinder) return std::max(local.norm() - s.radius_m, 0.0);
  Eigen::Vector2d lo, hi;
  if (s.kind == world::ShapeKind::Box) {
    hi = s.box_size_m.head<2>() / 2;
    lo = -hi;
  } else {
    lo = s.mesh_bounds_m.min().head<2>();
    hi = s.mesh_bounds_m.max().head<2>();
  }
  const Eigen::Vector2d outside = (lo - local).cwiseMax(local - hi).cwiseMax(0.0);
  return outside.norm();
}

double partBottom(const world::StaticPart& part) {
  const auto& s = part.shape;
  const double z = part.pose.translation().z();
  if (s.kind == world::ShapeKind::Box) return z - s.box_size_m.z() / 2;
  if (s.kind == world::ShapeKind::Cylinder) return z - s.height_m / 2;
  return z + s.mesh_bounds_m.min().z();
}

}  // namespace

world::Material material(const char* name, double albedo, double specularity) {
  world::Material m;
  m.name = name;
  m.ir_albedo = albedo;
  m.specularity = specularity;
  return m;
}


double angleDifference(double a, double b) {
  double d = std::fmod(a - b, 2 * kPi);
  if (d > kPi) d -= 2 * kPi;
  if (d <= -kPi) d += 2 * kPi;
  return d;
}

SensorGeometry sensorGeometry(const robot::RobotDescription& robot) {
  world::WorldDef w = bareWorld({material("plain", 0.8, 0.0)});
  Rng placements = stream(0, "placements");
  Simulation sim(w, robot, {}, 240.0, placements);
  SensorGeometry g;
  g.bottom_mounts = IrRing::mountsOf(sim.body(), bottomRingDef());
  g.top_mounts = IrRing::mountsOf(sim.body(), topRingDef());
  Eigen::Isometry3d tips = Eigen::Isometry3d::Identity();
  tips.translation() = sim.fingertipCentre();
  g.hand_ir_left = tips.inverse() * sim.body().linkFrame(kHandIrLeft);
  g.hand_ir_right = tips.inverse() * sim.body().linkFrame(kHandIrRight);
  g.compass_mount = sim.body().linkFrame("base_link").inverse() * sim.body().linkFrame(kCompass);
  return g;
}

world::Material whitePaper() {
  world::Material m = material("white_paper", kReferenceAlbedo, 0.0);
  return m;
}

std::vector<double> detectionRanges(const IrRing& ring, const world::Material& target, const Eigen::Vector2d& size_m,
                                    double incidence_rad) {
  const double z = ring.mounts().front().translation().z();
  world::WorldDef w = bareWorld({target});
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0, 0, z);
  pose.linear() = Eigen::AngleAxisd(incidence_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  w.parts.push_back(box("target", {0.002, size_m.x(), size_m.y()}, pose, 0));
  Bench bench(std::move(w));
  std::vector<double> ranges;
  for (int i = 0; i < ring.def().count; ++i) {
    if (ring.status(i) != body::SensorStatus::Good) {
      ranges.push_back(0.0);
      continue;
    }
    // Turn and place the base so this sensor's real axis points along -x at the target's centre.
    const Eigen::Vector3d axis_base = ring.axis(i, Eigen::Isometry3d::Identity());
    const double yaw = kPi - std::atan2(axis_base.y(), axis_base.x());
    const auto detectedAt = [&](double d) {
      Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
      base.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      Eigen::Vector3d mount = ring.mounts()[i].translation();
      mount.z() = 0.0;
      base.translation() = Eigen::Vector3d(d, 0, 0) - base.linear() * mount;
      return ring.sampleOne(i, bench.physics.dynamics(), bench.def.materials, {}, base, nullptr).detected;
    };
    double lo = 0.005, hi = ring.def().beam.max_range_m;
    if (!detectedAt(lo)) {
      ranges.push_back(0.0);
      continue;
    }
    for (int k = 0; k < kBisections; ++k) {
      const double mid = 0.5 * (lo + hi);
      (detectedAt(mid) ? lo : hi) = mid;
    }
    ranges.push_back(lo);
  }
  return ranges;
}

CrossedIrMap crossedIrMap(const HandSensorsDef& def, const SensorGeometry& geometry, double tip_height_m,
                          double step_m) {
  // Figure 3-5's extent: from just behind the fingertips to beyond the IRs' reach, a foot wide.
  const double x0 = -0.05, x1 = 0.25, half_width = 0.15;
  const int nx = static_cast<int>(std::lround((x1 - x0) / step_m)) + 1;
  const int ny = static_cast<int>(std::lround(2 * half_width / step_m)) + 1;
  return scan(def, geometry, tip_height_m, x0, -half_width, step_m, nx, ny);
}

double crossoverHeight(const HandSensorsDef& def, const SensorGeometry& geometry) {
  constexpr double kHeightStep_m = 0.0025, kMaxHeight_m = 0.15, kStep_m = 0.0025;
  double highest = 0.0;
  for (double h = 0.0; h <= kMaxHeight_m + 1e-9; h += kHeightStep_m) {
    const CrossedIrMap line = scan(def, geometry, h, -0.05, 0.0, kStep_m, 121, 1);
    for (int ix = 0; ix < line.nx; ++ix)
      if (line.leftAt(ix, 0) && line.rightAt(ix, 0)) highest = h;
  }
  return highest;
}

double PerceivedCardinals::northError(double true_north_rad) const { return angleDifference(north_rad, true_north_rad); }

double PerceivedCardinals::worstNonOrthogonality() const {
  // Turning clockwise from north: east, south, west, each a quarter turn on.
  const double order[5] = {north_rad, east_rad, south_rad, west_rad, north_rad};
  double worst = 0.0;
  for (int k = 0; k < 4; ++k) {
    double gap = -angleDifference(order[k + 1], order[k]);
    if (gap < 0) gap += 2 * kPi;
    worst = std::max(worst, std::abs(gap - kPi / 2));
  }
  return worst;
}

PerceivedCardinals perceivedCardinals(const FluxGateCompass& compass, const Eigen::Vector3d& at_m) {
  const Eigen::Vector3d field = compass.field().at(at_m);  // turning on the spot leaves it the same
  const auto reading = [&](double yaw) {
    Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
    frame.translation() = at_m;
    frame.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return compass.settledHeading(frame, field);
  };
  // The heading the robot reads falls as it turns left; find where it equals each cardinal.
  const auto facing = [&](double target) {
    constexpr int kScan = 72;
    const auto g = [&](double yaw) { return angleDifference(reading(yaw), target); };
    for (int k = 0; k < kScan; ++k) {
      double a = 2 * kPi * k / kScan, b = 2 * kPi * (k + 1) / kScan;
      double ga = g(a), gb = g(b);
      if (!(ga >= 0 && gb < 0) || ga - gb > kPi) continue;  // a real crossing, not the wrap at pi
      for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (a + b);
        (g(mid) >= 0 ? a : b) = mid;
      }
      return 0.5 * (a + b);
    }
    return 0.0;
  };
  PerceivedCardinals p;
  p.at_m = at_m.head<2>();
  p.north_rad = facing(0.0);
  p.east_rad = facing(kPi / 2);
  p.south_rad = facing(kPi);
  p.west_rad = facing(3 * kPi / 2);
  return p;
}

std::vector<Eigen::Vector2d> freeFloor(const world::WorldDef& world, double spacing_m, double radius_m) {
  std::vector<Eigen::Vector2d> points;
  const double inset = world.wall_thickness_m / 2 + radius_m;
  for (const auto& room : world.rooms) {
    const Eigen::Vector2d lo = room.min_m.array() + inset, hi = room.max_m.array() - inset;
    for (double x = std::ceil(lo.x() / spacing_m) * spacing_m; x <= hi.x(); x += spacing_m)
      for (double y = std::ceil(lo.y() / spacing_m) * spacing_m; y <= hi.y(); y += spacing_m) {
        const Eigen::Vector2d p(x, y);
        const bool clear = std::all_of(world.parts.begin(), world.parts.end(), [&](const world::StaticPart& part) {
          return partBottom(part) > kOverheadClearance_m || footprintDistance(part, p) >= radius_m;
        });
        if (clear) points.push_back(p);
      }
  }
  return points;
}

}  // namespace herbert::sensors
