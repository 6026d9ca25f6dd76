// compile(): a wiring is checked once and every mistake is named.

#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>

#include "controller/compiled_wiring.hpp"
#include "controller/hand.hpp"

namespace herbert::controller {
namespace {

/// Expects compile(def) to throw std::invalid_argument whose message contains `needle`.
void expectRejected(const WiringDef& def, const std::string& needle) {
  try {
    compile(def);
    ADD_FAILURE() << "accepted; expected an error containing: " << needle;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

/// The hand wiring, changed by `edit`.
WiringDef handWith(const std::function<void(WiringDef&)>& edit) {
  WiringDef w = hand::handWiring();
  edit(w);
  return w;
}

TEST(Compile, ResolvesTheHandWiring) {
  const CompiledWiring w = compile(hand::handWiring());
  EXPECT_EQ(w.modules.size(), 6u);
  EXPECT_EQ(w.nodes.size(), 6u);  // 5 suppressors and the split
  EXPECT_EQ(w.boards[index(*w.findBoard("cradle"))].modules.size(), 3u);
  const CompiledWire& open = w.wires[index(*w.findWire("fingers.open"))];
  EXPECT_EQ(open.type, ValueType::Bool);
  EXPECT_EQ(open.writer, WriterKind::Node);
  EXPECT_EQ(w.wires[index(*w.findWire("hand.excess"))].type,
            ValueType::Fingers);  // a suppressor passes its type
  EXPECT_EQ(w.wires[index(*w.findWire("GRAB.fingers"))].writer, WriterKind::Module);
  EXPECT_FALSE(w.findWire("nowhere"));
}

TEST(Compile, SortsNodesAfterTheNodesFeedingThem) {
  // Declared backwards: the first suppressor reads the second's output.
  const CompiledWiring w =
      compile(handWith([](WiringDef& d) { std::swap(d.suppressors[0], d.suppressors[1]); }));
  std::vector<std::string> order;
  for (const CompiledNode& n : w.nodes) order.push_back(w.wires[index(n.outputs[0])].name);
  EXPECT_EQ(order, (std::vector<std::string>{"hand.grab", "hand.deposit", "hand.excess", "hand.open",
                                             "fingers.open", "fingers.close"}));
}

TEST(Compile, RejectsBadNames) {
  expectRejected(handWith([](WiringDef& d) { d.modules.push_back(d.modules[0]); }),
                 "module 'CLAW': is declared twice");
  expectRejected(handWith([](WiringDef& d) { d.modules[1].board = "nowhere"; }), "unknown board 'nowhere'");
  expectRejected(handWith([](WiringDef& d) { d.boards[0].level = "Nowhere"; }), "unknown level 'Nowhere'");
  expectRejected(handWith([](WiringDef& d) { d.levels.push_back({"Grip"}); }),
                 "level 'Grip': is declared twice");
  expectRejected(handWith([](WiringDef& d) { d.boards.push_back(d.boards[0]); }),
                 "board 'grip': is declared twice");
  expectRejected(handWith([](WiringDef& d) { d.modules[0].name.clear(); }), "module #1: has an empty name");
  expectRejected(handWith([](WiringDef& d) { d.modules[1].inputs = {"finger_bean"}; }),
                 "wire 'finger_bean' is written by no sensor");
  expectRejected(handWith([](WiringDef& d) { d.modules[2].inputs.push_back("wrist_switch"); }),
                 "reads wire 'wrist_switch' twice");
  expectRejected(handWith([](WiringDef& d) { d.suppressors[0].dominant = "GRAB.finger"; }),
                 "suppressor 'hand.grab': wire 'GRAB.finger' is written by no sensor");
}

TEST(Compile, RejectsAWireWithTwoWriters) {
  expectRejected(handWith([](WiringDef& d) { d.sensors.push_back({.wire = "hand.grab"}); }),
                 "wire 'hand.grab' already has a writer");
}

TEST(Compile, RejectsMismatchedTypes) {
  expectRejected(handWith([](WiringDef& d) { d.suppressors[3].dominant = "GRAB.fingers"; }),
                 "dominant wire 'GRAB.fingers' carries fingers but inferior wire 'hand.open' carries bool");
  expectRejected(handWith([](WiringDef& d) { d.splits[0].bundle = "finger_beam"; }), "not a two-wire bundle");
  expectRejected(handWith([](WiringDef& d) { d.drives[0].wires = {"fingers.open"}; }),
                 "drive of fingers: needs");
  expectRejected(handWith([](WiringDef& d) {
                   d.drives.push_back({.resource = Resource::Arm, .wires = {"CRUSH.open"}});
                 }),
                 "drive of arm: needs");
  expectRejected(handWith([](WiringDef& d) { d.drives.push_back(d.drives[0]); }),
                 "drive of fingers: is declared twice");
}

TEST(Compile, RejectsALoopOfNodes) {
  expectRejected(handWith([](WiringDef& d) { d.suppressors[0].inferior = "hand.deposit"; }),
                 "nodes: form a loop: suppressor 'hand.grab', suppressor 'hand.deposit'");
}

TEST(Compile, RejectsBadTimes) {
  expectRejected(handWith([](WiringDef& d) { d.suppressors[0].hold_ns = 0; }), "needs a positive hold time");
  expectRejected(handWith([](WiringDef& d) {
                   d.inhibitors.push_back({"x", "CLAW.fingers", "GRAB.fingers", 0});
                 }),
                 "inhibitor 'x': needs a positive hold time");
  expectRejected(handWith([](WiringDef& d) { d.sensors[0].stale_ns = 0; }),
                 "needs a positive staleness time");
  expectRejected(handWith([](WiringDef& d) { d.boards[0].nominal_period_ns = 0; }),
                 "needs a positive nominal period");
  expectRejected(handWith([](WiringDef& d) { d.max_clock_skew = 1.5; }), "max_clock_skew");
  expectRejected(
      handWith([](WiringDef& d) { d.modules[2].mode->monostable_ns = 0; }),
      "module 'DEPOSIT': module 'DEPOSIT' has a mode memory whose monostable time is not positive");
}

TEST(Compile, RejectsAModuleWithoutOutputs) {
  expectRejected(handWith([](WiringDef& d) { d.modules[0].outputs.clear(); }),
                 "module 'CLAW': has no output port");
  expectRejected(handWith([](WiringDef& d) { d.modules[0].outputs[0].name.clear(); }), "empty name");
}

}  // namespace
}  // namespace herbert::controller
