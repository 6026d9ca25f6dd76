#pragma once
// Two-wire command bundles and partial suppression (report 3.3, 6.4). A command is split over two
// wires that act like a pair of antagonistic muscles: one wire on moves the joint one way, the
// other wire on moves it the other way, both on lock it, neither on is "don't care" ("a command is
// not valid unless at least one of the two wires is high", 6.4). A suppressor on just one wire of
// the bundle then blocks motion in one direction only: CRUSH raises `open` on closing fingers,
// turning squeeze (01) into stay put (11), while a command to open (10) passes through unaltered.
// A component wire with no valid packet reads as off.

#include <cstdint>
#include <optional>
#include <utility>

#include "controller/value.hpp"
#include "sim/body_interface.hpp"

namespace herbert::controller {

/// The finger bundle's truth table (3.3): open close -> action, "velocity".
///   0 0  don't care  undefined
///   0 1  squeeze      +1
///   1 0  draw apart   -1
///   1 1  stay put      0
enum class FingerAction : std::uint8_t { DontCare, Squeeze, DrawApart, StayPut };

FingerAction fingerAction(body::FingerWires wires);

/// The table's "velocity": +1 squeeze, -1 draw apart, 0 stay put, nothing for don't care.
/// Partial suppression is "a weak form of subtraction" on it (3.3).
std::optional<int> fingerVelocity(body::FingerWires wires);

/// The rotation bundle's truth table (6.4) as a base command: left only -> Increase (turn left,
/// counter-clockwise), right only -> Decrease, both -> Hold (no rotation), neither -> nothing
/// (don't care: the resource falls back to its default).
std::optional<body::BaseDrive> rotationDrive(RotationWires wires);

/// Named bundle values for module bodies.
inline constexpr body::FingerWires kFingersOpen{.open = true, .close = false};
inline constexpr body::FingerWires kFingersClose{.open = false, .close = true};
inline constexpr body::FingerWires kFingersHold{.open = true, .close = true};
inline constexpr RotationWires kTurnLeft{.left = true, .right = false};
inline constexpr RotationWires kTurnRight{.left = false, .right = true};
inline constexpr RotationWires kNoRotation{.left = true, .right = true};

/// True for the value types that are two-wire bundles (Fingers, Rotation).
bool isBundle(ValueType type);

/// A bundle value's two component wires: (open, close) for the fingers, (left, right) for
/// rotation. Throws std::invalid_argument for a value that is not a bundle.
std::pair<bool, bool> splitBundle(const Value& bundle);

}  // namespace herbert::controller
