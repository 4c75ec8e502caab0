// Runs the gspm binary in the background with its stderr on a pipe, so a
// test can wait for a log line and then send a signal (Ctrl-C, SIGTERM).
#pragma once

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace gspm::test {

class SpawnedGspm {
 public:
  // `args` after the binary's name, one argument each.
  explicit SpawnedGspm(const std::vector<std::string>& args) {
    std::vector<std::string> all = {GSPM_GSPM_BINARY};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    int fds[2];
    if (::pipe(fds) != 0) return;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    fd_ = fds[0];
  }
  ~SpawnedGspm() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (fd_ >= 0) ::close(fd_);
  }
  SpawnedGspm(const SpawnedGspm&) = delete;
  SpawnedGspm& operator=(const SpawnedGspm&) = delete;

  bool started() const { return pid_ > 0; }
  // Reads stderr until it holds `text` (true) or the pipe closes (false).
  bool waitForLog(const std::string& text) {
    char buffer[256];
    while (log_.find(text) == std::string::npos) {
      const ssize_t got = ::read(fd_, buffer, sizeof buffer);
      if (got <= 0) return false;
      log_.append(buffer, size_t(got));
    }
    return true;
  }
  void signal(int sig) { ::kill(pid_, sig); }
  // Reads the rest of stderr and waits: the exit code, or -1 if killed by a signal.
  int wait() {
    std::thread drain([this] {
      char buffer[256];
      for (ssize_t got; (got = ::read(fd_, buffer, sizeof buffer)) > 0;)
        log_.append(buffer, size_t(got));
    });
    int status = 0;
    const pid_t waited = ::waitpid(pid_, &status, 0);
    drain.join();
    pid_ = -1;
    if (waited < 0 || !WIFEXITED(status)) return -1;
    return WEXITSTATUS(status);
  }
  const std::string& log() const { return log_; }

 private:
  pid_t pid_ = -1;
  int fd_ = -1;
  std::string log_;
};

}  // namespace gspm::test
