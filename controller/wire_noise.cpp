#include "controller/wire_noise.hpp"

#include <stdexcept>

#include "sim/random.hpp"

namespace herbert::controller {
namespace {

bool coin(std::mt19937_64& draws) { return (draws() >> 63) != 0; }
std::uint8_t byte(std::mt19937_64& draws) { return static_cast<std::uint8_t>(draws() >> 56); }

}  // namespace

std::optional<Value> passThrough(const WireNoise& noise, const Value& value, std::mt19937_64& draws) {
  if (noise.drop > 0.0 && uniform(draws, 0.0, 1.0) < noise.drop) return std::nullopt;
  if (noise.corrupt > 0.0 && uniform(draws, 0.0, 1.0) < noise.corrupt) return randomValue(typeOf(value), draws);
  return value;
}

Value randomValue(ValueType type, std::mt19937_64& draws) {
  switch (type) {
    case ValueType::Bool: return coin(draws);
    case ValueType::BaseDrive: {
      // Decrease, Hold, Increase: the enumeration's values are -1, 0, 1.
      return static_cast<body::BaseDrive>(static_cast<int>(draws() % 3) - 1);
    }
    case ValueType::ArmDirection:
      return static_cast<body::ArmDirection>(draws() % (body::kArmDirectionCount + 1));  // Stop and the 10
    case ValueType::Fingers: {
      const bool open = coin(draws);
      return body::FingerWires{.open = open, .close = coin(draws)};
    }
    case ValueType::Rotation: {
      const bool left = coin(draws);
      return RotationWires{.left = left, .right = coin(draws)};
    }
    case ValueType::Length: return Length{uniform(draws, 0.0, kGarbledLengthMax_m)};
    case ValueType::HandPosition: {
      const double x_m = uniform(draws, kGarbledXMin_m, kGarbledXMax_m);
      return HandPosition{.x_m = x_m, .z_m = uniform(draws, 0.0, kGarbledZMax_m)};
    }
    case ValueType::IrRings: {
      const auto bottom = static_cast<std::uint16_t>(draws() >> (64 - body::kBottomRingSize));
      return IrRings{.bottom = bottom, .top = static_cast<std::uint16_t>(draws() >> (64 - body::kTopRingSize))};
    }
    case ValueType::Heading: return Heading{byte(draws)};
    case ValueType::CanSighting: {
      CanSighting can;
      can.seen = coin(draws);
      can.x = byte(draws);
      can.y = byte(draws);
      can.disparity = byte(draws);
      return can;
    }
  }
  throw std::logic_error("randomValue: a value type without a case");
}

}  // namespace herbert::controller
