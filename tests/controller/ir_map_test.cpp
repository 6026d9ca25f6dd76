// The body IR map of report 5.2 and 5.3: the top/bottom OR, the corroboration filter, apertures,
// door detection, BLOCK's test and the VEER and HUG space tables.

#include "controller/ir_map.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "controller/two_wire.hpp"

namespace herbert::controller::ir_map {
namespace {

Map positions(std::initializer_list<int> ps) {
  Map m = 0;
  for (int p : ps) m = static_cast<Map>(m | (1U << p));
  return m;
}

bool same(RotationWires a, RotationWires b) { return a.left == b.left && a.right == b.right; }

TEST(IrMap, PositionsAreCountedFromStraightAhead) {
  EXPECT_EQ(fromFront(0), 0);   // just left of ahead
  EXPECT_EQ(fromFront(15), 0);  // just right of ahead
  EXPECT_EQ(fromFront(7), 7);
  EXPECT_EQ(fromFront(8), 7);  // straight behind
  EXPECT_TRUE(onLeft(3));
  EXPECT_FALSE(onLeft(12));
}

TEST(IrMap, EachTopSensorIsOredIntoTheBottomPositionsUnderIt) {
  // Top sensor j spans 360/14 = 25.7 degrees from j * 25.7; bottom i sits at (i + 0.5) * 22.5.
  EXPECT_EQ(alignedTop(0), 0);    // 11.25 deg: in top 0's sector [0, 25.7)
  EXPECT_EQ(alignedTop(1), 1);    // 33.75 deg
  EXPECT_EQ(alignedTop(7), 6);    // 168.75 deg: [154.3, 180)
  EXPECT_EQ(alignedTop(8), 7);    // 191.25 deg
  EXPECT_EQ(alignedTop(15), 13);  // 348.75 deg
  // "The top ring of sensors can fill in any obstacles missed by the bottom ring".
  EXPECT_EQ(merge({.bottom = positions({2}), .top = 1U << 13}), positions({2, 15}));
}

TEST(IrMap, UncorroboratedReadingsArePruned) {
  // "Pruning proximity readings that are not corroborated by at least one adjacent sensor".
  EXPECT_EQ(corroborated(positions({0, 5, 6, 10})), positions({5, 6}));
  EXPECT_EQ(corroborated(positions({15, 0})), positions({15, 0}));  // neighbours across the front
  EXPECT_EQ(corroborated(merge({.bottom = positions({1}), .top = 1U << 0})), positions({0, 1}));  // top fills in bottom
}

TEST(IrMap, BlockedMeansAnApertureUnderThreeReadingsAhead) {
  EXPECT_TRUE(blocked(positions({0})));
  EXPECT_TRUE(blocked(positions({15})));
  EXPECT_TRUE(blocked(positions({1, 14})));
  EXPECT_FALSE(blocked(positions({1})));
  EXPECT_FALSE(blocked(positions({2, 13})));
}

TEST(IrMap, AperturesAndDoors) {
  EXPECT_EQ(apertures(0), std::vector<int>{16});
  std::vector<int> runs = apertures(positions({3, 4, 8, 9}));
  std::sort(runs.begin(), runs.end());
  EXPECT_EQ(runs, (std::vector<int>{3, 9}));
  // "Both a narrow aperture (3-5 readings) and a wide aperture (> 8 readings)".
  EXPECT_TRUE(door(positions({3, 4, 8, 9})));
  EXPECT_TRUE(door(positions({0, 6})));           // 5 (1..5) and 9 (7..15)
  EXPECT_FALSE(door(positions({3, 4, 10, 11})));  // 5 and 7: no wide aperture
  EXPECT_FALSE(door(positions({3, 4, 7, 8})));    // 2 and 10: no narrow one
  EXPECT_FALSE(door(0));                          // open space: one wide aperture only
}

TEST(IrMap, VeerTurnsTowardTheNearestFreeSpaceAfterGrowingObstacles) {
  // Figure 5-6's idea: grown obstacles {15, 0, 1, 2} and {5..10}; free agents nearest ahead are
  // 14 on the right (one from ahead) and 3 on the left (three from ahead): the right one wins.
  EXPECT_TRUE(same(veer(positions({0, 1, 6, 7, 8, 9})), kTurnRight));
  EXPECT_TRUE(same(veer(positions({14, 15})), kTurnLeft));
  // A 3-reading gap at 3..5 shrinks to one free position when grown and is then removed as a lone
  // pixel: too small to fit through, so the turn goes to the wider space on the right.
  EXPECT_TRUE(same(veer(positions({0, 1, 2, 6, 7, 8, 9, 10, 11, 12})), kTurnRight));
  EXPECT_TRUE(same(veer(0xFFFF), kTurnRight));  // nowhere to go: turn right (chosen)
}

TEST(IrMap, HugTurnsTowardTheLeadingEdgeOfTheObjectBehind) {
  EXPECT_TRUE(same(*hug(positions({4, 5, 6})), kTurnLeft));     // leading edge at 4
  EXPECT_TRUE(same(*hug(positions({9, 10, 11})), kTurnRight));  // leading edge at 11
  EXPECT_FALSE(hug(positions({1, 2})).has_value());             // only the front 6: not HUG's
  EXPECT_TRUE(same(*hug(positions({3, 12})), kTurnRight));      // a tie: right (chosen)
}

}  // namespace
}  // namespace herbert::controller::ir_map
