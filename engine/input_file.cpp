#include "engine/input_file.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>

namespace gspm {

InputRead readInputFile(const std::string& path, uint64_t maxBytes, std::string& text) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return InputRead::IsDirectory;
  std::ifstream in(path, std::ios::binary);
  if (!in) return InputRead::CannotOpen;
  // Read in chunks rather than by the file's size: a device or a pipe has none.
  text.clear();
  char chunk[1 << 16];
  while (in) {
    in.read(chunk, sizeof chunk);
    const size_t n = size_t(in.gcount());
    if (std::memchr(chunk, '\0', n)) {
      text.clear();
      return InputRead::Binary;
    }
    text.append(chunk, n);
    if (text.size() > maxBytes) {
      text.clear();
      return InputRead::TooLarge;
    }
  }
  if (in.bad()) return InputRead::CannotOpen;
  return InputRead::Ok;
}

std::string describeInputRead(InputRead result, uint64_t maxBytes, const std::string& what) {
  switch (result) {
    case InputRead::Ok:
      return "";
    case InputRead::IsDirectory:
      return "is a directory, not " + what;
    case InputRead::Binary:
      return "has a NUL byte: it is not text, so not " + what;
    case InputRead::TooLarge:
      return "is larger than " + std::to_string(maxBytes >> 20) + " MiB, the limit for " + what;
    default:
      return "cannot be opened";
  }
}

}  // namespace gspm
