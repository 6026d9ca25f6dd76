// Walls generated from rooms: shared edges give one wall, corners and crossings are filled once,
// doorways cut clean openings and hang their leaves where the hinge says.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/world_def.hpp"
#include "test_worlds.hpp"

namespace herbert::world {
namespace {

using test::kInlineFile;

/// A world of the given rooms and doorways, one material, walls 0.1 m thick and 2.4 m high.
WorldDef rooms(const std::string& room_lines, const std::string& doorway_lines = "") {
  return loadWorldString("name: t\nnorth_deg: 90\nfloor_material: m\nwalls: {material: m}\n"
                         "materials:\n"
                         "  - {name: m, ir_albedo: 0.5, laser_reflectance: 0.5, specularity: 0, colour: [0.5, 0.5, 0.5],"
                         " friction: 0.5}\n"
                         "rooms:\n" + room_lines +
                             (doorway_lines.empty() ? "" : "doorways:\n" + doorway_lines) +
                             "home: {min_m: [1, 0.05], max_m: [2, 1]}\n",
                         kInlineFile);
}

double wallVolume_m3(const WorldDef& w) {
  double v = 0.0;
  for (const StaticPart& p : w.parts) v += p.shape.box_size_m.prod();
  return v;
}

TEST(WallPlan, OneRoomHasFourWallsFillingItsCorners) {
  const WorldDef w = rooms("  - {name: a, min_m: [0, 0], max_m: [4, 3]}\n");
  ASSERT_EQ(w.parts.size(), 4u);
  // Walls along x run 4.1 m (past both corners), walls along y 2.9 m (between them).
  EXPECT_NEAR(wallVolume_m3(w), (2 * 4.1 + 2 * 2.9) * 0.1 * 2.4, 1e-12);
}

TEST(WallPlan, RoomsSideBySideShareOneWall) {
  const WorldDef w = rooms("  - {name: a, min_m: [0, 0], max_m: [4, 4]}\n"
                           "  - {name: b, min_m: [4, 0], max_m: [8, 4]}\n");
  // Along x: y = 0 and y = 4, each one wall 8.1 m long; along y: x = 0, 4, 8, each 3.9 m.
  // Doubled walls would give 7 parts and (4 x 4.1 + 4 x 3.9) x 0.24 m^3.
  ASSERT_EQ(w.parts.size(), 5u);
  EXPECT_NEAR(wallVolume_m3(w), (2 * 8.1 + 3 * 3.9) * 0.1 * 2.4, 1e-12);
}

TEST(WallPlan, FourRoomsMeetingAtACrossFillTheCrossingOnce) {
  const WorldDef w = rooms("  - {name: a, min_m: [0, 0], max_m: [3, 3]}\n"
                           "  - {name: b, min_m: [3, 0], max_m: [6, 3]}\n"
                           "  - {name: c, min_m: [0, 3], max_m: [3, 6]}\n"
                           "  - {name: d, min_m: [3, 3], max_m: [6, 6]}\n");
  // Three walls along x of 6.1 m; three lines along y, each cut at y = 3 into two 2.9 m pieces.
  ASSERT_EQ(w.parts.size(), 3u + 6u);
  EXPECT_NEAR(wallVolume_m3(w), (3 * 6.1 + 6 * 2.9) * 0.1 * 2.4, 1e-12);
}

TEST(WallPlan, DoorwayCutsAnOpeningAndHangsItsLeafFromTheHinge) {
  const WorldDef w = rooms("  - {name: a, min_m: [0, 0], max_m: [4, 4]}\n"
                           "  - {name: b, min_m: [0, 4], max_m: [4, 8]}\n",
                           "  - {name: d, at_m: [2, 4.03], leaf: {hinge: -x, opens_to: +y, open_deg: 90, "
                           "material: m}}\n");
  ASSERT_EQ(w.doorways.size(), 1u);
  const Doorway& d = w.doorways[0];
  EXPECT_EQ(d.centre_m, Eigen::Vector2d(2, 4));  // snapped onto the wall's centre line
  EXPECT_NEAR(d.width_m, 0.6604, 1e-12);        // 26" by default (5.4)
  EXPECT_EQ(d.wall_direction_rad, 0.0);
  EXPECT_NEAR(d.leaf_angle_rad, std::numbers::pi / 2, 1e-12);
  double wall_y4_m = 0.0;
  const StaticPart* leaf = nullptr;
  for (const StaticPart& p : w.parts) {
    if (p.object.starts_with("wall_") && p.pose.translation().y() == 4.0 && p.shape.box_size_m.y() == 0.1)
      wall_y4_m += p.shape.box_size_m.x();
    if (p.name == "d/leaf") leaf = &p;
  }
  EXPECT_NEAR(wall_y4_m, 4.1 - 0.6604, 1e-12);  // the wall less the opening
  ASSERT_NE(leaf, nullptr);
  // Hinge on the -x jamb (x = 2 - 0.3302), just off the wall face on the +y side:
  // y = 4 + 0.05 + 0.02; open 90 degrees the leaf points +y, so its centre is half a width on.
  EXPECT_NEAR(leaf->pose.translation().x(), 2 - 0.3302, 1e-12);
  EXPECT_NEAR(leaf->pose.translation().y(), 4 + 0.07 + 0.3302, 1e-12);
  EXPECT_NEAR(leaf->pose.translation().z(), 2.03 / 2, 1e-12);
  EXPECT_NEAR(std::atan2(leaf->pose.linear()(1, 0), leaf->pose.linear()(0, 0)), std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR((leaf->shape.box_size_m - Eigen::Vector3d(0.6604, 0.04, 2.03)).norm(), 0.0, 1e-12);
}

TEST(WallPlan, ArchwayWithoutLeafHasOnlyALintel) {
  const WorldDef w = rooms("  - {name: a, min_m: [0, 0], max_m: [4, 4]}\n"
                           "  - {name: b, min_m: [4, 0], max_m: [8, 4]}\n",
                           "  - {name: arch, at_m: [4, 2], width_m: 1.0, height_m: 2.1}\n");
  ASSERT_EQ(w.doorways.size(), 1u);
  EXPECT_FALSE(w.doorways[0].has_leaf);
  EXPECT_NEAR(w.doorways[0].wall_direction_rad, std::numbers::pi / 2, 1e-12);
  int lintels = 0;
  for (const StaticPart& p : w.parts) {
    EXPECT_NE(p.name, "arch/leaf");
    if (p.name == "arch/lintel") {
      ++lintels;
      EXPECT_NEAR((p.shape.box_size_m - Eigen::Vector3d(0.1, 1.0, 2.4 - 2.1)).norm(), 0.0, 1e-12);
    }
  }
  EXPECT_EQ(lintels, 1);
}

}  // namespace
}  // namespace herbert::world
