#include "engine/setting_ranges.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "engine/error.hpp"

namespace gspm {

std::string IntRange::text() const {
  return std::to_string(lo) + ".." + std::to_string(hi);
}

namespace settings {

bool maxRadiusAllowed(double r) {
  return r == 0.0 || (r >= kMaxRadiusLo && r <= kMaxRadiusHi);
}

std::string maxRadiusRangeText() {
  return "0 (automatic) or in [" + formatNumber(kMaxRadiusLo) + ", " + formatNumber(kMaxRadiusHi) +
         "]";
}

std::string seedRangeText() {
  return "0.." + std::to_string(kSeedMax);
}

}  // namespace settings

namespace {

// The whole text as a decimal number (strtod on digits, sign, point and
// exponent only: no hex, no inf or nan). Underflow: a non-zero value too
// small for a double ("1e-400"), which strtod would round to 0.
enum class Number { Bad, Ok, Underflow };
Number wholeDouble(const std::string& text, double& out) {
  if (text.empty() || text.find_first_not_of("0123456789+-.eE") != std::string::npos)
    return Number::Bad;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return Number::Bad;
  return errno == ERANGE && std::fabs(out) < 1.0 ? Number::Underflow : Number::Ok;
}

std::string quoted(const std::string& text) {
  return "'" + text + "'";
}

}  // namespace

std::string parseIntSetting(const std::string& text, const IntRange& range, int64_t& out) {
  const std::string notInteger = "must be an integer in " + range.text() + ", got " + quoted(text);
  const std::string outside = "must be in " + range.text() + ", got " + text;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, out);
  if (r.ptr == end && r.ec == std::errc::result_out_of_range) return outside;
  if (r.ptr != end || r.ec != std::errc() || text.empty()) {
    double x = 0.0;
    if (wholeDouble(text, x) != Number::Ok || x != std::floor(x)) return notInteger;
    if (!(x >= double(range.lo) && x <= double(range.hi))) return outside;
    out = int64_t(x);
  }
  return range.contains(out) ? "" : outside;
}

std::string parseSeedSetting(const std::string& text, uint64_t& out) {
  const std::string range = settings::seedRangeText();
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, out);
  if (r.ptr == end && r.ec == std::errc::result_out_of_range)
    return "must be in " + range + ", got " + text;
  if (r.ptr != end || r.ec != std::errc() || text.empty()) {
    double x = 0.0;  // an integral number such as 1e3, as the scene file accepts
    if (wholeDouble(text, x) != Number::Ok || x != std::floor(x))
      return "must be an integer in " + range + ", got " + quoted(text);
    if (!(x >= 0.0 && x < 18446744073709551616.0)) return "must be in " + range + ", got " + text;
    out = uint64_t(x);
  }
  return "";
}

std::string parseMaxRadiusSetting(const std::string& text, double& out) {
  const std::string range = settings::maxRadiusRangeText();
  const Number n = wholeDouble(text, out);
  if (n == Number::Bad) return "must be a number, " + range + ", got " + quoted(text);
  if (n == Number::Underflow || !settings::maxRadiusAllowed(out))
    return "must be " + range + ", got " + text;
  return "";
}

}  // namespace gspm
