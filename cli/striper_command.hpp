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
  double at_s = 1.1;                  ///< simulated time; the picture is of the last sweep ended by then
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

/// Runs the trial (its colony or its script, as `herbert run` does) to `at_s` with the striper on,
/// and takes its last complete sweep. Throws InputError for bad input and when no sweep has ended
/// by `at_s`, std::runtime_error if the physics diverges.
StriperSnapshot striperSnapshot(const std::string& scenario_file, std::optional<std::uint64_t> seed, double at_s);

/// When the first sweep of a striper ends (its last deflection).
double firstSweepEnd_s(const sensors::StriperDef& def);

/// {"disparity": 32 rows of 256 (255 = no return), "can": null or {"x", "y", "disparity"},
///  "candidates": [...]}: the last disparity image and the LOVP report.
nlohmann::json striperJson(const vision::DisparityImage& image, const vision::CanReport& report);

/// The 512 x 512 picture of a snapshot (four 256 x 256 panels).
render::RgbImage striperPicture(const StriperSnapshot& snapshot);

}  // namespace herbert::cli
