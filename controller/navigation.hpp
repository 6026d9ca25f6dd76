#pragma once
// The base's navigation behaviors (report 5.2, 5.3, figure 5-5):
//
//   Stall     (5.2): TREK (go forward), STUCK (stalled: back up a while), TWIST-NAV (the report's
//             second TWIST: backing up: turn right briefly)
//   Avoid     (5.2): BLOCK (an aperture under 3 readings ahead: stop), VEER (something in the
//             front quadrant: turn toward the nearest free space, a space table)
//   Thigmo    (5.2): LIMBO (nothing in the front half: stop), RETRACE (entered an open zone: back
//             up a while), HUG (nothing in the front 6: turn toward the closest object behind)
//   Strategic (5.3): ORIENT (at a door, homeward: turn toward the home heading, south), BALK (at a
//             door, homeward: no translation unless within +/-30 degrees of home), LOST (at a door
//             not approached from home within +/-55 degrees: close the hand for a while)
//
// The avoidance behaviors (BLOCK, VEER) read the IR rings merged and pruned (5.2's clean-up);
// Thigmo and the door test read them merged only (behavior_inputs.hpp). Ports:
// "translate" (BaseDrive), "rotate" (RotationWires), LOST's "fingers" (FingerWires). The report
// names two modules TWIST (3.6 and 5.2); module names are unique here, so the Stall level's one
// is TWIST-NAV.

#include <vector>

#include "controller/module.hpp"

namespace herbert::controller::navigation {

/// Each level's modules, lowest priority first, on boards "stall", "avoid", "thigmo",
/// "strategic".
std::vector<ModuleDef> stallModules();
std::vector<ModuleDef> avoidModules();
std::vector<ModuleDef> thigmoModules();
std::vector<ModuleDef> strategicModules();

}  // namespace herbert::controller::navigation
