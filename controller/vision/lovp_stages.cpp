#include "controller/vision/lovp_stages.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace herbert::vision {

std::optional<LovpLine> LovpStage::receive(LovpLine line) {
  old_space_ = std::move(new_space_);
  new_space_ = std::move(line);
  process(*new_space_, old_space_ ? &*old_space_ : nullptr);
  std::optional<LovpLine> leaving = std::move(old_space_);
  // The stage keeps its own copy of old-space only as long as it still needs it: until the
  // next line arrives it works on new-space alone.
  old_space_.reset();
  return leaving;
}

void LovpStage::reset() {
  new_space_.reset();
  old_space_.reset();
  clearTables();
}

namespace {

/// Whether [first, end) is the foot of a wide run of `line` (the line above): under a run of at
/// least kMinFeatureWidthPx, each of its ends within a side's largest dent of that run's.
bool isFootOfWideRun(const LovpLine& line, int first, int end) {
  if (!line.binary[first]) return false;
  int left = first, right = first;
  while (left > 0 && line.binary[left - 1]) --left;
  while (right < kScanLines - 1 && line.binary[right + 1]) ++right;
  return right - left + 1 >= kMinFeatureWidthPx && end - 1 <= right && first - left <= kMaxSideWanderPx &&
         right - (end - 1) <= kMaxSideWanderPx;
}

}  // namespace

void BinarizeStage::process(LovpLine& newer, LovpLine* older) {
  for (int x = 0; x < kScanLines; ++x) newer.binary[x] = newer.disparity[x] != kNoReturn ? 1 : 0;
  // Delete features narrower than the minimum width: narrow runs, except the foot of a wide run
  // above (a can's bottom line, cut short by what it stands on, is still the can: 4.2).
  for (int x = 0; x < kScanLines;) {
    if (!newer.binary[x]) {
      ++x;
      continue;
    }
    int end = x;
    while (end < kScanLines && newer.binary[end]) ++end;
    if (end - x < kMinFeatureWidthPx && !(older != nullptr && isFootOfWideRun(*older, x, end)))
      for (int k = x; k < end; ++k) newer.binary[k] = 0;
    x = end;
  }
  for (int x = 0; x < kScanLines; ++x) {
    if (!newer.binary[x]) continue;
    std::uint8_t e = 0;
    // The image's border is no edge: what it cuts off may go on beyond it.
    if (x > 0 && !newer.binary[x - 1]) e |= kEdgeLeft;
    if (x < kScanLines - 1 && !newer.binary[x + 1]) e |= kEdgeRight;
    if (older == nullptr || !older->binary[x]) e |= kEdgeTop;
    newer.edges[x] = e;
  }
  if (older != nullptr)
    for (int x = 0; x < kScanLines; ++x)
      if (older->binary[x] && !newer.binary[x]) older->edges[x] |= kEdgeBottom;
}

void TopStage::process(LovpLine& newer, LovpLine* /*older*/) {
  for (int x = 0; x < kScanLines;) {
    if (!(newer.edges[x] & kEdgeLeft) || !(newer.edges[x] & kEdgeTop)) {  // an upper-left corner
      ++x;
      continue;
    }
    int end = x;  // follow the top edge to the right edge that closes the run
    while (end < kScanLines && (newer.edges[end] & kEdgeTop) && !(newer.edges[end] & kEdgeRight)) ++end;
    const bool closed = end < kScanLines && (newer.edges[end] & kEdgeTop) && (newer.edges[end] & kEdgeRight);
    if (closed && end - x + 1 < kMaxTopLengthPx)
      for (int k = x; k <= end; ++k) newer.marks[k] |= kMarkTop;
    x = end + 1;
  }
}

