#pragma once
// The arm's 14 behaviors (report 3.4, 3.5, figure 3-8), one board per level of competence, all
// writing ArmDirection on their port "arm":
//
//   Local (3.4): EGYPT (the default: freeze), BACK (one crossed IR only: back and down briefly),
//          EXTEND (both IRs seen recently: straight out, for one sensor range of travel),
//          OVER (both IRs: up), STOP (an edge of the finger beam: freeze several seconds)
//   Skim  (3.4): DESCEND (straight down), DIAGONAL (holding something: down and slightly out),
//          SURFACE (after a touch: out and slightly down for a while), BOUNCE (tip switch: recoil
//          up about 1/2"), UNCRASH (wrist but no tips: back and up)
//   Park  (3.5): ENGARDE (parked awhile: diagonally up, then out to IN-SPACE; refractory),
//          HOME (stopped away from home: a diagonal toward home for a minute; no satisfaction)
//   Path  (3.5): HOIST (as HOME, inside the workspace: up near the top, then straight in),
//          EDGE (beyond the far edge: stop, which triggers the retraction)
//
// Their priorities are declared in herbert_wiring.cpp.

#include <vector>

#include "controller/module.hpp"

namespace herbert::controller::arm {

/// Each level's modules, lowest priority first, on boards "local", "skim", "park", "path".
std::vector<ModuleDef> localModules();
std::vector<ModuleDef> skimModules();
std::vector<ModuleDef> parkModules();
std::vector<ModuleDef> pathModules();

}  // namespace herbert::controller::arm
