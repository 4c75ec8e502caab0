// Errors that the apps turn into one line and exit code 2. Library code
// throws; it never exits, so every error can be tested in-process.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace gspm {

// Bad input: names the file, the JSON path (e.g. "/shapes/3/size") and, where
// known, the line, then says what is wrong.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string jsonPath, std::string message, int line = 0)
      : std::runtime_error(format(file, jsonPath, message, line)),
        file_(std::move(file)),
        jsonPath_(std::move(jsonPath)),
        message_(std::move(message)),
        line_(line) {}

  const std::string& file() const { return file_; }
  const std::string& message() const { return message_; }  // what is wrong, without the place
  const std::string& jsonPath() const { return jsonPath_; }
  int line() const { return line_; }

 private:
  static std::string format(const std::string& file, const std::string& path,
                            const std::string& message, int line) {
    std::ostringstream s;  // (string += chains trip a false -Wrestrict in GCC 12)
    s << file;
    if (line > 0) s << ':' << line;
    if (!path.empty()) s << ": " << path;
    s << ": " << message;
    return s.str();
  }
  std::string file_, jsonPath_, message_;
  int line_;
};

// Compact number for messages: "0.5", "1e+30", "inf".
inline std::string formatNumber(double x) {
  std::ostringstream s;
  s.precision(9);
  s << x;
  return s.str();
}

// A violated internal invariant: a bug in gspm, not in the input.
class InternalError : public std::logic_error {
  using std::logic_error::logic_error;
};

}  // namespace gspm

// CHECK-style assertions that print both operands. GSPM_DCHECK is debug-only.
#define GSPM_CHECK(cond)                                                                   \
  do {                                                                                     \
    if (!(cond))                                                                           \
      throw ::gspm::InternalError(std::string(__FILE__) + ":" + std::to_string(__LINE__) + \
                                  ": check failed: " #cond);                               \
  } while (0)
#define GSPM_CHECK_OP(a, op, b)                                                                   \
  do {                                                                                            \
    if (!((a)op(b)))                                                                              \
      throw ::gspm::InternalError(std::string(__FILE__) + ":" + std::to_string(__LINE__) +        \
                                  ": check failed: " #a " " #op " " #b " (" + std::to_string(a) + \
                                  " vs " + std::to_string(b) + ")");                              \
  } while (0)
#ifdef GSPM_DEBUG_CHECKS
#define GSPM_DCHECK(cond) GSPM_CHECK(cond)
#else
#define GSPM_DCHECK(cond) \
  do {                    \
  } while (0)
#endif
