#pragma once
// `herbert ablate SCENARIO`: the batch once with the colony intact and once with each of its
// boards switched off (report 2.3: the shutdown switch of one board), to measure how much
// competence remains when one agent fails (report 1, 3.3: the robot should keep working at a
// lower level).

#include <string>
#include <vector>

#include "batch/batch_runner.hpp"

namespace herbert::batch {

struct AblationRow {
  std::string board_off;  ///< "" for the intact colony
  BatchSummary summary;
};

/// Herbert's boards (controller/herbert_wiring.hpp) the scenario does not already switch off.
std::vector<std::string> boardsToAblate(const scenario::ScenarioDef& def);

/// Runs `plan` intact into plan.out_dir/intact, then with each board off into
/// plan.out_dir/off-<board>; the first row is the intact colony.
std::vector<AblationRow> runAblation(const BatchPlan& plan, const scenario::ScenarioDef& def);

/// | board off | trials | successes | rate | 95% interval | relative to intact |
std::string ablationTable(const std::string& scenario, const std::vector<AblationRow>& rows);

}  // namespace herbert::batch
