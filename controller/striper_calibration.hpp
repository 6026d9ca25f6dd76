#pragma once
// Where the arm's workspace lies in the light-striper's image: the data behind ALIGN's and
// APPROACH's space tables (report 4.3, figure 4-14). The report measured them on the robot
// ("calibrated by placing a vertical post" in the workspace); here the trial measures them on the
// robot's own striper before the first step (sensors/striper_calibration.hpp), so a robot
// description with the striper moved gets tables that fit it.

#include <array>
#include <cstdint>

#include "controller/vision/disparity_line.hpp"

namespace herbert::controller {

/// One deflection's window comparator (4.3): the raw disparities of "a plane at the near and far
/// boundaries of the workspace" on that deflection.
struct ApproachRow {
  std::uint8_t far = 0;   ///< below this disparity the can is beyond the workspace: advance
  std::uint8_t near = 0;  ///< above this disparity it is nearer than the workspace: retreat
};

struct StriperCalibration {
  /// The scan line (image x) that sees the arm's vertical plane in the middle of the workspace.
  int workspace_x = 0;
  /// Per deflection, top (0) to bottom.
  std::array<ApproachRow, vision::kDeflections> approach{};
};

/// The calibration measured on models/herbert.urdf's striper (a CTest measures it again and
/// compares): what `herbert wiring` and the behavior tests use.
StriperCalibration herbertStriperCalibration();

}  // namespace herbert::controller
