// The arm's behaviors (report 3.4, 3.5): Local, Skim, Park and Path, each on synthetic hand and
// position streams: when it fires, what it commands, when it lets go, and where it must stay
// silent; and the priorities of figure 3-8 where two of them meet.

#include "controller/arm_levels.hpp"

#include "behavior_fixture.hpp"

namespace herbert::controller::testing {
namespace {

using namespace behavior;

/// Where the hand explores: in the workspace, below home, nothing sensed.
Senses exploring() { return {.hand = kInSpaceLow}; }

// ---- Local (3.4) ----------------------------------------------------------------------------

TEST_F(Behaviors, EgyptFreezesTheArmByDefault) {
  // Parked, nothing sensed: "EGYPT freezes the arm", and it alone drives it.
  const Window w = hold({}, 1 * s);
  EXPECT_EQ(said("EGYPT.arm", w), "stop");
  EXPECT_EQ(winner(Resource::Arm), "EGYPT");
  // It is a default: it never lets go while its board runs; with the board off it is gone.
  colony_.setBoardOn(colony_.board("local"), false);
  EXPECT_EQ(said("EGYPT.arm", hold({}, 1 * s)), "");
}

TEST_F(Behaviors, BackBacksAndLowersBrieflyForOneSidedIr) {
  Senses one = exploring();
  one.ir_left = true;
  EXPECT_EQ(said("BACK.arm", hold(exploring(), 1 * s)), "");  // nothing seen: silent
  const Window w = hold(one, 2 * s);
  // "When only one of the two IR sensors is active, this module briefly drives the hand backward
  // and down": in-down within a board period, for kBackPulse_ns (500 ms) though the IR stays on.
  EXPECT_EQ(said("BACK.arm", w), "in-down");
  EXPECT_LE(*first("BACK.arm", w) - w.from, kAnswer_ns);
  EXPECT_LE(*last("BACK.arm", w) - w.from, kAnswer_ns + kBackPulse_ns);
  EXPECT_GE(*last("BACK.arm", w) - w.from, kBackPulse_ns - kAnswer_ns);
  // Both IRs: OVER's pattern, not BACK's.
  Senses both = exploring();
  both.ir_left = both.ir_right = true;
  EXPECT_EQ(said("BACK.arm", hold(both, 1 * s)), "");
  // A new one-sided pattern (the right IR now) is a new pulse.
  Senses right = exploring();
  right.ir_right = true;
  EXPECT_EQ(said("BACK.arm", hold(right, 1 * s)), "in-down");
}

TEST_F(Behaviors, ExtendReachesOneSensorRangeBeyondWhereBothIrsLastSawSomething) {
  Senses one = exploring();
  one.ir_right = true;
  EXPECT_EQ(said("EXTEND.arm", hold(one, 1 * s)), "");  // one side only: silent
  Senses both = exploring();
  both.ir_left = both.ir_right = true;
  const Window seen = hold(both, 1 * s);
  EXPECT_EQ(said("EXTEND.arm", seen), "out");
  EXPECT_LE(*first("EXTEND.arm", seen) - seen.from, kAnswer_ns);
  // The IRs go dark; EXTEND goes on for 4" / 1.3"/s = 3.08 s, "a distance equivalent to the
  // farthest sensor range", then lets go.
  const Window after = hold(exploring(), 5 * s);
  EXPECT_EQ(said("EXTEND.arm", after), "out");
  EXPECT_NEAR(static_cast<double>(*last("EXTEND.arm", after) - after.from),
              static_cast<double>(kExtendMonostable_ns), static_cast<double>(2 * kAnswer_ns));
  EXPECT_EQ(winner(Resource::Arm), "DESCEND");  // after EXTEND, the exploration resumes
}

TEST_F(Behaviors, OverRaisesTheHandWhileBothIrsSeeSomething) {
  Senses both = exploring();
  both.ir_left = both.ir_right = true;
  const Window w = hold(both, 1 * s);
  EXPECT_EQ(said("OVER.arm", w), "up");
  EXPECT_EQ(winner(Resource::Arm), "OVER");  // over EXTEND, which has the same trigger
  // No monostable: it lets go within a board period of the IRs clearing, and EXTEND takes over.
  const Window after = hold(exploring(), 1 * s);
  EXPECT_LE(sentFor("OVER.arm", after), kAnswer_ns);
  EXPECT_EQ(winner(Resource::Arm), "EXTEND");
  Senses one = exploring();
  one.ir_left = true;
  EXPECT_EQ(said("OVER.arm", hold(one, 1 * s)), "");  // one side: silent
}

TEST_F(Behaviors, StopFreezesTheArmOnEitherEdgeOfTheFingerBeam) {
  EXPECT_EQ(said("STOP.arm", hold(exploring(), 1 * s)), "");  // beam clear, no edge: silent
  Senses holding = exploring();
  holding.finger_beam = true;
  // Rising edge (a can between the fingers): stop "for several seconds" (kStopFreeze_ns, 10 s)...
  const Window w = hold(holding, 12 * s);
  EXPECT_EQ(said("STOP.arm", w), "stop");
  EXPECT_LE(*first("STOP.arm", w) - w.from, kAnswer_ns);
  EXPECT_NEAR(static_cast<double>(*last("STOP.arm", w) - w.from), static_cast<double>(kStopFreeze_ns),
              static_cast<double>(kAnswer_ns));
  // ... not forever though the beam stays broken ("using the edge rather than the signal").
  EXPECT_EQ(said("STOP.arm", hold(holding, 2 * s)), "");
  // Falling edge (the deposit phase): another freeze.
  const Window released = hold(exploring(), 1 * s);
  EXPECT_EQ(said("STOP.arm", released), "stop");
  EXPECT_EQ(winner(Resource::Arm), "STOP");
}

// ---- Skim (3.4) -----------------------------------------------------------------------------

TEST_F(Behaviors, DescendDrivesStraightDownInTheWorkspace) {
  const Window w = hold(exploring(), 1 * s);
  EXPECT_EQ(said("DESCEND.arm", w), "down");
  EXPECT_EQ(winner(Resource::Arm), "DESCEND");
  // Parked, or behind the inner edge: silent (chosen applicability, see arm_levels.cpp).
  EXPECT_EQ(said("DESCEND.arm", hold({}, 1 * s)), "");
  EXPECT_EQ(said("DESCEND.arm", hold({.hand = {.x_m = 0.30, .z_m = 0.5}}, 1 * s)), "");
}

TEST_F(Behaviors, DiagonalAddsAForwardComponentWhenHoldingSomething) {
  EXPECT_EQ(said("DIAGONAL.arm", hold(exploring(), 1 * s)), "");  // empty hand: silent
  Senses holding = exploring();
  holding.finger_beam = true;
  const Window w = hold(holding, 1 * s);
  EXPECT_EQ(said("DIAGONAL.arm", w), "down-slightly-out");
  EXPECT_EQ(winner(Resource::Arm), "STOP");  // the beam's rising edge freezes the arm first...
  hold(holding, kStopFreeze_ns);
  EXPECT_EQ(winner(Resource::Arm), "DIAGONAL");  // ... then DIAGONAL overrides DESCEND
}

TEST_F(Behaviors, SurfaceSkimsForwardAndDownForAWhileAfterATouch) {
  EXPECT_EQ(said("SURFACE.arm", hold(exploring(), 1 * s)), "");
  Senses touch = exploring();
  touch.tip = true;
  hold(touch, 200 * ms);
  // "When any of the tactile sensors have been activated, this module directs the hand to go
  // forward and slightly down for a while": kSurfaceMonostable_ns (3 s) after the touch.
  const Window after = hold(exploring(), 4 * s);
  EXPECT_EQ(said("SURFACE.arm", after), "out-slightly-down");
  EXPECT_NEAR(static_cast<double>(*last("SURFACE.arm", after) - after.from),
              static_cast<double>(kSurfaceMonostable_ns), static_cast<double>(2 * kAnswer_ns));
  // The wrist counts as a touch too.
  Senses wrist = exploring();
  wrist.wrist = true;
  EXPECT_EQ(said("SURFACE.arm", hold(wrist, 300 * ms)), "out-slightly-down");
}

TEST_F(Behaviors, BounceRecoilsAboutHalfAnInchThenSurfaceTakesOver) {
  EXPECT_EQ(said("BOUNCE.arm", hold(exploring(), 1 * s)), "");
  Senses touch = exploring();
  touch.tip = true;
  const Window contact = hold(touch, 200 * ms);
  EXPECT_EQ(said("BOUNCE.arm", contact), "up");
  EXPECT_EQ(winner(Resource::Arm), "BOUNCE");  // the recoil comes first, over SURFACE
  // The tips clear; BOUNCE goes on for 0.5" / 1.3"/s = 0.38 s, then SURFACE's skim wins.
  const Window after = hold(exploring(), 1 * s);
  EXPECT_NEAR(static_cast<double>(*last("BOUNCE.arm", after) - after.from),
              static_cast<double>(kBounceMonostable_ns), static_cast<double>(2 * kAnswer_ns));
  EXPECT_EQ(winner(Resource::Arm), "SURFACE");
}

TEST_F(Behaviors, UncrashBacksAwayAndRisesWhenTheWristButNoTipFeelsForce) {
  Senses both = exploring();
  both.wrist = both.tip = true;
  EXPECT_EQ(said("UNCRASH.arm", hold(both, 1 * s)), "");  // pressing down on a table: BOUNCE's case
  hold(exploring(), 2 * s);
  Senses crash = exploring();
  crash.wrist = true;
  const Window w = hold(crash, 1 * s);
  EXPECT_EQ(said("UNCRASH.arm", w), "in-up");
  EXPECT_EQ(winner(Resource::Arm), "UNCRASH");
  // Lets go kUncrashMonostable_ns (1 s) after the wrist clears.
  const Window after = hold(exploring(), 2 * s);
  EXPECT_NEAR(static_cast<double>(*last("UNCRASH.arm", after) - after.from),
              static_cast<double>(kUncrashMonostable_ns), static_cast<double>(2 * kAnswer_ns));
}

// A touch-down: tips and wrist close together, the tips lift first (BOUNCE), and the finger
// assembly swings back onto its stop a moment later. The wrist still closed without the tips is
// not a crash: UNCRASH stays out, and acts again on the next closing of the wrist alone.
TEST_F(Behaviors, UncrashIgnoresTheWristStillClosedAfterTheTipsLift) {
  Senses both = exploring();
  both.wrist = both.tip = true;
  hold(both, 300 * ms);
  Senses lingering = exploring();
  lingering.wrist = true;
  EXPECT_EQ(said("UNCRASH.arm", hold(lingering, 800 * ms)), "");
  hold(exploring(), 1 * s);
  EXPECT_EQ(said("UNCRASH.arm", hold(lingering, 500 * ms)), "in-up");
}

// ---- Park (3.5) -----------------------------------------------------------------------------

TEST_F(Behaviors, EngardeDeploysUpThenOutAfterBeingParkedAwhileWithARefractoryPeriod) {
  // Parked: nothing for kEngardeParked_ns (5 s), then diagonally up.
  const Window parked = hold({}, 6 * s);
  EXPECT_EQ(said("ENGARDE.arm", parked), "out-up");
  // (the delay starts at the first board run and ends at one: up to two periods late)
  EXPECT_NEAR(static_cast<double>(*first("ENGARDE.arm", parked) - parked.from),
              static_cast<double>(kEngardeParked_ns), static_cast<double>(2 * kAnswer_ns));
  // High enough (ABOVE-SPACE): straight out.
  EXPECT_EQ(said("ENGARDE.arm", hold({.hand = {.x_m = 0.25, .z_m = 0.96}}, 1 * s)), "out");
  // At the farther inner boundary (IN-SPACE) it shuts down...
  const Window arrived = hold({.hand = kInSpaceHigh}, 1 * s);
  EXPECT_LE(sentFor("ENGARDE.arm", arrived), kAnswer_ns);
  // ... and if the hand drifts back over the boundary the refractory period (10 s) keeps it off.
  const Window drift = hold({.hand = {.x_m = 0.38, .z_m = 0.96}}, kEngardeRefractory_ns - 2 * s);
  EXPECT_EQ(said("ENGARDE.arm", drift), "");
  EXPECT_EQ(said("ENGARDE.arm", hold({.hand = {.x_m = 0.38, .z_m = 0.96}}, 2 * s)), "out");
}

TEST_F(Behaviors, HomeRetractsAlongADiagonalAndHasNoSatisfactionClause) {
  EXPECT_EQ(said("HOME.arm", hold(exploring(), 1 * s)), "");  // moving: silent
  Senses stopped = exploring();
  stopped.arm_still = true;
  // Stopped below and beyond home: in and up.
  const Window w = hold(stopped, 2 * s);
  EXPECT_EQ(said("HOME.arm", w), "in-up");
  // Above and nearer than home, outside the AT-HOME square: out and down.
  stopped.hand = {.x_m = arm_space::kHome.x_m - 0.03, .z_m = arm_space::kHome.z_m + 0.14};
  EXPECT_EQ(said("HOME.arm", hold(stopped, 1 * s)), "out-down");
  // Home reached: it holds the hand there for the rest of its minute ("its internal monostable
  // never gets deliberately reset")...
  Senses parked;
  parked.arm_still = true;
  const Window held = hold(parked, kHomeTimeout_ns - 3 * s - 500 * ms);
  EXPECT_EQ(said("HOME.arm", held), "stop");
  EXPECT_EQ(winner(Resource::Arm), "HOME");
  // ... then lets go, about a minute after the stop was detected.
  const Window later = hold(parked, 2 * s);
  EXPECT_NEAR(static_cast<double>(*last("HOME.arm", later) - w.from), static_cast<double>(kHomeTimeout_ns),
              static_cast<double>(2 * kAnswer_ns));
}

TEST_F(Behaviors, HomeGivesUpAfterAMinuteOnAHandStuckAwayFromHome) {
  Senses stuck = exploring();
  stuck.arm_still = true;
  const Window w = hold(stuck, kHomeTimeout_ns + 5 * s);
  EXPECT_EQ(said("HOME.arm", w), "in-up");
  EXPECT_NEAR(static_cast<double>(*last("HOME.arm", w) - w.from), static_cast<double>(kHomeTimeout_ns),
              static_cast<double>(2 * kAnswer_ns));
}

// ---- Path (3.5) -----------------------------------------------------------------------------

TEST_F(Behaviors, HoistLiftsNearTheTopThenComesStraightInAndIsSilentOutsideTheWorkspace) {
  Senses stopped = exploring();
  stopped.arm_still = true;
  const Window low = hold(stopped, 1 * s);
  EXPECT_EQ(said("HOIST.arm", low), "up");
  EXPECT_EQ(winner(Resource::Arm), "HOIST");  // over HOME's in-up
  Senses high = stopped;
  high.hand = kInSpaceHigh;
  high.arm_still = false;
  EXPECT_EQ(said("HOIST.arm", hold(high, 1 * s)), "in");
  // Behind the inner edge it leaves the rest to HOME.
  high.hand = {.x_m = 0.30, .z_m = 0.96};
  const Window behind = hold(high, 1 * s);
  EXPECT_LE(sentFor("HOIST.arm", behind), kAnswer_ns);
  EXPECT_EQ(winner(Resource::Arm), "HOME");
  EXPECT_EQ(said("HOME.arm", behind), "in-down");
}

TEST_F(Behaviors, EdgeStopsTheHandBeyondTheFarEdgeUnderTheRetraction) {
  EXPECT_EQ(said("EDGE.arm", hold(exploring(), 1 * s)), "");
  Senses beyond{.ir_left = true, .ir_right = true, .hand = kBeyondSpace};
  hold(beyond, 500 * ms);
  const Window w = hold({.hand = kBeyondSpace}, 1 * s);  // EXTEND's monostable still pushes out
  EXPECT_EQ(said("EDGE.arm", w), "stop");
  EXPECT_EQ(said("EXTEND.arm", w), "out");
  EXPECT_EQ(winner(Resource::Arm), "EDGE");
  // The stop is what the motion predicate sees: HOME then retracts over EDGE.
  Senses stopped{.hand = kBeyondSpace, .arm_still = true};
  hold(stopped, 1 * s);
  EXPECT_EQ(winner(Resource::Arm), "HOME");
}

}  // namespace
}  // namespace herbert::controller::testing
