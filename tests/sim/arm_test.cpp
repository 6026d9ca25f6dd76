// The arm: the parallelograms keep the hand level (3.1), and the mutant moves the hand in the
// 10 directions of figure 3-10 at about 1.3"/s.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/arm_kinematics.hpp"
#include "sim/mutant.hpp"
#include "sim_fixtures.hpp"

namespace herbert {
namespace {

using body::ArmDirection;

constexpr double kDeg = M_PI / 180.0;

/// Fingertip centre in the arm plane of a robot at the origin facing +x: (out, up).
Eigen::Vector2d armPlaneTip(const Simulation& sim) {
  const Eigen::Vector3d t = sim.fingertipCentre();
  return {t.x(), t.z()};
}

TEST(Parallelogram, KeepsTheHandLevelAcrossTheWorkspaceMovingAndUnderGravity) {
  test::Rig rig(test::emptyWorld());
  double worst_rad = 0.0, worst_gap_m = 0.0;
  auto watch = [&] {
    worst_rad = std::max(worst_rad, std::abs(rig.sim->handPitch()));
    worst_gap_m = std::max(worst_gap_m, rig.sim->body().maxLoopGap());
  };
  body::ActuatorCommands c;
  // Park -> inner edge -> top -> far edge -> down to the floor -> in -> up: round the edges of
  // the logical workspace (x 0.578..0.896 m from the axis, z 0..0.991 m) at 33 mm/s.
  for (auto [dir, seconds] : std::initializer_list<std::pair<ArmDirection, double>>{
           {ArmDirection::Out, 6.5}, {ArmDirection::Up, 9}, {ArmDirection::Out, 9.5}, {ArmDirection::Down, 26},
           {ArmDirection::Stop, 5}, {ArmDirection::In, 9.5}, {ArmDirection::Up, 18}, {ArmDirection::OutDown, 5}}) {
    c.arm = dir;
    rig.run(c, seconds, watch);
  }
  EXPECT_LT(worst_rad, 1.0 * kDeg);  // issue: within 1 degree everywhere
  EXPECT_LT(worst_gap_m, 2e-3);      // loops stay closed within 2 mm (measured 1.5 mm)
  EXPECT_FALSE(rig.sim->health());
}

TEST(Parallelogram, HandStaysLevelHoldingStillAtFullExtension) {
  HardwareDef hw;
  hw.park_beyond_edge_m = 0.508 + 0.15;  // far edge of the workspace, low: the arm's longest lever
  hw.park_height_m = 0.10;
  test::Rig rig(test::emptyWorld(), {}, 240.0, hw);
  double worst_rad = 0.0;
  rig.run({}, 10.0, [&] { worst_rad = std::max(worst_rad, std::abs(rig.sim->handPitch())); });
  EXPECT_LT(worst_rad, 1.0 * kDeg);
  // The servos hold the arm against gravity: the tips sag by no more than a centimetre.
  EXPECT_NEAR(armPlaneTip(*rig.sim).y(), 0.10, 0.01);
}

class MutantDirection : public ::testing::TestWithParam<ArmDirection> {};

TEST_P(MutantDirection, MovesTheHandThatWayAtAboutOnePointThreeInchesPerSecond) {
  HardwareDef hw;
  hw.park_beyond_edge_m = arm::kWorkspaceCentreBeyondEdge_m;  // start at the workspace centre
  hw.park_height_m = arm::kWorkspaceHeight_m / 2;
  test::Rig rig(test::emptyWorld(), {}, 240.0, hw);
  rig.run({}, 0.5);  // let the servos settle under gravity
  const Eigen::Vector2d from = armPlaneTip(*rig.sim);
  body::ActuatorCommands c;
  c.arm = GetParam();
  constexpr double kSeconds = 4.0;
  rig.run(c, kSeconds);
  const Eigen::Vector2d moved = armPlaneTip(*rig.sim) - from;
  const Eigen::Vector2d want = arm::directionVector(GetParam());
  const double angle = std::acos(std::clamp(moved.normalized().dot(want), -1.0, 1.0));
  EXPECT_LT(angle, 10.0 * kDeg) << "moved " << moved.transpose();  // issue: within 10 degrees
  // 3.1: about 1.3"/s (33 mm/s); the servo lag at the start costs a little distance.
  EXPECT_NEAR(moved.norm() / kSeconds, arm::kHandSpeed_mps, 0.2 * arm::kHandSpeed_mps);
}

INSTANTIATE_TEST_SUITE_P(AllTen, MutantDirection,
                         ::testing::Values(ArmDirection::Up, ArmDirection::Down, ArmDirection::Out, ArmDirection::In,
                                           ArmDirection::OutUp, ArmDirection::OutDown, ArmDirection::InUp,
                                           ArmDirection::InDown, ArmDirection::OutSlightlyDown,
                                           ArmDirection::DownSlightlyOut));

TEST(Mutant, DiagonalRunsCornerToCornerOfTheWorkspaceItDescendsIn) {
  // 3.4: DIAGONAL's slant takes the hand from the inner top corner to the outer bottom corner,
  // from where ENGARDE leaves it (IN-SPACE, ABOVE-SPACE): 10.5" out over 37" down.
  const Eigen::Vector2d d = arm::directionVector(ArmDirection::DownSlightlyOut);
  EXPECT_NEAR(d.x() / -d.y(), 10.5 / 37.0, 1e-12);
}

TEST(Mutant, StopSendsZeroBytes) {
  const auto g = arm::ArmGeometry::fromDescription(test::herbertUrdf());
  const arm::Mutant m(g, 0.25, 0.25);
  const auto [s, e] = m.servoBytes(ArmDirection::Stop, 0.5, -1.0);
  EXPECT_EQ(s, 0);
  EXPECT_EQ(e, 0);
}

}  // namespace
}  // namespace herbert
