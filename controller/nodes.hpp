#pragma once
// Arbitration nodes (report 2.1, figure 2-2). Each is stepped once per instant with the packets
// that arrive on its inputs at that instant (at most one per input) and returns the packet it puts
// on its output, if any. A dominant packet switches the node for its time constant (a
// retriggerable monostable, "slightly longer than the standard interpacket time", 2.3); when no
// further dominant packet comes within it, the node switches back and the inferior stream's next
// packet passes through unaltered. Nothing of the inferior stream is latched while switched, so
// there is no lock-out (figure 2-6b): the inferior module is still sending when the dominant
// relinquishes control.

#include <optional>

#include "controller/monostable.hpp"
#include "controller/packet.hpp"
#include "controller/time.hpp"

namespace herbert::controller {

/// Suppressor node (circle "S"): the dominant input, coming into the side, replaces the inferior
/// one. While switched, dominant packets pass and inferior packets are dropped; otherwise inferior
/// packets pass. A dominant and an inferior packet at the same instant: the dominant wins.
class SuppressorNode {
 public:
  /// `hold_ns` > 0: how long the node stays switched after the last dominant packet.
  explicit SuppressorNode(TimeNs hold_ns) : switched_(hold_ns) {}

  std::optional<Packet> step(TimeNs now_ns, const std::optional<Packet>& inferior,
                             const std::optional<Packet>& dominant);

  /// Whether the node is switched to the dominant input at `now_ns`.
  bool switched(TimeNs now_ns) const { return switched_.isSet(now_ns); }

 private:
  Monostable switched_;
};

/// Inhibitor node (circle "I"): a dominant packet blocks the inferior output for the time constant
/// and passes nothing itself. Herbert used inhibition only inside modules (the applicability gate,
/// 2.1); the node is here for wirings that want it.
class InhibitorNode {
 public:
  /// `hold_ns` > 0: how long the output stays blocked after the last dominant packet.
  explicit InhibitorNode(TimeNs hold_ns) : blocked_(hold_ns) {}

  std::optional<Packet> step(TimeNs now_ns, const std::optional<Packet>& inferior,
                             const std::optional<Packet>& dominant);

  /// Whether the output is blocked at `now_ns`.
  bool blocked(TimeNs now_ns) const { return blocked_.isSet(now_ns); }

 private:
  Monostable blocked_;
};

}  // namespace herbert::controller
