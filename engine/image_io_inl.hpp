// writeAtomically: template part of image_io.hpp.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace gspm {

std::string temporaryPathFor(const std::string& path);

template <typename WriteFn>
void writeAtomically(const std::string& path, WriteFn&& write) {
  const std::string tmp = temporaryPathFor(path);
  try {
    write(tmp);
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) throw std::runtime_error(path + ": cannot rename temporary file: " + ec.message());
  } catch (...) {
    std::error_code ignore;
    std::filesystem::remove(tmp, ignore);
    throw;
  }
}

}  // namespace gspm
