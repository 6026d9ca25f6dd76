// Modules (figures 2-3 and 2-4): the applicability predicate gates the transfer function; the mode
// memory is set by the initiation predicate, cleared by the satisfaction predicate and by its
// retriggerable monostable; a refractory period keeps a module off for a while after it stops.
// Each test runs a module every 100 ms and writes, per run, 'A' when the module is active (and
// sent its packet) or '.' when it is not. Input strings give a bool wire's value per run:
// '1', '0', or '-' for no valid packet.

#include "controller/module.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <string_view>

namespace herbert::controller {
namespace {

constexpr TimeNs kRun_ns = milliseconds(100);

Predicate on(std::string wire) {
  return [wire](const InputPorts& in) { return in.on(wire); };
}

void sendTrue(const InputPorts&, OutputPorts& out) { out.send("out", true); }

ModuleDef plain() {
  return {.name = "M",
          .board = "b",
          .inputs = {"x", "go", "done"},
          .outputs = {{.name = "out"}},
          .transfer = sendTrue};
}

ModuleDef modal(Trigger trigger, TimeNs monostable_ns) {
  ModuleDef def = plain();
  def.mode = ModeMemoryDef{
      .initiation = on("go"), .satisfaction = on("done"), .monostable_ns = monostable_ns, .trigger = trigger};
  return def;
}

std::optional<Value> bit(char c) {
  if (c == '-') return std::nullopt;
  return Value{c == '1'};
}

/// Runs `def` once per 100 ms with wires x, go, done as given (missing characters read as '0').
std::string runs(const ModuleDef& def, std::string_view x, std::string_view go, std::string_view done = "") {
  Module module(def);
  std::string out;
  const std::size_t n = std::max({x.size(), go.size(), done.size()});
  for (std::size_t k = 0; k < n; ++k) {
    const auto at = [k](std::string_view s) { return k < s.size() ? s[k] : '0'; };
    const InputPorts in(def.name, def.inputs, {bit(at(x)), bit(at(go)), bit(at(done))});
    OutputPorts ports(def.name, def.outputs);
    const bool active = module.run(static_cast<TimeNs>(k) * kRun_ns, in, ports);
    EXPECT_EQ(active, module.active());
    EXPECT_EQ(active, ports.sent()[0].has_value());  // packets only through an open gate
    out += active ? 'A' : '.';
  }
  return out;
}

TEST(Module, WithoutPredicatesItIsAlwaysApplicable) {
  EXPECT_EQ(runs(plain(), "---", ""), "AAA");  // CLAW-like: sends whatever it sees
}

TEST(Module, TheApplicabilityPredicateGatesTheTransferFunction) {
  ModuleDef def = plain();
  def.applicable = on("x");
  EXPECT_EQ(runs(def, "-0110-", ""), "..AA..");  // active exactly while the predicate holds
}

TEST(Figure2_4, LevelTriggeredModeLastsThePresetTimeAfterThePredicateFalls) {
  // The initiation predicate holds on the runs at 0, 100 and 200 ms, each retriggering the 1 s
  // monostable: the mode lasts until 200 ms + 1 s, so the runs at 0..1100 ms are active.
  EXPECT_EQ(runs(modal(Trigger::Level, kSecond_ns), "", "111000000000000"), "AAAAAAAAAAAA...");
}

TEST(Figure2_4, TimeoutClearsTheMode) {
  // One event at 0 ms; nothing clears the mode but the 500 ms timer: active at 0..400 ms.
  EXPECT_EQ(runs(modal(Trigger::Level, milliseconds(500)), "", "100000000000"), "AAAAA.......");
}

TEST(Figure2_4, RetriggerExtendsTheMode) {
  // A second event at 400 ms, before the 500 ms pulse from 0 ms ran out: set until 900 ms.
  EXPECT_EQ(runs(modal(Trigger::Level, milliseconds(500)), "", "1000100000000"), "AAAAAAAAA....");
}

TEST(Figure2_4, SatisfactionClearsTheModeBeforeItsTimerExpires) {
  // Set at 0 ms for 1 s; the goal is achieved at 300 ms: inactive from then on.
  EXPECT_EQ(runs(modal(Trigger::Level, kSecond_ns), "", "1000000000", "0001000000"), "AAA.......");
  // On one run satisfaction wins over a trigger; a level trigger still true sets it again next run.
  EXPECT_EQ(runs(modal(Trigger::Level, kSecond_ns), "", "11111", "00100"), "AA.AA");
}

TEST(Figure2_4, EdgeTriggeredModeRunsAFixedTime) {
  // TWIST (3.6): only the rising edge sets the mode, so a predicate held true gates the transfer
  // function for the 500 ms preset time only (runs at 0..400 ms) ...
  EXPECT_EQ(runs(modal(Trigger::RisingEdge, milliseconds(500)), "", "1111111111"), "AAAAA.....");
  // ... and a new rising edge (low at 700 ms, high at 800 ms) sets it again.
  EXPECT_EQ(runs(modal(Trigger::RisingEdge, milliseconds(500)), "", "1111111011"), "AAAAA...AA");
  // A second edge within the pulse retriggers it: edges at 0 and 300 ms keep it set until 800 ms.
  EXPECT_EQ(runs(modal(Trigger::RisingEdge, milliseconds(500)), "", "1001000000"), "AAAAAAAA..");
}

TEST(Figure2_4, ApplicabilityAndModeMemoryTogether) {
  // EXCESS-like: the mode (set at 0 ms, 1 s) and the applicability predicate must both hold.
  ModuleDef def = modal(Trigger::Level, kSecond_ns);
  def.applicable = on("x");
  EXPECT_EQ(runs(def, "1101111", "1000000"), "AA.AAAA");
}

TEST(Refractory, KeepsAModuleOffForAWhileAfterItsGateCloses) {
  // Applicable at 0, 100 ms, not at 200 ms: the gate closes at 200 ms and a 300 ms refractory
  // period keeps it closed until 500 ms although the predicate holds again from 400 ms.
  ModuleDef def = plain();
  def.applicable = on("x");
  def.refractory_ns = milliseconds(300);
  EXPECT_EQ(runs(def, "1100111111", ""), "AA...AAAAA");
}

TEST(Refractory, IgnoresTheInitiationPredicateMeanwhile) {
  // ENGARDE (3.5): satisfied at 200 ms, it shuts down; a new event at 400 ms falls within the
  // 500 ms refractory period and is ignored; the event at 1000 ms sets the mode again.
  ModuleDef def = modal(Trigger::RisingEdge, kSecond_ns);
  def.refractory_ns = milliseconds(500);
  EXPECT_EQ(runs(def, "", "1000100000100", "0010000000000"), "AA........AAA");
}

TEST(Module, ResetReturnsToPowerOn) {
  const ModuleDef def = modal(Trigger::Level, kSecond_ns);
  Module module(def);
  OutputPorts out(def.name, def.outputs);
  EXPECT_TRUE(module.run(0, InputPorts(def.name, def.inputs, {bit('0'), bit('1'), bit('0')}), out));
  module.reset();
  EXPECT_FALSE(module.active());
  // The mode bit is gone: with no new event the module stays off (it would be on until 1 s).
  EXPECT_FALSE(module.run(kRun_ns, InputPorts(def.name, def.inputs, {bit('0'), bit('0'), bit('0')}), out));
}

TEST(Ports, MisuseIsAProgrammerError) {
  const ModuleDef def = plain();
  const InputPorts in(def.name, def.inputs, {Value{body::BaseDrive::Hold}, std::nullopt, std::nullopt});
  EXPECT_THROW(in.get<bool>("undeclared"), std::logic_error);  // modules read only their declared wires
  EXPECT_THROW(in.get<bool>("x"), std::logic_error);           // x carries a base_drive
  EXPECT_EQ(in.get<body::BaseDrive>("x"), body::BaseDrive::Hold);
  EXPECT_EQ(in.get<bool>("go"), std::nullopt);  // no valid packet
  OutputPorts out(def.name, def.outputs);
  EXPECT_THROW(out.send("out", body::BaseDrive::Hold), std::logic_error);  // declared bool
  EXPECT_THROW(out.send("undeclared", true), std::logic_error);
  EXPECT_THROW(InputPorts(def.name, def.inputs, {}), std::logic_error);  // one value per wire
}

TEST(Module, ChecksItsDefinition) {
  ModuleDef def = plain();
  def.transfer = nullptr;
  EXPECT_THROW(Module{def}, std::invalid_argument);
  def = modal(Trigger::Level, kSecond_ns);
  def.mode->initiation = nullptr;
  EXPECT_THROW(Module{def}, std::invalid_argument);
  EXPECT_THROW(Module{modal(Trigger::Level, 0)}, std::invalid_argument);
  def = plain();
  def.refractory_ns = -1;
  EXPECT_THROW(Module{def}, std::invalid_argument);
}

}  // namespace
}  // namespace herbert::controller
