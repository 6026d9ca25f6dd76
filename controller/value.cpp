#include "controller/value.hpp"

#include <array>

namespace herbert::controller {

std::string_view toString(ValueType type) {
  static constexpr std::array<std::string_view, std::variant_size_v<Value>> kNames = {
      "bool",   "base_drive",    "arm_direction", "fingers", "rotation",
      "length", "hand_position", "ir_rings",      "heading", "can_sighting"};
  return kNames[static_cast<std::size_t>(type)];
}

}  // namespace herbert::controller
