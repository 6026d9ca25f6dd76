#pragma once
// One line as it travels down the chain of line-oriented vision processors (report 4.1, figure
// 4-4): the raw disparities plus the 256-byte scratch-pads the stages fill in. A stage only ever
// holds two of these, the newest ("new-space") and the one before it ("old-space").

#include <array>
#include <cstdint>
#include <vector>

#include "controller/vision/can_report.hpp"
#include "controller/vision/disparity_line.hpp"

namespace herbert::vision {

/// Edge marks of stage 1 (figure 4-9), bits of LovpLine::edges; set on object pixels.
enum EdgeBits : std::uint8_t { kEdgeLeft = 1, kEdgeRight = 2, kEdgeTop = 4, kEdgeBottom = 8 };
/// What stages 2 and 3 mark (figure 4-10), bits of LovpLine::marks.
enum MarkBits : std::uint8_t { kMarkTop = 1, kMarkSide = 2 };

/// Where a side chain of stage 3 ended (on the line that holds its last pixel).
struct SideEnd {
  int top_row = 0, top_left_x = 0, top_right_x = 0;  ///< the top the side hangs from
  bool left = true;  ///< the left side (L edges) or the right one (R edges)
  int x = 0;         ///< the side's last pixel
  int row = 0;
  std::uint8_t disparity = 0;  ///< raw disparity there
};

struct LovpLine {
  int row = 0;    ///< deflection; rows past kDeflections - 1 are the blank flush lines
  bool blank = false;
  std::array<std::uint8_t, kScanLines> disparity{};  ///< raw, as the striper gave it
  std::array<std::uint8_t, kScanLines> binary{};     ///< 1 = a depth reading, after thinning
  std::array<std::uint8_t, kScanLines> edges{};      ///< EdgeBits
  std::array<std::uint8_t, kScanLines> marks{};      ///< MarkBits
  std::vector<SideEnd> side_ends;                    ///< stage 3 -> stage 4
  std::vector<CanCandidate> candidates;              ///< stage 4 -> stage 5: so far this sweep
  int best = -1;                                     ///< stage 4's choice among them, -1 none
};

/// A blank line (no readings): what the chain is flushed with at the end of a sweep.
inline LovpLine blankLine(int row) {
  LovpLine line;
  line.row = row;
  line.blank = true;
  line.disparity.fill(kNoReturn);
  return line;
}

}  // namespace herbert::vision
