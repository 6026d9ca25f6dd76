// The base's behaviors for the arm and the eyes (report 3.6, 4.3): Swivel, Seek and Lock, on
// synthetic crossed-IR, LOVP, hand and base streams.

#include "controller/base_levels.hpp"

#include "behavior_fixture.hpp"

namespace herbert::controller::testing {
namespace {

using namespace behavior;

/// The hand out in the workspace (POINT holds the base), nothing sensed.
Senses armOut() { return {.hand = kInSpaceLow}; }
Senses leftIr() {
  Senses s = armOut();
  s.ir_left = true;
  return s;
}
Senses rightIr() {
  Senses s = armOut();
  s.ir_right = true;
  return s;
}
Senses bothIr() {
  Senses s = armOut();
  s.ir_left = s.ir_right = true;
  return s;
}

// ---- Swivel (3.6) ---------------------------------------------------------------------------

TEST_F(Behaviors, FreezeHoldsTranslationByDefault) {
  const Window w = hold({}, 1 * s);
  EXPECT_EQ(said("FREEZE.translate", w), "hold");
  // With every navigation and vision level off, it alone drives the translation.
  for (const char* level : {"Stall", "Thigmo", "Avoid", "Strategic", "Seek", "Lock"}) {
    colony_.setLevelOn(colony_.level(level), false);
  }
  hold({}, 1 * s);
  EXPECT_EQ(winner(Resource::Translate), "FREEZE");
  EXPECT_EQ(last_.commands.translate, body::BaseDrive::Hold);
}

TEST_F(Behaviors, LimpHoldsRotationByDefault) {
  EXPECT_EQ(said("LIMP.rotate", hold({}, 1 * s)), "no-rotation");
  for (const char* level : {"Stall", "Thigmo", "Avoid", "Strategic", "Seek", "Lock"}) {
    colony_.setLevelOn(colony_.level(level), false);
  }
  hold({}, 1 * s);
  EXPECT_EQ(winner(Resource::Rotate), "LIMP");
  EXPECT_EQ(last_.commands.rotate, body::BaseDrive::Hold);
}

TEST_F(Behaviors, TwistTurnsTowardAOneSidedCanAfterALongWaitForALimitedTime) {
  const Window w = hold(leftIr(), 3 * s);
  // Silent for the "long delay" (kTwistWait_ns, 1.5 s)...
  // (the delay starts at the first board run that sees the pattern and ends at a run: two periods)
  EXPECT_NEAR(static_cast<double>(*first("TWIST.rotate", w) - w.from), static_cast<double>(kTwistWait_ns),
              static_cast<double>(2 * kAnswer_ns));
  // ... then the left IR alone (which looks right) turns the robot right, for at most
  // kTwistMaxTurn_ns, the rising edge being one event.
  EXPECT_EQ(said("TWIST.rotate", w), "right");
  EXPECT_NEAR(static_cast<double>(*last("TWIST.rotate", w) - *first("TWIST.rotate", w)),
              static_cast<double>(kTwistMaxTurn_ns), static_cast<double>(kAnswer_ns));
  EXPECT_EQ(said("TWIST.rotate", hold(leftIr(), 2 * s)), "");
}

TEST_F(Behaviors, TwistStillTurnsWhenBacksRetreatHidesTheCanForAWhile) {
  // BACK draws the hand back for kBackPulse_ns whenever one IR alone sees the can, and the can
  // drops out of that IR's range: the one-sided pattern comes and goes. TWIST remembers each IR
  // for kTwistSeen_ns, so gaps shorter than that do not restart its wait, and it turns after
  // kTwistWait_ns from the first sighting, while the left IR sees the can again (the second
  // sighting spans 1.2 to 2.1 s, the wait ends between 1.5 s and two board periods later).
  const TimeNs on = 900 * ms, off = 300 * ms;
  static_assert(off + kAnswer_ns < kTwistSeen_ns, "the gaps must be shorter than TWIST's memory");
  const TimeNs start = now_;
  for (int k = 0; k < 3; ++k) {
    hold(leftIr(), on);
    hold(armOut(), off);
  }
  const Window w{start, now_};
  ASSERT_TRUE(first("TWIST.rotate", w).has_value());  // a wait for 1.5 s of unbroken sighting never ends
  EXPECT_NEAR(static_cast<double>(*first("TWIST.rotate", w) - start), static_cast<double>(kTwistWait_ns),
              static_cast<double>(2 * kAnswer_ns));
  EXPECT_EQ(said("TWIST.rotate", w).substr(0, 5), "right");
}

TEST_F(Behaviors, TwistStopsWhenBothSeeTheCanOrWhenItIsLost) {
  // Holds `senses` until TWIST starts turning; then its mode has kTwistMaxTurn_ns left.
  int twists = 0;  // TWIST's packets so far
  const auto untilTwisting = [&](const Senses& senses) {
    for (TimeNs t = 0; t < 3 * s && count("TWIST.rotate", {0, now_ + 1}) == twists; t += 10 * ms) {
      hold(senses, 10 * ms);
    }
    twists = count("TWIST.rotate", {0, now_ + 1});
  };
  untilTwisting(rightIr());
  EXPECT_EQ(said("TWIST.rotate", Window{0, now_}), "left");  // the right IR alone: turn left
  const Window both = hold(bothIr(), 300 * ms);               // satisfied: both see the can
  EXPECT_EQ(said("TWIST.rotate", both), "");
  hold(armOut(), 3 * s);
  twists = count("TWIST.rotate", {0, now_ + 1});
  untilTwisting(rightIr());
  const Window lost = hold(armOut(), 150 * ms);  // "if ... the can is lost ... the robot stops"
  EXPECT_EQ(said("TWIST.rotate", lost), "no-rotation");
}

TEST_F(Behaviors, QuenchLocksRotationOnceBothIrsWereOnRecentlyUntilNeitherIsForALongWhile) {
  EXPECT_EQ(said("QUENCH.rotate", hold(leftIr(), 3 * s)), "");  // one side only: silent
  hold(armOut(), 3 * s);
  // Left on, then (not at the same time) right on: the asymmetry changed side.
  hold(leftIr(), 500 * ms);
  hold(armOut(), 300 * ms);
  const Window w = hold(rightIr(), 3 * s);
  EXPECT_EQ(said("QUENCH.rotate", w), "no-rotation");
  EXPECT_LE(*first("QUENCH.rotate", w) - w.from, kAnswer_ns);
  // The right IR stays on long after the left one's monostable ran out: QUENCH stays in, since only
  // "a long interval in which neither IR is active" ends it.
  EXPECT_GE(*last("QUENCH.rotate", w), w.to - kAnswer_ns);
  EXPECT_EQ(winner(Resource::Rotate), "QUENCH");  // over TWIST, which now wants to turn left
  // Neither IR for kQuenchRecent_ns (2 s): both monostables out, QUENCH lets go.
  const Window dark = hold(armOut(), 3 * s);
  EXPECT_NEAR(static_cast<double>(*last("QUENCH.rotate", dark) - dark.from),
              static_cast<double>(kQuenchRecent_ns), static_cast<double>(2 * kAnswer_ns));
}

TEST_F(Behaviors, SwivelLeavesTheBaseAloneWhileTheHandIsParked) {
  // A parked hand's IRs see a wall on one side, then a jamb on the other, as the robot drives.
  Senses left{.ir_left = true}, right{.ir_right = true};
  const Window one_side = hold(left, 3 * s);
  EXPECT_EQ(said("TWIST.rotate", one_side), "");  // out, it would turn after kTwistWait_ns
  hold({}, 300 * ms);
  const Window other_side = hold(right, 1 * s);
  EXPECT_EQ(said("QUENCH.rotate", other_side), "");  // out, it would lock rotation at once
}

// ---- Seek (4.3) -----------------------------------------------------------------------------

CanSighting can(int x, int y, int disparity) {
  return {.seen = true,
          .x = static_cast<std::uint8_t>(x),
          .y = static_cast<std::uint8_t>(y),
          .disparity = static_cast<std::uint8_t>(disparity)};
}

TEST_F(Behaviors, AlignEmitsABriefRotationPulsePerScanTowardTheCan) {
  // A can left of the workspace's slice: one kAlignPulse_ns (0.1 s) left turn per report.
  const Window w = hold({}, kScanPeriod_ns, can(40, 12, 140));
  EXPECT_EQ(said("ALIGN.rotate", w), "left");
  EXPECT_NEAR(static_cast<double>(*last("ALIGN.rotate", w) - *first("ALIGN.rotate", w)),
              static_cast<double>(kAlignPulse_ns), static_cast<double>(kAnswer_ns));
  EXPECT_EQ(said("ALIGN.rotate", hold({}, kScanPeriod_ns, can(220, 12, 140))), "right");
  // Inside the slice (128 +/- 8 lines), or no can: silent.
  EXPECT_EQ(said("ALIGN.rotate", hold({}, kScanPeriod_ns, can(130, 12, 140))), "");
  EXPECT_EQ(said("ALIGN.rotate", hold({}, kScanPeriod_ns, CanSighting{})), "");
}

TEST_F(Behaviors, ApproachAdvancesOrRetreatsByThePerRowDisparityWindow) {
  // Row 10's window: far 116, near 180 (testStriper()). Disparity 60: beyond the workspace.
  const Window far = hold({}, kScanPeriod_ns, can(128, 10, 60));
  EXPECT_EQ(said("APPROACH.translate", far), "increase");
  EXPECT_NEAR(static_cast<double>(*last("APPROACH.translate", far) - *first("APPROACH.translate", far)),
              static_cast<double>(kApproachPulse_ns), static_cast<double>(kAnswer_ns));
  EXPECT_EQ(said("APPROACH.translate", hold({}, kScanPeriod_ns, can(128, 10, 220))), "decrease");
  EXPECT_EQ(said("APPROACH.translate", hold({}, kScanPeriod_ns, can(128, 10, 150))), "");  // in range
  EXPECT_EQ(said("APPROACH.translate", hold({}, kScanPeriod_ns, can(60, 10, 60))), "");    // aim first
}

TEST_F(Behaviors, StareHoldsTheBaseForTwoScansAfterACanAndGetsBored) {
  const Window w = hold({}, 3 * s, can(128, 10, 150));
  EXPECT_EQ(said("STARE.translate", w), "hold");
  EXPECT_EQ(said("STARE.rotate", w), "no-rotation");
  // "Within the last two scans": 2.2 s after the report.
  EXPECT_NEAR(static_cast<double>(*last("STARE.translate", w) - w.from), static_cast<double>(kStareRecent_ns),
              static_cast<double>(2 * kAnswer_ns));
  // Seen on every scan for kStareBoredAfter_ns (30 s): bored, it lets the base go.
  TimeNs bored_at = 0;
  for (TimeNs t = 0; t < kStareBoredAfter_ns + 5 * s; t += kScanPeriod_ns) {
    const Window scan = hold({}, kScanPeriod_ns, can(128, 10, 150));
    if (bored_at == 0 && count("STARE.translate", scan) == 0) bored_at = t;
  }
  EXPECT_NEAR(static_cast<double>(bored_at), static_cast<double>(kStareBoredAfter_ns),
              static_cast<double>(kScanPeriod_ns + kAnswer_ns));
  // And it stays bored for a while even with no can.
  EXPECT_EQ(said("STARE.translate", hold({}, 5 * s, can(128, 10, 150))), "");
}

TEST_F(Behaviors, TailTurnsTheRobotRoundOncePerClosureWhenTheHandIsParkedClosed) {
  EXPECT_EQ(said("TAIL.rotate", hold({}, 1 * s)), "");  // parked, fingers open: silent
  Senses closed{.finger_separation_m = 0.06};
  const Window w = hold(closed, kTailTurn_ns + 2 * s);
  EXPECT_EQ(said("TAIL.rotate", w), "left");
  // Ballistic: kTailTurn_ns of turning (180 degrees at 22.5 deg/s), once per closure.
  EXPECT_NEAR(static_cast<double>(*last("TAIL.rotate", w) - *first("TAIL.rotate", w)),
              static_cast<double>(kTailTurn_ns), static_cast<double>(kAnswer_ns));
  EXPECT_EQ(winner(Resource::Rotate), "LIMP");
  EXPECT_EQ(said("TAIL.rotate", hold(closed, 2 * s)), "");
  // "Only on the initial closure" (5.3): the arm goes out and parks again, the fingers still shut
  // (LOST holding them): no second turn.
  hold({.hand = kInSpaceLow, .finger_separation_m = 0.06}, 3 * s);
  EXPECT_EQ(said("TAIL.rotate", hold(closed, kTailTurn_ns)), "");
  // The fingers open and close again at home: a new closure, a new turn.
  hold({}, 1 * s);
  EXPECT_EQ(said("TAIL.rotate", hold(closed, 2 * s)), "left");
}

// The parked hand and its can stand out in front: TAIL turns away from the side where the rings
// see more (a wall on the left, positions 3 to 6: a right turn), and keeps that direction for
// the whole turn even when the wall leaves the map as the robot turns.
TEST_F(Behaviors, TailTurnsAwayFromTheWallBesideIt) {
  Senses closed{.finger_separation_m = 0.06, .rings = bottom({3, 4, 5, 6})};
  EXPECT_EQ(said("TAIL.rotate", hold(closed, 2 * s)), "right");
  closed.rings = {};
  EXPECT_EQ(said("TAIL.rotate", hold(closed, 2 * s)), "right");
}

// ---- Lock (4.3) -----------------------------------------------------------------------------

TEST_F(Behaviors, TuckFreezesTheArmWhileTheBaseMovesAndForAWhileAfter) {
  Senses stopped{.hand = kInSpaceLow};
  EXPECT_EQ(said("TUCK.arm", hold(stopped, 1 * s)), "");
  Senses moving = stopped;
  moving.base_motion = body::BaseDrive::Decrease;
  const Window w = hold(moving, 1 * s);
  EXPECT_EQ(said("TUCK.arm", w), "stop");
  EXPECT_EQ(winner(Resource::Arm), "TUCK");  // over everything of the arm
  const Window after = hold(stopped, 5 * s);
  EXPECT_NEAR(static_cast<double>(*last("TUCK.arm", after) - after.from), static_cast<double>(kTuckRecent_ns),
              static_cast<double>(2 * kAnswer_ns));
  EXPECT_EQ(winner(Resource::Arm), "DESCEND");  // released: "time for it to extend"
}

// 4.3: "we do not want the arm to be deployed until the robot has finished aligning itself with
// the can": with the hand empty, a turn (ALIGN's pulses) holds the arm as an advance does, for
// kTuckRecent_ns after.
TEST_F(Behaviors, TuckAlsoWaitsForTheBaseToStopTurning) {
  Senses stopped{.hand = kInSpaceLow};
  hold(stopped, 1 * s);
  Senses turning = stopped;
  turning.base_turn = body::BaseDrive::Increase;
  EXPECT_EQ(said("TUCK.arm", hold(turning, 1 * s)), "stop");
  EXPECT_EQ(winner(Resource::Arm), "TUCK");
  const Window after = hold(stopped, 5 * s);
  EXPECT_NEAR(static_cast<double>(*last("TUCK.arm", after) - after.from), static_cast<double>(kTuckRecent_ns),
              static_cast<double>(2 * kAnswer_ns));
}

// 5.3: at home, LIMBO holds the base while ORIENT and HUG turn it to and fro, and "this
// conflict condition persists indefinitely and eventually releases ... TUCK": holding a can
// (the finger beam broken), turning in place does not hold the arm, and once STOP's freeze on
// the beam's edge (kStopFreeze_ns) is over, DIAGONAL takes the can down.
TEST_F(Behaviors, TuckLetsTheArmGoWhileTheBaseOnlyTurnsHoldingACan) {
  Senses turning{.finger_beam = true, .hand = kInSpaceLow};
  turning.base_turn = body::BaseDrive::Increase;
  const Window w = hold(turning, kStopFreeze_ns + 2 * s);
  EXPECT_EQ(said("TUCK.arm", w), "");
  EXPECT_EQ(winner(Resource::Arm), "DIAGONAL");
}

TEST_F(Behaviors, PointForbidsBaseMotionUnlessTheHandIsHome) {
  EXPECT_EQ(said("POINT.translate", hold({}, 1 * s)), "");  // parked: silent
  const Window w = hold(armOut(), 1 * s);
  EXPECT_EQ(said("POINT.translate", w), "hold");
  EXPECT_EQ(said("POINT.rotate", w), "no-rotation");
  EXPECT_EQ(winner(Resource::Translate), "POINT");  // TREK's forward is suppressed
  EXPECT_EQ(last_.commands.translate, body::BaseDrive::Hold);
}

}  // namespace
}  // namespace herbert::controller::testing
