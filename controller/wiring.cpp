#include "controller/wiring.hpp"

#include <array>

namespace herbert::controller {

std::string_view toString(Resource resource) {
  static constexpr std::array<std::string_view, kResourceCount> kNames = {"translate", "rotate", "arm",
                                                                          "fingers"};
  return kNames[static_cast<std::size_t>(resource)];
}

}  // namespace herbert::controller