void SideStage::process(LovpLine& newer, LovpLine* older) {
  // Extend each open chain into the new line, or close it on the old one.
  std::vector<Chain> still_open;
  for (Chain& chain : chains_) {
    const std::uint8_t edge = chain.end.left ? kEdgeLeft : kEdgeRight;
    if (chain.end.row == chain.end.top_row) {
      // Just below the top, the top edge may go on as a stair of top-edge fragments before the
      // side turns down (figure 4-10): follow them outward first.
      const int step = chain.end.left ? -1 : 1;
      int x = chain.end.x;
      while (x + step >= 0 && x + step < kScanLines && newer.binary[x] && (newer.edges[x + step] & kEdgeTop)) x += step;
      if (x == 0 || x == kScanLines - 1) continue;  // the stair runs out of the image: no side
      chain.end.x = x;
    }
    int found = -1;
    for (int dx = 0; dx <= kMaxSideWanderPx && found < 0; ++dx) {
      for (const int x : {chain.end.x - dx, chain.end.x + dx}) {
        if (x < 0 || x >= kScanLines) continue;
        if (newer.edges[x] & edge) {
          found = x;
          break;
        }
      }
    }
    if (found >= 0) {
      chain.end.x = found;
      chain.end.row = newer.row;
      newer.marks[found] |= kMarkSide;
      still_open.push_back(chain);
    } else if (older != nullptr) {
      chain.end.disparity = older->disparity[chain.end.x];
      older->side_ends.push_back(chain.end);
    }
  }
  chains_ = std::move(still_open);
  // Open two chains at the ends of every top on the new line.
  for (int x = 0; x < kScanLines; ++x) {
    if (!(newer.marks[x] & kMarkTop) || (x > 0 && (newer.marks[x - 1] & kMarkTop))) continue;
    int right = x;
    while (right + 1 < kScanLines && (newer.marks[right + 1] & kMarkTop)) ++right;
    for (const bool left : {true, false}) {
      Chain chain;
      chain.end = SideEnd{newer.row, x, right, left, left ? x : right, newer.row, 0};
      newer.marks[chain.end.x] |= kMarkSide;
      chains_.push_back(chain);
    }
  }
}

void CoterminationStage::clearTables() {
  waiting_.clear();
  candidates_.clear();
  best_ = -1;
}

void CoterminationStage::process(LovpLine& newer, LovpLine* /*older*/) {
  for (const SideEnd& end : newer.side_ends) {
    auto partner = waiting_.end();
    for (auto it = waiting_.begin(); it != waiting_.end(); ++it)
      if (it->top_row == end.top_row && it->top_left_x == end.top_left_x && it->left != end.left) partner = it;
    if (partner == waiting_.end()) {
      waiting_.push_back(end);
      continue;
    }
    const SideEnd left = end.left ? end : *partner, right = end.left ? *partner : end;
    waiting_.erase(partner);
    const int bottom = std::max(left.row, right.row);
    if (std::abs(left.row - right.row) > kCoterminationRows || bottom - left.top_row + 1 < kMinSideRows) continue;
    CanCandidate c;
    c.top_row = left.top_row;
    c.bottom_row = bottom;
    c.left_x = left.x;
    c.right_x = right.x;
    c.bottom_x = (left.x + right.x) / 2;
    c.disparity = (left.disparity + right.disparity) / 2.0;
    // The can's width is the wider of its top and its sides' ends: a foot cut short by what the
    // can stands on is narrower than the can.
    const int width = std::max(right.x - left.x, left.top_right_x - left.top_left_x) + 1;
    c.aspect = static_cast<double>((bottom - c.top_row + 1) * kVerticalStretch) / width;
    if (c.aspect < kMinCanAspect || c.aspect > kMaxCanAspect) continue;
    candidates_.push_back(c);
    if (best_ < 0 || std::abs(c.aspect - kCanAspect) < std::abs(candidates_[best_].aspect - kCanAspect))
      best_ = static_cast<int>(candidates_.size()) - 1;
  }
  newer.candidates = candidates_;
  newer.best = best_;
}

void ReportStage::process(LovpLine& newer, LovpLine* /*older*/) {
  if (newer.row != kDeflections - 1) return;
  CanReport report;
  report.candidates = newer.candidates;
  report.chosen = newer.best;
  if (newer.best >= 0) {
    const CanCandidate& c = newer.candidates[newer.best];
    report.seen = true;
    report.x = c.bottom_x;
    report.y = c.bottom_row;
    report.disparity = static_cast<int>(std::lround(c.disparity));
  }
  report_ = report;
}

}  // namespace herbert::vision
