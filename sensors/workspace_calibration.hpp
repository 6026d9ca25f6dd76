#pragma once
// Measures where the arm's workspace lies in the striper's image (report 4.3: the space tables
// of ALIGN and APPROACH were "calibrated by placing a vertical post" in the workspace). The
// post here is geometric: the vertical line in the arm's plane at the workspace's centre, near
// and far boundaries (sim/arm_kinematics.hpp); each deflection's sheet meets it at one point,
// and the pixel at which the camera sees that point gives the scan line and the disparity.

#include "controller/striper_calibration.hpp"
#include "sensors/striper.hpp"

namespace herbert::sensors {

/// The calibration of `striper` on the robot of `sim`, as it stands now (call before the first
/// step: only the robot's own frames matter, not where it stands).
controller::StriperCalibration calibrateWorkspace(const Simulation& sim, const LightStriper& striper);

}  // namespace herbert::sensors
