// Each kind of injected fault in a whole trial (sim/trial_loop.hpp): it has its effect on the
// simulated robot, its colony or its world. The scenarios are the office of scenarios/office.yaml,
// Herbert 0.78 m south of the west bench, facing it; those about a sensor hold the robot still
// (a script with no steps), so the fault is the only difference between two runs.

#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include "controller/sensor_wires.hpp"
#include "sensors/sensor_names.hpp"
#include "sim/input_error.hpp"
#include "sim/scenario_def.hpp"
#include "sim/trial.hpp"
#include "sim/trial_loop.hpp"
#include "sim_fixtures.hpp"

namespace herbert {
namespace {

constexpr double kPi = std::numbers::pi;

/// The office scenario with `extra` appended (a `faults:` block, a controller), loaded from a
/// file so the loader reads the block as a user's file would be read.
scenario::ScenarioDef office(const std::string& file, const std::string& extra) {
  const std::string path = std::string(HERBERT_BINARY_DIR) + "/" + file;
  std::ofstream out(path);
  out << "name: faults\nworld: " << test::sourcePath("worlds/office.yaml")
      << "\nrobot: " << test::sourcePath("models/herbert.urdf")
      << "\nstart: {at_m: [2.2, 9.4], heading_deg: 90}\nduration_s: 10\n" << extra;
  out.close();
  return scenario::loadScenario(path);
}

const std::string kStill = "controller: {kind: script}\n";

// Bottom sensor 08 looks straight back (sensor 0 is just left of ahead, 22.5 degrees apart CCW),
// at the open room: it sees nothing, until it is stuck on.
TEST(FaultTrial, StuckOnRingIrReadsOnWhateverIsInFront) {
  const auto plain = senseAt(office("ir_plain.yaml", kStill), 1, 1.0);
  ASSERT_EQ(plain.ir_bottom.sensors[8].status, body::SensorStatus::Good);
  ASSERT_FALSE(plain.ir_bottom.sensors[8].detected);
  const auto stuck = senseAt(office("ir_stuck.yaml", kStill + "faults:\n  sensors:\n"
                                                              "    - {sensor: ir_bottom_08, fault: stuck_on}\n"
                                                              "    - {sensor: ir_top_07, fault: dead, from_s: 0.5}\n"),
                             1, 1.0);
  EXPECT_TRUE(stuck.ir_bottom.sensors[8].detected);
  EXPECT_EQ(stuck.ir_top.sensors[7].status, body::SensorStatus::Dead);
  for (int i = 0; i < body::kBottomRingSize; ++i)
    if (i != 8) {
      EXPECT_EQ(stuck.ir_bottom.sensors[i].bin, plain.ir_bottom.sensors[i].bin) << i;
    }
}

// The hand is parked in the air at the start: no tip touches anything until a switch sticks.
TEST(FaultTrial, StuckClosedTipSwitchReadsPressed) {
  const auto plain = senseAt(office("tip_plain.yaml", kStill), 1, 1.0);
  ASSERT_FALSE(plain.hand.tip_switch_any);
  ASSERT_FALSE(plain.hand.wrist_switch);
  const auto stuck = senseAt(office("tip_stuck.yaml", kStill + "faults:\n  sensors:\n"
                                                               "    - {sensor: tip_switch_right_back, fault: stuck_closed}\n"
                                                               "    - {sensor: wrist_switch, fault: stuck_closed}\n"),
                             1, 1.0);
  EXPECT_TRUE(stuck.hand.tip_switches[3]);
  EXPECT_TRUE(stuck.hand.tip_switch_any);
  EXPECT_TRUE(stuck.hand.wrist_switch);
}

// The robot stands still with the same noise draws in both runs: the flux gate's filtered field
// is the same, so the headings differ by the offset to within the two roundings to the 8-bit
// word, one count (360 / 256 = 1.41 degrees).
TEST(FaultTrial, CompassOffsetShiftsTheHeading) {
  const auto plain = senseAt(office("compass_plain.yaml", kStill), 1, 2.0);
  const auto turned = senseAt(office("compass_offset.yaml", kStill + "faults:\n  compass: {offset_deg: 30}\n"), 1, 2.0);
  ASSERT_EQ(turned.compass.status, body::SensorStatus::Good);
  double shift_rad = turned.compass.heading_from_north_rad - plain.compass.heading_from_north_rad;
  shift_rad = std::remainder(shift_rad, 2 * kPi);
  EXPECT_NEAR(shift_rad, 30 * kPi / 180, 2 * kPi / 256 + 1e-12);
}

/// Steps `loop` to `until_s`, calling `each` after every step.
template <class Each>
void stepTo(TrialLoop& loop, double until_s, Each each) {
  while (loop.sim().time_s() < until_s - 0.5 * loop.sim().step_s()) {
    ASSERT_FALSE(loop.step().has_value());
    each();
  }
}

// The colony's IR rings wire, every packet dropped: in 2 s (20 ring scans) nothing arrives on it,
// where without the fault every scan does.
TEST(FaultTrial, AllDroppedWireDeliversNothing) {
  const auto plain = office("wire_plain.yaml", "");
  const auto lossy = office("wire_lossy.yaml", "faults:\n  wires:\n    - {wire: ir_rings, drop: 1}\n");
  int arrived_plain = 0, arrived_lossy = 0;
  for (auto* def : {&plain, &lossy}) {
    TrialLoop loop(*def, 1);
    const controller::Colony& colony = loop.brain()->colony();
    const controller::WireId rings = colony.wire(controller::sensor::kIrRings);
    int& arrived = def == &plain ? arrived_plain : arrived_lossy;
    stepTo(loop, 2.0, [&] {
      arrived += colony.arrived(rings).has_value();
      if (def == &lossy) {
        EXPECT_FALSE(colony.read(rings).has_value());
      }
    });
  }
  EXPECT_GE(arrived_plain, 19);  // the rings are scanned at 20 Hz
  EXPECT_EQ(arrived_lossy, 0);
}

/// Whether any module of `board` put a packet on any of its output wires at the last tick.
bool boardSent(const controller::Colony& colony, const std::string& board) {
  const controller::BoardId id = colony.board(board);
  for (controller::ModuleId m : colony.wiring().boards[controller::index(id)].modules)
    for (controller::WireId w : colony.wiring().modules[controller::index(m)].outputs)
      if (const auto& packet = colony.arrived(w); packet && packet->sender == m) return true;
  return false;
}

// The local board's EGYPT (3.4) reads nothing and sends on every run of its board, so the board
// sends from the start; it dies at 1.5 s and comes back at 3 s: between, none of its modules
// sends anything, and after, it sends again.
TEST(FaultTrial, DeadBoardsModulesSendNothingFromItsDeath) {
  const auto def = office("board.yaml", "faults:\n  boards:\n    - {board: local, from_s: 1.5, until_s: 3}\n");
  TrialLoop loop(def, 1);
  const controller::Colony& colony = loop.brain()->colony();
  int before = 0, during = 0, after = 0;
  stepTo(loop, 4.5, [&] {
    const double t = loop.sim().time_s();
    const bool sent = boardSent(colony, "local");
    (t < 1.5 ? before : t < 3.0 ? during : after) += sent;
    if (t >= 1.5 && t < 3.0) {
      EXPECT_FALSE(colony.boardRunning(colony.board("local"))) << t;
    }
  });
  EXPECT_GT(before, 0);
  EXPECT_EQ(during, 0);
  EXPECT_GT(after, 0);
}

// The bench can (2.2, 10.3) knocked over toward -x at 0.5 s: 2 s later it lies on its side,
// its axis within 15 degrees of horizontal, still on the bench's top (0.75 m): its centre one
// radius (0.033 m) above it, to within 1 cm.
TEST(FaultTrial, KnockedCanLiesOnItsSide) {
  const auto def = office("can.yaml", kStill + "faults:\n  cans:\n    - {can: bench_can, at_s: 0.5, toward_deg: 180}\n");
  TrialLoop loop(def, 1);
  const auto& cans = loop.sim().world().cans();
  const auto can = std::find_if(cans.begin(), cans.end(), [](const auto& c) { return c.name == "bench_can"; });
  ASSERT_NE(can, cans.end());
  stepTo(loop, 0.4, [] {});
  EXPECT_LT(Simulation::tilt(*can), 5 * kPi / 180);  // upright before
  stepTo(loop, 2.5, [] {});
  EXPECT_NEAR(Simulation::tilt(*can), kPi / 2, 15 * kPi / 180);
  const btVector3 centre = can->body->getWorldTransform().getOrigin();
  EXPECT_NEAR(centre.z(), 0.75 + 0.033, 0.01);
  EXPECT_LT(centre.x(), 2.2);  // it fell the way it was pushed
}

TEST(FaultTrial, KnockingACanTheWorldLacksIsBadInput) {
  const auto def = office("can_unknown.yaml", "faults:\n  cans:\n    - {can: no_such_can, at_s: 1}\n");
  try {
    TrialLoop loop(def, 1);
    FAIL() << "an unknown can was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 8);  // the header is 5 lines, then faults:, cans:, the item
    EXPECT_NE(std::string(e.what()).find("no_such_can"), std::string::npos);
  }
}

}  // namespace
}  // namespace herbert
