#pragma once
// `herbert merge OUT.sqlite DB...`: the shards of one batch (--shard i/n, one database each)
// joined into one database, as if the batch had run on one machine.

#include <string>
#include <vector>

namespace herbert::batch {

/// Writes every row of `inputs` into `out`, which must not exist. Throws ResultsDbError (bad
/// input) when an input is not a results database, when they hold different batches (scenario,
/// its file, seed or boards off), or when two hold the same trial; nothing is left at `out` then.
/// Returns the number of trials written.
std::size_t mergeDatabases(const std::string& out, const std::vector<std::string>& inputs);

}  // namespace herbert::batch
