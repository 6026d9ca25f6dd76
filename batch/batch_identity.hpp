#pragma once
// What makes two sets of trials parts of the same batch: the scenario (its name and the bytes of
// its file), its seed and the boards switched off beyond the scenario's own. A database records
// it, so --resume and herbert merge refuse to mix batches, and herbert report can read the
// experiment's figure without the scenario file.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/scenario_def.hpp"

namespace herbert::batch {

/// Trials with index k mod count == index belong to the shard (--shard i/n, MPI ranks).
struct Shard {
  std::int64_t index = 0;
  std::int64_t count = 1;
  bool holds(std::int64_t k) const { return k % count == index; }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
  bool operator==(const Shard&) const = default;
};

struct BatchIdentity {
  std::string scenario;         ///< the scenario's name
  std::string scenario_file;    ///< where it was loaded from (shown, not compared)
  std::string scenario_digest;  ///< 16 hex digits: XXH3-64 of the scenario file's bytes
  std::uint64_t seed = 0;       ///< the scenario's seed; trial k runs trialSeed(seed, k)
  std::vector<std::string> boards_off;  ///< switched off beyond the scenario's own (herbert ablate)
  scenario::ExperimentDef experiment;   ///< as the file gave it when the batch began
};

/// The identity of a batch of `def` with `extra_boards_off`; reads the scenario file's bytes.
BatchIdentity identityOf(const scenario::ScenarioDef& def, const std::vector<std::string>& extra_boards_off);

/// Why `found` (a database's) is not the batch `wanted`; nullopt when it is.
std::optional<std::string> mismatch(const BatchIdentity& wanted, const BatchIdentity& found);

/// The experiment block as JSON text and back (a results database's meta table).
std::string experimentJson(const scenario::ExperimentDef& experiment);
scenario::ExperimentDef experimentFromJson(const std::string& text);

}  // namespace herbert::batch
