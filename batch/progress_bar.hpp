#pragma once
// A one-line progress bar on stderr, redrawn in place; drawn only when stderr is a terminal,
// so logs and tests see nothing of it.

#include <cstdint>

namespace herbert::batch {

class ProgressBar {
 public:
  /// `total` trials to run now; draws nothing unless stderr is a terminal.
  explicit ProgressBar(std::int64_t total);
  /// Ends the line the bar was drawn on.
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void update(std::int64_t done, std::int64_t successes);

 private:
  std::int64_t total_;
  bool enabled_;
};

}  // namespace herbert::batch
