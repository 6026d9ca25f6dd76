#pragma once
// The base's behaviors that serve the arm and the eyes (report 3.6, 4.3, figures 3-13, 4-15):
//
//   Swivel (3.6): FREEZE (no translation), LIMP (no rotation), TWIST (one crossed IR only for a
//          long time: a timed turn until both see the can), QUENCH (both IRs on recently, not
//          necessarily together: lock rotation; two monostables)
//   Seek   (4.3): ALIGN (space table: can left or right of the workspace's image slice: a brief
//          rotation pulse per scan), APPROACH (per-row near/far disparity window: advance or
//          retreat), STARE (can seen in the last two scans: hold the base; bored after a long
//          stare), TAIL (hand parked with the fingers closed: turn round)
//   Lock   (4.3): TUCK (the base advanced or retreated recently: freeze the arm), POINT (hand
//          not at home: no base motion)
//
// Ports: "translate" (BaseDrive), "rotate" (RotationWires), "arm" (ArmDirection).

#include <optional>
#include <vector>

#include "controller/module.hpp"
#include "controller/striper_calibration.hpp"
#include "controller/value.hpp"

namespace herbert::controller::base {

/// ALIGN's space table (4.3, figure 4-14): a can left of the workspace's slice of the image
/// turns the robot left, right of it right; inside the slice, or no can, nothing. The slice is
/// kAlignDeadZone lines either side of the scan line that sees the arm's plane on the can's
/// deflection at the can's disparity: the camera sits beside the arm, so that plane runs
/// slanted through the image (on one deflection, 50 lines apart at the workspace's near and far
/// boundaries), and the line is followed between the two posts of the calibration
/// (StriperCalibration::rows). A deflection that does not see both posts uses workspace_x.
std::optional<RotationWires> alignTable(const CanSighting& can, const StriperCalibration& calibration);

/// APPROACH's space table (4.3): only for a can within kApproachZone lines of the workspace, its
/// raw disparity against its row's window (StriperCalibration::rows): below the far boundary's
/// disparity (farther than the workspace) advance, Increase; above the near one's (nearer) retreat,
/// Decrease; in between, nothing. The report prints the rule as "if zA(s) < nearA then advance; if
/// zA(s) > farA then retreat", which, with z a depth, would drive the robot into near cans; the
/// sense of the surrounding text (bring the robot "within grasping distance") is kept instead.
std::optional<body::BaseDrive> approachTable(const CanSighting& can, const StriperCalibration& calibration);

/// Each level's modules, lowest priority first, on boards "swivel", "seek", "lock".
std::vector<ModuleDef> swivelModules();
std::vector<ModuleDef> seekModules(const StriperCalibration& calibration);
std::vector<ModuleDef> lockModules();

}  // namespace herbert::controller::base
