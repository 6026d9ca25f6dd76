// Herbert's whole colony (herbert_wiring.hpp): it compiles, it has the report's 41 behaviors in
// 13 levels, every module is on its resource's chain, the DOT drawing shows every module, and
// switching a board off removes exactly its modules' packets.

#include "controller/herbert_wiring.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "controller/colony.hpp"
#include "controller/compiled_wiring.hpp"
#include "controller/sensor_wires.hpp"
#include "controller/wiring_print.hpp"

namespace herbert::controller {
namespace {

constexpr TimeNs ms = kMillisecond_ns;

TEST(HerbertWiring, HasTheReportsFortyOneBehaviorsInThirteenLevels) {
  const CompiledWiring w = compile(herbertWiring());
  EXPECT_EQ(w.def.modules.size(), 41U);  // "41 behaviors" (2.3)
  EXPECT_EQ(w.def.levels.size(), 13U);   // 13 behavior slots, one board per level
  EXPECT_EQ(w.def.boards.size(), 13U);
  EXPECT_EQ(w.def.sensors.size(), sensor::kSensorWires.size());
  EXPECT_EQ(w.drives.size(), 4U);  // fingers, arm, translate, rotate
}

TEST(HerbertWiring, EveryModuleIsOnExactlyOneChainPerResourceItDrives) {
  const WiringDef def = herbertWiring();
  std::map<std::string, int> on_chains;
  for (const PriorityChain& chain : herbertChains()) {
    for (const std::string& m : chain.modules) ++on_chains[m];
  }
  for (const ModuleDef& m : def.modules) {
    // CRUSH and SPREAD act on one wire of the split finger bundle, past the chain.
    const bool split_only = m.name == "CRUSH" || m.name == "SPREAD";
    const int expected = split_only ? 0 : static_cast<int>(m.outputs.size());
    EXPECT_EQ(on_chains[m.name], expected) << m.name;
  }
}

TEST(HerbertWiring, TextAndDotShowEveryModuleAndNode) {
  const CompiledWiring w = compile(herbertWiring());
  const std::string text = wiringText(w);
  const std::string dot = wiringDot(w);
  for (const ModuleDef& m : w.def.modules) {
    EXPECT_NE(dot.find("\"module:" + m.name + "\" [shape=box, label=\"" + m.name + "\"]"), std::string::npos)
        << m.name;
    EXPECT_NE(text.find("  " + m.name + " on " + m.board + ":"), std::string::npos) << m.name;
  }
  for (const LevelDef& level : w.def.levels) {
    EXPECT_NE(dot.find("\"cluster_level_" + level.name + "\""), std::string::npos) << level.name;
  }
  for (const SuppressorDef& node : w.def.suppressors) {
    EXPECT_NE(dot.find("\"S:" + node.output + "\""), std::string::npos) << node.output;
  }
  EXPECT_NE(text.find("arm <- arm.tuck"), std::string::npos);
  EXPECT_NE(text.find("rotate <- rotate.quench"), std::string::npos);
  EXPECT_NE(text.find("translate <- translate.point"), std::string::npos);
  EXPECT_NE(text.find("fingers <- fingers.open, fingers.close"), std::string::npos);
}

/// Readings that make most modules of every level applicable at once.
std::vector<SensorPacket> busy(const Colony& c) {
  using namespace sensor;
  return {{c.wire(kFingerBeam), true},
          {c.wire(kTipSwitch), false},
          {c.wire(kWristSwitch), true},
          {c.wire(kIrLeft), true},
          {c.wire(kIrRight), true},
          {c.wire(kForceLo), true},
          {c.wire(kForceHi), true},
          {c.wire(kAbsForceHi), true},
          {c.wire(kHandPosition), HandPosition{.x_m = 0.5, .z_m = 0.3}},
          {c.wire(kFingerSeparation), Length{0.06}},
          {c.wire(kArmStill), true},
          {c.wire(kIrRings), IrRings{.bottom = 0b0000'0011'0001'1000, .top = 0}},  // a door
          {c.wire(kStalled), true},
          {c.wire(kBaseMotion), body::BaseDrive::Increase},
          {c.wire(kCompass), Heading{64}}};
}

/// Per module, the packets it sent from `from` to `to` (10 ms ticks, busy readings).
std::map<std::string, int> packets(Colony& colony, TimeNs from, TimeNs to) {
  const CompiledWiring& w = colony.wiring();
  std::map<std::string, int> sent;
  for (TimeNs now = from; now < to; now += 10 * ms) {
    colony.tick(now, busy(colony));
    for (std::size_t m = 0; m < w.modules.size(); ++m) {
      for (WireId out : w.modules[m].outputs) sent[w.def.modules[m].name] += colony.arrived(out) ? 1 : 0;
    }
  }
  return sent;
}

TEST(HerbertWiring, SwitchingABoardOffRemovesExactlyItsModulesPackets) {
  // Modules read only sensor wires, so a colony with one board off must send, from every other
  // module, exactly the packets of a twin colony (same seed, same board clocks) with all boards on.
  const WiringDef def = herbertWiring();
  int busy_modules = 0;
  for (const BoardDef& board : def.boards) {
    std::mt19937_64 rng_on(3), rng_off(3);
    Colony reference(herbertWiring(), rng_on);
    Colony switched(herbertWiring(), rng_off);
    packets(reference, 0, 1000 * ms);
    packets(switched, 0, 1000 * ms);
    switched.setBoardOn(switched.board(board.name), false);
    const std::map<std::string, int> on = packets(reference, 1000 * ms, 3000 * ms);
    const std::map<std::string, int> off = packets(switched, 1000 * ms, 3000 * ms);
    for (const ModuleDef& m : def.modules) {
      if (m.board == board.name) {
        EXPECT_EQ(off.at(m.name), 0) << board.name << " off: " << m.name;
        busy_modules += on.at(m.name) > 0 ? 1 : 0;
      } else {
        EXPECT_EQ(off.at(m.name), on.at(m.name)) << board.name << " off changed " << m.name;
      }
    }
  }
  // Enough of the colony was busy for the check to mean something.
  EXPECT_GE(busy_modules, 25);
}

TEST(HerbertWiring, ALevelSwitchedOffFallsBackToTheLevelsBelow) {
  // "The robot can perform useful actions with just the lower level implemented" (3.3): with
  // Lock off, POINT no longer holds the base while the arm is out, and TREK drives forward.
  std::mt19937_64 rng(4);
  Colony colony(herbertWiring(), rng);
  using namespace sensor;
  const std::vector<SensorPacket> arm_out = {
      {colony.wire(kHandPosition), HandPosition{.x_m = 0.5, .z_m = 0.3}},
      {colony.wire(kIrRings), IrRings{.bottom = 0b0011'0000'0000'0000, .top = 0}}};  // a wall ahead-right
  TickResult r;
  for (TimeNs t = 0; t < 1000 * ms; t += 10 * ms) r = colony.tick(t, arm_out);
  EXPECT_EQ(r.commands.translate, body::BaseDrive::Hold);
  colony.setLevelOn(colony.level("Lock"), false);
  for (TimeNs t = 1000 * ms; t < 2000 * ms; t += 10 * ms) r = colony.tick(t, arm_out);
  EXPECT_EQ(r.commands.translate, body::BaseDrive::Increase);
}

}  // namespace
}  // namespace herbert::controller
