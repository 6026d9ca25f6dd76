// A module's own timers (module.hpp): monostables and delays beyond the mode bit, read by its
// predicates, and the either-edge trigger of STOP (report 3.4, 3.6).

#include <gtest/gtest.h>

#include "controller/module.hpp"

namespace herbert::controller {
namespace {

constexpr TimeNs kRun_ns = 100 * kMillisecond_ns;

/// Runs `module` once at run `k` with the bool input `x`; returns whether it was active.
bool runAt(Module& module, const ModuleDef& def, int k, bool x) {
  OutputPorts out(def.name, def.outputs);
  return module.run(k * kRun_ns, InputPorts(def.name, def.inputs, {Value{x}}), out);
}

ModuleDef withTimer(TimerDef timer) {
  return {.name = "M",
          .board = "b",
          .inputs = {"x"},
          .outputs = {{.name = "o"}},
          .applicable = [](const InputPorts& in) { return in.timer("t"); },
          .timers = {std::move(timer)},
          .transfer = [](const InputPorts&, OutputPorts& out) { out.send("o", true); }};
}

TEST(ModuleTimers, ADelayIsSetOnceItsInputHeldForThePresetTime) {
  const ModuleDef def = withTimer({.name = "t",
                                   .kind = TimerKind::Delay,
                                   .input = [](const InputPorts& in) { return in.on("x"); },
                                   .preset_ns = 300 * kMillisecond_ns});
  Module m(def);
  // x from run 1: held since 100 ms, set from 400 ms; it falls with x at once.
  const bool expected[] = {false, false, false, false, true, true, false, false};
  const bool x[] = {false, true, true, true, true, true, false, true};
  for (int k = 0; k < 8; ++k) EXPECT_EQ(runAt(m, def, k, x[k]), expected[k]) << "run " << k;
}

TEST(ModuleTimers, AMonostableTimerRemembersItsInputForThePresetTime) {
  const ModuleDef def = withTimer({.name = "t",
                                   .input = [](const InputPorts& in) { return in.on("x"); },
                                   .preset_ns = 250 * kMillisecond_ns});
  Module m(def);
  // x at run 1 only: set at 100 and 200 ms, clear at 350 ms and after.
  const bool expected[] = {false, true, true, true, false};
  for (int k = 0; k < 5; ++k) EXPECT_EQ(runAt(m, def, k, k == 1), expected[k]) << "run " << k;
  m.reset();
  EXPECT_FALSE(runAt(m, def, 5, false));
}

TEST(ModuleTimers, AnEitherEdgeTriggerFiresOnRiseAndFallButNotOnALevel) {
  const ModuleDef def{.name = "STOP",
                      .board = "b",
                      .inputs = {"x"},
                      .outputs = {{.name = "o"}},
                      .mode = ModeMemoryDef{.initiation = [](const InputPorts& in) { return in.on("x"); },
                                            .monostable_ns = 150 * kMillisecond_ns,
                                            .trigger = Trigger::AnyEdge},
                      .transfer = [](const InputPorts&, OutputPorts& out) { out.send("o", true); }};
  Module m(def);
  const bool x[] = {false, true, true, true, false, false, false};
  const bool expected[] = {false, true, true, false, true, true, false};
  for (int k = 0; k < 7; ++k) EXPECT_EQ(runAt(m, def, k, x[k]), expected[k]) << "run " << k;
}

TEST(ModuleTimers, ABadTimerIsRefused) {
  EXPECT_THROW(Module(withTimer({.name = "t", .input = {}})), std::invalid_argument);
  EXPECT_THROW(
      Module(withTimer({.name = "t", .input = [](const InputPorts&) { return true; }, .preset_ns = 0})),
      std::invalid_argument);
  const ModuleDef def = withTimer({.name = "t", .input = [](const InputPorts& in) { return in.timer("u"); }});
  Module m(def);
  EXPECT_THROW(runAt(m, def, 0, false), std::logic_error);  // reads a timer it does not declare
}

}  // namespace
}  // namespace herbert::controller
