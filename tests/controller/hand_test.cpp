// The hand controller of figure 3-6 (report 3.3), run as a colony: Grip (CLAW, GRAB, DEPOSIT)
// and Cradle (EXCESS, CRUSH, SPREAD), with CRUSH and SPREAD partially suppressing one wire each
// of the split finger bundle.

#include "controller/hand.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "controller/colony.hpp"
#include "controller/two_wire.hpp"

namespace herbert::controller {
namespace {

constexpr TimeNs ms = kMillisecond_ns;

struct HandSensors {
  bool beam = false;  ///< something between the fingers
  bool wrist = false;
  bool tip = false;
  bool force_lo = false;
  bool force_hi = false;
  bool abs_force_hi = false;
};

class Hand : public ::testing::Test {
 protected:
  /// Ticks every 10 ms for `duration`, posting `s` on every tick (or nothing when `s` is empty),
  /// and counts the packets arriving on each module's output wire.
  TickResult hold(const std::optional<HandSensors>& s, TimeNs duration) {
    TickResult r;
    for (const TimeNs end = now_ + duration; now_ < end; now_ += 10 * ms) {
      std::vector<SensorPacket> readings;
      if (s) {
        readings = {{wire("finger_beam"), s->beam},  {wire("wrist_switch"), s->wrist},
                    {wire("tip_switch"), s->tip},    {wire("force_lo"), s->force_lo},
                    {wire("force_hi"), s->force_hi}, {wire("abs_force_hi"), s->abs_force_hi}};
      }
      r = colony_.tick(now_, readings);
      for (const std::string port : {"CLAW.fingers", "GRAB.fingers", "DEPOSIT.fingers", "EXCESS.fingers",
                                     "CRUSH.open", "SPREAD.close"}) {
        if (colony_.arrived(wire(port))) ++packets_[port.substr(0, port.find('.'))];
      }
    }
    return r;
  }

  WireId wire(std::string_view name) const { return colony_.wire(name); }
  ModuleId id(std::string_view name) const { return colony_.module(name); }

  /// The module in charge of the finger bundle's open and close wires.
  static std::pair<std::optional<ModuleId>, std::optional<ModuleId>> winners(const TickResult& r) {
    return {r.trace.winners.at(0).module, r.trace.winners.at(1).module};
  }
  std::pair<std::optional<ModuleId>, std::optional<ModuleId>> both(std::string_view open,
                                                                   std::string_view close) {
    return {id(open), id(close)};
  }
  std::vector<ModuleId> ids(std::initializer_list<std::string_view> names) const {
    std::vector<ModuleId> out;
    for (std::string_view n : names) out.push_back(id(n));
    return out;
  }

