#pragma once
// What the report tests share: the small batch they draw and film, and counting a PNG's pixels.

#include <filesystem>
#include <string>

#include "tests/cli/run_herbert.hpp"

namespace herbert::test_support {

/// Four 2 s scripted trials in the lab, about half failing (tests/data/report/reach.yaml).
inline constexpr const char* kReachScenario = "tests/data/report/reach.yaml";
inline constexpr int kReachTrials = 4;

/// `herbert batch kReachScenario --trials kReachTrials --jobs 2 --keep-traces --out DIR`.
CliRun reachBatch(const std::filesystem::path& dir);

/// A PNG's pixels as 8-bit r, g, b; the count of those for which `keep(r, g, b)` holds.
int countPixels(const std::filesystem::path& png, bool (*keep)(int r, int g, int b));

}  // namespace herbert::test_support
