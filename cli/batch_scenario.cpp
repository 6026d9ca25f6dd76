#include "cli/batch_scenario.hpp"

#include "batch/batch_identity.hpp"
#include "sim/input_error.hpp"

namespace herbert::cli {

BatchOnDisk readBatch(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / "results.sqlite";
  if (!std::filesystem::exists(path))
    throw batch::ResultsDbError(path.string() + ": no such file (is " + dir.string() + " a batch's --out?)");
  const batch::ResultsDb db(path.string(), batch::ResultsDb::Mode::ReadOnly);
  const auto identity = db.identity();
  if (!identity) throw batch::ResultsDbError(path.string() + ": holds no batch");
  return {dir, *identity, db.records()};
}

scenario::ScenarioDef batchScenario(const BatchOnDisk& batch) {
  const std::string& file = batch.identity.scenario_file;
  if (!std::filesystem::exists(file))
    throw InputError(file, 0, "the scenario of the batch in " + batch.dir.string() + " is gone (it is read from where the batch read it)");
  scenario::ScenarioDef def = scenario::loadScenario(file);
  if (const auto why = batch::mismatch(batch::identityOf(def, batch.identity.boards_off), batch.identity))
    throw InputError(file, 0, "changed since the batch in " + batch.dir.string() + " ran (the database " + *why + ")");
  const auto& off = batch.identity.boards_off;
  def.controller.boards_off.insert(def.controller.boards_off.end(), off.begin(), off.end());
  return def;
}

}  // namespace herbert::cli
