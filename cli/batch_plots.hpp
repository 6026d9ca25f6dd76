#pragma once
// One batch's figures, drawn from the traces `herbert batch --keep-traces` kept in
// DIR/trials/<k>/ (herbert plot-batch, herbert report --html): every trial overlaid, failures red.
//   fingertip_paths.png   the fingertips over the arm's workspace (report figure 3-14)
//   base_paths.png        the base over the floor plan (figures 5-15, 5-16)
//   centering_paths.png   the can in the robot's frame around the grab zone (figure 4-19)
//   control_timeline.png  who drove each actuator wire in one trial: the first failed one (the
//                         one to explain), else trial 0 (figure 2-2 over a run)

#include <filesystem>
#include <string>
#include <vector>

#include "cli/batch_scenario.hpp"

namespace herbert::cli {

struct BatchFigure {
  std::filesystem::path file;
  std::string caption;
};

/// Draws the batch's figures into `out` (created). Throws InputError when its scenario cannot
/// be found again (batchScenario) or no trial kept a trace, or a kept trace is malformed.
std::vector<BatchFigure> plotBatch(const BatchOnDisk& batch, const std::filesystem::path& out);

}  // namespace herbert::cli
