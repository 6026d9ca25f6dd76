#include "sensors/sensor_names.hpp"

#include <algorithm>
#include <cstdio>

#include "sim/body_interface.hpp"

namespace herbert::sensors {
namespace {

std::string numbered(const char* prefix, int index) {
  char text[32];
  std::snprintf(text, sizeof text, "%s_%02d", prefix, index);
  return text;
}

std::vector<std::string> allNames() {
  std::vector<std::string> names;
  for (int i = 0; i < body::kBottomRingSize; ++i) names.push_back(bottomRingName(i));
  for (int i = 0; i < body::kTopRingSize; ++i) names.push_back(topRingName(i));
  names.insert(names.end(), {kHandIrLeft, kHandIrRight, kFingerBeam});
  for (const char* tip : kTipSwitches) names.emplace_back(tip);
  names.emplace_back(kCompass);
  return names;
}

}  // namespace

std::string bottomRingName(int index) { return numbered("ir_bottom", index); }
std::string topRingName(int index) { return numbered("ir_top", index); }

const std::vector<std::string>& sensorNames() {
  static const std::vector<std::string> names = allNames();  // immutable once made
  return names;
}

bool isSensorName(const std::string& name) {
  const auto& names = sensorNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace herbert::sensors
