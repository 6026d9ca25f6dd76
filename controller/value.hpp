#pragma once
// What a wire carries: one packet's value (report 2.1). Herbert's packets were 24 bits; here a
// value is one of a few small types, the same set for every wire, so the wiring stays data.
// Adding a type for a new kind of wire is one alternative here and one name in value.cpp.

#include <cstdint>
#include <string_view>
#include <variant>

#include "sim/body_interface.hpp"

namespace herbert::controller {

/// The rotation bundle's two wires (report 6.4, figure 6-2): left only = turn left, right only =
/// turn right, both = no rotation, neither = don't care. Decoded by rotationDrive().
struct RotationWires {
  bool left = false;
  bool right = false;
};

/// A packet's value. The finger bundle (3.3) is body::FingerWires itself.
using Value = std::variant<bool, body::BaseDrive, body::ArmDirection, body::FingerWires, RotationWires>;

/// The type of a wire, in the order of Value's alternatives.
enum class ValueType : std::uint8_t { Bool, BaseDrive, ArmDirection, Fingers, Rotation };

/// The alternative `value` holds.
constexpr ValueType typeOf(const Value& value) { return static_cast<ValueType>(value.index()); }

/// The ValueType of the alternative T.
template <class T>
constexpr ValueType valueTypeOf() {
  return typeOf(Value{T{}});
}

/// "bool", "base_drive", "arm_direction", "fingers", "rotation".
std::string_view toString(ValueType type);

}  // namespace herbert::controller
