#include "cli/ablate_command.hpp"

#include <filesystem>
#include <iostream>

#include "batch/ablation.hpp"
#include "cli/batch_command.hpp"
#include "cli/exit_status.hpp"
#include "cli/scenario_input.hpp"

namespace herbert::cli {

namespace fs = std::filesystem;

CLI::App* addAblateCommand(CLI::App& app, AblateOptions& options) {
  CLI::App* ablate = app.add_subcommand("ablate", "Run the batch intact and with each board of the colony switched off; table of remaining competence");
  ablate->add_option("SCENARIO", options.scenario_file, "A colony scenario (scenarios/*.yaml)")->required();
  ablate->add_option("--trials", options.trials, "Trials per variant (default: the scenario's experiment trials, else 10)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1000000}));
  ablate->add_option("--jobs", options.jobs, "Worker processes at once (default 1)")->check(CLI::Range(1, 1024));
  ablate->add_option("--out", options.out_dir, "Results directory: DIR/intact, DIR/off-<board> (default: results/<scenario name>/ablate)");
  ablate->footer("Exit status: 0 ran, 2 bad input or usage (a scripted scenario, or DIR already holds these batches), 1 internal error.");
  return ablate;
}

int ablateCommand(const AblateOptions& options) {
  const auto def = loadScenarioOrSayWhy(options.scenario_file);
  if (!def) return kExitBadInput;
  if (def->controller.kind != scenario::ControllerKind::Colony) {
    std::cerr << options.scenario_file << ": herbert ablate switches the colony's boards off; this scenario is driven by its script\n";
    return kExitBadInput;
  }
  batch::BatchPlan plan;
  plan.trials = options.trials.value_or(def->experiment.trials.value_or(batch::kDefaultTrials));
  plan.jobs = options.jobs;
  plan.out_dir = options.out_dir.empty() ? fs::path("results") / def->name / "ablate" : fs::path(options.out_dir);
  plan.wall_limit_s = batch::defaultWallLimitS(*def);
  try {
    std::cout << batch::ablationTable(def->name, batch::runAblation(plan, *def));
  } catch (const batch::ResultsDbError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  }
  return kExitRan;
}

}  // namespace herbert::cli
