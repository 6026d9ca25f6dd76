// The arm levels in a loop with a toy arm (not the simulator): the hand moves at the report's
// 1.3"/s in the commanded direction of figure 3-10 above a table top; the tip switch closes when
// the fingertips touch it, and the motion predicate is computed every 5 s. The expected outcome,
// from 3.4-3.5: the parked arm deploys (ENGARDE), finds the table (DESCEND), hops along it (BOUNCE,
// SURFACE), is stopped past the far edge (EDGE) and retracts home (HOME, HOIST).

#include <cmath>

#include "behavior_fixture.hpp"

namespace herbert::controller::testing {
namespace {

using body::ArmDirection;

/// Figure 3-10's directions as unit vectors (x out, z up); the shallow ones at about 18 degrees.
std::pair<double, double> unit(ArmDirection d) {
  constexpr double k = 0.7071067811865476;
  switch (d) {
    case ArmDirection::Stop: return {0, 0};
    case ArmDirection::Up: return {0, 1};
    case ArmDirection::Down: return {0, -1};
    case ArmDirection::Out: return {1, 0};
    case ArmDirection::In: return {-1, 0};
    case ArmDirection::OutUp: return {k, k};
    case ArmDirection::OutDown: return {k, -k};
    case ArmDirection::InUp: return {-k, k};
    case ArmDirection::InDown: return {-k, -k};
    case ArmDirection::OutSlightlyDown: return {0.95, -0.31};
    case ArmDirection::DownSlightlyOut: break;
  }
  return {0.31, -0.95};
}

TEST_F(Behaviors, TheArmDeploysFindsATableHopsAlongItAndComesHome) {
  constexpr double kTable_m = 0.50;  ///< table top height; the table reaches from x = 0.30 m on
  constexpr TimeNs kTick = 10 * ms;
  HandPosition hand = arm_space::kHome;
  HandPosition at_last_check = hand;
  bool still = false;
  std::vector<double> touches;  ///< x of each new contact with the table
  bool touching = false;
  bool left_home = false;
  bool stopped_at_edge = false;
  std::optional<TimeNs> home_again;
  double lowest_z = 10.0;
  for (int k = 0; now_ < 240 * s && !home_again; ++k) {
    if (k % 500 == 0) {  // the motion predicate, every 5 s
      still = std::hypot(hand.x_m - at_last_check.x_m, hand.z_m - at_last_check.z_m) < sensor::kMotionThreshold_m;
      at_last_check = hand;
    }
    const bool on_table = hand.x_m > 0.30 && hand.z_m <= kTable_m + 1e-4;
    if (on_table && !touching) touches.push_back(hand.x_m);
    touching = on_table;
    hold({.tip = on_table, .hand = hand, .arm_still = still}, kTick);
    const auto [ux, uz] = unit(last_.commands.arm);
    hand.x_m += ux * behavior::kHandSpeed_mps * 1e-9 * static_cast<double>(kTick);
    hand.z_m += uz * behavior::kHandSpeed_mps * 1e-9 * static_cast<double>(kTick);
    if (hand.x_m > 0.30) hand.z_m = std::max(hand.z_m, kTable_m);  // the table is solid
    lowest_z = std::min(lowest_z, hand.z_m);
    const arm_space::Predicates p = arm_space::predicates(hand);
    left_home = left_home || !p.in_yard;
    stopped_at_edge = stopped_at_edge || (p.beyond_space && winner(Resource::Arm) == "EDGE");
    if (left_home && p.at_home) home_again = now_;
  }
  // It hopped: several separate touches, each farther out than the one before.
  ASSERT_GE(touches.size(), 4U);
  for (std::size_t i = 1; i < touches.size(); ++i) EXPECT_GT(touches[i], touches[i - 1]) << "touch " << i;
  EXPECT_LT(touches.front(), arm_space::kInSpace_m + 0.05);  // found the table just past IN-SPACE
  EXPECT_GE(lowest_z, kTable_m);
  EXPECT_TRUE(stopped_at_edge);
  ASSERT_TRUE(home_again.has_value());  // "the robot brings [the hand] back" within 4 minutes
}

}  // namespace
}  // namespace herbert::controller::testing
