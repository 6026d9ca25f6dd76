#include "batch/trial_record.hpp"

#include <nlohmann/json.hpp>
#include <stdexcept>

namespace herbert::batch {

TrialRecord recordOf(const TrialTask& task, const TrialResult& result) {
  return {.index = task.index,
          .seed = task.seed,
          .outcome = std::string(toString(result.outcome)),
          .reason = result.reason,
          .sim_time_s = result.sim_time_s,
          .steps = result.steps,
          .trace_digest = result.trace_digest,
          .measures = result.measures,
          .wall_time_s = 0.0};
}

TrialRecord unfinished(const TrialTask& task, const char* outcome, std::string reason) {
  TrialRecord record;
  record.index = task.index;
  record.seed = task.seed;
  record.outcome = outcome;
  record.reason = std::move(reason);
  return record;
}

std::string toJsonLine(const TrialRecord& record) {
  nlohmann::ordered_json measures = nlohmann::ordered_json::array();
  for (const auto& m : record.measures) measures.push_back({{"name", m.name}, {"value", m.value}});
  const nlohmann::ordered_json json = {
      {"index", record.index},       {"seed", record.seed},   {"outcome", record.outcome},
      {"reason", record.reason},     {"sim_time_s", record.sim_time_s}, {"steps", record.steps},
      {"trace_digest", record.trace_digest}, {"measures", measures}, {"wall_time_s", record.wall_time_s},
  };
  return json.dump();
}

TrialRecord fromJsonLine(const std::string& line) {
  try {
    const auto json = nlohmann::json::parse(line);
    TrialRecord record;
    record.index = json.at("index").get<std::int64_t>();
    record.seed = json.at("seed").get<std::uint64_t>();
    record.outcome = json.at("outcome").get<std::string>();
    record.reason = json.at("reason").get<std::string>();
    record.sim_time_s = json.at("sim_time_s").get<double>();
    record.steps = json.at("steps").get<std::int64_t>();
    record.trace_digest = json.at("trace_digest").get<std::string>();
    for (const auto& m : json.at("measures")) record.measures.push_back({m.at("name").get<std::string>(), m.at("value").get<double>()});
    record.wall_time_s = json.at("wall_time_s").get<double>();
    return record;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("malformed trial record '" + line + "': " + e.what());
  }
}

}  // namespace herbert::batch
