#include "batch/merge.hpp"

#include <filesystem>
#include <map>

#include "batch/results_db.hpp"

namespace herbert::batch {

namespace fs = std::filesystem;

std::size_t mergeDatabases(const std::string& out, const std::vector<std::string>& inputs) {
  if (fs::exists(out)) throw ResultsDbError(out + ": already exists; merge writes a new database");
  std::optional<BatchIdentity> identity;
  std::map<std::int64_t, std::pair<TrialRecord, std::string>> rows;  // by index, with its file
  for (const auto& input : inputs) {
    if (!fs::exists(input)) throw ResultsDbError(input + ": no such file");
    const ResultsDb db(input, ResultsDb::Mode::ReadOnly);
    const auto found = db.identity();
    if (!found) throw ResultsDbError(input + ": holds no batch");
    if (!identity) identity = found;
    if (const auto why = mismatch(*identity, *found))
      throw ResultsDbError(input + ": " + *why + " (as " + inputs.front() + " does)");
    for (auto& record : db.records()) {
      const auto [at, fresh] = rows.try_emplace(record.index, record, input);
      if (!fresh)
        throw ResultsDbError(input + ": trial " + std::to_string(record.index) + " is also in " + at->second.second);
    }
  }
  // Written under a temporary name and renamed, so a failure leaves no half-merged database.
  const std::string temporary = out + ".partial";
  fs::remove(temporary);
  {
    ResultsDb db(temporary, ResultsDb::Mode::ReadWrite);
    db.setIdentity(*identity, Shard{});
    for (const auto& [index, row] : rows) db.insert(row.first);
  }
  fs::rename(temporary, out);
  return rows.size();
}

}  // namespace herbert::batch
