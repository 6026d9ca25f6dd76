// The navigation levels in a loop with a toy base (not the simulator): a point robot 18" across
// that drives at 0.25 m/s and turns at 22.5 deg/s as commanded, beside a straight wall; its two
// IR rings are ideal rays out to 2 ft (bottom) and 1 ft (top). The expected outcome, from 5.2 and
// figure 5-10: "the interaction of these two levels of competence allow the robot to follow walls
// at a set distance": VEER turns it out when too close, HUG in when too far, and it never touches.

#include <cmath>
#include <numbers>

#include "behavior_fixture.hpp"

namespace herbert::controller::testing {
namespace {

constexpr double kBodyRadius_m = 0.2286;  ///< 18" diameter
constexpr double kSpeed_mps = 0.25;
constexpr double kTurnRate_radps = std::numbers::pi / 8;

/// The bit pattern of an ideal ring of `n` sensors, sensor i at bearing (i + 1/2) 360/n degrees
/// counter-clockwise from the heading, seeing the wall y = 0 within `range_m` of the body's edge.
std::uint16_t ringSees(int n, double range_m, double y_m, double heading_rad) {
  std::uint16_t bits = 0;
  for (int i = 0; i < n; ++i) {
    const double bearing = (i + 0.5) * 2 * std::numbers::pi / n;
    const double down = -std::sin(heading_rad + bearing);  // how much the ray points at the wall
    if (down <= 0) continue;
    if ((y_m / down) - kBodyRadius_m < range_m) bits = static_cast<std::uint16_t>(bits | (1U << i));
  }
  return bits;
}

/// Where the toy robot went.
struct Track {
  double x = 0, y = 0;
  double closest = 0, farthest = 0;  ///< distance of its centre from the wall
};

class WallLoop : public Behaviors {
 protected:
  /// Drives the toy base for 60 s from `y` m off the wall with heading `heading` (rad, 0 along it).
  Track follow(double y, double heading) {
    Track t{.x = 0, .y = y, .closest = y, .farthest = 0};
    while (now_ < 60 * s) {
      Senses senses;
      senses.rings = {.bottom = ringSees(16, 0.61, t.y, heading), .top = ringSees(14, 0.30, t.y, heading)};
      hold(senses, 10 * ms);
      const double v = last_.commands.translate == body::BaseDrive::Increase   ? kSpeed_mps
                       : last_.commands.translate == body::BaseDrive::Decrease ? -kSpeed_mps
                                                                               : 0.0;
      const double r = last_.commands.rotate == body::BaseDrive::Increase   ? kTurnRate_radps
                       : last_.commands.rotate == body::BaseDrive::Decrease ? -kTurnRate_radps
                                                                            : 0.0;
      heading += r * 0.01;
      t.x += v * std::cos(heading) * 0.01;
      t.y += v * std::sin(heading) * 0.01;
      if (now_ > 20 * s) t.farthest = std::max(t.farthest, t.y);  // once settled
      t.closest = std::min(t.closest, t.y);
    }
    return t;
  }
};

TEST_F(WallLoop, HeadingIntoTheWallVeerTurnsItOutAndItFollowsWithoutTouching) {
  const Track t = follow(0.55, -0.4);  // 23 degrees into the wall, which is on its right
  EXPECT_GT(t.closest, kBodyRadius_m);          // never touched the wall
  EXPECT_GT(t.x, 0.8 * kSpeed_mps * 60);        // along it at over 80% of full speed
  EXPECT_LT(t.farthest, kBodyRadius_m + 0.61);  // within sight of it once settled
  EXPECT_GT(count("VEER.rotate", {0, now_}), 0);
}

TEST_F(WallLoop, TooFarFromTheWallHugTurnsItInAndItFollowsWithoutTouching) {
  const Track t = follow(0.75, 0.0);  // parallel, seen only by the back sensors
  EXPECT_GT(t.closest, kBodyRadius_m);
  EXPECT_GT(t.x, 0.8 * kSpeed_mps * 60);
  EXPECT_LT(t.farthest, kBodyRadius_m + 0.61);  // spiralled in (figure 5-10 left), within sight
  EXPECT_GT(count("HUG.rotate", {0, now_}), 0);
}

}  // namespace
}  // namespace herbert::controller::testing
