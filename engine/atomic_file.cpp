#include "engine/atomic_file.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace gspm {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& reason) {
  throw std::runtime_error(path + ": cannot write: " + reason);
}

std::string systemReason() {
  return std::strerror(errno);
}

// Creates `tmp` (it must not exist) and writes `bytes` to it, checked to the
// last byte and flushed to disk, where a full disk may report only now.
void writeNew(const std::string& tmp, std::string_view bytes, const std::string& path) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, systemReason());
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string reason = n < 0 ? systemReason() : "nothing written";
      ::close(fd);
      fail(path, reason);
    }
    done += size_t(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL) {  // EINVAL: a file that cannot sync (a pipe)
    const std::string reason = systemReason();
    ::close(fd);
    fail(path, reason);
  }
  if (::close(fd) != 0) fail(path, systemReason());
}

}  // namespace

std::string temporaryPathFor(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const fs::path p(path);
  std::string name = ".gspm-tmp-";  // (appended: GCC 12 warns falsely on a + chain)
  name += std::to_string(::getpid());
  name += "-";
  name += std::to_string(counter++);
  name += p.extension().string();
  return (p.parent_path() / name).string();
}

namespace detail {

void syncOrThrow(const std::string& tmp, const std::string& path) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) fail(path, systemReason());
  const bool synced = ::fsync(fd) == 0 || errno == EINVAL;
  const std::string reason = synced ? "" : systemReason();
  if (::close(fd) != 0 && synced) fail(path, systemReason());
  if (!synced) fail(path, reason);
}

void renameOrThrow(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail(path, systemReason());
}

void removeQuietly(const std::string& tmp) {
  ::unlink(tmp.c_str());
}

}  // namespace detail

void writeFilesAtomically(const std::vector<FileContent>& files) {
  std::vector<std::string> tmps;
  try {
    for (const FileContent& f : files) {
      tmps.push_back(temporaryPathFor(f.path));
      writeNew(tmps.back(), f.bytes, f.path);
    }
    for (size_t i = 0; i < files.size(); ++i) detail::renameOrThrow(tmps[i], files[i].path);
  } catch (...) {
    for (const std::string& tmp : tmps) detail::removeQuietly(tmp);
    throw;
  }
}

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  writeFilesAtomically({{path, bytes}});
}

std::string whyNotWritable(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return "is a directory";
  // The write renames a new file over it: a device (/dev/full) or a pipe
  // would be replaced, not written to.
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    return "is not a regular file (gspm replaces the file it writes)";
  const fs::path folder = fs::path(path).parent_path();
  const std::string shown = folder.empty() ? "." : folder.string();
  if (!folder.empty() && !fs::is_directory(folder, ec))
    return "directory '" + shown + "' does not exist";
  // The temporary first, then the name itself when no file has it yet (the
  // rename would fail on a name too long for the folder's file system).
  const bool exists = fs::exists(path, ec);
  // No signal may end the process between a trial's creation and its
  // removal (gspm exits at once on Ctrl-C before its work): held until after.
  sigset_t signals, previous;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, &previous);
  std::string why;
  for (const std::string& trial : {temporaryPathFor(path), exists ? std::string() : path}) {
    if (trial.empty()) continue;
    const int fd = ::open(trial.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) {
      why = errno == ENAMETOOLONG ? "the name is too long"
                                  : "cannot create a file in '" + shown + "': " + systemReason();
      break;
    }
    ::close(fd);
    ::unlink(trial.c_str());
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  return why;
}

}  // namespace gspm
