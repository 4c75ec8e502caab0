// Ctrl-C (SIGINT) and SIGTERM for a command that writes its results at the
// end. Until keepResults() a signal ends the process at once, exit code 128 +
// the signal, after one line saying so: nothing has been written yet, so
// nothing is left behind. From keepResults() on it only raises the flag:
// the work stops early (the renderer reads the flag between tiles), the
// results are written in full, and the command then exits with exitCode().
#pragma once

#include <atomic>

namespace gspm::app {

class InterruptGuard {
 public:
  // `before` ends the line printed on an early signal, e.g. "before the render".
  explicit InterruptGuard(const char* before);
  ~InterruptGuard();  // the previous handlers again
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  void keepResults();
  const std::atomic<bool>* flag() const;
  int signal() const;  // 0 while none came, else SIGINT or SIGTERM
  int exitCode() const { return 128 + signal(); }
};

}  // namespace gspm::app
