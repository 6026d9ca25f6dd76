#pragma once
// The trace of who is in charge, one per colony tick, as plain data: for every wire that drives
// an actuator resource, which module's packet won through the last suppressor and is now acted
// on; and which modules have their gate open. Names come from Colony::wiring().

#include <optional>
#include <vector>

#include "controller/ids.hpp"
#include "controller/time.hpp"
#include "controller/wiring.hpp"

namespace herbert::controller {

/// Who commands one final wire of a resource (two entries for a split bundle: open and close).
struct WireWinner {
  Resource resource = Resource::Translate;
  WireId wire{};
  std::optional<ModuleId> module{};  ///< sender of its valid packet; empty = none, the default applies
};

struct Trace {
  TimeNs time_ns = 0;
  std::vector<WireWinner> winners{};  ///< per drive wire, in drive declaration order
  std::vector<ModuleId> active{};     ///< modules whose gate was open on their last run, by id
};

}  // namespace herbert::controller
