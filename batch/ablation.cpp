#include "batch/ablation.hpp"

#include <algorithm>
#include <iostream>

#include "batch/experiment_report.hpp"
#include "controller/herbert_wiring.hpp"

namespace herbert::batch {

std::vector<std::string> boardsToAblate(const scenario::ScenarioDef& def) {
  std::vector<std::string> boards;
  const auto& already_off = def.controller.boards_off;
  for (const auto& board : controller::herbertWiring().boards)
    if (std::find(already_off.begin(), already_off.end(), board.name) == already_off.end()) boards.push_back(board.name);
  return boards;
}

std::vector<AblationRow> runAblation(const BatchPlan& plan, const scenario::ScenarioDef& def) {
  std::vector<std::string> variants = {""};
  for (auto& board : boardsToAblate(def)) variants.push_back(std::move(board));
  std::vector<AblationRow> rows;
  for (const auto& board : variants) {
    BatchPlan variant = plan;
    variant.out_dir = plan.out_dir / (board.empty() ? std::string("intact") : "off-" + board);
    if (!board.empty()) variant.boards_off.push_back(board);
    PreparedBatch batch = prepareBatch(variant, def);
    rows.push_back({board, summarize(runLocally(batch, variant, def))});
    std::cerr << summaryLine(board.empty() ? def.name + " intact" : def.name + " without " + board, rows.back().summary) << '\n';
  }
  return rows;
}

std::string ablationTable(const std::string& scenario, const std::vector<AblationRow>& rows) {
  std::string table = "Remaining competence of " + scenario + " with one board switched off\n\n"
                      "| board off | trials | successes | rate | 95% interval | relative to intact |\n"
                      "|---|---:|---:|---:|---|---:|\n";
  const double intact_rate = rows.empty() ? 0.0 : rows.front().summary.interval.rate;
  for (const auto& r : rows) {
    const auto& s = r.summary;
    // Relative competence is undefined when the intact colony never succeeds.
    const std::string relative = intact_rate > 0.0 ? fixed3(s.interval.rate / intact_rate) : "-";
    table += "| " + (r.board_off.empty() ? std::string("(none: intact)") : r.board_off) + " | " + std::to_string(s.trials) +
             " | " + std::to_string(s.successes) + " | " + fixed3(s.interval.rate) + " | [" + fixed3(s.interval.low) + ", " +
             fixed3(s.interval.high) + "] | " + relative + " |\n";
  }
  return table;
}

}  // namespace herbert::batch
