#include "sensors/sensor_faults.hpp"

#include "sensors/sensor_names.hpp"

namespace herbert::sensors {

SensorFaults realHerbertFaults() {
  SensorFaults f;
  f.dead = {bottomRingName(10), bottomRingName(11)};
  f.blocked = {topRingName(0), topRingName(13)};
  return f;
}

}  // namespace herbert::sensors
