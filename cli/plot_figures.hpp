#pragma once
// The figures of `herbert plot` (one run) and `herbert plot-batch` (a batch's runs overlaid),
// drawn with cairo into PNG files on a white ground.
// Each throws std::runtime_error if its file cannot be written.

#include <filesystem>
#include <string>
#include <vector>

#include "cli/plot_run_files.hpp"
#include "sim/arm_kinematics.hpp"
#include "sim/world_def.hpp"

namespace herbert::cli {

/// One run on a figure: its trace, and whether it failed (failures are drawn red, the rest blue).
struct PlottedRun {
  RunTrace trace;
  bool failed = false;
};

/// The base's paths over the world's floor plan, north up: rooms, wall and furniture footprints,
/// doorways, the home area, each can's first and last place, the robot at its start and end
/// (report figures 5-15 and 5-16 when the runs are a batch's).
void plotBasePaths(const world::WorldDef& world, const std::vector<PlottedRun>& runs, const std::string& title,
                   const std::filesystem::path& out);

/// The fingertip centre's paths in the arm's plane (x out from the robot's axis, z up from the
/// floor) over the logical workspace and the body's front edge (report figure 3-14).
void plotFingertipPaths(const arm::ArmGeometry& arm, const std::vector<PlottedRun>& runs, const std::string& title,
                        const std::filesystem::path& out);

/// Seen from above in the robot's frame (forward up, the arm's line vertical through the axis),
/// each run's can (the one that came nearest the grab zone) over the run, around the 3" x 12"
/// grab zone centred in the workspace (report 4.4, figure 4-19: visual centering).
void plotCenteringPaths(const arm::ArmGeometry& arm, const std::vector<PlottedRun>& runs, const std::string& title,
                        const std::filesystem::path& out);

/// For each drive wire, which module was in charge over the run, one colour per module (the
/// report's timing diagrams, figure 2-2, over a whole run); `end_s` closes the last row.
void plotTimeline(const ControlTimeline& control, double end_s, const std::string& title,
                  const std::filesystem::path& out);

}  // namespace herbert::cli
