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

/// Where a deflection's sheet meets a vertical post in the arm's plane, as the camera sees it.
struct PostSighting {
  int x = -1;         ///< scan line; -1: the post is out of the camera's view on this deflection
  int disparity = 0;  ///< raw disparity there
};

/// Where one deflection sees the workspace: ALIGN's slice and APPROACH's window comparator (4.3).
struct WorkspaceRow {
  /// The raw disparities of "a plane at the near and far boundaries of the workspace":
  std::uint8_t far = 0;   ///< below this disparity the can is beyond the workspace: advance
  std::uint8_t near = 0;  ///< above this disparity it is nearer than the workspace: retreat
  /// The posts at the workspace's near and far boundaries: the camera beside the arm sees the
  /// arm's plane slanted, so on one deflection a nearer can (larger disparity) in that plane
  /// shows on another scan line than a farther one.
  PostSighting near_post, far_post;
};

struct StriperCalibration {
  /// The scan line that sees the arm's plane in the middle of the workspace on the middle
  /// deflection: ALIGN's slice on a deflection that does not see both posts.
  int workspace_x = 0;
  /// Per deflection, top (0) to bottom.
  std::array<WorkspaceRow, vision::kDeflections> rows{};
};

/// The calibration measured on models/herbert.urdf's striper (a CTest measures it again and
/// compares): what `herbert wiring` and the behavior tests use.
StriperCalibration herbertStriperCalibration();

}  // namespace herbert::controller
