#pragma once
// `herbert check FILE...`: validates robot (.urdf), world and scenario (.yaml/.yml) files.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace herbert::cli {

struct CheckOptions {
  std::vector<std::string> files;
};

/// Adds the `check` subcommand to `app`, filling `options` when it parses.
CLI::App* addCheckCommand(CLI::App& app, CheckOptions& options);

/// Checks every file, printing "FILE: ok" or "file:line: message"; returns the exit status.
int checkFiles(const CheckOptions& options);

}  // namespace herbert::cli
