#pragma once
// What the report tests share: the small batch they draw and film, and counting a PNG's pixels.

#include <filesystem>
#include <string>

#include "tests/cli/png_pixels.hpp"
#include "tests/cli/run_herbert.hpp"

namespace herbert::test_support {

/// Four 2 s scripted trials in the lab, about half failing (tests/data/report/reach.yaml).
inline constexpr const char* kReachScenario = "tests/data/report/reach.yaml";
inline constexpr int kReachTrials = 4;

/// `herbert batch kReachScenario --trials kReachTrials --jobs 2 --keep-traces --out DIR`.
CliRun reachBatch(const std::filesystem::path& dir);


}  // namespace herbert::test_support
