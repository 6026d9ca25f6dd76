#pragma once
// The names of Herbert's individual sensors: the URDF frames they sit on (models/herbert.urdf).
// A scenario's fault lists name sensors by these.

#include <string>
#include <vector>

namespace herbert::sensors {

/// "ir_bottom_00".."ir_bottom_15".
std::string bottomRingName(int index);
/// "ir_top_00".."ir_top_13".
std::string topRingName(int index);

inline constexpr const char* kHandIrLeft = "hand_ir_left";
inline constexpr const char* kHandIrRight = "hand_ir_right";
inline constexpr const char* kFingerBeam = "finger_beam";
inline constexpr const char* kCompass = "compass";
/// Left front, left back, right front, right back: the order of HandReading::tip_switches.
inline constexpr const char* kTipSwitches[4] = {"tip_switch_left_front", "tip_switch_left_back",
                                                "tip_switch_right_front", "tip_switch_right_back"};

/// Every sensor a fault list may name, in ring, hand, compass order.
const std::vector<std::string>& sensorNames();
bool isSensorName(const std::string& name);

}  // namespace herbert::sensors
