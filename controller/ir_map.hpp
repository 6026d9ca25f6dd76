#pragma once
// The body IR proximity map as the navigation behaviors see it (report 5.2), and the space
// tables of VEER and HUG. A map is one bit per position of the 16-sensor bottom ring, in its
// order: position 0 just left of straight ahead, counter-clockwise seen from above, so 0..7 are
// on the left and 8..15 on the right, and the front two positions are 0 and 15.
//
// Position sets used by the behaviors, by distance from straight ahead (fromFront):
//   0       the "forward two sensor positions" (BLOCK)
//   <= 1    the front quadrant, the front 4 sensors (VEER's applicability, figure 5-9)
//   <= 2    the front 6 sensors, "the front portion" that HUG wants empty
//   <= 3    the front half (LIMBO)
//   >= 3    the back 10 sensors, HUG's space table
// so the two positions at distance 2 are figure 5-9's grey ones: an object there leaves both
// VEER and HUG quiet and the robot goes straight on.

#include <cstdint>
#include <optional>
#include <vector>

#include "controller/value.hpp"

namespace herbert::controller::ir_map {

inline constexpr int kPositions = 16;

/// The position sets above, as the farthest distance from straight ahead each takes in.
inline constexpr int kFrontQuadrant = 1;  ///< the front 4 sensors (VEER)
inline constexpr int kFrontPortion = 2;   ///< the front 6 sensors (HUG)
inline constexpr int kFrontHalf = 3;      ///< the front half (LIMBO)

/// Bit i set: position i sees something.
using Map = std::uint16_t;

constexpr bool occupied(Map map, int position) { return (map >> position) & 1U; }

/// Distance of `position` from straight ahead, in positions: 0 for 0 and 15, ..., 7 for 7 and 8.
constexpr int fromFront(int position) {
  return position < kPositions / 2 ? position : kPositions - 1 - position;
}

/// Position 0..7 is on the robot's left.
constexpr bool onLeft(int position) { return position < kPositions / 2; }

/// The top ring sensor vertically aligned with bottom position `i`: the one whose 360/14 degree
/// sector holds the bottom sensor's bearing (both rings start half a spacing left of ahead).
constexpr int alignedTop(int i) { return (2 * i + 1) * 14 / (2 * kPositions); }

/// 5.2, figure 5-7 left: "we pairwise OR the top and bottom readings": each bottom position ORed
/// with its aligned top sensor, so the top ring "can fill in any obstacles missed by the bottom".
Map merge(IrRings rings);

/// 5.2, figure 5-7 right: "pruning proximity readings that are not corroborated by at least one
/// adjacent sensor" (false triggers from bright lights, cosine-law drop-ins).
Map corroborated(Map map);

/// Whether any position within `max_from_front` of straight ahead sees something.
bool anyWithin(Map map, int max_from_front);

/// BLOCK's test (5.2): "if either of the forward two sensor positions is blocked, or both of the
/// adjacent sensors are blocked": an aperture under 3 readings ahead is impassable.
bool blocked(Map map);

/// The lengths of the runs of free positions around the ring (circular), in no set order; an
/// empty ring is one run of 16.
std::vector<int> apertures(Map map);

/// 5.3: "if there is both a narrow aperture (3-5 readings) and a wide aperture (> 8 readings),
/// the robot has discovered a door".
bool door(Map map);

/// VEER's space table (5.2, figure 5-6): grow every obstacle by one position each side, remove
/// lone free positions, then each free position's agent says "go left" (left side) or "go right";
/// the free position nearest straight ahead wins ("agents 2 and 14 are both activated but ...
/// agent 2 wins"), the right one on a tie (chosen). With no free space at all VEER turns right
/// (chosen, as the Stall level's TWIST does) to look for a way out.
RotationWires veer(Map map);

/// HUG's space table (5.2): turn toward the closest object among the back 10 positions, the one
/// nearest straight ahead ("it is the leading edge of the object that matters"), the right one
/// on a tie (chosen); nothing there: nothing.
std::optional<RotationWires> hug(Map map);

/// More positions see something on the robot's left than on its right (TAIL's side, 4.3).
bool moreOnLeft(Map map);

}  // namespace herbert::controller::ir_map
