#pragma once
// The five line-oriented vision processors of figure 4-8. Each holds only the two newest lines
// (new-space and old-space, figure 4-4) plus its own small tables; when a line arrives the old
// one is passed on, so every stage adds one line of latency, as on the robot (4.1).

#include <optional>
#include <vector>

#include "controller/vision/lovp_line.hpp"

namespace herbert::vision {

/// Features narrower than this are streaks, not cans: a can at 6 ft still spans 8 px (4.2).
inline constexpr int kMinFeatureWidthPx = 6;
/// A can top is shorter than this: a can 15" from the sensor (4.2).
inline constexpr int kMaxTopLengthPx = 40;
/// Largest local dent and bump of a side: how far it may step sideways from one line to the
/// next (4.2).
inline constexpr int kMaxSideWanderPx = 4;
/// Sides must span at least this many lines, the top's own included (chosen: a can at 6 ft is
/// two deflections tall).
inline constexpr int kMinSideRows = 2;
/// Sides "terminate at the same height" within this many lines (chosen: a can's bottom merges
/// with the returns of what it stands on, on one side a line or two before the other).
inline constexpr int kCoterminationRows = 2;
/// The chosen can is the candidate whose aspect ratio is closest to this (4.2).
inline constexpr double kCanAspect = 2.7;
/// Candidates whose aspect ratio lies outside this window are not cans at all (chosen; the
/// report keeps the closest whatever it is: a can seen from 0.5 m, foreshortened by the
/// laser's 50-degree look down, is about 1.3; slabs of floor or table a line or two deep are
/// under 1).
inline constexpr double kMinCanAspect = 1.0;
inline constexpr double kMaxCanAspect = 2 * kCanAspect;

class LovpStage {
 public:
  virtual ~LovpStage() = default;
  /// Scrolls a line in: new-space becomes old-space, the line goes to new-space, the stage
  /// works on both, and the old line leaves for the next stage (none after the first line):
  /// one line of latency per stage.
  std::optional<LovpLine> receive(LovpLine line);
  /// Forgets both lines and the tables: a new sweep starts.
  void reset();

 protected:
  virtual void process(LovpLine& newer, LovpLine* older) = 0;
  virtual void clearTables() {}

 private:
  std::optional<LovpLine> new_space_, old_space_;  ///< old-space lives only during receive()
};

/// Stage 1 (figure 4-9): 1 wherever there is a reading, features narrower than
/// kMinFeatureWidthPx deleted (runs that narrow, unless each of their ends lies within
/// kMaxSideWanderPx of a wide run's just above: its foot, chosen), then left/right/top/bottom
/// edges marked from the pixels above and beside (none at the image's left and right borders,
/// chosen: an object cut by them is not known to end there).
class BinarizeStage final : public LovpStage {
  void process(LovpLine& newer, LovpLine* older) override;
};

/// Stage 2 (figure 4-10): a can top is a whole run that starts at an upper-left corner, is top
/// edge all along, ends at a right edge (so nothing above touches it: objects are distinct when
/// not 4-connected) and is shorter than kMaxTopLengthPx.
class TopStage final : public LovpStage {
  void process(LovpLine& newer, LovpLine* older) override;
};

/// Stage 3: from each end of a top, follows the left (or right) edge down, line by line, while
/// each step sideways is at most kMaxSideWanderPx (just below the top, after following the top
/// edge's stair outward); records where each side ends.
class SideStage final : public LovpStage {
  void process(LovpLine& newer, LovpLine* older) override;
  void clearTables() override { chains_.clear(); }
  struct Chain {
    SideEnd end;      ///< the chain so far: its top, side and last pixel
  };
  std::vector<Chain> chains_;  ///< open chains
};

/// Stage 4: two sides of one top that end on the same line make a can candidate, its aspect
/// ratio its lines (stretched) over the wider of its top and its bottom; keeps the candidate
/// whose aspect ratio is closest to kCanAspect.
class CoterminationStage final : public LovpStage {
  void process(LovpLine& newer, LovpLine* older) override;
  void clearTables() override;
  std::vector<SideEnd> waiting_;  ///< ends whose partner has not ended yet
  std::vector<CanCandidate> candidates_;
  int best_ = -1;
};

/// Stage 5: the interface to the subsumption processors (the "mutant" of figure 4-8): once the
/// last line of the image has come through, holds the report.
class ReportStage final : public LovpStage {
 public:
  /// The report, once the sweep's last line has arrived; cleared by reset().
  const std::optional<CanReport>& report() const { return report_; }

 private:
  void process(LovpLine& newer, LovpLine* older) override;
  void clearTables() override { report_.reset(); }
  std::optional<CanReport> report_;
};

}  // namespace herbert::vision
