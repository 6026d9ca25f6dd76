// The colony tick: boards run when due, packets propagate through the nodes, actuator resources
// take the latest valid packet or their default, and the trace says who is in charge.
//
// The test colony: LOW (board "low", level Low) always asks the arm to go down; HIGH (board
// "high", level High) asks it to go up while the sensor wire "trigger" is on. HIGH's stream comes
// into the side of the suppressor "arm" (figure 2-2), which drives the arm.

#include "controller/colony.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "controller/two_wire.hpp"

namespace herbert::controller {
namespace {

constexpr TimeNs ms = kMillisecond_ns;

ModuleDef armModule(std::string name, std::string board, body::ArmDirection direction, Predicate applicable) {
  return {.name = std::move(name),
          .board = std::move(board),
          .inputs = {"trigger"},
          .outputs = {{.name = "arm", .type = ValueType::ArmDirection}},
          .applicable = std::move(applicable),
          .transfer = [direction](const InputPorts&, OutputPorts& out) { out.send("arm", direction); }};
}

/// `skew`: the boards' clock skew; 0 gives periods of exactly 100 ms.
WiringDef armWiring(double skew, bool inhibit = false) {
  WiringDef w;
  w.name = "arm test";
  w.max_clock_skew = skew;
  w.levels = {{"Low"}, {"High"}};
  w.boards = {{.name = "low", .level = "Low"}, {.name = "high", .level = "High"}};
  w.sensors = {{.wire = "trigger", .type = ValueType::Bool, .stale_ns = 250 * ms}};
  w.modules = {armModule("LOW", "low", body::ArmDirection::Down, nullptr),
               armModule("HIGH", "high", body::ArmDirection::Up,
                         [](const InputPorts& in) { return in.on("trigger"); })};
  if (inhibit) {
    w.inhibitors = {{.output = "arm", .inferior = "LOW.arm", .dominant = "HIGH.arm"}};
  } else {
    w.suppressors = {{.output = "arm", .inferior = "LOW.arm", .dominant = "HIGH.arm"}};
  }
  w.drives = {{.resource = Resource::Arm, .wires = {"arm"}}};
  return w;
}

TimeNs ceilTo(TimeNs t, TimeNs step) { return (t + step - 1) / step * step; }

/// With no skew and 1 ms ticks, a board's k-th run falls on the first tick at or after its phase,
/// plus k whole periods of 100 ms.
TimeNs firstRunAtOrAfter(const BoardClock& clock, TimeNs t) {
  const TimeNs first = ceilTo(clock.phase_ns, ms);
  return t <= first ? first : first + ceilTo(t - first, clock.period_ns);
}

class SuppressionAtTheColony : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(SuppressionAtTheColony, DominantTakesOverHoldsThenReleases) {
  std::mt19937_64 rng(GetParam());
  Colony colony(armWiring(0.0), rng);
  const ModuleId low = colony.module("LOW"), high = colony.module("HIGH");
  const WireId arm = colony.wire("arm"), trigger = colony.wire("trigger");
  const BoardClock lo = colony.clock(colony.board("low")), hi = colony.clock(colony.board("high"));
  // HIGH is applicable on [1000, 1500) ms: its packets run from its first run at or after 1000 ms
  // to its last run before 1500 ms. The node releases kNodeHold_ns after that last packet, and the
  // arm wire's last HIGH packet goes stale at the same time (staleness 150 ms); LOW's next packet
  // after the release passes through (no lock-out).
  const TimeNs high_first = firstRunAtOrAfter(hi, 1000 * ms);
  const TimeNs high_last = firstRunAtOrAfter(hi, 1500 * ms) - hi.period_ns;
  const TimeNs release = high_last + kNodeHold_ns;
  const TimeNs low_back = firstRunAtOrAfter(lo, release);
  const auto isRun = [](const BoardClock& c, TimeNs t) { return firstRunAtOrAfter(c, t) == t; };

