#pragma once
// `herbert striper-image SCENARIO [--seed N] [--at T] --out FILE.png`: one light-striper sweep
// of a scenario, run through the LOVP chain and drawn as figures 4-6, 4-10 and 4-11 do: the
// camera's view, the disparity image stretched 8 times vertically, the binary image with the
// can tops and sides found, and the disparity image with the chosen can underlined.
// Also the JSON the `herbert sense` command gives under its "striper" key.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "controller/vision/can_report.hpp"
#include "controller/vision/lovp_chain.hpp"
#include "render/frame.hpp"
#include "render/png_image.hpp"
#include "sensors/striper.hpp"

namespace herbert::cli {

struct StriperImageOptions {
  std::string scenario_file;
  std::optional<std::uint64_t> seed;  ///< unset = the scenario's own seed
  double at_s = 1.1;                  ///< simulated time at which the sweep ends
  std::string out_file;
};

CLI::App* addStriperImageCommand(CLI::App& app, StriperImageOptions& options);
int striperImage(const StriperImageOptions& options);

/// One sweep of a scenario and what the vision processors made of it.
struct StriperSnapshot {
  sensors::StriperSweep sweep;
  vision::CanReport report;
  std::array<vision::LovpLine, vision::kDeflections> lines;  ///< as they left the chain
  render::Frame camera_view;  ///< colour, from the striper camera at the sweep's end
};

/// Runs the scenario's script with the striper on so that a sweep ends at `at_s` (its first
/// deflection 31/32 of a sweep period earlier, or at 0). Throws InputError for bad input.
StriperSnapshot striperSnapshot(const std::string& scenario_file, std::optional<std::uint64_t> seed, double at_s);

/// {"disparity": 32 rows of 256 (255 = no return), "can": null or {"x", "y", "disparity"},
///  "candidates": [...]}: the last disparity image and the LOVP report.
nlohmann::json striperJson(const vision::DisparityImage& image, const vision::CanReport& report);

/// The 512 x 512 picture of a snapshot (four 256 x 256 panels).
render::RgbImage striperPicture(const StriperSnapshot& snapshot);

}  // namespace herbert::cli
