#include "engine/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace gspm {

ProgressBar::ProgressBar(std::string label, int64_t total, bool quiet)
    : label_(std::move(label)),
      total_(std::max<int64_t>(total, 1)),
      visible_(!quiet && ::isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()) {
  if (!visible_) return;
  // A painter thread redraws five times a second, so workers never print.
  painter_ = std::thread([this] {
    std::unique_lock lock(mutex_);
    while (!stop_) {
      draw(false);
      wake_.wait_for(lock, std::chrono::milliseconds(200));
    }
  });
}

ProgressBar::~ProgressBar() {
  if (!visible_) return;
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  painter_.join();
  draw(true);
  std::fputc('\n', stderr);
}

void ProgressBar::draw(bool final) const {
  const int64_t done = std::min(done_.load(std::memory_order_relaxed), total_);
  const double frac = static_cast<double>(done) / static_cast<double>(total_);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int width = 30;
  const int filled = static_cast<int>(frac * width);
  char bar[width + 1];
  for (int i = 0; i < width; ++i) bar[i] = i < filled ? '=' : (i == filled ? '>' : ' ');
  bar[width] = 0;
  if (final || frac <= 0.0)
    std::fprintf(stderr, "\r%s [%s] %3d%% %6.1fs      ", label_.c_str(), bar,
                 static_cast<int>(frac * 100.0), elapsed);
  else
    std::fprintf(stderr, "\r%s [%s] %3d%% %6.1fs eta %5.1fs", label_.c_str(), bar,
                 static_cast<int>(frac * 100.0), elapsed, elapsed * (1.0 - frac) / frac);
  std::fflush(stderr);
}

}  // namespace gspm
