#include "apps/interrupt.hpp"

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstring>

namespace gspm::app {

namespace {

std::atomic<bool> gFlag{false};
std::atomic<int> gSignal{0};
std::atomic<bool> gKeep{false};
char gMessage[160];  // written by the handler: no allocation there
size_t gMessageLength = 0;
struct sigaction gPrevious[2];

extern "C" void onSignal(int sig) {
  gSignal.store(sig);
  gFlag.store(true);
  if (gKeep.load()) return;
  const ssize_t ignored = ::write(STDERR_FILENO, gMessage, gMessageLength);
  (void)ignored;
  ::_exit(128 + sig);
}

}  // namespace

InterruptGuard::InterruptGuard(const char* before) {
  gFlag = false;
  gSignal = 0;
  gKeep = false;
  const char head[] = "\ngspm: interrupted ";
  const char tail[] = ": nothing written\n";
  gMessageLength = 0;
  for (const char* part : {head, before, tail}) {
    const size_t n = std::min(std::strlen(part), sizeof gMessage - gMessageLength);
    std::memcpy(gMessage + gMessageLength, part, n);
    gMessageLength += n;
  }
  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGINT, &action, &gPrevious[0]);
  ::sigaction(SIGTERM, &action, &gPrevious[1]);
}

InterruptGuard::~InterruptGuard() {
  ::sigaction(SIGINT, &gPrevious[0], nullptr);
  ::sigaction(SIGTERM, &gPrevious[1], nullptr);
}

void InterruptGuard::keepResults() {
  gKeep = true;
}

const std::atomic<bool>* InterruptGuard::flag() const {
  return &gFlag;
}

int InterruptGuard::signal() const {
  return gSignal.load();
}

}  // namespace gspm::app
