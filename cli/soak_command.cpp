#include "cli/soak_command.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/exit_status.hpp"
#include "cli/scenario_input.hpp"
#include "cli/seed_option.hpp"
#include "sim/atomic_file.hpp"

namespace herbert::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

/// The most simulated hours one soak may be asked for (chosen: a year).
constexpr double kMaxSimHours = 24.0 * 365.0;

/// A CSV field (RFC 4180): in quotes, with each quote doubled.
std::string csvQuoted(const std::string& text) {
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + '"';
}

ordered_json toJson(const std::string& scenario, std::uint64_t first_seed, double max_growth_mib,
                    const batch::SoakVerdict& v, std::size_t trials) {
  return {{"scenario", scenario},
          {"first_seed", first_seed},
          {"trials", trials},
          {"sim_hours", v.sim_hours},
          {"outcomes", v.outcomes},
          {"physics_errors", v.physics_errors},
          {"nonfinite_values", v.nonfinite_values},
          {"first_resident_mib", v.first_resident_mib},
          {"last_resident_mib", v.last_resident_mib},
          {"max_resident_mib", v.max_resident_mib},
          {"growth_mib", v.growth_mib},
          {"max_growth_mib", max_growth_mib},
          {"passed", v.passed},
          {"verdict", v.why}};
}

}  // namespace

CLI::App* addSoakCommand(CLI::App& app, SoakOptions& options) {
  CLI::App* soak = app.add_subcommand("soak", "Run a scenario's trials back to back in one process for H simulated hours; "
                                              "check for physics errors, non-finite values and memory growth");
  soak->add_option("SCENARIO", options.scenario_file, "Scenario file (scenarios/*.yaml)")->required();
  soak->add_option("--sim-hours", options.sim_hours, "Simulated hours to run, over as many trials as that takes (default 1)")
      ->check(CLI::Range(1e-6, kMaxSimHours));
  addSeedOption(*soak, options.seed);
  soak->add_option("--out", options.out_dir, "Results directory (default: results/<scenario name>/soak)");
  soak->add_option("--max-growth-mib", options.max_growth_mib,
                   "Resident memory the process may gain after its first trial (default 16)")
      ->check(CLI::NonNegativeNumber);
  soak->footer("Trial k runs seed S + k. DIR/soak.csv gets a row as each trial ends (trial, seed, outcome, simulated s, "
               "trace frames checked, non-finite values, resident MiB); DIR/soak.json the verdict. Exit status: 0 passed, 3 a physics error, "
               "a non-finite value or memory growth, 2 bad input or usage, 1 internal error.");
  return soak;
}

int soakCommand(const SoakOptions& options) {
  const auto loaded = loadScenarioOrSayWhy(options.scenario_file);
  if (!loaded) return kExitBadInput;
  const scenario::ScenarioDef& def = *loaded;
  const std::uint64_t first_seed = options.seed.value_or(def.seed);
  const fs::path out = options.out_dir.empty() ? fs::path("results") / def.name / "soak" : fs::path(options.out_dir);
  fs::create_directories(out);
  // Each row is written whole and flushed as its trial ends: a killed soak keeps what it ran.
  std::ofstream csv(out / "soak.csv", std::ios::trunc);
  if (!csv) {
    std::cerr << "herbert soak: cannot write " << (out / "soak.csv").string() << '\n';
    return kExitInternalError;
  }
  csv << "trial,seed,outcome,sim_time_s,frames,nonfinite_values,resident_mib,reason\n" << std::flush;
  const auto trials = batch::runSoak(def, first_seed, options.sim_hours, [&](const batch::SoakTrial& t) {
    csv << t.index << ',' << t.seed << ',' << toString(t.outcome) << ',' << std::setprecision(10) << t.sim_time_s << ',' << t.frames << ','
        << t.nonfinite_values << ',' << std::setprecision(6) << t.resident_mib << ',' << csvQuoted(t.reason) << '\n'
        << std::flush;
  });
  if (!csv) {
    std::cerr << "herbert soak: writing " << (out / "soak.csv").string() << " failed\n";
    return kExitInternalError;
  }
  const batch::SoakVerdict v = batch::judgeSoak(trials, options.max_growth_mib);
  AtomicFile json((out / "soak.json").string());
  json.stream() << toJson(def.name, first_seed, options.max_growth_mib, v, trials.size()).dump(2) << '\n';
  json.commit();
  std::cout << std::fixed << std::setprecision(3) << def.name << ": " << trials.size() << " trials, " << v.sim_hours
            << " simulated h; " << (v.passed ? "passed: " : "FAILED: ") << v.why << "; resident " << std::setprecision(1)
            << v.first_resident_mib << " -> " << v.last_resident_mib << " MiB (max " << v.max_resident_mib << ") -> "
            << out.string() << '\n';
  return v.passed ? kExitRan : kExitSoakFailed;
}

}  // namespace herbert::cli
