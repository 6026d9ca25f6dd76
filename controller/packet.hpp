#pragma once
// A packet: one discrete sample of a conceptually continuous signal (report 2.1).

#include <optional>

#include "controller/ids.hpp"
#include "controller/time.hpp"
#include "controller/value.hpp"

namespace herbert::controller {

/// One packet on a wire. It carries its origin so that whoever reads it downstream, through any
/// number of nodes, can tell which module's command it is (the trace of who is in charge).
struct Packet {
  Value value{};
  TimeNs sent_ns = 0;                ///< when its sender emitted it
  std::optional<ModuleId> sender{};  ///< the module that sent it; empty for a sensor reading
};

}  // namespace herbert::controller
