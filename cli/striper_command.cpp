#include "cli/striper_command.hpp"


#include <algorithm>
#include <iostream>

#include "cli/exit_status.hpp"
#include "cli/seed_option.hpp"
#include "sim/input_error.hpp"
#include "sim/robot_description.hpp"
#include "sim/scenario_def.hpp"
#include "sim/simulation.hpp"
#include "sim/trial.hpp"
#include "sim/trial_loop.hpp"
#include "sim/world_def.hpp"

namespace herbert::cli {
namespace {

using vision::kDeflections;
using vision::kNoReturn;
using vision::kScanLines;
using vision::kVerticalStretch;

constexpr int kPanel = 256;  ///< panel side, px: 256 scan lines by 32 deflections x 8

/// Grey level of a raw disparity (figure 4-6): no return white, the closer the darker.
std::uint8_t grey(std::uint8_t disparity) {
  return disparity == kNoReturn ? 255 : static_cast<std::uint8_t>(230 - disparity * 200 / 254);
}

render::RgbImage disparityPanel(const vision::DisparityImage& image) {
  render::RgbImage panel(kPanel, kPanel);
  for (int y = 0; y < kDeflections * kVerticalStretch; ++y)
    for (int x = 0; x < kScanLines; ++x) {
      const std::uint8_t g = grey(image.disparity[static_cast<std::size_t>(y / kVerticalStretch)][static_cast<std::size_t>(x)]);
      panel.set(x, y, g, g, g);
    }
  return panel;
}

}  // namespace

CLI::App* addStriperImageCommand(CLI::App& app, StriperImageOptions& options) {
  CLI::App* cmd = app.add_subcommand("striper-image", "Draw one light-striper sweep and the cans the LOVPs find (PNG)");
  cmd->add_option("SCENARIO", options.scenario_file, "Scenario file (scenarios/*.yaml)")->required();
  addSeedOption(*cmd, options.seed);
  cmd->add_option("--at", options.at_s, "Simulated time (s): the picture is of the last sweep that has ended by then (default 1.1, the first)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", options.out_file, "PNG file to write")->required();
  cmd->footer("Panels: camera view | disparity (fig 4-6) / binary, tops blue, sides red | chosen can green (figs 4-10, 4-11).");
  return cmd;
}

StriperSnapshot striperSnapshot(const std::string& scenario_file, std::optional<std::uint64_t> seed, double at_s) {
  const scenario::ScenarioDef def = scenario::loadScenario(scenario_file);
  TrialLoop loop(def, seed.value_or(def.seed), TrialLoop::Striper::Always);
  loop.runTo(at_s);
  sensors::LightStriper& striper = *loop.striper();
  if (!striper.lastSweep() || !loop.lastCan())
    throw InputError(def.file, 0,
                     "no light-striper sweep has ended by t=" + std::to_string(at_s) + " s (the first ends at " +
                         std::to_string(firstSweepEnd_s(striper.def())) + " s)");
  StriperSnapshot snap;
  snap.sweep = *striper.lastSweep();
  snap.report = *loop.lastCan();
  snap.lines = loop.lovpLines();
  snap.camera_view = striper.cameraView(loop.sim());
  return snap;
}

double firstSweepEnd_s(const sensors::StriperDef& def) {
  return def.phase_s + def.sweep_period_s * (kDeflections - 1) / kDeflections;
}

nlohmann::json striperJson(const vision::DisparityImage& image, const vision::CanReport& report) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : image.disparity) rows.push_back(std::vector<int>(row.begin(), row.end()));
  nlohmann::json candidates = nlohmann::json::array();
  for (const vision::CanCandidate& c : report.candidates)
    candidates.push_back({{"top_y", c.top_row}, {"bottom_y", c.bottom_row}, {"left_x", c.left_x},
                          {"right_x", c.right_x}, {"aspect", c.aspect}, {"disparity", c.disparity}});
  nlohmann::json can = nullptr;
  if (report.seen) can = {{"x", report.x}, {"y", report.y}, {"disparity", report.disparity}};
  return {{"sweep", image.sweep}, {"no_return", kNoReturn}, {"disparity", rows}, {"can", can},
          {"candidates", candidates}, {"chosen", report.chosen}};
}

render::RgbImage striperPicture(const StriperSnapshot& snap) {
  render::RgbImage picture(2 * kPanel, 2 * kPanel);
  // Top left: the camera's view, rows flipped to the picture's top-down order.
  render::RgbImage view(kPanel, kPanel);
  const render::Frame& f = snap.camera_view;
  for (int r = 0; r < std::min(f.height_px, kPanel); ++r)
    for (int c = 0; c < std::min(f.width_px, kPanel); ++c) {
      const std::size_t i = f.index(c, r) * 3;
      view.set(c, kPanel - 1 - r, f.colour_rgb[i], f.colour_rgb[i + 1], f.colour_rgb[i + 2]);
    }
  picture.paste(view, 0, 0);
  const render::RgbImage disparity = disparityPanel(snap.sweep.image);
  picture.paste(disparity, kPanel, 0);
  // Bottom left: binary image after thinning, tops and sides (figure 4-10).
  render::RgbImage marks(kPanel, kPanel);
  for (int y = 0; y < kPanel; ++y)
    for (int x = 0; x < kScanLines; ++x) {
      const vision::LovpLine& line = snap.lines[static_cast<std::size_t>(y / kVerticalStretch)];
      const auto m = line.marks[static_cast<std::size_t>(x)];
      if (m & vision::kMarkSide) marks.set(x, y, 200, 20, 20);
      else if (m & vision::kMarkTop) marks.set(x, y, 30, 60, 200);
      else if (line.binary[static_cast<std::size_t>(x)]) marks.set(x, y, 170, 170, 170);
    }
  picture.paste(marks, 0, kPanel);
  // Bottom right: the disparity image, the chosen can underlined, other candidates arched over.
  render::RgbImage chosen = disparity;
  for (std::size_t k = 0; k < snap.report.candidates.size(); ++k) {
    const vision::CanCandidate& c = snap.report.candidates[k];
    if (static_cast<int>(k) == snap.report.chosen) {
      const int y = (c.bottom_row + 1) * kVerticalStretch;
      for (int t = 0; t < 3; ++t)
        for (int x = c.left_x; x <= c.right_x; ++x) chosen.set(x, y + t, 20, 170, 40);
    } else {
      const int top = c.top_row * kVerticalStretch - 3;
      for (int x = c.left_x; x <= c.right_x; ++x) chosen.set(x, top, 230, 120, 0);
      for (int y = top; y < top + 6; ++y) {
        chosen.set(c.left_x, y, 230, 120, 0);
        chosen.set(c.right_x, y, 230, 120, 0);
      }
    }
  }
  picture.paste(chosen, kPanel, kPanel);
  return picture;
}

int striperImage(const StriperImageOptions& options) {
  StriperSnapshot snap;
  try {
    snap = striperSnapshot(options.scenario_file, options.seed, options.at_s);
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  }
  render::writePng(striperPicture(snap), options.out_file);
  std::cout << options.out_file << ": ";
  if (snap.report.seen)
    std::cout << "can at (" << snap.report.x << ", " << snap.report.y << ", " << snap.report.disparity << ")";
  else
    std::cout << "no can";
  std::cout << ", " << snap.report.candidates.size() << " candidate(s)\n";
  return kExitRan;
}

}  // namespace herbert::cli
