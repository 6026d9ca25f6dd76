// The wiring printed as text and as Graphviz DOT.

#include "controller/wiring_print.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "controller/hand.hpp"

namespace herbert::controller {
namespace {

int count(const std::string& haystack, const std::string& needle) {
  int n = 0;
  for (std::size_t at = haystack.find(needle); at != std::string::npos; at = haystack.find(needle, at + 1))
    ++n;
  return n;
}

WiringDef handWithInhibitor() {
  WiringDef w = hand::handWiring();
  w.inhibitors.push_back({.output = "quiet", .inferior = "CLAW.fingers", .dominant = "finger_beam"});
  return w;
}

TEST(WiringDot, ContainsEveryModuleAndNode) {
  const CompiledWiring w = compile(handWithInhibitor());
  const std::string dot = wiringDot(w);
  for (const ModuleDef& m : w.def.modules) {
    EXPECT_EQ(count(dot, "\"module:" + m.name + "\" [shape=box, label=\"" + m.name + "\"]"), 1) << m.name;
  }
  // Five suppressors as circles labelled S, one inhibitor labelled I, one split.
  EXPECT_EQ(count(dot, "[shape=circle, label=\"S\"]"), 5);
  EXPECT_EQ(count(dot, "[shape=circle, label=\"I\"]"), 1);
  for (const SuppressorDef& s : w.def.suppressors) EXPECT_EQ(count(dot, "\"S:" + s.output + "\" [shape"), 1);
  EXPECT_EQ(count(dot, "\"I:quiet\" [shape"), 1);
  EXPECT_EQ(count(dot, "\"split:hand.excess\" [shape=diamond"), 1);
  // A cluster per level holding a cluster per board; the actuator and the sensors.
  EXPECT_EQ(count(dot, "subgraph \"cluster_level_Grip\""), 1);
  EXPECT_EQ(count(dot, "subgraph \"cluster_level_Cradle\""), 1);
  EXPECT_EQ(count(dot, "subgraph \"cluster_board_grip\""), 1);
  EXPECT_EQ(count(dot, "\"actuator:fingers\" [shape=doubleoctagon"), 1);
  EXPECT_EQ(count(dot, "\"sensor:finger_beam\" [shape=plaintext"), 1);
  // Wires are edges: CLAW into the first suppressor; GRAB into its side (bold).
  EXPECT_EQ(count(dot, "\"module:CLAW\" -> \"S:hand.grab\" [label=\"CLAW.fingers\"];"), 1);
  EXPECT_EQ(count(dot, "\"module:GRAB\" -> \"S:hand.grab\" [label=\"GRAB.fingers\", style=bold];"), 1);
  EXPECT_EQ(count(dot, "\"S:fingers.open\" -> \"actuator:fingers\""), 1);
  EXPECT_EQ(count(dot, "{"), count(dot, "}"));
  EXPECT_EQ(dot.rfind("digraph \"hand\" {", 0), 0u);
}

TEST(WiringDot, PlacesNodesInTheLevelOfTheirDominantModule) {
  const std::string dot = wiringDot(compile(handWithInhibitor()));
  const std::size_t cradle = dot.find("subgraph \"cluster_level_Cradle\"");
  const std::size_t grip = dot.find("subgraph \"cluster_level_Grip\"");
  ASSERT_LT(grip, cradle);
  const auto at = [&](const std::string& vertex) { return dot.find("\"" + vertex + "\" [shape"); };
  EXPECT_LT(at("S:hand.deposit"), cradle);                  // DEPOSIT is in Grip
  EXPECT_GT(at("S:fingers.open"), cradle);                  // CRUSH is in Cradle
  EXPECT_GT(at("S:hand.excess"), cradle);                   // EXCESS is in Cradle
  const std::size_t outside = dot.find("\n  }\n", cradle);  // the end of the Cradle cluster
  EXPECT_GT(at("split:hand.excess"), outside);              // a split belongs to no level
  EXPECT_GT(at("I:quiet"), outside);                        // nor does a node a sensor dominates
}

TEST(WiringText, ListsEveryPart) {
  const std::string text = wiringText(compile(handWithInhibitor()));
  EXPECT_NE(text.find("wiring hand\n"), std::string::npos);
  EXPECT_NE(text.find("    board grip (nominal period 100 ms): CLAW, GRAB, DEPOSIT\n"), std::string::npos);
  EXPECT_NE(text.find("    board cradle (nominal period 100 ms): EXCESS, CRUSH, SPREAD\n"),
            std::string::npos);
  EXPECT_NE(text.find("  finger_beam (bool, stale after 250 ms)\n"), std::string::npos);
  EXPECT_NE(text.find("  CLAW on grip: reads (none); writes CLAW.fingers (fingers)\n"), std::string::npos);
  EXPECT_NE(text.find("  DEPOSIT on grip: reads wrist_switch, tip_switch; writes DEPOSIT.fingers (fingers); "
                      "mode memory 1000 ms level-triggered without satisfaction\n"),
            std::string::npos);
  EXPECT_NE(text.find("  S hand.grab = CLAW.fingers suppressed by GRAB.fingers (hold 150 ms)\n"),
            std::string::npos);
  EXPECT_NE(text.find("  I quiet = CLAW.fingers inhibited by finger_beam (hold 150 ms)\n"),
            std::string::npos);
  EXPECT_NE(text.find("  split hand.excess into hand.open, hand.close\n"), std::string::npos);
  EXPECT_NE(text.find("  fingers <- fingers.open, fingers.close\n"), std::string::npos);
  for (const char* m : {"CLAW", "GRAB", "DEPOSIT", "EXCESS", "CRUSH", "SPREAD"}) {
    EXPECT_NE(text.find(std::string("  ") + m + " on "), std::string::npos) << m;
  }
}

TEST(WiringText, PrintsRefractoryPeriodsEdgeTriggersAndOddDurations) {
  WiringDef w = hand::handWiring();
  w.modules[2].refractory_ns = milliseconds(300);
  w.modules[2].mode->trigger = Trigger::RisingEdge;
  w.modules[2].mode->satisfaction = [](const InputPorts&) { return false; };
  w.suppressors[0].hold_ns = 1'500'000;  // 1.5 ms
  const std::string text = wiringText(compile(w));
  EXPECT_NE(text.find("mode memory 1000 ms edge-triggered with satisfaction; refractory 300 ms\n"),
            std::string::npos);
  EXPECT_NE(text.find("(hold 1.5 ms)"), std::string::npos);
  EXPECT_NE(
      text.find(
          "  GRAB on grip: reads finger_beam; writes GRAB.fingers (fingers); applicability predicate\n"),
      std::string::npos);
}

}  // namespace
}  // namespace herbert::controller
