#include "controller/ir_map.hpp"

#include <algorithm>
#include <bit>

#include "controller/behavior_constants.hpp"
#include "controller/two_wire.hpp"

namespace herbert::controller::ir_map {

namespace {

constexpr Map kAll = 0xFFFF;

/// The map turned by one position: bit i of the result is bit i+1 (i-1) of `map`, circularly.
Map fromNext(Map map) { return static_cast<Map>(((map >> 1) | (map << (kPositions - 1))) & kAll); }
Map fromPrevious(Map map) { return static_cast<Map>(((map << 1) | (map >> (kPositions - 1))) & kAll); }

RotationWires toward(int position) { return onLeft(position) ? kTurnLeft : kTurnRight; }

/// The position of `map` nearest straight ahead among those at least `min_from_front` from it,
/// the right one of a pair.
std::optional<int> nearestAhead(Map map, int min_from_front) {
  for (int d = min_from_front; d < kPositions / 2; ++d) {
    if (occupied(map, kPositions - 1 - d)) return kPositions - 1 - d;
    if (occupied(map, d)) return d;
  }
  return std::nullopt;
}

}  // namespace

Map merge(IrRings rings) {
  Map map = rings.bottom;
  for (int i = 0; i < kPositions; ++i) {
    if ((rings.top >> alignedTop(i)) & 1U) map = static_cast<Map>(map | (1U << i));
  }
  return map;
}

Map corroborated(Map map) { return static_cast<Map>(map & (fromNext(map) | fromPrevious(map))); }

bool anyWithin(Map map, int max_from_front) {
  for (int i = 0; i < kPositions; ++i) {
    if (occupied(map, i) && fromFront(i) <= max_from_front) return true;
  }
  return false;
}

bool blocked(Map map) {
  return occupied(map, 0) || occupied(map, kPositions - 1) ||
         (occupied(map, 1) && occupied(map, kPositions - 2));
}

std::vector<int> apertures(Map map) {
  if (map == 0) return {kPositions};
  int start = 0;  // an occupied position: runs are counted from just after it
  while (!occupied(map, start)) ++start;
  std::vector<int> runs;
  int run = 0;
  for (int k = 1; k <= kPositions; ++k) {
    if (occupied(map, (start + k) % kPositions)) {
      if (run > 0) runs.push_back(run);
      run = 0;
    } else {
      ++run;
    }
  }
  return runs;
}

bool door(Map map) {
  const std::vector<int> runs = apertures(map);
  const auto narrow = [](int n) { return n >= behavior::kDoorNarrowMin && n <= behavior::kDoorNarrowMax; };
  const auto wide = [](int n) { return n >= behavior::kDoorWideMin; };
  return std::any_of(runs.begin(), runs.end(), narrow) && std::any_of(runs.begin(), runs.end(), wide);
}

RotationWires veer(Map map) {
  const Map grown = static_cast<Map>(map | fromNext(map) | fromPrevious(map));
  Map free = static_cast<Map>(~grown & kAll);
  free = static_cast<Map>(free & (fromNext(free) | fromPrevious(free)));  // no lone free pixels
  const std::optional<int> agent = nearestAhead(free, 0);
  return agent ? toward(*agent) : kTurnRight;
}

std::optional<RotationWires> hug(Map map) {
  const std::optional<int> object = nearestAhead(map, 3);
  if (!object) return std::nullopt;
  return toward(*object);
}

bool moreOnLeft(Map map) {
  constexpr Map kLeft = (1U << (kPositions / 2)) - 1;  // positions 0..7 (onLeft)
  return std::popcount(static_cast<Map>(map & kLeft)) > std::popcount(static_cast<Map>(map & ~kLeft));
}

}  // namespace herbert::controller::ir_map
