#pragma once
// Line noise on a wire (an injected fault, scenario `faults: wires`): the report's packets ran
// over serial lines between boards (2.3), and a line can lose a packet or garble one. While the
// noise acts, each packet put on the wire is dropped with probability `drop`, else replaced with
// probability `corrupt` by a random value of the wire's type (its sender kept).

#include <limits>
#include <optional>
#include <random>

#include "controller/time.hpp"
#include "controller/value.hpp"

namespace herbert::controller {

struct WireNoise {
  double drop = 0.0;     ///< probability a packet is lost
  double corrupt = 0.0;  ///< probability a packet that is not lost arrives garbled
  TimeNs from_ns = 0;
  TimeNs until_ns = std::numeric_limits<TimeNs>::max();  ///< acts on [from_ns, until_ns)
  bool covers(TimeNs now_ns) const { return now_ns >= from_ns && now_ns < until_ns; }
};

/// What one packet becomes on a noisy line: nothing (lost), or its value, garbled or not.
/// Draws one uniform for the loss (if `drop` > 0), one for the garbling (if `corrupt` > 0) and
/// those of randomValue() when it garbles.
std::optional<Value> passThrough(const WireNoise& noise, const Value& value, std::mt19937_64& draws);

/// A value of `type` drawn uniformly from all the type can hold: every bit pattern of its
/// booleans and bytes, every word of its enumerations, and for lengths and positions the ranges
/// below (chosen: a little beyond anything the arm's mutant can report, 3.1, so a garbled
/// reading may be impossible, as a garbled packet's can).
Value randomValue(ValueType type, std::mt19937_64& draws);

/// Garbled finger separations lie in [0, kGarbledLengthMax_m): the jaws open 4.25" (0.108 m) at
/// most (3.1).
inline constexpr double kGarbledLengthMax_m = 0.15;
/// Garbled hand positions lie in x [kGarbledXMin_m, kGarbledXMax_m), z [0, kGarbledZMax_m): the
/// logical workspace spans 0.35..0.67 m out from the body's edge and 0.99 m up (3.5,
/// arm_space.hpp), and the parked hand sits 0.13 m out.
inline constexpr double kGarbledXMin_m = -0.3;
inline constexpr double kGarbledXMax_m = 1.0;
inline constexpr double kGarbledZMax_m = 1.2;

}  // namespace herbert::controller
