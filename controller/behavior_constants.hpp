#pragma once
// Every time constant and threshold of Herbert's behaviors, in one place (report 3.4-3.6, 4.3,
// 5.2, 5.3). Each says where its number comes from: the report, a derivation from the report's
// numbers, or "chosen" where the report gives none. The hand's own constants (DEPOSIT, EXCESS)
// are in hand.hpp; the arm's spatial predicates in arm_space.hpp; the sensor wires' rates in
// sensor_wires.hpp.

#include <array>
#include <cstdint>

#include "controller/time.hpp"

namespace herbert::controller::behavior {

/// Inches to metres: the report's lengths appear once, here.
inline constexpr double kInch_m = 0.0254;

/// Hand speed, "approximately 1.3 inches per second" (3.1), m/s.
inline constexpr double kHandSpeed_mps = 1.3 * kInch_m;

/// The time the hand needs at kHandSpeed_mps to travel `distance_m`.
constexpr TimeNs handTravelTime(double distance_m) {
  return static_cast<TimeNs>(distance_m / kHandSpeed_mps * static_cast<double>(kSecond_ns));
}

// ---- Local (3.4) ----------------------------------------------------------------------------

/// BACK "briefly drives the hand backward and down": chosen 0.5 s, about 0.65" of travel.
inline constexpr TimeNs kBackPulse_ns = milliseconds(500);
/// The crossed IRs' range, "tuned ... down to a range of 4 inches" (3.2).
inline constexpr double kCrossedIrRange_m = 4 * kInch_m;
/// EXTEND's monostable "moves the hand a distance equivalent to the farthest sensor range"
/// (3.4): 4" at 1.3"/s, 3.08 s.
inline constexpr TimeNs kExtendMonostable_ns = handTravelTime(kCrossedIrRange_m);
/// STOP locks the arm "for several seconds" (3.4). Chosen 10 s: two intervals of the motion
/// predicate, so that HOME surely sees the stop it is meant to see (3.5).
inline constexpr TimeNs kStopFreeze_ns = milliseconds(10'000);

// ---- Skim (3.4) -----------------------------------------------------------------------------

/// BOUNCE's continuation sets how far the hand rises, "about 1/2 inch" (3.4): 0.5" at 1.3"/s,
/// 0.38 s.
inline constexpr TimeNs kBounceMonostable_ns = handTravelTime(0.5 * kInch_m);
/// SURFACE goes forward and slightly down "for a while" (3.4). Chosen 3 s: a hop of about 4".
inline constexpr TimeNs kSurfaceMonostable_ns = milliseconds(3000);
/// UNCRASH backs away and rises; the report gives no time. Chosen 1 s, about 1.3" of travel,
/// long enough for the finger beam to clear the back edge of a deposited can (3.4).
inline constexpr TimeNs kUncrashMonostable_ns = milliseconds(1000);
/// UNCRASH acts on the wrist switch's closing, seen in the one board run that first reads it
/// closed: chosen 50 ms, shorter than any board's period (100 ms less 20%) ...
inline constexpr TimeNs kUncrashOnset_ns = milliseconds(50);
/// ... and holds its crash from run to run while the wrist stays closed without the tips: chosen
/// 150 ms, longer than any board's period (100 ms and 20%).
inline constexpr TimeNs kUncrashLatch_ns = milliseconds(150);

// ---- Park and Path (3.5) --------------------------------------------------------------------

/// ENGARDE deploys "after it has been parked awhile": chosen 5 s in the yard.
inline constexpr TimeNs kEngardeParked_ns = milliseconds(5000);
/// How long after the hand leaves the yard ENGARDE still tries to reach IN-SPACE. Chosen 30 s:
/// the trip from home to the inner edge is about 0.4 m, 12 s at the hand's speed.
inline constexpr TimeNs kEngardeDeploy_ns = milliseconds(30'000);
/// ENGARDE's "short refractory period": chosen 10 s.
inline constexpr TimeNs kEngardeRefractory_ns = milliseconds(10'000);
/// HOME and HOIST trigger when the hand "stops": the motion predicate turning true (moving, then
/// stopped). Its rising edge counts as news for this long, so that the module sees it together
/// with the hand's position: chosen 0.5 s, a few board runs.
inline constexpr TimeNs kStopNews_ns = milliseconds(500);
/// HOME and HOIST: "we allow the arm about a minute to reach home" (3.5).
inline constexpr TimeNs kHomeTimeout_ns = milliseconds(60'000);

// ---- Swivel (3.6) ---------------------------------------------------------------------------

/// TWIST "waits until it is sure that it has seen an object on one side only"; the delay must
/// outlast BACK's pulse, which stops the hand's advance. Chosen 1.5 s.
inline constexpr TimeNs kTwistWait_ns = milliseconds(1500);
/// How long TWIST remembers that an IR saw the can: longer than BACK's pulse, in which the hand
/// draws back out of the IRs' range. Chosen 1 s.
inline constexpr TimeNs kTwistSeen_ns = milliseconds(1000);
/// TWIST's monostable governs "the maximum turn the module can make". The turn wanted is about
/// 3 degrees ("on the order of one inch at a radius of 20 inches"), the least reliable turn about
/// 5; chosen 0.1 s, as ALIGN's pulse: the swivel batch measured 4.0 degrees per turn (0.25 s
/// turned 8.6, through the packets, the suppressors' hold and the base's command period); the
/// satisfaction clause (both IRs) ends it sooner.
inline constexpr TimeNs kTwistMaxTurn_ns = milliseconds(100);
/// QUENCH's pair of monostables: how long each remembers that its IR was on "recently". Chosen
/// 2 s; both expired is the "long interval in which neither IR is active" that ends QUENCH.
inline constexpr TimeNs kQuenchRecent_ns = milliseconds(2000);
/// QUENCH's mode memory forgets even without that interval, as every monostable does (2.2).
/// Chosen 20 s.
inline constexpr TimeNs kQuenchMax_ns = milliseconds(20'000);

// ---- Seek and Lock (4.3) --------------------------------------------------------------------

/// One range image takes a full sweep of 1.1 s (4.1).
inline constexpr TimeNs kScanPeriod_ns = milliseconds(1100);
/// STARE holds the base if a can was seen "within the last two scans".
inline constexpr TimeNs kStareRecent_ns = 2 * kScanPeriod_ns;
/// STARE "gets bored" after observing something continually "for a long time": chosen 30 s...
inline constexpr TimeNs kStareBoredAfter_ns = milliseconds(30'000);
/// ... and "for a while" disregards all objects sighted: chosen 20 s.
inline constexpr TimeNs kStareBoredFor_ns = milliseconds(20'000);
/// ALIGN's "brief rotation pulse", one per scan, "determined by the ALIGN module's monostable":
/// chosen 0.1 s. The base turns about 4.5 degrees for it (3.6: "the minimum achievable turn is
/// about 5 degrees"), because the packets, the suppressor's hold and the base's 0.2 s command
/// period stretch it; a 0.2 s pulse turned 9, 0.12 m at the workspace centre, past the 3" grab zone.
inline constexpr TimeNs kAlignPulse_ns = milliseconds(100);
/// APPROACH drives for this long after each report that asks it to. Chosen 0.6 s, about 0.15 m
/// at the simulated base's 0.25 m/s, within one scan period so consecutive scans re-decide.
inline constexpr TimeNs kApproachPulse_ns = milliseconds(600);
/// TAIL's ballistic turn "to face the opposite direction": 180 degrees at the simulated base's
/// 22.5 deg/s rotation is 8 s (chosen to match sim/base_drive.hpp's BaseDriveDef).
inline constexpr TimeNs kTailTurn_ns = milliseconds(8000);
/// How long TAIL's parked-and-closed latch takes to set. Any time far shorter than the arm's trip
/// out of its parking spot and back, which takes seconds, will do (chosen 50 ms).
inline constexpr TimeNs kTailLatch_ns = milliseconds(50);
/// TUCK freezes the arm "if the base has advanced or retreated recently": chosen 3 s.
inline constexpr TimeNs kTuckRecent_ns = milliseconds(3000);
/// The fingers count as closed (TAIL, ORIENT, BALK: "monitor the separation of the fingers")
/// below this separation. Chosen 80 mm: between a can's 66 mm and the 108 mm full opening.
inline constexpr double kFingersClosed_m = 0.080;

/// ALIGN ignores "a small vertical slice centered on the arm's workspace": chosen +/-8 lines.
inline constexpr int kAlignDeadZone = 8;
/// APPROACH "only responds to cans in a small area around the workspace": chosen +/-32 lines
/// (about 9 degrees) of the line that sees the arm's plane at the can's depth (ALIGN's slice
/// centre), so that APPROACH waits until ALIGN has roughly aimed the robot.
inline constexpr int kApproachZone = 32;
// Where the workspace lies in the image (ALIGN's slice, APPROACH's windows) is measured on the
// robot's own striper: controller/striper_calibration.hpp.

// ---- Stall, Thigmo (5.2) --------------------------------------------------------------------

/// STUCK backs the robot up "for a while": chosen 2 s (about 0.5 m at 0.25 m/s).
inline constexpr TimeNs kStuckBackup_ns = milliseconds(2000);
/// The Stall level's TWIST turns the robot "briefly to the right": chosen 1 s (22.5 degrees).
inline constexpr TimeNs kStallTwist_ns = milliseconds(1000);
/// RETRACE backs the robot up "for a while": chosen 2 s.
inline constexpr TimeNs kRetrace_ns = milliseconds(2000);

// ---- Strategic (5.3) ------------------------------------------------------------------------

/// Compass counts in a turn (body::CompassReading's 8-bit word).
inline constexpr int kCompassCounts = 256;
/// Degrees to compass counts, rounded.
constexpr int compassCounts(double degrees) {
  return static_cast<int>(degrees * kCompassCounts / 360.0 + 0.5);
}
/// The home vector: "to get home the robot always travels south".
inline constexpr int kHomeHeading = kCompassCounts / 2;
/// BALK: "the alignment threshold ... must be set fairly loose (e.g. +/- 30 degrees)".
inline constexpr int kBalkTolerance = compassCounts(30);
/// LOST: "the tolerance on this test is set fairly broad (+/- 55 degrees)".
inline constexpr int kLostTolerance = compassCounts(55);
/// ORIENT stops turning within this of the home heading: chosen +/-11.25 degrees, a quarter of
/// the compass's 3-bit local consistency.
inline constexpr int kOrientDeadband = compassCounts(11.25);
/// LOST "forces the hand to close for a length of time", renewed at each door on the way home.
/// Chosen 30 s: long enough to follow walls to the next door (the strategic experiment), and
/// run out when a homeward robot, which renews it passing the home door itself, presses its can
/// on the floor there: 40 to 56 s after the door in the collection task. Held 60 s, LOST closed
/// the hand again on the can DEPOSIT had just let go, and HOIST lifted it back up.
inline constexpr TimeNs kLostHold_ns = milliseconds(30'000);
/// A door: "both a narrow aperture (3-5 readings) and a wide aperture (> 8 readings)".
inline constexpr int kDoorNarrowMin = 3;
inline constexpr int kDoorNarrowMax = 5;
inline constexpr int kDoorWideMin = 9;

}  // namespace herbert::controller::behavior
