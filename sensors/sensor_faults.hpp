#pragma once
// Faults a scenario can give a robot's sensors (report 5.1: on the real robot two bottom-ring
// sensors near 4 o'clock were dead and the front two of the top ring were blocked by the hand).

#include <set>
#include <string>

namespace herbert::sensors {

/// Sensors named by their URDF frames (sensor_names.hpp). A dead or blocked sensor never fires;
/// its reading says which.
struct SensorFaults {
  std::set<std::string> dead;
  std::set<std::string> blocked;
};

/// The real robot's faults, as figure 5-3 shows them: bottom sensors 10 and 11 (the two
/// nearest 4 o'clock, 124 and 101 degrees clockwise of ahead) dead, top sensors 00 and 13
/// (either side of straight ahead) blocked by the hand.
SensorFaults realHerbertFaults();

}  // namespace herbert::sensors
