#pragma once
// Timed faults injected into Herbert's senses (a scenario's `faults: sensors` and `faults:
// compass`), on top of the untimed dead and blocked sensors of sensor_faults.hpp. A faulty
// sensor does not say so: its reading keeps status Good (a dead ring IR excepted, which reads
// Dead as sensor_faults' do), so the colony sees only wrong bits, as on the real robot (5.1).

#include <string>
#include <vector>

#include "sim/fault_window.hpp"

namespace herbert::sensors {

/// The wrist switch (3.2) has no frame of its own (it reads the finger pivot); faults name it so.
inline constexpr const char* kWristSwitch = "wrist_switch";

/// What a faulty on/off sensor reads.
enum class BinaryFaultKind {
  Dead,      ///< IRs: nothing (a ring IR also reports status Dead)
  StuckOn,   ///< always on: an IR sees something, a switch is closed, the finger beam is broken
  StuckOff,  ///< always off
  Noisy,     ///< IRs: each sample flipped with the probabilities below
};

/// One fault of a ring IR (ir_bottom_NN, ir_top_NN), a crossed hand IR (hand_ir_left,
/// hand_ir_right), the finger beam, a tip switch (tip_switch_{left,right}_{front,back}) or the
/// wrist switch.
struct BinarySensorFault {
  std::string sensor;
  BinaryFaultKind kind = BinaryFaultKind::Dead;
  double false_positive = 0.0;  ///< Noisy: chance a sample that sees nothing reads on
  double false_negative = 0.0;  ///< Noisy: chance a sample that sees something reads off
  FaultWindow when;
};

/// The compass reads `offset_rad` clockwise of the truth (a twisted mount, 5.1's compass).
struct CompassOffsetFault {
  double offset_rad = 0.0;
  FaultWindow when;
};

struct TimedSensorFaults {
  std::vector<BinarySensorFault> binary;  ///< applied in this order
  std::vector<CompassOffsetFault> compass;
  bool empty() const { return binary.empty() && compass.empty(); }
};

/// Whether `name` is a sensor a BinarySensorFault may name, and whether it is a switch (tip or
/// wrist: stuck closed or open only) rather than an IR.
bool isBinarySensorName(const std::string& name);
bool isSwitchName(const std::string& name);

}  // namespace herbert::sensors
