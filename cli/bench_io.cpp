#include "cli/bench_io.hpp"

#include <iostream>
#include <stdexcept>

#include "cli/scenario_input.hpp"

namespace herbert::cli {

std::optional<BenchInputs> openBenchInputs(const std::string& scenario_file, const std::string& json_file) {
  auto def = loadScenarioOrSayWhy(scenario_file);
  if (!def) return std::nullopt;
  BenchInputs inputs{std::move(*def), nullptr};
  if (!json_file.empty() && json_file != "-") {
    try {
      inputs.json_file = std::make_unique<AtomicFile>(json_file);
    } catch (const std::runtime_error& e) {
      std::cerr << json_file << ": cannot be written: " << e.what() << '\n';
      return std::nullopt;
    }
  }
  return inputs;
}

void writeBenchResults(BenchInputs& inputs, const std::string& json_option, const std::string& table,
                       const std::string& json) {
  const bool json_to_stdout = json_option == "-";
  (json_to_stdout ? std::cerr : std::cout) << table;
  if (json_to_stdout) std::cout << json << '\n';
  if (inputs.json_file) {
    inputs.json_file->stream() << json << '\n';
    inputs.json_file->commit();
  }
}

}  // namespace herbert::cli
