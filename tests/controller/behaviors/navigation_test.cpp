// The navigation behaviors (report 5.2, 5.3): Stall, Avoid, Thigmo and Strategic, on synthetic
// IR ring, stall, base-motion and compass streams. Ring positions: 0 just left of straight ahead,
// counter-clockwise; 15 just right of it (ir_map.hpp).

#include "controller/navigation.hpp"

#include "behavior_fixture.hpp"

namespace herbert::controller::testing {
namespace {

using namespace behavior;

Senses ring(IrRings rings) { return {.rings = rings}; }

/// A door (5.3): a narrow aperture of 3 readings (5..7) and a wide one of 9 (10..2).
IrRings doorway() { return bottom({3, 4, 8, 9}); }

/// At the door with the fingers closed on a can, heading `compass` counts.
/// At a doorway, advancing (approaching it) unless `advancing` is false.
Senses atDoor(int compass, bool closed = true, bool advancing = true) {
  return {.finger_separation_m = closed ? 0.06 : 0.108,
          .rings = doorway(),
          .base_motion = advancing ? body::BaseDrive::Increase : body::BaseDrive::Hold,
          .compass = static_cast<std::uint8_t>(compass)};
}

constexpr int kNorth = 0;
constexpr int kEast = 64;
constexpr int kSouth = 128;
constexpr int kWest = 192;

// ---- Stall (5.2) ----------------------------------------------------------------------------

TEST_F(Behaviors, TrekConstantlyUrgesTheRobotForward) {
  const Window w = hold(ring(bottom({12, 13})), 2 * s);  // a wall ahead-right, none in the front 4
  EXPECT_EQ(said("TREK.translate", w), "increase");
  EXPECT_EQ(winner(Resource::Translate), "TREK");
  EXPECT_EQ(last_.commands.translate, body::BaseDrive::Increase);
}

TEST_F(Behaviors, StuckBacksUpAWhileWhenStalled) {
  Senses wall = ring(bottom({12, 13}));
  EXPECT_EQ(said("STUCK.translate", hold(wall, 1 * s)), "");
  Senses stalled = wall;
  stalled.stalled = true;
  const Window w = hold(stalled, 500 * ms);
  EXPECT_EQ(said("STUCK.translate", w), "decrease");
  EXPECT_EQ(winner(Resource::Translate), "STUCK");
  // "Back up for a while": kStuckBackup_ns (2 s) after the stall signal ends.
  const Window after = hold(wall, 3 * s);
  EXPECT_NEAR(static_cast<double>(*last("STUCK.translate", after) - after.from),
              static_cast<double>(kStuckBackup_ns), static_cast<double>(2 * kAnswer_ns));
}

TEST_F(Behaviors, TwistNavTurnsRightBrieflyWhenTheRobotStartsBackingUp) {
  Senses forward = ring(bottom({10, 11}));
  forward.base_motion = body::BaseDrive::Increase;
  EXPECT_EQ(said("TWIST-NAV.rotate", hold(forward, 1 * s)), "");
  Senses backing = forward;
  backing.base_motion = body::BaseDrive::Decrease;
  const Window w = hold(backing, 3 * s);
  EXPECT_EQ(said("TWIST-NAV.rotate", w), "right");
  // "Briefly": kStallTwist_ns (1 s) from the start of the backing up, not while it lasts.
  EXPECT_NEAR(static_cast<double>(*last("TWIST-NAV.rotate", w) - *first("TWIST-NAV.rotate", w)),
              static_cast<double>(kStallTwist_ns), static_cast<double>(kAnswer_ns));
}

// ---- Avoid (5.2) ----------------------------------------------------------------------------

TEST_F(Behaviors, BlockStopsForAnApertureUnderThreeReadingsAhead) {
  // A front position blocked (0, corroborated by 1): stop, over TREK.
  Window w = hold(ring(bottom({0, 1})), 1 * s);
  EXPECT_EQ(said("BLOCK.translate", w), "hold");
  EXPECT_EQ(winner(Resource::Translate), "BLOCK");
  // Both adjacent positions (1 and 14) blocked: a 2-reading gap ahead, impassable.
  EXPECT_EQ(said("BLOCK.translate", hold(ring(bottom({1, 2, 13, 14})), 1 * s)), "hold");
  // Only one side of the gap: passable. A lone front reading: pruned as uncorroborated (5.2).
  EXPECT_EQ(said("BLOCK.translate", hold(ring(bottom({1, 2})), 1 * s)), "");
  EXPECT_EQ(said("BLOCK.translate", hold(ring(bottom({0})), 1 * s)), "");
}

TEST_F(Behaviors, VeerTurnsTowardTheNearestFreeSpaceWhenTheFrontQuadrantIsOccupied) {
  // Figure 5-6's situation: obstacles ahead-left (0, 1) and to the left (6..9); grown, the nearest
  // free position is 14, on the right (one from ahead), the nearest on the left is 3: turn right.
  Window w = hold(ring(bottom({0, 1, 6, 7, 8, 9})), 1 * s);
  EXPECT_EQ(said("VEER.rotate", w), "right");
  EXPECT_EQ(winner(Resource::Rotate), "VEER");
  // Something ahead-right: turn left.
  EXPECT_EQ(said("VEER.rotate", hold(ring(bottom({14, 15})), 1 * s)), "left");
  // Nothing in the front quadrant (the front 4): silent.
  EXPECT_EQ(said("VEER.rotate", hold(ring(bottom({2, 3})), 1 * s)), "");
}

// ---- Thigmo (5.2) ---------------------------------------------------------------------------

TEST_F(Behaviors, LimboStopsWhenNothingIsInTheFrontHalf) {
  const Window w = hold(ring(bottom({6, 7})), 1 * s);  // something behind, on the left
  EXPECT_EQ(said("LIMBO.translate", w), "hold");
  EXPECT_EQ(winner(Resource::Translate), "LIMBO");
  EXPECT_EQ(said("LIMBO.translate", hold(ring(bottom({2, 3})), 1 * s)), "");  // in the front half
}

TEST_F(Behaviors, RetraceBacksUpAWhileOnEnteringAnOpenZone) {
  EXPECT_EQ(said("RETRACE.translate", hold(ring(bottom({2, 3})), 1 * s)), "");
  // All the IR readings vanish (a sharply convex corner): back up for kRetrace_ns (2 s), once.
  const Window w = hold(ring({}), 4 * s);
  EXPECT_EQ(said("RETRACE.translate", w), "decrease");
  EXPECT_NEAR(static_cast<double>(*last("RETRACE.translate", w) - w.from), static_cast<double>(kRetrace_ns),
              static_cast<double>(2 * kAnswer_ns));
  EXPECT_EQ(winner(Resource::Translate), "LIMBO");  // then LIMBO holds the lost robot
}

TEST_F(Behaviors, HugTurnsTowardTheClosestObjectBehindWhenTheFrontIsEmpty) {
  EXPECT_EQ(said("HUG.rotate", hold(ring(bottom({4, 5})), 1 * s)), "left");
  EXPECT_EQ(winner(Resource::Rotate), "HUG");
  EXPECT_EQ(said("HUG.rotate", hold(ring(bottom({10, 11})), 1 * s)), "right");
  // An object in the front 6 (here at the grey positions 2 and 13 of figure 5-9, with 3): silent,
  // and VEER too: the robot goes straight on.
  const Window grey = hold(ring(bottom({2, 3})), 1 * s);
  EXPECT_EQ(said("HUG.rotate", grey), "");
  EXPECT_EQ(said("VEER.rotate", grey), "");
}

TEST_F(Behaviors, ThigmoSeeksALoneReadingThatAvoidPrunes) {
  // A wall's end at a convex corner, seen by one sensor: position 12, on the right at the back
  // edge of the front half. 5.2 prunes uncorroborated readings "for the avoidance behaviors";
  // Thigmo, which seeks objects out, keeps it: no open zone, so RETRACE does not back up, LIMBO
  // does not stop, and HUG turns toward it. Pruned, the map would be empty and RETRACE would
  // back the robot up.
  const Window lone = hold(ring(bottom({12})), 1 * s);
  EXPECT_EQ(said("RETRACE.translate", lone), "");
  EXPECT_EQ(said("LIMBO.translate", lone), "");
  EXPECT_EQ(said("HUG.rotate", lone), "right");
  // The same lone reading in the front quadrant (position 15) is pruned for VEER and BLOCK.
  const Window ahead = hold(ring(bottom({15})), 1 * s);
  EXPECT_EQ(said("VEER.rotate", ahead), "");
  EXPECT_EQ(said("BLOCK.translate", ahead), "");
}

// ---- Strategic (5.3) ------------------------------------------------------------------------

TEST_F(Behaviors, OrientTurnsTowardSouthAtADoorOnTheWayHome) {
  EXPECT_EQ(said("ORIENT.rotate", hold(atDoor(kEast), 1 * s)), "right");  // south is clockwise of east
  EXPECT_EQ(said("ORIENT.rotate", hold(atDoor(kWest), 1 * s)), "left");
  EXPECT_EQ(said("ORIENT.rotate", hold(atDoor(kSouth), 1 * s)), "");        // aligned
  EXPECT_EQ(said("ORIENT.rotate", hold(atDoor(kEast, false), 1 * s)), "");  // outbound
  EXPECT_EQ(said("ORIENT.rotate",
                 hold({.finger_separation_m = 0.06, .rings = bottom({3, 4, 8, 9, 12, 13}), .compass = kEast},
                      1 * s)),
            "");  // no wide aperture: a corridor, not a door
}

TEST_F(Behaviors, LostFindsADoorWhoseJambsAreEachSeenByOneSensor) {
  // Following a wall past a doorway on its left: the near jamb at position 0 and the far one at
  // 4, each seen by one sensor, a gap of 3 (1..3) between and 11 open on the right. Pruning lone
  // readings (5.2, for the avoidance behaviors) would leave an empty map and no door.
  const Senses passing{.rings = bottom({0, 4}), .base_motion = body::BaseDrive::Increase, .compass = kWest};
  EXPECT_EQ(said("LOST.fingers", hold(passing, 1 * s)), "close");
}

TEST_F(Behaviors, BalkForbidsTranslationAtADoorUnlessWithinThirtyDegreesOfHome) {
  const Window w = hold(atDoor(kEast), 1 * s);  // 90 degrees off
  EXPECT_EQ(said("BALK.translate", w), "hold");
  EXPECT_EQ(said("BALK.translate", hold(atDoor(kSouth - compassCounts(20)), 1 * s)), "");  // 20 degrees off
  EXPECT_EQ(said("BALK.translate", hold(atDoor(kSouth + compassCounts(40)), 1 * s)), "hold");
  EXPECT_EQ(said("BALK.translate", hold(atDoor(kEast, false), 1 * s)), "");
}

TEST_F(Behaviors, LostClosesTheHandAtADoorNotApproachedFromHome) {
  // Heading north, away from home: the door was approached from home's direction: nothing.
  EXPECT_EQ(said("LOST.fingers", hold(atDoor(kNorth, false), 1 * s)), "");
  EXPECT_EQ(said("LOST.fingers", hold(atDoor(kNorth + compassCounts(50), false), 1 * s)), "");  // within 55
  // Heading east at a door: close the hand, over GRAB's opening.
  const Window w = hold(atDoor(kEast, false), 1 * s);
  EXPECT_EQ(said("LOST.fingers", w), "close");
  EXPECT_EQ(winner(Resource::Fingers, 1), "LOST");
  EXPECT_EQ(last_.commands.fingers.close, true);
  // It goes on "for a length of time" (kLostHold_ns, 30 s) after the door...
  const Window after = hold({}, kLostHold_ns + 2 * s);
  EXPECT_NEAR(static_cast<double>(*last("LOST.fingers", after) - after.from),
              static_cast<double>(kLostHold_ns), static_cast<double>(2 * kAnswer_ns));
}

// 5.3: LOST checks "every time the robot approaches a door". Halted at home by LIMBO, facing
// south with the home door's jambs behind, the robot approaches none: the hand stays free for
// DEPOSIT. Advancing past the same door, it is checked again.
TEST_F(Behaviors, LostChecksOnlyARobotApproachingTheDoor) {
  EXPECT_EQ(said("LOST.fingers", hold(atDoor(kSouth, false, false), 5 * s)), "");
  EXPECT_EQ(said("LOST.fingers", hold(atDoor(kSouth, false, true), 1 * s)), "close");
}

TEST_F(Behaviors, LostMakesTailTurnTheRobotRoundAndDepositStillOpensTheHand) {
  hold(atDoor(kEast, false), 1 * s);
  // The hand, parked, now closes (the separation falls): TAIL's trigger, simulated by LOST.
  const Window closed = hold({.finger_separation_m = 0.06}, 2 * s);
  EXPECT_EQ(said("TAIL.rotate", closed), "left");
  // At home the can is pressed on a surface: DEPOSIT outranks LOST and opens the hand.
  hold({.wrist = true, .finger_separation_m = 0.06}, 500 * ms);
  EXPECT_EQ(winner(Resource::Fingers, 0), "DEPOSIT");
  EXPECT_EQ(last_.commands.fingers.open, true);
}

}  // namespace
}  // namespace herbert::controller::testing
