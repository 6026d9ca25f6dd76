#include "controller/two_wire.hpp"

#include <stdexcept>
#include <string>

namespace herbert::controller {

FingerAction fingerAction(body::FingerWires wires) {
  if (wires.open && wires.close) return FingerAction::StayPut;
  if (wires.open) return FingerAction::DrawApart;
  if (wires.close) return FingerAction::Squeeze;
  return FingerAction::DontCare;
}

std::optional<int> fingerVelocity(body::FingerWires wires) {
  switch (fingerAction(wires)) {
    case FingerAction::Squeeze: return +1;
    case FingerAction::DrawApart: return -1;
    case FingerAction::StayPut: return 0;
    case FingerAction::DontCare: break;
  }
  return std::nullopt;
}

std::optional<body::BaseDrive> rotationDrive(RotationWires wires) {
  if (wires.left && wires.right) return body::BaseDrive::Hold;
  if (wires.left) return body::BaseDrive::Increase;
  if (wires.right) return body::BaseDrive::Decrease;
  return std::nullopt;
}

bool isBundle(ValueType type) { return type == ValueType::Fingers || type == ValueType::Rotation; }

std::pair<bool, bool> splitBundle(const Value& bundle) {
  if (const auto* f = std::get_if<body::FingerWires>(&bundle)) return {f->open, f->close};
  if (const auto* r = std::get_if<RotationWires>(&bundle)) return {r->left, r->right};
  throw std::invalid_argument("splitBundle: a " + std::string(toString(typeOf(bundle))) +
                              " value is not a two-wire bundle");
}

}  // namespace herbert::controller
