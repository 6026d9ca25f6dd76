#include "controller/sensor_wires.hpp"

#include <stdexcept>
#include <string>

namespace herbert::controller::sensor {

SensorDef sensorDef(std::string_view name) {
  for (const SensorWire& wire : kSensorWires) {
    if (wire.name == name) return {.wire = std::string(name), .type = wire.type, .stale_ns = wire.stale_ns};
  }
  throw std::invalid_argument("no sensor wire '" + std::string(name) + "'");
}

void addSensors(WiringDef& wiring) {
  for (const SensorWire& wire : kSensorWires) wiring.sensors.push_back(sensorDef(wire.name));
}

}  // namespace herbert::controller::sensor
