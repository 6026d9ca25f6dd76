#include "controller/nodes.hpp"

namespace herbert::controller {

std::optional<Packet> SuppressorNode::step(TimeNs now_ns, const std::optional<Packet>& inferior,
                                           const std::optional<Packet>& dominant) {
  if (dominant) {
    switched_.trigger(now_ns);
    return dominant;
  }
  if (inferior && !switched_.isSet(now_ns)) return inferior;
  return std::nullopt;
}

std::optional<Packet> InhibitorNode::step(TimeNs now_ns, const std::optional<Packet>& inferior,
                                          const std::optional<Packet>& dominant) {
  if (dominant) blocked_.trigger(now_ns);
  if (inferior && !blocked_.isSet(now_ns)) return inferior;
  return std::nullopt;
}

}  // namespace herbert::controller
