#include "batch/progress_bar.hpp"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace herbert::batch {
namespace {

constexpr int kBarWidth = 40;  ///< characters; chosen to fit an 80-column terminal with its counts

}  // namespace

ProgressBar::ProgressBar(std::int64_t total) : total_(total), enabled_(isatty(STDERR_FILENO) == 1 && total > 0) {
  update(0, 0);
}

ProgressBar::~ProgressBar() {
  if (enabled_) std::fputs("\n", stderr);
}

void ProgressBar::update(std::int64_t done, std::int64_t successes) {
  if (!enabled_) return;
  const auto filled = static_cast<int>(kBarWidth * done / total_);
  const std::string bar = std::string(static_cast<std::size_t>(filled), '#') + std::string(static_cast<std::size_t>(kBarWidth - filled), '.');
  std::fprintf(stderr, "\r[%s] %lld/%lld trials, %lld successes", bar.c_str(), static_cast<long long>(done),
               static_cast<long long>(total_), static_cast<long long>(successes));
  std::fflush(stderr);
}

}  // namespace herbert::batch
