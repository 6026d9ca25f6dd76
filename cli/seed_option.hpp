#pragma once
// The `--seed N` option every trial-running command takes.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>

namespace herbert::cli {

/// Adds `--seed` to `command`. CLI11 alone would wrap "-1" round to 2^64 - 1 and saturate
/// larger numbers; a seed must be exact, so anything but a whole number 0..2^64-1 is a usage error.
void addSeedOption(CLI::App& command, std::optional<std::uint64_t>& seed);

}  // namespace herbert::cli
