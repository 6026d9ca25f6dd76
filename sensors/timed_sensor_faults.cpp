#include "sensors/timed_sensor_faults.hpp"

#include <algorithm>
#include <iterator>

#include "sensors/sensor_names.hpp"

namespace herbert::sensors {

bool isSwitchName(const std::string& name) {
  return name == kWristSwitch || std::find(std::begin(kTipSwitches), std::end(kTipSwitches), name) != std::end(kTipSwitches);
}

bool isBinarySensorName(const std::string& name) {
  return name == kWristSwitch || (isSensorName(name) && name != kCompass);
}

}  // namespace herbert::sensors