  for (TimeNs t = 0; t <= 2500 * ms; t += ms) {
    const bool on = t >= 1000 * ms && t < 1500 * ms;
    const TickResult r = colony.tick(t, {{trigger, on}});
    // Which sender's packet reaches the node's output at this tick.
    std::optional<ModuleId> reaches;
    if (on && isRun(hi, t)) {
      reaches = high;  // a dominant packet always passes, replacing the inferior's
    } else if (isRun(lo, t) && (t < high_first || t >= release)) {
      reaches = low;  // an inferior packet passes unless the node is switched
    }
    const std::optional<Packet>& arrived = colony.arrived(arm);
    ASSERT_EQ(arrived ? arrived->sender : std::nullopt, reaches) << "t = " << t / ms << " ms";
    // Who is in charge: the sender of the arm wire's valid packet.
    std::optional<ModuleId> winner;
    body::ArmDirection command = body::ArmDirection::Stop;  // default: no valid packet
    if (t >= ceilTo(lo.phase_ns, ms) && t < high_first) {
      winner = low, command = body::ArmDirection::Down;
    } else if (t >= high_first && t < high_last + kCommandStale_ns) {
      winner = high, command = body::ArmDirection::Up;  // held across HIGH's 100 ms gaps
    } else if (t >= low_back) {
      winner = low, command = body::ArmDirection::Down;
    }
    ASSERT_EQ(r.trace.winners.size(), 1u);
    EXPECT_EQ(r.trace.winners[0].resource, Resource::Arm);
    ASSERT_EQ(r.trace.winners[0].module, winner) << "t = " << t / ms << " ms";
    ASSERT_EQ(r.commands.arm, command) << "t = " << t / ms << " ms";
    // Active modules: LOW from its first run on; HIGH from its first run in the window to its
    // first run after it.
    const bool high_active = t >= high_first && t < firstRunAtOrAfter(hi, 1500 * ms);
    std::vector<ModuleId> active;
    if (t >= ceilTo(lo.phase_ns, ms)) active.push_back(low);
    if (high_active) active.push_back(high);
    ASSERT_EQ(r.trace.active, active) << "t = " << t / ms << " ms";
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, SuppressionAtTheColony, ::testing::Values(1u, 2u, 3u, 4u, 5u));

TEST(Colony, SkewedClocksStillHoldTheSuppressorBetweenDominantPackets) {
  // With clocks skewed up to 20% the dominant board sends every 80 to 120 ms; the 150 ms hold
  // covers every gap, so no LOW packet slips through between HIGH's first and last packets.
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed);
    Colony colony(armWiring(kMaxClockSkew), rng);
    const WireId arm = colony.wire("arm"), trigger = colony.wire("trigger");
    std::optional<TimeNs> first_high, last_high;
    std::vector<TimeNs> low_passed;
    for (TimeNs t = 0; t <= 3000 * ms; t += ms) {
      colony.tick(t, {{trigger, t >= 1000 * ms && t < 2000 * ms}});
      const std::optional<Packet>& p = colony.arrived(arm);
      if (!p) continue;
      if (p->sender == colony.module("HIGH")) {
        if (!first_high) first_high = t;
        last_high = t;
      } else {
        low_passed.push_back(t);
      }
    }
    ASSERT_TRUE(first_high && last_high);
    for (TimeNs t : low_passed) {
      EXPECT_TRUE(t < *first_high || t >= *last_high + kNodeHold_ns) << "seed " << seed << ", t = " << t / ms;
    }
  }
}

TEST(Colony, InhibitionBlocksTheInferiorAndPassesNothingOfItsOwn) {
  std::mt19937_64 rng(3);
  Colony colony(armWiring(0.0, /*inhibit=*/true), rng);
  const WireId arm = colony.wire("arm"), trigger = colony.wire("trigger");
  const BoardClock lo = colony.clock(colony.board("low")), hi = colony.clock(colony.board("high"));
  const TimeNs high_first = firstRunAtOrAfter(hi, 1000 * ms);
  const TimeNs release = firstRunAtOrAfter(hi, 1500 * ms) - hi.period_ns + kNodeHold_ns;
  for (TimeNs t = 0; t <= 2500 * ms; t += ms) {
    colony.tick(t, {{trigger, t >= 1000 * ms && t < 1500 * ms}});
    const bool low_runs = firstRunAtOrAfter(lo, t) == t;
    // LOW's packets pass except while inhibited; HIGH's never reach the output.
    const bool passes = low_runs && (t < high_first || t >= release);
    const std::optional<Packet>& arrived = colony.arrived(arm);
    ASSERT_EQ(arrived.has_value(), passes) << "t = " << t / ms << " ms";
    if (arrived) {
      EXPECT_EQ(arrived->sender, colony.module("LOW"));
    }
  }
}

TEST(Colony, SensorReadingsGoStale) {
  // One "trigger" reading at 1000 ms, valid for its wire's 250 ms: HIGH runs on it during
  // [1000, 1250) ms only, then the reading is stale and HIGH's gate closes.
  std::mt19937_64 rng(5);
  Colony colony(armWiring(0.0), rng);
  const WireId high_arm = colony.wire("HIGH.arm"), trigger = colony.wire("trigger");
  const BoardClock hi = colony.clock(colony.board("high"));
  for (TimeNs t = 0; t <= 2000 * ms; t += ms) {
    std::vector<SensorPacket> sensors;
    if (t == 1000 * ms) sensors.push_back({trigger, true});
    colony.tick(t, sensors);
    const bool expected = firstRunAtOrAfter(hi, t) == t && t >= 1000 * ms && t < 1250 * ms;
    ASSERT_EQ(colony.arrived(high_arm).has_value(), expected) << "t = " << t / ms << " ms";
  }
}

/// Ticks `colony` every ms over [from, to) with "trigger" on; returns the last result.
TickResult runTriggered(Colony& colony, TimeNs from, TimeNs to) {
  TickResult r;
  for (TimeNs t = from; t < to; t += ms) r = colony.tick(t, {{colony.wire("trigger"), true}});
  return r;
}

TEST(Colony, ACutDominantWireLeavesTheInferiorInCharge) {
  std::mt19937_64 rng(1);
  Colony colony(armWiring(0.0), rng);
  colony.setWireFailed(colony.wire("HIGH.arm"), true);
  const TickResult r = runTriggered(colony, 0, 1000 * ms);
  // HIGH is active and sends, but its packets die on the cut wire: LOW keeps the arm.
  EXPECT_EQ(r.trace.active, (std::vector<ModuleId>{colony.module("LOW"), colony.module("HIGH")}));
  EXPECT_FALSE(colony.read(colony.wire("HIGH.arm")));
  EXPECT_EQ(r.trace.winners[0].module, colony.module("LOW"));
  EXPECT_EQ(r.commands.arm, body::ArmDirection::Down);
}

TEST(Colony, ACutSensorWireStarvesItsReaders) {
  std::mt19937_64 rng(1);
  Colony colony(armWiring(0.0), rng);
  colony.setWireFailed(colony.wire("trigger"), true);
  const TickResult r = runTriggered(colony, 0, 1000 * ms);
  EXPECT_EQ(r.trace.active, (std::vector<ModuleId>{colony.module("LOW")}));  // HIGH never sees it
  EXPECT_EQ(r.commands.arm, body::ArmDirection::Down);
}

TEST(Colony, ACutFinalWireLeavesTheResourceAtItsDefault) {
  std::mt19937_64 rng(1);
  Colony colony(armWiring(0.0), rng);
  colony.setWireFailed(colony.wire("arm"), true);
  const TickResult r = runTriggered(colony, 0, 1000 * ms);
  EXPECT_EQ(r.trace.winners[0].module, std::nullopt);   // nobody in charge
  EXPECT_EQ(r.commands.arm, body::ArmDirection::Stop);  // the default
  colony.setWireFailed(colony.wire("arm"), false);      // mended: HIGH's next packet gets through
  EXPECT_EQ(runTriggered(colony, 1000 * ms, 1200 * ms).commands.arm, body::ArmDirection::Up);
}

TEST(Colony, ASwitchedOffBoardEmitsNoPacketsAndTheRestRuns) {
  std::mt19937_64 rng(1);
  Colony colony(armWiring(0.0), rng);
  const BoardId high = colony.board("high");
  EXPECT_EQ(runTriggered(colony, 0, 1000 * ms).commands.arm, body::ArmDirection::Up);
  colony.setBoardOn(high, false);
  EXPECT_FALSE(colony.boardRunning(high));
  TickResult r = runTriggered(colony, 1000 * ms, 2000 * ms);
  EXPECT_FALSE(colony.read(colony.wire("HIGH.arm")));  // no HIGH packets
  EXPECT_EQ(r.trace.active, (std::vector<ModuleId>{colony.module("LOW")}));
  EXPECT_EQ(r.commands.arm, body::ArmDirection::Down);  // LOW's packets pass again
  colony.setBoardOn(high, true);
  EXPECT_EQ(runTriggered(colony, 2000 * ms, 3000 * ms).commands.arm, body::ArmDirection::Up);
}

TEST(Colony, ASwitchedOffLevelStopsAllItsBoards) {
  std::mt19937_64 rng(1);
  Colony colony(armWiring(0.0), rng);
  colony.setLevelOn(colony.level("Low"), false);
  EXPECT_FALSE(colony.boardRunning(colony.board("low")));
  EXPECT_TRUE(colony.boardRunning(colony.board("high")));
  TickResult r = runTriggered(colony, 0, 1000 * ms);
  EXPECT_EQ(r.trace.active, (std::vector<ModuleId>{colony.module("HIGH")}));
  EXPECT_EQ(r.commands.arm, body::ArmDirection::Up);
  for (TimeNs t = 1000 * ms; t < 2000 * ms; t += ms) r = colony.tick(t, {{colony.wire("trigger"), false}});
  EXPECT_EQ(r.trace.winners[0].module, std::nullopt);  // HIGH silent and LOW's level off: nobody
  EXPECT_EQ(r.commands.arm, body::ArmDirection::Stop);
  colony.setLevelOn(colony.level("Low"), true);
  colony.setBoardOn(colony.board("low"), false);  // the board's own switch still counts
  EXPECT_FALSE(colony.boardRunning(colony.board("low")));
}

TEST(Colony, BeforeAnyPacketEveryResourceHasItsDefault) {
  std::mt19937_64 rng(1);
  Colony colony(armWiring(0.0), rng);
  const TickResult r = colony.tick(-1);  // before every board's first run
  EXPECT_EQ(r.trace.time_ns, -1);
  EXPECT_EQ(r.trace.winners[0].module, std::nullopt);
  EXPECT_TRUE(r.trace.active.empty());
  const body::ActuatorCommands defaults;
  EXPECT_EQ(r.commands.arm, defaults.arm);
  EXPECT_EQ(r.commands.translate, defaults.translate);
  EXPECT_EQ(r.commands.rotate, defaults.rotate);
  EXPECT_EQ(fingerAction(r.commands.fingers), FingerAction::DontCare);
}

TEST(Colony, SameSeedSameInputsGiveTheSameTrace) {
  std::mt19937_64 rng_a(9), rng_b(9);
  Colony a(armWiring(kMaxClockSkew), rng_a), b(armWiring(kMaxClockSkew), rng_b);
  for (TimeNs t = 0; t <= 3000 * ms; t += 4 * ms) {
    const bool on = (t / (700 * ms)) % 2 == 1;
    const TickResult ra = a.tick(t, {{a.wire("trigger"), on}}), rb = b.tick(t, {{b.wire("trigger"), on}});
    ASSERT_EQ(ra.trace.winners[0].module, rb.trace.winners[0].module);
    ASSERT_EQ(ra.trace.active, rb.trace.active);
    ASSERT_EQ(ra.commands.arm, rb.commands.arm);
  }
}

TEST(Colony, MisuseIsAProgrammerError) {
  std::mt19937_64 rng(1);
  Colony colony(armWiring(0.0), rng);
  colony.tick(100 * ms);
  EXPECT_THROW(colony.tick(99 * ms), std::logic_error);  // time runs forward
  EXPECT_THROW(colony.tick(100 * ms, {{colony.wire("LOW.arm"), true}}), std::logic_error);  // not a sensor
  EXPECT_THROW(colony.tick(100 * ms, {{colony.wire("trigger"), kFingersOpen}}),
               std::logic_error);  // a bool wire
  EXPECT_THROW(colony.module("NOBODY"), std::invalid_argument);
  EXPECT_THROW(colony.wire("nowhere"), std::invalid_argument);
  EXPECT_THROW(colony.board("none"), std::invalid_argument);
  EXPECT_THROW(colony.level("none"), std::invalid_argument);
  EXPECT_EQ(colony.name(colony.module("HIGH")), "HIGH");
}

/// One module driving every resource, to check each drive's decoding.
WiringDef everyResource(bool split_rotation) {
  WiringDef w;
  w.name = "every resource";
  w.levels = {{"L"}};
  w.boards = {{.name = "b", .level = "L"}};
  w.modules = {{.name = "ALL",
                .board = "b",
                .outputs = {{.name = "t", .type = ValueType::BaseDrive},
                            {.name = "r", .type = ValueType::Rotation},
                            {.name = "a", .type = ValueType::ArmDirection},
                            {.name = "f", .type = ValueType::Fingers}},
                .transfer =
                    [](const InputPorts&, OutputPorts& out) {
                      out.send("t", body::BaseDrive::Increase);
                      out.send("r", kTurnRight);
                      out.send("a", body::ArmDirection::Out);
                      out.send("f", kFingersClose);
                    }},
               // QUENCH-like: locks rotation by raising the left wire, which turns right (01) into 11.
               {.name = "LOCK",
                .board = "b",
                .outputs = {{.name = "left", .type = ValueType::Bool}},
                .transfer = [](const InputPorts&, OutputPorts& out) { out.send("left", true); }}};
  w.drives = {{.resource = Resource::Translate, .wires = {"ALL.t"}},
              {.resource = Resource::Arm, .wires = {"ALL.a"}},
              {.resource = Resource::Fingers, .wires = {"ALL.f"}}};
  if (split_rotation) {
    w.splits = {{.bundle = "ALL.r", .first = "r.left", .second = "r.right"}};
    w.suppressors = {{.output = "rotate.left", .inferior = "r.left", .dominant = "LOCK.left"}};
    w.drives.push_back({.resource = Resource::Rotate, .wires = {"rotate.left", "r.right"}});
  } else {
    w.drives.push_back({.resource = Resource::Rotate, .wires = {"ALL.r"}});
  }
  return w;
}

TickResult runFor(Colony& colony, TimeNs until) {
  TickResult r;
  for (TimeNs t = 0; t < until; t += 10 * ms) r = colony.tick(t);
  return r;
}

TEST(Colony, DecodesEveryResource) {
  std::mt19937_64 rng(1);
  Colony colony(everyResource(false), rng);
  const TickResult r = runFor(colony, 300 * ms);
  EXPECT_EQ(r.commands.translate, body::BaseDrive::Increase);
  EXPECT_EQ(r.commands.rotate, body::BaseDrive::Decrease);  // 01: turn right
  EXPECT_EQ(r.commands.arm, body::ArmDirection::Out);
  EXPECT_EQ(fingerAction(r.commands.fingers), FingerAction::Squeeze);
  ASSERT_EQ(r.trace.winners.size(), 4u);  // one wire per resource, in drive order
  for (const WireWinner& w : r.trace.winners) EXPECT_EQ(w.module, colony.module("ALL"));
}

TEST(Colony, PartialSuppressionOfTheRotationBundle) {
  std::mt19937_64 rng(1);
  Colony colony(everyResource(true), rng);
  const TickResult r = runFor(colony, 300 * ms);
  EXPECT_EQ(r.commands.rotate, body::BaseDrive::Hold);  // 01 with left raised by LOCK: 11, no rotation
  ASSERT_EQ(r.trace.winners.size(), 5u);
  EXPECT_EQ(r.trace.winners[3].resource, Resource::Rotate);
  EXPECT_EQ(r.trace.winners[3].module, colony.module("LOCK"));  // left wire
  EXPECT_EQ(r.trace.winners[4].module, colony.module("ALL"));   // right wire, untouched
}

}  // namespace
}  // namespace herbert::controller
