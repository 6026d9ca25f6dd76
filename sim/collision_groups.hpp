#pragma once
// Bullet collision filter groups shared by the world and the robot.

namespace herbert {

enum CollisionGroup : int {
  kGroupStatic = 1 << 0,  ///< floor, walls, doors, furniture
  kGroupCan = 1 << 1,     ///< loose objects: cans
  kGroupRobot = 1 << 2,   ///< Herbert's links
};
inline constexpr int kMaskStatic = kGroupCan | kGroupRobot;
inline constexpr int kMaskCan = kGroupStatic | kGroupCan | kGroupRobot;
inline constexpr int kMaskRobot = kGroupStatic | kGroupCan;

/// Collision margin for every shape we make: Bullet's 0.04 m default is larger than a can's
/// radius and lets the fingers pass through it (shared/bullet-notes.md).
inline constexpr double kCollisionMargin_m = 0.001;

}  // namespace herbert
