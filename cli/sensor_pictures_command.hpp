#pragma once
// `herbert sensor-pictures [--out DIR] [--unit-seed N]`: draws the report's sensor figures from
// the simulated sensors, as PNG files:
//   ring_perimeter.png  the IR rings' detection perimeter for a white 8.5x11" sheet (figure 5-3)
//   crossed_ir.png      the crossed IRs' detection regions for a can at three hand heights (3-5)
//   compass_north.png   perceived north over the office floor (figure 5-4)

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

namespace herbert::cli {

struct SensorPicturesOptions {
  std::string out_dir = "results/sensor-pictures";
  std::uint64_t unit_seed = 1;  ///< which robot unit's calibration is drawn
  std::string robot_file = "models/herbert.urdf";
  std::string world_file = "worlds/office.yaml";
};

CLI::App* addSensorPicturesCommand(CLI::App& app, SensorPicturesOptions& options);

/// Draws the three pictures into the output directory; returns the exit status.
int drawSensorPictures(const SensorPicturesOptions& options);

}  // namespace herbert::cli
