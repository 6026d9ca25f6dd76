#pragma once
// What the LOVP chain tells the rest of the robot once per sweep (report 4.2): "no can", or the
// image coordinates of the chosen can's bottom and a typical raw disparity.

#include <vector>

namespace herbert::vision {

/// Two sides that end at the same height under one top: a can-shaped object (figure 4-10).
struct CanCandidate {
  int top_row = 0;           ///< image y of the top
  int bottom_row = 0;        ///< image y where the sides end
  int left_x = 0, right_x = 0;  ///< the sides' x at their ends
  int bottom_x = 0;          ///< centre of the bottom
  double disparity = 0.0;    ///< mean raw disparity at the two side ends
  double aspect = 0.0;       ///< height (stretched kVerticalStretch times) over width
};

struct CanReport {
  bool seen = false;
  int x = 0;          ///< image x of the chosen can's bottom centre, 0..255 (left to right)
  int y = 0;          ///< image y (deflection) of its bottom, 0 (top) .. 31
  int disparity = 0;  ///< mean raw disparity of its side ends
  /// Every candidate of the sweep, the chosen one included (for pictures; not sent on).
  std::vector<CanCandidate> candidates;
  int chosen = -1;    ///< index into candidates, -1 for no can
};

}  // namespace herbert::vision
