#include "controller/herbert_wiring.hpp"

#include <cctype>

#include "controller/arm_levels.hpp"
#include "controller/base_levels.hpp"
#include "controller/hand.hpp"
#include "controller/navigation.hpp"
#include "controller/sensor_wires.hpp"

namespace herbert::controller {

namespace {

/// A level of competence and its board's modules.
struct Level {
  std::string name;
  std::vector<ModuleDef> modules;
};

/// The 13 levels, in the report's order; each level has one board, named as the level in lower
/// case, which its modules name (a module on another board fails compile()).
std::vector<Level> levels(const StriperCalibration& striper) {
  return {{"Grip", hand::gripModules()},
          {"Cradle", hand::cradleModules()},
          {"Local", arm::localModules()},
          {"Skim", arm::skimModules()},
          {"Park", arm::parkModules()},
          {"Path", arm::pathModules()},
          {"Swivel", base::swivelModules()},
          {"Seek", base::seekModules(striper)},
          {"Lock", base::lockModules()},
          {"Stall", navigation::stallModules()},
          {"Avoid", navigation::avoidModules()},
          {"Thigmo", navigation::thigmoModules()},
          {"Strategic", navigation::strategicModules()}};
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::vector<PriorityChain> herbertChains() {
  return {
      // Fingers, figure 3-6: LOST (5.3) closes the hand over GRAB's opening but yields to DEPOSIT,
      // which must still release the can at home; EXCESS, then CRUSH and SPREAD on one wire each
      // (hand.cpp's addFingerArbitration).
      {Resource::Fingers, "hand", "fingers", {"CLAW", "GRAB", "LOST", "DEPOSIT", "EXCESS"}},
      // Arm, figure 3-8. The Skim level explores only where the Local level sees nothing, so it is
      // slotted in just above the default EGYPT, under BACK, EXTEND, OVER and STOP (DESCEND over
      // OVER would drive the hand into every hurdle). In Skim, BOUNCE dominates SURFACE: both fire on
      // a touch, and the recoil must come first ("after the initial bounce, the SURFACE module
      // prompts the robot to search along the top", 3.4); SURFACE's longer monostable then takes
      // over. EDGE stops the hand over everything that drives it outward, but under Park's
      // retraction, which the stop is meant to trigger (an EDGE above HOME would pin the hand beyond
      // the edge). HOIST suppresses HOME ("a more specific behavior ... suppresses a general purpose
      // behavior"). TUCK (Lock, 4.3) freezes the arm over all of them while the base moves.
      {Resource::Arm,
       "arm",
       "arm",
       {"EGYPT", "DESCEND", "DIAGONAL", "SURFACE", "BOUNCE", "UNCRASH", "BACK", "EXTEND", "OVER", "STOP",
        "EDGE", "ENGARDE", "HOME", "HOIST", "TUCK"}},
      // Translation, figures 3-13, 4-15, 5-5. FREEZE is the default; the navigation levels stack on
      // it (Strategic "override[s] the Thigmo level ... but defer[s] to the Avoid level"); STARE
      // blocks every navigation command "not part of the robot's can centering routine", APPROACH
      // and ALIGN over it; BLOCK over APPROACH ("the light striper tells the robot to advance but
      // the robot's proximity sensors detect an obstacle ahead and enforce a stop", 4.3); POINT over
      // all: no base motion while the hand is out.
      {Resource::Translate,
       "translate",
       "translate",
       {"FREEZE", "TREK", "STUCK", "LIMBO", "RETRACE", "BALK", "STARE", "APPROACH", "BLOCK", "POINT"}},
      // Rotation: LIMP is the default; navigation, then Seek (STARE, ALIGN, and TAIL's turn round),
      // then POINT; Swivel's TWIST and QUENCH turn the base for the extended arm, so they must
      // dominate POINT, and QUENCH dominates TWIST (figure 3-13).
      {Resource::Rotate,
       "rotate",
       "rotate",
       {"LIMP", "TWIST-NAV", "HUG", "ORIENT", "VEER", "STARE", "ALIGN", "TAIL", "POINT", "TWIST", "QUENCH"}},
  };
}

WiringDef herbertWiring(const StriperCalibration& striper) {
  WiringDef w;
  w.name = "herbert";
  for (Level& level : levels(striper)) {
    const std::string board = lower(level.name);
    w.levels.push_back({level.name});
    w.boards.push_back({.name = board, .level = level.name});
    for (ModuleDef& module : level.modules) w.modules.push_back(std::move(module));
  }
  sensor::addSensors(w);
  for (const PriorityChain& chain : herbertChains()) {
    if (chain.resource == Resource::Fingers) {
      hand::addFingerArbitration(w, chain.modules);
    } else {
      w.drives.push_back({.resource = chain.resource,
                          .wires = {addSuppressorChain(w, chain.prefix, chain.port, chain.modules)}});
    }
  }
  return w;
}

}  // namespace herbert::controller
