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

/// A length, as the arm mutant reports finger separation (3.1).
struct Length {
  double m = 0.0;
};

/// The hand's place in the arm's vertical plane, as the mutant computes it from the joint angles
/// (3.1) at 14.3 Hz: x out from the body's front edge, z up from the floor.
struct HandPosition {
  double x_m = 0.0;
  double z_m = 0.0;
};

/// Both rings of body IR proximity sensors, the outermost threshold bit of each (5.1). Bit i of
/// `bottom` is ir_bottom_i (16 sensors), bit j of `top` is ir_top_j (14 sensors): sensor 0 is just
/// left of straight ahead and the indices run counter-clockwise seen from above, 22.5 degrees
/// apart on the bottom ring and 360/14 degrees apart on the top one (body::IrRingReading).
struct IrRings {
  std::uint16_t bottom = 0;
  std::uint16_t top = 0;
};

/// The compass heading (5.1) in binary angle units: 256 to the turn, clockwise from perceived
/// north (0 north, 64 east, 128 south, 192 west). Only about 3 bits are locally consistent.
struct Heading {
  std::uint8_t counts = 0;
};

/// The LOVP chain's report, once per range image (4.2): "no can", or where the chosen can's
/// bottom is in the image and its mean raw disparity. The image is 256 scan lines by 32 laser
/// deflections; x counts scan lines from the robot's left to its right, y counts deflections
/// from the highest (0) to the most declined (31) sheet, and the disparity grows as the object
/// comes nearer (4.1).
struct CanSighting {
  bool seen = false;           ///< false: "no can"
  std::uint8_t x = 0;          ///< scan line, 0..255, left to right
  std::uint8_t y = 0;          ///< laser deflection, 0..31, top to bottom
  std::uint8_t disparity = 0;  ///< raw disparity, larger = nearer
};

/// A packet's value. The finger bundle (3.3) is body::FingerWires itself.
using Value = std::variant<bool, body::BaseDrive, body::ArmDirection, body::FingerWires, RotationWires,
                           Length, HandPosition, IrRings, Heading, CanSighting>;

/// The type of a wire, in the order of Value's alternatives.
enum class ValueType : std::uint8_t {
  Bool,
  BaseDrive,
  ArmDirection,
  Fingers,
  Rotation,
  Length,
  HandPosition,
  IrRings,
  Heading,
  CanSighting,
};

/// The alternative `value` holds.
constexpr ValueType typeOf(const Value& value) { return static_cast<ValueType>(value.index()); }

/// The ValueType of the alternative T.
template <class T>
constexpr ValueType valueTypeOf() {
  return typeOf(Value{T{}});
}

/// "bool", "base_drive", "arm_direction", "fingers", "rotation", "length", "hand_position",
/// "ir_rings", "heading", "can_sighting".
std::string_view toString(ValueType type);

}  // namespace herbert::controller
