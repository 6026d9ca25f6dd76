#pragma once
// The chain of five LOVPs that finds cans in the light-striper's disparity image (report 4.2,
// figure 4-8). Lines go in one at a time as the striper delivers them; after the sweep's last
// line the chain is flushed with blank lines (the mirror's return sweep) and reports "no can"
// or the chosen can's bottom (x, y, disparity).

#include <array>
#include <optional>

#include "controller/vision/can_report.hpp"
#include "controller/vision/disparity_line.hpp"
#include "controller/vision/lovp_line.hpp"
#include "controller/vision/lovp_stages.hpp"

namespace herbert::vision {

/// Stages in the chain, each one line of latency (figure 4-8).
inline constexpr int kLovpStages = 5;

class LovpChain {
 public:
  /// Takes the next line of the current sweep. Row 0 starts a new sweep; a line out of order
  /// drops the sweep until the next row 0. Returns the report with the sweep's last line.
  std::optional<CanReport> push(const DisparityLine& line);

  /// Every line of the last reported sweep as it left the chain: binary image, edges, tops and
  /// sides (figures 4-9 to 4-11).
  const std::array<LovpLine, kDeflections>& lastLines() const { return finished_; }

 private:
  std::optional<CanReport> feed(LovpLine line);
  void reset();

  BinarizeStage binarize_;
  TopStage tops_;
  SideStage sides_;
  CoterminationStage cotermination_;
  ReportStage report_;
  int expected_row_ = 0;  ///< -1: dropping lines until the next sweep starts
  std::array<LovpLine, kDeflections> current_{}, finished_{};
};

/// Runs a whole image through a fresh chain (tests and pictures).
CanReport findCan(const DisparityImage& image, std::array<LovpLine, kDeflections>* lines = nullptr);

}  // namespace herbert::vision
