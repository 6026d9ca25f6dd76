// The shipped worlds load, hold what their files say, and keep every solid inside the building
// and apart from every other.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sim/world_def.hpp"
#include "sim/world_footprint.hpp"
#include "test_worlds.hpp"

namespace herbert::world {
namespace {

using test::worldFile;

/// The lowest y of any room's clear floor: the southernmost place there is (north is +y).
double southernmostFloor_m(const WorldDef& w) {
  double south = std::numeric_limits<double>::infinity();
  for (const Room& r : w.rooms) south = std::min(south, r.min_m.y() + w.wall_thickness_m / 2);
  return south;
}

bool isWall(const StaticPart& p) { return p.object.starts_with("wall_") || p.name.ends_with("/lintel"); }

/// True if the point lies on an edge of some room (a wall's centre line).
bool onSomeRoomEdge(const WorldDef& w, const Eigen::Vector2d& q) {
  constexpr double kEps_m = 1e-9;
  return std::any_of(w.rooms.begin(), w.rooms.end(), [&](const Room& r) {
    const bool in_x = q.x() >= r.min_m.x() - kEps_m && q.x() <= r.max_m.x() + kEps_m;
    const bool in_y = q.y() >= r.min_m.y() - kEps_m && q.y() <= r.max_m.y() + kEps_m;
    const bool on_x_edge = std::abs(q.y() - r.min_m.y()) < kEps_m || std::abs(q.y() - r.max_m.y()) < kEps_m;
    const bool on_y_edge = std::abs(q.x() - r.min_m.x()) < kEps_m || std::abs(q.x() - r.max_m.x()) < kEps_m;
    return (in_x && on_x_edge) || (in_y && on_y_edge);
  });
}

/// A wall lies on the rooms' edges: every point of its centre line, sampled every 5 cm and
/// stopping half a thickness short of its ends (where it fills a corner), is on some room edge.
bool wallOnRoomEdges(const WorldDef& w, const StaticPart& p) {
  const Eigen::Vector3d size = p.shape.box_size_m;
  const bool along_x = size.x() >= size.y();
  const double length = (along_x ? size.x() : size.y()) - w.wall_thickness_m;
  const Eigen::Vector2d centre = p.pose.translation().head<2>();
  const Eigen::Vector2d axis = along_x ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1);
  const int samples = std::max(2, static_cast<int>(length / 0.05));
  for (int i = 0; i <= samples; ++i)
    if (!onSomeRoomEdge(w, centre + axis * (length * (double(i) / samples - 0.5)))) return false;
  return true;
}

/// Everything else stands on the clear floor of one room.
bool onSomeClearFloor(const WorldDef& w, const StaticPart& p) {
  const Eigen::Vector2d half_wall = Eigen::Vector2d::Constant(w.wall_thickness_m / 2);
  return std::any_of(w.rooms.begin(), w.rooms.end(),
                     [&](const Room& r) { return inside(footprintOf(p), r.min_m + half_wall, r.max_m - half_wall); });
}

/// How deep two axis-aligned boxes (walls and lintels are axis-aligned) interpenetrate: the
/// least overlap over the three axes, m (negative when apart).
double depth_m(const StaticPart& a, const StaticPart& b) {
  const Eigen::Vector3d lo = (a.pose.translation() - a.shape.box_size_m / 2).cwiseMax(b.pose.translation() - b.shape.box_size_m / 2);
  const Eigen::Vector3d hi = (a.pose.translation() + a.shape.box_size_m / 2).cwiseMin(b.pose.translation() + b.shape.box_size_m / 2);
  return (hi - lo).minCoeff();
}

TEST(WorldFiles, OfficeHoldsWhatItsFileSays) {
  const WorldDef w = loadWorld(worldFile("office.yaml"));
  EXPECT_EQ(w.name, "office");
  EXPECT_EQ(w.rooms.size(), 5u);      // corridor, room_west, room_mid, room_east, mail_room
  EXPECT_EQ(w.doorways.size(), 5u);   // three rooms to the corridor, west to mid, mail room to the corridor
  // 17 wall pieces (y=0: 1, y=4: 2, y=5.9: 4, y=10.9: 1, x=0: 2, x=4: 1, x=5: 2, x=10: 2, x=15: 2),
  // 5 lintels + 4 leaves (the mail room's doorway has none), 40 furniture parts (3 legged x 5,
  // shelf 9, 9 boxes, pedestal, mesh).
  EXPECT_EQ(w.parts.size(), 66u);
  EXPECT_EQ(w.surfaces.size(), 15u);  // every furniture item but the waste bin
  // 3 fixed; 10 drawn: 2 on bench_west, 1 on desk_mid, 3 on table_east, 1 on each sideboard,
  // 2 on the floor.
  EXPECT_EQ(w.cans.size(), 13u);
  EXPECT_EQ(std::count_if(w.cans.begin(), w.cans.end(), [](const CanDef& c) { return c.at_m.has_value(); }), 3);
  EXPECT_EQ(w.iron.size(), 3u);
  ASSERT_TRUE(w.rebar.has_value());
  EXPECT_EQ(w.lights.size(), 7u);
  EXPECT_NEAR(w.north_rad, std::numbers::pi / 2, 1e-12);  // north_deg: 90, north is +y
  for (const Doorway& d : w.doorways) EXPECT_NEAR(d.width_m, 26 * 0.0254, 1e-3) << d.name;  // 26" doors (5.4)
}

TEST(WorldFiles, OfficeDetailsComeThroughAsWritten) {
  const WorldDef w = loadWorld(worldFile("office.yaml"));
  // The waste bin's hand-written OBJ: 0.32 m across the rim corners, 0.35 m tall, base on the floor.
  const auto bin = std::find_if(w.parts.begin(), w.parts.end(), [](const StaticPart& p) { return p.name == "waste_bin/mesh"; });
  ASSERT_NE(bin, w.parts.end());
  EXPECT_EQ(bin->shape.kind, ShapeKind::Mesh);
  EXPECT_NEAR((bin->shape.mesh_bounds_m.min() - Eigen::Vector3d(-0.16, -0.16, 0)).norm(), 0.0, 1e-6);
  EXPECT_NEAR((bin->shape.mesh_bounds_m.max() - Eigen::Vector3d(0.16, 0.16, 0.35)).norm(), 0.0, 1e-6);
  // A pedestal offers the square inscribed in its round top: 0.4 m / sqrt(2) on a side, 0.7 m up.
  const Surface* plinth = w.surface("plinth");
  ASSERT_NE(plinth, nullptr);
  EXPECT_NEAR(plinth->size_m.x(), 0.4 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(plinth->centre.translation().z(), 0.7, 1e-12);
  // The book stands on the desk: its top is the desk's 0.74 m plus 3.5 cm.
  EXPECT_NEAR(w.surface("book")->centre.translation().z(), 0.74 + 0.035, 1e-12);
  // The shelf: two sides, a back, a bottom, four inner boards and a top.
  EXPECT_EQ(std::count_if(w.parts.begin(), w.parts.end(), [](const StaticPart& p) { return p.object == "shelf_west"; }), 9);
  // Iron: induced unless a direction is given, which is made a unit vector.
  ASSERT_EQ(w.iron.size(), 3u);
  EXPECT_FALSE(w.iron[0].direction.has_value());
  ASSERT_TRUE(w.iron[2].direction.has_value());
  EXPECT_EQ(*w.iron[2].direction, Eigen::Vector3d(1, 0, 0));
  // The rebar grid covers the whole building when no rectangle is given.
  EXPECT_EQ(w.rebar->min_m, Eigen::Vector2d(0, 0));
  EXPECT_EQ(w.rebar->max_m, Eigen::Vector2d(15, 10.9));
  EXPECT_NEAR(w.earth_field_horizontal_ut, 19.1, 1e-12);
  EXPECT_NEAR(w.earth_field_inclination_rad, 69.5 * std::numbers::pi / 180, 1e-12);
  EXPECT_EQ(w.materials[w.floor_material].name, "tile");
}

TEST(WorldFiles, OfficeCanTopsAreWithinTheArmsReach) {
  const WorldDef w = loadWorld(worldFile("office.yaml"));
  for (const CanDef& c : w.cans) {
    const double z = c.at_m ? c.at_m->z() : c.region->z_m;
    // The arm reaches from the floor to 0.99 m (report 3.2); a can's support is the floor or a
    // top between 0.6 and 0.8 m (the book on the desk adds 3.5 cm).
    EXPECT_TRUE(z == 0.0 || (z >= 0.6 && z <= 0.8)) << c.name << " stands at z = " << z;
  }
}

TEST(WorldFiles, LabHomeIsTheSouthernmostArea) {
  const WorldDef w = loadWorld(worldFile("lab.yaml"));
  // One room and no doors: home is where the robot can go no further south (5.3), the clear
  // floor along the south wall.
  EXPECT_NEAR(w.home_min_m.y(), southernmostFloor_m(w), 1e-9);
  EXPECT_LT(w.home_min_m.x(), w.home_max_m.x());
}

TEST(WorldFiles, OfficeHomeIsTheOpenFloorSouthOfItsDoor) {
  const WorldDef w = loadWorld(worldFile("office.yaml"));
  // 5.3, figure 5-12 middle: homeward, the robot passes a door in an east-west wall, turns south
  // "out into the middle of some large open region" and LIMBO halts it: home begins at that
  // wall's clear face, spans the door, and runs far enough south to hold a halted robot with
  // its can (Herbert 0.457 m across, the arm 0.9 m out: at least 1.5 m).
  const auto door = std::find_if(w.doorways.begin(), w.doorways.end(), [&](const Doorway& d) {
    return std::abs(std::sin(d.wall_direction_rad)) < 1e-9 &&
           std::abs(d.centre_m.y() - w.wall_thickness_m / 2 - w.home_max_m.y()) < 1e-9;
  });
  ASSERT_NE(door, w.doorways.end()) << "no east-west doorway on home's north edge";
  EXPECT_LE(w.home_min_m.x(), door->centre_m.x() - door->width_m / 2);
  EXPECT_GE(w.home_max_m.x(), door->centre_m.x() + door->width_m / 2);
  EXPECT_GE(w.home_max_m.y() - w.home_min_m.y(), 1.5);
  EXPECT_FALSE(door->has_leaf);  // nothing swung into the open floor where LIMBO halts him
}

TEST(WorldFiles, EveryPartStandsInsideSomeRoomOrWall) {
  for (const char* file : {"office.yaml", "lab.yaml"}) {
    const WorldDef w = loadWorld(worldFile(file));
    for (const StaticPart& p : w.parts)
      EXPECT_TRUE(isWall(p) ? wallOnRoomEdges(w, p) : onSomeClearFloor(w, p)) << file << ": " << p.name;
  }
}

TEST(WorldFiles, NoTwoSolidsOverlap) {
  for (const char* file : {"office.yaml", "lab.yaml"}) {
    const WorldDef w = loadWorld(worldFile(file));
    for (std::size_t i = 0; i < w.parts.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        EXPECT_FALSE(overlap(footprintOf(w.parts[i]), footprintOf(w.parts[j])))
            << file << ": " << w.parts[i].name << " and " << w.parts[j].name;
  }
}

TEST(WorldFiles, WallsOfAdjacentRoomsDoNotOverlap) {
  const WorldDef w = loadWorld(worldFile("office.yaml"));
  std::vector<const StaticPart*> walls;
  for (const StaticPart& p : w.parts)
    if (isWall(p)) walls.push_back(&p);
  ASSERT_EQ(walls.size(), 22u);  // 17 pieces and 5 lintels
  for (std::size_t i = 0; i < walls.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      // Touching (depth 0, up to rounding) is how walls meet; any overlap would be a solid inside a solid.
      EXPECT_LT(depth_m(*walls[i], *walls[j]), 1e-9) << walls[i]->name << " and " << walls[j]->name;
  // The walls between room_west, room_mid and room_east and the corridor are built once: the
  // wall along y = 5.9 runs from x = -0.05 to 15.05 less three 0.66 m openings.
  double length_m = 0.0;
  for (const StaticPart* p : walls)
    if (!p->name.ends_with("/lintel") && std::abs(p->pose.translation().y() - 5.9) < 1e-9 && p->shape.box_size_m.y() == 0.1)
      length_m += p->shape.box_size_m.x();
  EXPECT_NEAR(length_m, 15.1 - 3 * 0.66, 1e-9);
}

TEST(WorldFiles, LabKeepsTheScriptedPickupGeometry) {
  const WorldDef w = loadWorld(worldFile("lab.yaml"));
  ASSERT_EQ(w.rooms.size(), 1u);
  EXPECT_EQ(w.doorways.size(), 0u);  // closed
  EXPECT_EQ(w.rooms[0].min_m, Eigen::Vector2d(-2.5, -2.5));
  EXPECT_EQ(w.rooms[0].max_m, Eigen::Vector2d(2.5, 2.5));
  EXPECT_EQ(w.parts.size(), 9u);  // 4 walls, the bench's top and 4 legs
  const Surface* bench = w.surface("bench_1");
  ASSERT_NE(bench, nullptr);
  EXPECT_NEAR(bench->centre.translation().x(), 0.0, 1e-12);
  EXPECT_NEAR(bench->centre.translation().y(), 1.5, 1e-12);
  EXPECT_NEAR(bench->centre.translation().z(), 0.75, 1e-12);  // top face 0.75 m up
  EXPECT_NEAR(bench->size_m.x(), 1.2, 1e-12);                 // long side along x
  EXPECT_NEAR(bench->size_m.y(), 0.6, 1e-12);
  EXPECT_NEAR(bench->centre.translation().y() - bench->size_m.y() / 2, 1.2, 1e-12);  // south edge
  ASSERT_EQ(w.cans.size(), 1u);
  ASSERT_TRUE(w.cans[0].at_m.has_value());
  EXPECT_TRUE(w.cans[0].upright);
  EXPECT_NEAR((*w.cans[0].at_m - Eigen::Vector3d(0, 1.35, 0.75)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(w.cans[0].radius_m, 0.033, 1e-12);  // a 12 oz can: 66 x 122 mm, 15 g
  EXPECT_NEAR(w.cans[0].height_m, 0.122, 1e-12);
  EXPECT_NEAR(w.cans[0].mass_kg, 0.015, 1e-12);
  EXPECT_EQ(w.materials[w.cans[0].material].name, "aluminium");
}

}  // namespace
}  // namespace herbert::world
