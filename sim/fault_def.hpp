#pragma once
// The faults a scenario injects (its `faults:` block, scenarios/README.md): timed sensor faults,
// line noise on the colony's wires, boards that die mid-run and cans knocked over. Plain data,
// read by sim/scenario_faults.cpp; the sensor set, the colony and the trial loop act on it.

#include <string>
#include <vector>

#include "sensors/timed_sensor_faults.hpp"
#include "sim/fault_window.hpp"

namespace herbert::scenario {

/// Packets lost or garbled on one of the colony's wires (controller/wire_noise.hpp).
struct WireFault {
  std::string wire;  ///< as `herbert wiring` prints it
  double drop = 0.0;
  double corrupt = 0.0;
  FaultWindow when;
};

/// A board that dies at `when.from_s` (its modules stop sending, as if its shutdown switch were
/// thrown, 2.3) and, if `until_s` is given, comes back then, starting clean.
struct BoardFault {
  std::string board;
  FaultWindow when;
};

/// A can knocked over at `at_s`: tipped about its bottom edge onto its side, falling toward
/// `toward_rad` (world frame, CCW from +x), and left lying there at rest.
struct CanKnock {
  std::string can;   ///< a can of the world (expanded names: `bench_drawn_2`)
  std::string file;  ///< the scenario file as it was named, and the line the can stands on,
  int line = 0;      ///< for a name the world lacks
  double at_s = 0.0;
  double toward_rad = 0.0;
};

struct FaultsDef {
  sensors::TimedSensorFaults sensors;
  std::vector<WireFault> wires;
  std::vector<BoardFault> boards;
  std::vector<CanKnock> cans;
  bool empty() const { return sensors.empty() && wires.empty() && boards.empty() && cans.empty(); }
};

}  // namespace herbert::scenario
