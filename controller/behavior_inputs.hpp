#pragma once
// What several behaviors read off their input wires, written once: each module still computes
// it from its own inputs (they share no memory), as each board did from its own serial lines.

#include <cstdlib>
#include <optional>

#include "controller/arm_space.hpp"
#include "controller/behavior_constants.hpp"
#include "controller/ir_map.hpp"
#include "controller/module.hpp"
#include "controller/sensor_wires.hpp"

namespace herbert::controller::behavior {

/// Figure 3-11's predicates from the hand_position wire, if it carries a valid packet.
inline std::optional<arm_space::Predicates> space(const InputPorts& in) {
  const std::optional<HandPosition> hand = in.get<HandPosition>(sensor::kHandPosition);
  if (!hand) return std::nullopt;
  return arm_space::predicates(*hand);
}

/// One figure 3-11 predicate, false without a valid hand position.
template <class Field>
bool where(const InputPorts& in, Field field) {
  const std::optional<arm_space::Predicates> p = space(in);
  return p && (*p).*field;
}

/// The crossed IRs (3.2).
inline bool irLeft(const InputPorts& in) { return in.on(sensor::kIrLeft); }
inline bool irRight(const InputPorts& in) { return in.on(sensor::kIrRight); }
inline bool bothIrs(const InputPorts& in) { return irLeft(in) && irRight(in); }
inline bool oneIrOnly(const InputPorts& in) { return irLeft(in) != irRight(in); }

/// The body IR rings merged (5.2, figure 5-7 left), if the ir_rings wire carries a valid packet:
/// Thigmo's map. 5.2 prunes uncorroborated readings "for the avoidance behaviors", so that they
/// are less "skittish"; a level that seeks objects out keeps a lone reading, which is often all
/// that is left of a wall's end at a convex corner.
inline std::optional<ir_map::Map> mergedRing(const InputPorts& in) {
  const std::optional<IrRings> rings = in.get<IrRings>(sensor::kIrRings);
  if (!rings) return std::nullopt;
  return ir_map::merge(*rings);
}

/// The merged map with lone readings pruned as well (5.2's whole clean-up): the avoidance
/// behaviors' map.
inline std::optional<ir_map::Map> ring(const InputPorts& in) {
  const std::optional<ir_map::Map> merged = mergedRing(in);
  if (!merged) return std::nullopt;
  return ir_map::corroborated(*merged);
}

/// "The fingers closed" (4.3 TAIL, 5.3 ORIENT and BALK), from the finger separation.
inline bool fingersClosed(const InputPorts& in) {
  const std::optional<Length> separation = in.get<Length>(sensor::kFingerSeparation);
  return separation && separation->m < kFingersClosed_m;
}

/// The signed compass counts from the heading to `target`, in [-128, 127]: positive means the
/// target is clockwise (to the right).
constexpr int headingError(Heading heading, int target) {
  const int d = ((target - heading.counts) % kCompassCounts + kCompassCounts) % kCompassCounts;
  return d >= kCompassCounts / 2 ? d - kCompassCounts : d;
}

/// A door in the merged IR scan (5.3). Not pruned: that is for the avoidance behaviors (5.2), and
/// a jamb passing at the side is often seen by one sensor only, so pruning hid every door.
inline bool atDoor(const InputPorts& in) {
  const std::optional<ir_map::Map> map = mergedRing(in);
  return map && ir_map::door(*map);
}

/// Homeward-bound: the hand holds something, "these two behaviors monitor the separation of the
/// fingers to determine whether it is time to go home" (5.3).
inline bool homeward(const InputPorts& in) { return fingersClosed(in); }

/// |error| of the compass heading from `target`, if the compass wire is valid.
inline std::optional<int> offBy(const InputPorts& in, int target) {
  const std::optional<Heading> heading = in.get<Heading>(sensor::kCompass);
  if (!heading) return std::nullopt;
  return std::abs(headingError(*heading, target));
}

}  // namespace herbert::controller::behavior
