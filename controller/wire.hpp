#pragma once
// A wire (report 2.1): "the receiver of such a stream acts on the basis of a particular packet
// only until the next packet arrives". A packet is therefore valid until the next one replaces it
// or until it is older than the wire's staleness time, whichever comes first; a silent sender
// thus releases what it commanded. A failed (cut) wire delivers nothing.

#include <optional>

#include "controller/packet.hpp"
#include "controller/time.hpp"

namespace herbert::controller {

class Wire {
 public:
  /// `stale_ns` > 0: a packet sent at t is valid on [t, t + stale_ns).
  explicit Wire(TimeNs stale_ns);

  /// Puts `packet` on the wire. Returns false, and drops it, when the wire is failed.
  bool deliver(const Packet& packet);

  /// The latest valid packet at `now_ns`, or nothing (none yet, stale, or failed).
  std::optional<Packet> read(TimeNs now_ns) const;

  /// Cuts (true) or mends (false) the wire. Cutting forgets the packet it held; a mended wire
  /// carries only packets sent after it was mended.
  void setFailed(bool failed);
  bool failed() const { return failed_; }

  TimeNs staleNs() const { return stale_ns_; }

 private:
  TimeNs stale_ns_;
  bool failed_ = false;
  std::optional<Packet> latest_;
};

}  // namespace herbert::controller
