#pragma once
// The hand controller of figure 3-6 (report 3.3): six modules in two levels of competence.
//
//   Grip:   CLAW (default: stay put) < GRAB (finger beam broken: close, else open)
//           < DEPOSIT (wrist or tip switch: open, and keep opening for a while: monostable)
//   Cradle: EXCESS (force dangerously high: back off, monostable) suppresses the whole bundle;
//           the bundle then splits, and CRUSH injects on the open wire only (caps the closing
//           force), SPREAD on the close wire only (caps the opening force).
//
// Sensor wires (bool, sensor_wires.hpp): finger_beam (the beam across the back of the fingers is
// broken), wrist_switch, tip_switch (the four fingertip switches ORed), and the three force regions
// of figure 3-7. The figure is not reproduced in the text; this reading of it is ours: on the signed
// finger force (positive squeezing), force_hi = squeezing noticeably, force_lo = pushing apart
// noticeably, abs_force_hi = either sign dangerously high ("either portion of the ABS-FORCE-HI
// region"). Monostable times are not given in the report and are named below.

#include <string>
#include <vector>

#include "controller/time.hpp"
#include "controller/wiring.hpp"

namespace herbert::controller::hand {

/// DEPOSIT keeps opening "for a short while after the tactile stimulus vanishes" (3.3): long
/// enough at 3"/s finger speed to open well clear of a can. Not given in the report: chosen.
inline constexpr TimeNs kDepositMonostable_ns = milliseconds(1000);
/// EXCESS "continues to drive the fingers even after the initial threshold is passed" (3.3).
/// Not given in the report: chosen.
inline constexpr TimeNs kExcessMonostable_ns = milliseconds(500);

/// The Grip level's modules (CLAW, GRAB, DEPOSIT) on board "grip" and the Cradle level's
/// (EXCESS, CRUSH, SPREAD) on board "cradle", lowest priority first.
std::vector<ModuleDef> gripModules();
std::vector<ModuleDef> cradleModules();

/// Declares the finger resource's arbitration (figure 3-6): `chain` (lowest priority first, the
/// hand's own CLAW, GRAB, DEPOSIT, EXCESS with any other level's finger module slotted in) on
/// wires "hand.<module>", the bundle split into "hand.open" and "hand.close", CRUSH on the open
/// wire and SPREAD on the close wire, and the fingers' drive from "fingers.open" and
/// "fingers.close".
void addFingerArbitration(WiringDef& wiring, const std::vector<std::string>& chain);

/// The hand alone (figure 3-6), as a wiring named "hand": its levels, boards, its sensor wires,
/// its modules and its arbitration.
WiringDef handWiring();

}  // namespace herbert::controller::hand
