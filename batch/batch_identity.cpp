#include "batch/batch_identity.hpp"

#include <xxhash.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace herbert::batch {
namespace {

std::string fileDigest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read to fingerprint the batch");
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(XXH3_64bits(bytes.data(), bytes.size())));
  return hex;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text = "[";
  for (const auto& n : names) text += (text.size() > 1 ? ", " : "") + n;
  return text + "]";
}

}  // namespace

BatchIdentity identityOf(const scenario::ScenarioDef& def, const std::vector<std::string>& extra_boards_off) {
  return {.scenario = def.name,
          .scenario_file = def.file,
          .scenario_digest = fileDigest(def.file),
          .seed = def.seed,
          .boards_off = extra_boards_off,
          .experiment = def.experiment};
}

std::optional<std::string> mismatch(const BatchIdentity& wanted, const BatchIdentity& found) {
  if (found.scenario != wanted.scenario)
    return "holds scenario '" + found.scenario + "', not '" + wanted.scenario + "'";
  if (found.scenario_digest != wanted.scenario_digest)
    return "holds scenario '" + found.scenario + "' from a different file (digest " + found.scenario_digest +
           ", not " + wanted.scenario_digest + ")";
  if (found.seed != wanted.seed)
    return "holds seed " + std::to_string(found.seed) + ", not " + std::to_string(wanted.seed);
  if (found.boards_off != wanted.boards_off)
    return "holds boards off " + joined(found.boards_off) + ", not " + joined(wanted.boards_off);
  return std::nullopt;
}

std::string experimentJson(const scenario::ExperimentDef& experiment) {
  nlohmann::ordered_json json = nlohmann::ordered_json::object();
  if (experiment.trials) json["trials"] = *experiment.trials;
  if (experiment.report)
    json["report"] = {{"rate", experiment.report->rate}, {"trials", experiment.report->trials}, {"source", experiment.report->source}};
  if (experiment.baseline)
    json["baseline"] = {{"successes", experiment.baseline->successes}, {"trials", experiment.baseline->trials}};
  if (experiment.min_rate_for_regression) json["min_rate_for_regression"] = *experiment.min_rate_for_regression;
  if (experiment.path_spread_m) json["path_spread_m"] = *experiment.path_spread_m;
  return json.dump();
}

scenario::ExperimentDef experimentFromJson(const std::string& text) {
  const auto json = nlohmann::json::parse(text);
  scenario::ExperimentDef experiment;
  if (json.contains("trials")) experiment.trials = json["trials"].get<std::int64_t>();
  if (json.contains("report")) {
    const auto& r = json["report"];
    experiment.report = scenario::ReportFigure{r.at("rate").get<double>(), r.at("trials").get<std::int64_t>(), r.at("source").get<std::string>()};
  }
  if (json.contains("baseline")) {
    const auto& b = json["baseline"];
    experiment.baseline = scenario::Baseline{b.at("successes").get<std::int64_t>(), b.at("trials").get<std::int64_t>()};
  }
  if (json.contains("min_rate_for_regression")) experiment.min_rate_for_regression = json["min_rate_for_regression"].get<double>();
  if (json.contains("path_spread_m")) experiment.path_spread_m = json["path_spread_m"].get<double>();
  return experiment;
}

}  // namespace herbert::batch
