#pragma once
// The hand controller of figure 3-6 (report 3.3): six modules in two levels of competence.
//
//   Grip:   CLAW (default: stay put) < GRAB (finger beam broken: close, else open)
//           < DEPOSIT (wrist or tip switch: open, and keep opening for a while: monostable)
//   Cradle: EXCESS (force dangerously high: back off, monostable) suppresses the whole bundle;
//           the bundle then splits, and CRUSH injects on the open wire only (caps the closing
//           force), SPREAD on the close wire only (caps the opening force).
//
// Sensor wires (bool): finger_beam (the beam across the back of the fingers is broken),
// wrist_switch, tip_switch (the two fingertips' switches ORed), and the three force regions of
// figure 3-7. The figure is not reproduced in the text; this reading of it is ours: on the signed
// finger force (positive squeezing), force_hi = squeezing noticeably, force_lo = pushing apart
// noticeably, abs_force_hi = either sign dangerously high ("either portion of the ABS-FORCE-HI
// region"). Monostable times are not given in the report and are named below.

#include "controller/time.hpp"
#include "controller/wiring.hpp"

namespace herbert::controller::hand {

/// The hand sensors report at 9.8 Hz (about 102 ms); a reading counts for a little over two
/// periods. Not given in the report.
inline constexpr TimeNs kSensorStale_ns = milliseconds(250);
/// DEPOSIT keeps opening "for a short while after the tactile stimulus vanishes" (3.3): long
/// enough at 3"/s finger speed to open well clear of a can. Not given in the report.
inline constexpr TimeNs kDepositMonostable_ns = milliseconds(1000);
/// EXCESS "continues to drive the fingers even after the initial threshold is passed" (3.3).
/// Not given in the report.
inline constexpr TimeNs kExcessMonostable_ns = milliseconds(500);

/// Adds the hand's levels, boards, sensors, modules, nodes and the fingers' drive to `wiring`.
void addHand(WiringDef& wiring);

/// The hand alone, as a wiring named "hand".
WiringDef handWiring();

}  // namespace herbert::controller::hand
