#include "controller/wire.hpp"

#include <stdexcept>

namespace herbert::controller {

Wire::Wire(TimeNs stale_ns) : stale_ns_(stale_ns) {
  if (stale_ns <= 0) throw std::invalid_argument("a wire's staleness time must be positive");
}

bool Wire::deliver(const Packet& packet) {
  if (failed_) return false;
  latest_ = packet;
  return true;
}

std::optional<Packet> Wire::read(TimeNs now_ns) const {
  if (failed_ || !latest_ || now_ns - latest_->sent_ns >= stale_ns_) return std::nullopt;
  return latest_;
}

void Wire::setFailed(bool failed) {
  failed_ = failed;
  if (failed) latest_.reset();
}

}  // namespace herbert::controller
