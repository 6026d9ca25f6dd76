#pragma once
// `herbert ablate SCENARIO [--trials N] [--jobs J] [--out DIR]`: the batch intact and once per
// board switched off, and the table of remaining competence (batch/ablation.hpp).

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

namespace herbert::cli {

struct AblateOptions {
  std::string scenario_file;
  std::optional<std::int64_t> trials;  ///< per variant; unset = the experiment's, else 10
  int jobs = 1;
  std::string out_dir;  ///< empty = results/<scenario name>/ablate
};

CLI::App* addAblateCommand(CLI::App& app, AblateOptions& options);
int ablateCommand(const AblateOptions& options);

}  // namespace herbert::cli
