// Suppressor and inhibitor nodes as the timing diagrams of figures 2-2 and 2-6. Each diagram is a
// string with one character per 50 ms slot: a sender's letter where it emits a packet, '.' where
// nothing is sent or passed. The expected output strings are the report's semantics.

#include "controller/nodes.hpp"

#include <gtest/gtest.h>

#include <string>
#include <string_view>

namespace herbert::controller {
namespace {

constexpr TimeNs kSlot_ns = milliseconds(50);

/// Steps `node` once per slot with the packets the two streams emit there and returns, per slot,
/// the letter of the sender whose packet the node put on its output ('.' for none).
template <class Node>
std::string diagram(Node& node, std::string_view inferior, std::string_view dominant) {
  std::string out;
  for (std::size_t k = 0; k < inferior.size(); ++k) {
    const TimeNs t = static_cast<TimeNs>(k) * kSlot_ns;
    const auto packet = [t](char c) -> std::optional<Packet> {
      if (c == '.') return std::nullopt;
      return Packet{true, t, idOf<ModuleId>(static_cast<std::size_t>(c))};
    };
    const std::optional<Packet> o = node.step(t, packet(inferior[k]), packet(dominant.at(k)));
    out += o ? static_cast<char>(index(*o->sender)) : '.';
  }
  return out;
}

// Figure 2-2. The dominant module sends every 100 ms from 250 ms to 550 ms; the inferior module
// sends every 50 ms throughout. Both nodes hold 150 ms, longer than the dominant's 100 ms gap.
constexpr std::string_view kInferior = "IIIIIIIIIIIIIIIIIIIII";
constexpr std::string_view kDominant = ".....D.D.D.D.........";

TEST(Figure2_2, SuppressorSubstitutesTheDominantStreamThenReleases) {
  SuppressorNode node(milliseconds(150));
  // 0-200 ms: inferior passes. 250-550 ms: the dominant's packets replace it, and the node stays
  // switched across the 100 ms gaps, so no inferior packet slips in. 600 and 650 ms: still
  // switched (within 150 ms of the last dominant packet at 550 ms). From 700 ms: released, the
  // inferior's packets pass through unaltered.
  EXPECT_EQ(diagram(node, kInferior, kDominant), "IIIIID.D.D.D..IIIIIII");
}

TEST(Figure2_2, InhibitorBlocksTheInferiorStreamAndPassesNothing) {
  InhibitorNode node(milliseconds(150));
  // Same streams: the inferior is blocked from 250 ms until 150 ms after the last dominant packet,
  // and the dominant's packets never reach the output.
  EXPECT_EQ(diagram(node, kInferior, kDominant), "IIIII.........IIIIIII");
  EXPECT_FALSE(node.blocked(milliseconds(1000)));
}

TEST(Figure2_2, ADominantPacketWinsAtTheSameInstant) {
  SuppressorNode node(milliseconds(150));
  // Both send at 0 and 100 ms: the dominant wins; the node releases 150 ms after 100 ms.
  EXPECT_EQ(diagram(node, "IIIIII", "D.D..."), "D.D..I");
  EXPECT_FALSE(node.switched(milliseconds(250)));
}

TEST(Figure2_6, BrooksPacketModelLocksOutTheInferiorCommand) {
  // (a) In Brooks' packet model a packet is a command for a while: M1 seizes the node for a preset
  // length of time (here 1 s) with one packet, and the one packet M2 sends meanwhile is lost: it
  // never reaches the output R.
  SuppressorNode node(milliseconds(1000));
  const std::string r = diagram(node, "......2.............", "..1.................");
  EXPECT_EQ(r, "..1.................");
  EXPECT_EQ(r.find('2'), std::string::npos);
}

TEST(Figure2_6, SignalModelHasNoLockOut) {
  // (b) In the signal model M2 keeps sending while M1 holds the node; 150 ms after M1's last
  // packet (400 ms) the node releases and M2's next packet (550 ms) is serviced.
  SuppressorNode node(milliseconds(150));
  EXPECT_EQ(diagram(node, ".....2.2.2.2.2.2.2.2", "..1.1.1.1..........."), "..1.1.1.1..2.2.2.2.2");
}

}  // namespace
}  // namespace herbert::controller
