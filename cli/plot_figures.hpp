#pragma once
// The per-run figures of `herbert plot`, drawn with cairo into PNG files on a white ground.
// Each throws std::runtime_error if its file cannot be written.

#include <filesystem>
#include <string>

#include "cli/plot_run_files.hpp"
#include "sim/arm_kinematics.hpp"
#include "sim/world_def.hpp"

namespace herbert::cli {

/// The base's path over the world's floor plan, north up: rooms, wall and furniture footprints,
/// doorways, the home area, each can's first and last place, the robot at its start and end.
void plotBasePath(const world::WorldDef& world, const RunTrace& trace, const std::string& title,
                  const std::filesystem::path& out);

/// The fingertip centre's path in the arm's plane (x out from the robot's axis, z up from the
/// floor) over the logical workspace and the body's front edge (report figure 3-14).
void plotFingertipPath(const arm::ArmGeometry& arm, const RunTrace& trace, const std::string& title,
                       const std::filesystem::path& out);

/// For each drive wire, which module was in charge over the run, one colour per module (the
/// report's timing diagrams, figure 2-2, over a whole run); `end_s` closes the last row.
void plotTimeline(const ControlTimeline& control, double end_s, const std::string& title,
                  const std::filesystem::path& out);

}  // namespace herbert::cli
