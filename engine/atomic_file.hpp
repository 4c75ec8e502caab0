// Atomic, checked file writes: a file appears complete under its name or not
// at all, every failure (a full disk included) is an error naming the file,
// and the old file stays as it was.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace gspm {

// The temporary file beside `path` that its write goes through: the same
// folder (rename must not cross file systems), the same extension (OIIO
// picks the format by it), hidden, unique in the process, and of a fixed
// length, so that any name that fits its folder fits with its temporary.
std::string temporaryPathFor(const std::string& path);

struct FileContent {
  std::string path;
  std::string_view bytes;
};

// Writes each file to its temporary and flushes it to disk (write errors,
// then fsync's, are checked), and only once all are written renames them
// into place: a failure replaces none of them. Throws std::runtime_error
// "PATH: cannot write: REASON" naming the file, never its temporary.
void writeFilesAtomically(const std::vector<FileContent>& files);
void writeFileAtomically(const std::string& path, std::string_view bytes);

// "" when `path` could be written so, else why not ("is a directory", "cannot
// create a file in /proc: No such file or directory", "File name too long"):
// a trial of its temporary (and of the name itself, when no file has it)
// created and removed at once. For the checks made before any work.
std::string whyNotWritable(const std::string& path);

// For writers that need a path (a file copy): `write` fills the temporary,
// which is then flushed and checked as above; on any exception the temporary
// is removed and the old file kept.
template <typename WriteFn>
void writeAtomically(const std::string& path, WriteFn&& write);

namespace detail {
void syncOrThrow(const std::string& tmp, const std::string& path);
void renameOrThrow(const std::string& tmp, const std::string& path);
void removeQuietly(const std::string& tmp);
}  // namespace detail

template <typename WriteFn>
void writeAtomically(const std::string& path, WriteFn&& write) {
  const std::string tmp = temporaryPathFor(path);
  try {
    write(tmp);
    detail::syncOrThrow(tmp, path);
    detail::renameOrThrow(tmp, path);
  } catch (...) {
    detail::removeQuietly(tmp);
    throw;
  }
}

}  // namespace gspm
