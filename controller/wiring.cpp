#include "controller/wiring.hpp"

#include <array>
#include <cctype>
#include <stdexcept>

namespace herbert::controller {

std::string_view toString(Resource resource) {
  static constexpr std::array<std::string_view, kResourceCount> kNames = {"translate", "rotate", "arm",
                                                                          "fingers"};
  return kNames[static_cast<std::size_t>(resource)];
}

std::string addSuppressorChain(WiringDef& wiring, std::string_view prefix, std::string_view port,
                               const std::vector<std::string>& modules) {
  if (modules.empty()) throw std::invalid_argument("a suppressor chain needs at least one module");
  const auto portWire = [&](const std::string& module) { return module + "." + std::string(port); };
  std::string wire = portWire(modules.front());
  for (std::size_t i = 1; i < modules.size(); ++i) {
    std::string output = std::string(prefix) + ".";
    for (char c : modules[i]) output += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    wiring.suppressors.push_back({.output = output, .inferior = wire, .dominant = portWire(modules[i])});
    wire = std::move(output);
  }
  return wire;
}

}  // namespace herbert::controller