  std::mt19937_64 rng_{11};
  Colony colony_{hand::handWiring(), rng_};
  TimeNs now_ = 0;
  std::map<std::string, int> packets_;  ///< per module: packets on its output wire
};

TEST_F(Hand, GripGraspsWhatIsBetweenTheFingers) {
  // No hand readings: only CLAW applies, "stay wherever they happen to be": 11.
  TickResult r = hold(std::nullopt, 300 * ms);
  EXPECT_EQ(fingerAction(r.commands.fingers), FingerAction::StayPut);
  EXPECT_EQ(winners(r), both("CLAW", "CLAW"));
  // Beam clear: GRAB suppresses CLAW and opens "in preparation for the next object": 10.
  r = hold(HandSensors{}, 300 * ms);
  EXPECT_EQ(fingerAction(r.commands.fingers), FingerAction::DrawApart);
  EXPECT_EQ(winners(r), both("GRAB", "GRAB"));
  EXPECT_EQ(r.trace.active, ids({"CLAW", "GRAB"}));  // CLAW still runs, suppressed
  // Beam broken: GRAB closes: 01.
  r = hold(HandSensors{.beam = true}, 300 * ms);
  EXPECT_EQ(fingerAction(r.commands.fingers), FingerAction::Squeeze);
}

TEST_F(Hand, DepositOpensOnTheWristAndKeepsOpeningForAWhile) {
  hold(HandSensors{.beam = true}, 300 * ms);
  // The wrist trips: DEPOSIT's output "takes precedent over both CLAW and GRAB": 10.
  TickResult r = hold(HandSensors{.beam = true, .wrist = true}, 300 * ms);
  EXPECT_EQ(fingerAction(r.commands.fingers), FingerAction::DrawApart);
  EXPECT_EQ(winners(r), both("DEPOSIT", "DEPOSIT"));
  // The stimulus vanishes but the beam still sees the can; DEPOSIT's 1 s monostable keeps the
  // fingers opening instead of letting GRAB regrasp at once...
  r = hold(HandSensors{.beam = true}, 800 * ms);
  EXPECT_EQ(fingerAction(r.commands.fingers), FingerAction::DrawApart);
  EXPECT_EQ(winners(r), both("DEPOSIT", "DEPOSIT"));
  // ... and by 1.3 s after (1 s mode + 150 ms node hold + one packet period) GRAB closes again.
  r = hold(HandSensors{.beam = true}, 500 * ms);
  EXPECT_EQ(fingerAction(r.commands.fingers), FingerAction::Squeeze);
  EXPECT_EQ(winners(r), both("GRAB", "GRAB"));
}

TEST_F(Hand, CrushHoldsClosingFingersAndLetsAnOpenCommandThrough) {
  // Section 3.3's walk-through. The fingers are closing: open false, close true.
  TickResult r = hold(HandSensors{.beam = true}, 300 * ms);
  EXPECT_EQ(fingerAction(r.commands.fingers), FingerAction::Squeeze);
  // The force is too high: CRUSH forces open true as well: 11, the fingers stay exactly there.
  r = hold(HandSensors{.beam = true, .force_hi = true}, 300 * ms);
  EXPECT_EQ(fingerAction(r.commands.fingers), FingerAction::StayPut);
  EXPECT_EQ(winners(r), both("CRUSH", "GRAB"));  // CRUSH on the open wire only
  // Another module (DEPOSIT) now opens: open true, close false. CRUSH has already set open to the
  // state it wants, so the command passes through unaltered: 10, velocity -1.
  r = hold(HandSensors{.beam = true, .wrist = true, .force_hi = true}, 300 * ms);
  EXPECT_EQ(fingerAction(r.commands.fingers), FingerAction::DrawApart);
  EXPECT_EQ(fingerVelocity(r.commands.fingers), -1);
  EXPECT_EQ(winners(r), both("CRUSH", "DEPOSIT"));
  EXPECT_EQ(std::get<bool>(colony_.read(wire("hand.open"))->value), true);  // what CRUSH replaces is alike
}

TEST_F(Hand, SpreadCapsTheOpeningForceViaTheCloseWire) {
  // Beam clear: GRAB opens (10); pushing apart hard, SPREAD raises close: 11, stay put.
  TickResult r = hold(HandSensors{.force_lo = true}, 300 * ms);
  EXPECT_EQ(fingerAction(r.commands.fingers), FingerAction::StayPut);
  EXPECT_EQ(winners(r), both("GRAB", "SPREAD"));
  // A close command (beam broken: 01) is what SPREAD wants on its wire: it passes unaltered.
  r = hold(HandSensors{.beam = true, .force_lo = true}, 300 * ms);
  EXPECT_EQ(fingerAction(r.commands.fingers), FingerAction::Squeeze);
}

TEST_F(Hand, ExcessBacksOffAndKeepsBackingOffForAWhile) {
  hold(HandSensors{.beam = true}, 300 * ms);
  // Dangerously high squeezing: EXCESS drives the fingers open (10) over GRAB's squeeze.
  TickResult r = hold(HandSensors{.beam = true, .force_hi = true, .abs_force_hi = true}, 300 * ms);
  EXPECT_EQ(fingerAction(r.commands.fingers), FingerAction::DrawApart);
  EXPECT_EQ(winners(r), both("CRUSH", "EXCESS"));  // CRUSH's open agrees with EXCESS's
  // Below the danger threshold but still squeezing: EXCESS goes on for its 500 ms monostable...
  r = hold(HandSensors{.beam = true, .force_hi = true}, 300 * ms);
  EXPECT_EQ(fingerAction(r.commands.fingers), FingerAction::DrawApart);
  // ... then GRAB's squeeze returns and CRUSH turns it into stay put (11).
  r = hold(HandSensors{.beam = true, .force_hi = true}, 700 * ms);
  EXPECT_EQ(fingerAction(r.commands.fingers), FingerAction::StayPut);
  EXPECT_EQ(winners(r), both("CRUSH", "GRAB"));
}

TEST_F(Hand, GripAloneStillGraspsButWithoutForceControl) {
  // "The robot can perform useful actions with just the lower level implemented" (3.3).
  colony_.setLevelOn(colony_.level("Cradle"), false);
  const TickResult r = hold(HandSensors{.beam = true, .force_hi = true, .abs_force_hi = true}, 1000 * ms);
  EXPECT_EQ(fingerAction(r.commands.fingers), FingerAction::Squeeze);  // nothing caps the force
  EXPECT_EQ(r.trace.active, ids({"CLAW", "GRAB"}));
  EXPECT_EQ(packets_["EXCESS"] + packets_["CRUSH"] + packets_["SPREAD"], 0);
  EXPECT_GT(packets_["GRAB"], 0);
}

TEST_F(Hand, SwitchingABoardOffRemovesExactlyItsModulesPackets) {
  // Readings that make all six modules applicable at once.
  const HandSensors all{
      .beam = true, .wrist = true, .force_lo = true, .force_hi = true, .abs_force_hi = true};
  hold(all, 500 * ms);
  packets_.clear();
  hold(all, 1000 * ms);
  // In 1 s each board sends 1 s / (100 ms +/- 20%) = 8 to 13 packets on each output.
  for (const char* m : {"CLAW", "GRAB", "DEPOSIT", "EXCESS", "CRUSH", "SPREAD"}) {
    EXPECT_GE(packets_[m], 8) << m;
    EXPECT_LE(packets_[m], 13) << m;
  }
  colony_.setBoardOn(colony_.board("grip"), false);
  packets_.clear();
  const TickResult r = hold(all, 1000 * ms);
  for (const char* m : {"CLAW", "GRAB", "DEPOSIT"}) EXPECT_EQ(packets_[m], 0) << m;    // grip's: gone
  for (const char* m : {"EXCESS", "CRUSH", "SPREAD"}) EXPECT_GE(packets_[m], 8) << m;  // cradle's: still
  EXPECT_EQ(r.trace.active, ids({"EXCESS", "CRUSH", "SPREAD"}));
}

TEST_F(Hand, ABoardSwitchedOffAndOnStartsClean) {
  hold(HandSensors{.beam = true, .wrist = true}, 300 * ms);
  hold(HandSensors{.beam = true}, 100 * ms);  // DEPOSIT's monostable now runs for about 1 s
  colony_.setBoardOn(colony_.board("grip"), false);
  colony_.setBoardOn(colony_.board("grip"), true);
  // The restarted board has no mode memory left: GRAB regrasps within a node hold and a period.
  const TickResult r = hold(HandSensors{.beam = true}, 300 * ms);
  EXPECT_EQ(fingerAction(r.commands.fingers), FingerAction::Squeeze);
  EXPECT_EQ(winners(r), both("GRAB", "GRAB"));
}

}  // namespace
}  // namespace herbert::controller
