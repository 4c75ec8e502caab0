// A progress bar on stderr for long work. Silent when asked to be, or when
// stderr is not a terminal (logs and CI stay clean).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

namespace gspm {

class ProgressBar {
 public:
  // `quiet` forces silence; otherwise it shows only on a terminal.
  ProgressBar(std::string label, int64_t total, bool quiet);
  ~ProgressBar();  // finishes the line
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void advance(int64_t n = 1) { done_.fetch_add(n, std::memory_order_relaxed); }
  bool visible() const { return visible_; }

 private:
  void draw(bool final) const;

  std::string label_;
  int64_t total_;
  bool visible_;
  std::atomic<int64_t> done_{0};
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread painter_;
};

}  // namespace gspm
