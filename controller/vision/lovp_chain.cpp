#include "controller/vision/lovp_chain.hpp"

namespace herbert::vision {

void LovpChain::reset() {
  binarize_.reset();
  tops_.reset();
  sides_.reset();
  cotermination_.reset();
  report_.reset();
}

std::optional<CanReport> LovpChain::feed(LovpLine line) {
  std::optional<LovpLine> through = binarize_.receive(std::move(line));
  if (through) through = tops_.receive(std::move(*through));
  if (through) through = sides_.receive(std::move(*through));
  if (through) through = cotermination_.receive(std::move(*through));
  if (!through) return std::nullopt;
  // Keep the finished line for pictures; the last stage adds nothing to it but the report.
  if (!through->blank) current_[static_cast<std::size_t>(through->row)] = *through;
  report_.receive(std::move(*through));
  return report_.report();
}

std::optional<CanReport> LovpChain::push(const DisparityLine& line) {
  if (line.row == 0) {
    reset();
    expected_row_ = 0;
  }
  if (line.row != expected_row_) {
    expected_row_ = -1;
    return std::nullopt;
  }
  LovpLine in;
  in.row = line.row;
  in.disparity = line.disparity;
  feed(std::move(in));
  ++expected_row_;
  if (line.row != kDeflections - 1) return std::nullopt;
  std::optional<CanReport> report;
  for (int k = 0; k < kLovpStages - 1 && !report; ++k) report = feed(blankLine(kDeflections + k));
  finished_ = current_;
  expected_row_ = -1;
  return report;
}

CanReport findCan(const DisparityImage& image, std::array<LovpLine, kDeflections>* lines) {
  LovpChain chain;
  std::optional<CanReport> report;
  for (int row = 0; row < kDeflections; ++row) {
    DisparityLine line;
    line.sweep = image.sweep;
    line.row = row;
    line.disparity = image.disparity[static_cast<std::size_t>(row)];
    report = chain.push(line);
  }
  if (lines != nullptr) *lines = chain.lastLines();
  return report.value_or(CanReport{});
}

}  // namespace herbert::vision
