#pragma once
// What `herbert plot` reads from a run directory: the columns of trace.csv it draws
// (sim/trace_csv.hpp) and the who-is-in-charge rows of control.csv (sim/control_csv.hpp).
// A missing file, a missing column or a field that is not a number throws InputError naming the
// file, the line and what was wrong.

#include <string>
#include <vector>

namespace herbert::cli {

/// The trace's base and fingertip columns, one entry per row; world frame, SI units.
struct RunTrace {
  std::vector<double> time_s, base_x_m, base_y_m, base_yaw_rad, hand_x_m, hand_y_m, hand_z_m;
  /// Each can's place on the floor plan, one entry per row.
  struct CanPath {
    std::string name;
    std::vector<double> x_m, y_m;
  };
  std::vector<CanPath> cans;
};

/// control.csv: each row holds from its time until the next row's.
struct ControlTimeline {
  struct Row {
    double time_s = 0.0;
    std::vector<std::string> module;  ///< per wire, "" = none in charge
  };
  std::vector<std::string> wires;  ///< the drive wires, in column order; empty for a script
  std::vector<Row> rows;
};

RunTrace readTrace(const std::string& path);
ControlTimeline readControl(const std::string& path);

}  // namespace herbert::cli
