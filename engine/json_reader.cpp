// Checked JSON reading: the line map, typed getters and unknown-key reports.
#include "engine/json_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "engine/error.hpp"

namespace gspm {

namespace {

std::string typeName(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::object:
      return "an object";
    case nlohmann::json::value_t::array:
      return "an array";
    case nlohmann::json::value_t::string:
      return "a string";
    case nlohmann::json::value_t::boolean:
      return "a boolean";
    default:
      return "a number";
  }
}

// What the line scan finds wrong that nlohmann accepts silently: a key given
// twice in one object (nlohmann keeps the last value) or a number that is not
// zero but underflows to 0 (1e-400).
struct ScanProblem {
  std::string pointer, message;
  int line = 0;
};

// A literal with a non-zero digit before its exponent that reads as 0.
bool underflowsToZero(const std::string& number) {
  const std::string mantissa = number.substr(0, number.find_first_of("eE"));
  return mantissa.find_first_of("123456789") != std::string::npos &&
         std::strtod(number.c_str(), nullptr) == 0.0;
}

// Deeper than any scene needs (it nests 5 levels). Checked before parsing:
// the line scan keeps each level's pointer, so 10^5 levels would take memory
// growing with the square of the depth.
constexpr int kMaxJsonDepth = 64;

// The line of the first value nested deeper than kMaxJsonDepth, or 0.
int lineTooDeep(const std::string& s) {
  int depth = 0, line = 1;
  bool inString = false;
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '\n') ++line;
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) return line;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return 0;
}

// Records the line on which every value starts, keyed by JSON pointer, and
// the first problem of ScanProblem's kinds. nlohmann does not expose
// positions to its callbacks, so this is a second, small scan. It runs only
// after nlohmann accepted the text and so may assume valid JSON; it keeps an
// explicit stack so deeply nested input cannot exhaust the C++ one.
std::unordered_map<std::string, int> scanLines(const std::string& s,
                                               std::optional<ScanProblem>& problem) {
  std::unordered_map<std::string, int> lines;
  size_t i = 0;
  int line = 1;
  auto skipSpace = [&] {
    for (; i < s.size(); ++i) {
      const char c = s[i];
      if (c == '\n')
        ++line;
      else if (c != ' ' && c != '\t' && c != '\r')
        break;
    }
  };
  auto skipString = [&] {  // at the opening quote; returns the literal with quotes
    const size_t start = i++;
    while (i < s.size() && s[i] != '"') i += s[i] == '\\' ? 2 : 1;
    ++i;
    return s.substr(start, i - start);
  };

  struct Frame {
    std::string pointer;
    bool isObject;
    size_t index;
    std::unordered_map<std::string, int> keys;  // an object's keys so far, with their lines
  };
  std::vector<Frame> stack;
  std::string pointer;
  if (s.compare(0, 3, "\xEF\xBB\xBF") == 0) i = 3;  // nlohmann skips a UTF-8 BOM too
  for (;;) {
    skipSpace();
    lines[pointer] = line;
    if (i >= s.size()) return lines;
    bool opened = false;
    if (s[i] == '{' || s[i] == '[') {
      stack.push_back({pointer, s[i] == '{', 0, {}});
      ++i;
      opened = true;
    } else if (s[i] == '"') {
      skipString();
    } else {
      const size_t start = i;
      while (i < s.size() && !std::strchr(",]} \t\r\n", s[i])) ++i;
      if (!problem && (s[start] == '-' || std::isdigit(static_cast<unsigned char>(s[start]))) &&
          underflowsToZero(s.substr(start, i - start)))
        problem = ScanProblem{pointer,
                              "number " + s.substr(start, i - start) +
                                  " underflows a double: it would read as 0 (write 0, or a "
                                  "value of magnitude >= 2.2e-308)",
                              line};
    }
    // Advance to the start of the next value, closing finished containers.
    for (;;) {
      skipSpace();
      if (stack.empty() || i >= s.size()) return lines;
      Frame& frame = stack.back();
      if (s[i] == '}' || s[i] == ']') {
        ++i;
        stack.pop_back();
        opened = false;
        continue;
      }
      if (!opened) {  // a ',' separates this element from the previous one
        ++i;
        skipSpace();
      }
      if (frame.isObject) {
        const int keyLine = line;
        // Decoded, so "a" and "\u0061" are the same key, as they are to nlohmann.
        const std::string key = nlohmann::json::parse(skipString()).get<std::string>();
        skipSpace();
        ++i;  // ':'
        pointer = frame.pointer + "/" + jsonPointerEscape(key);
        const auto [seen, fresh] = frame.keys.emplace(key, keyLine);
        if (!fresh && !problem)
          problem =
              ScanProblem{pointer,
                          "duplicate key '" + key + "' (first at line " +
                              std::to_string(seen->second) + "): a key may appear once per object",
                          keyLine};
      } else {
        pointer = frame.pointer + "/" + std::to_string(frame.index++);
      }
      break;
    }
  }
}

// Replays a failed parse through nlohmann's SAX interface to learn where it
// failed: the byte offset and the JSON pointer of the value being read. An
// overflowing number (1e999) throws out_of_range, which carries neither.
class FailureLocator : public nlohmann::json_sax<nlohmann::json> {
 public:
  size_t position = 0;
  std::string pointer;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(size_t) override { return open(false); }
  bool key(string_t& k) override {
    stack_.back().key = k;
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(size_t) override { return open(true); }
  bool end_array() override { return close(); }
  bool parse_error(size_t pos, const std::string&, const nlohmann::detail::exception&) override {
    position = pos;
    pointer = current();
    return false;
  }

 private:
  struct Frame {
    std::string pointer;
    bool isArray;
    size_t index = 0;
    std::string key;
  };
  std::string current() const {
    if (stack_.empty()) return "";
    const Frame& f = stack_.back();
    return f.pointer + "/" + (f.isArray ? std::to_string(f.index) : jsonPointerEscape(f.key));
  }
  bool value() {
    if (!stack_.empty() && stack_.back().isArray) ++stack_.back().index;
    return true;
  }
  bool open(bool isArray) {
    stack_.push_back({current(), isArray});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return value();
  }
  std::vector<Frame> stack_;
};

// "[json.exception.parse_error.101] parse error at line 3, column 5: syntax
// error ..." -> "syntax error ..."; the line goes into the InputError itself.
std::string cleanParseMessage(const std::string& what) {
  std::string msg = what;
  if (msg.rfind("[json.exception.", 0) == 0) {
    const size_t close = msg.find("] ");
    if (close != std::string::npos) msg = msg.substr(close + 2);
  }
  const size_t column = msg.find("column ");
  if (column != std::string::npos) {
    const size_t colon = msg.find(": ", column);
    if (colon != std::string::npos) msg = msg.substr(colon + 2);
  } else if (msg.rfind("parse error: ", 0) == 0) {
    msg = msg.substr(13);
  }
  return msg;
}

}  // namespace

std::string jsonPointerEscape(const std::string& key) {
  std::string out;
  for (const char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string closestMatch(const std::string& word, const std::set<std::string>& candidates) {
  // Optimal string alignment distance: insertions, deletions, substitutions
  // and swaps of neighbours ("albdeo") each cost one.
  auto distance = [](const std::string& a, const std::string& b) {
    const size_t n = a.size(), m = b.size();
    std::vector<std::vector<size_t>> d(n + 1, std::vector<size_t>(m + 1));
    for (size_t i = 0; i <= n; ++i) d[i][0] = i;
    for (size_t j = 0; j <= m; ++j) d[0][j] = j;
    for (size_t i = 1; i <= n; ++i) {
      for (size_t j = 1; j <= m; ++j) {
        const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
        d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
        if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
          d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
    return d[n][m];
  };
  std::string best;
  size_t bestDistance = std::numeric_limits<size_t>::max();
  for (const std::string& c : candidates) {
    const size_t dist = distance(word, c);
    if (dist < bestDistance) {
      bestDistance = dist;
      best = c;
    }
  }
  // Close means a typo, not a different word: at most 2 edits, and fewer than
  // half of the word changed.
  if (best.empty() || bestDistance > 2 || 2 * bestDistance >= std::max(word.size(), best.size()))
    return "";
  return best;
}

// ---- JsonDocument ----------------------------------------------------------

JsonDocument::JsonDocument(const std::string& text, std::string fileName)
    : fileName_(std::move(fileName)) {
  if (const int line = lineTooDeep(text))
    throw InputError(fileName_, "",
                     "JSON nested deeper than " + std::to_string(kMaxJsonDepth) +
                         " levels (a scene file needs 5)",
                     line);
  try {
    root_ = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    FailureLocator locator;
    nlohmann::json::sax_parse(text, &locator);
    // The position is just past the offending token; its line is that of the
    // last character read.
    const size_t end = std::min(locator.position > 0 ? locator.position - 1 : 0, text.size());
    const int line = 1 + int(std::count(text.begin(), text.begin() + long(end), '\n'));
    if (dynamic_cast<const nlohmann::json::out_of_range*>(&e))
      throw InputError(fileName_, locator.pointer,
                       "number overflows a double (numbers must be finite)", line);
    throw InputError(fileName_, "", "JSON syntax error: " + cleanParseMessage(e.what()), line);
  }
  std::optional<ScanProblem> problem;
  lines_ = scanLines(text, problem);
  if (problem) throw InputError(fileName_, problem->pointer, problem->message, problem->line);
}

int JsonDocument::lineOf(const std::string& pointer) const {
  std::string p = pointer;
  for (;;) {
    const auto it = lines_.find(p);
    if (it != lines_.end()) return it->second;
    if (p.empty()) return 0;
    p.resize(p.rfind('/'));
  }
}

void JsonDocument::fail(const std::string& pointer, const std::string& message) const {
  throw InputError(fileName_, pointer, message, lineOf(pointer));
}

// ---- Range -----------------------------------------------------------------

bool Range::contains(double x) const {
  const bool aboveLo = loOpen ? x > lo : x >= lo;
  const bool belowHi = hiOpen ? x < hi : x <= hi;
  return aboveLo && belowHi;
}

std::string Range::describe() const {
  const bool hasLo = std::isfinite(lo), hasHi = std::isfinite(hi);
  if (hasLo && hasHi)
    return std::string("in ") + (loOpen ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) +
           (hiOpen ? ")" : "]");
  if (hasLo) return (loOpen ? "> " : ">= ") + formatNumber(lo);
  if (hasHi) return (hiOpen ? "< " : "<= ") + formatNumber(hi);
  return "finite";
}

// ---- JsonValue -------------------------------------------------------------

JsonValue::JsonValue(const JsonDocument& doc, const nlohmann::json& value, std::string pointer,
                     std::string name)
    : doc_(&doc), value_(&value), pointer_(std::move(pointer)), name_(std::move(name)) {}

void JsonValue::fail(const std::string& message) const {
  doc_->fail(pointer_, message);
}

double JsonValue::asNumber(const Range& range) const {
  if (!value_->is_number()) fail(name_ + " must be a number, not " + typeName(*value_));
  const double x = value_->get<double>();
  // nlohmann turns overflowing literals such as 1e999 into infinities.
  if (!std::isfinite(x)) fail(name_ + " must be finite (the value overflows a double)");
  if (!range.contains(x)) fail(name_ + " must be " + range.describe() + ", got " + formatNumber(x));
  return x;
}

int64_t JsonValue::asInt(int64_t lo, int64_t hi) const {
  if (!value_->is_number()) fail(name_ + " must be an integer, not " + typeName(*value_));
  int64_t n = 0;
  if (value_->is_number_unsigned()) {
    const uint64_t u = value_->get<uint64_t>();
    if (u > uint64_t(std::numeric_limits<int64_t>::max())) fail(name_ + " is too large");
    n = int64_t(u);
  } else if (value_->is_number_integer()) {
    n = value_->get<int64_t>();
  } else {
    // Accept integral floats such as 2e5 for photon counts.
    const double x = value_->get<double>();
    if (!std::isfinite(x) || x != std::floor(x) || std::fabs(x) > 9.0e18)
      fail(name_ + " must be an integer, got " + formatNumber(x));
    n = int64_t(x);
  }
  if (n < lo || n > hi) {
    // Name both bounds only when both mean something to the user
    // ("1..16384"); an upper bound that is just the type's limit reads as noise.
    const bool meaningfulHi =
        hi != std::numeric_limits<int32_t>::max() && hi != std::numeric_limits<int64_t>::max();
    const bool meaningfulLo = lo != std::numeric_limits<int64_t>::min();
    std::string bounds;
    if (meaningfulLo && meaningfulHi)
      bounds = "in " + std::to_string(lo) + ".." + std::to_string(hi);
    else if (n < lo)
      bounds = ">= " + std::to_string(lo);
    else
      bounds = "<= " + std::to_string(hi);
    fail(name_ + " must be " + bounds + ", got " + std::to_string(n));
  }
  return n;
}

uint64_t JsonValue::asUint64() const {
  if (!value_->is_number()) fail(name_ + " must be an integer, not " + typeName(*value_));
  const std::string range = "0.." + std::to_string(std::numeric_limits<uint64_t>::max());
  if (value_->is_number_unsigned()) return value_->get<uint64_t>();
  if (value_->is_number_integer())  // negative: non-negative ones are unsigned
    fail(name_ + " must be in " + range + ", got " + std::to_string(value_->get<int64_t>()));
  const double x = value_->get<double>();
  if (!std::isfinite(x) || x != std::floor(x))
    fail(name_ + " must be an integer, got " + formatNumber(x));
  if (!(x >= 0.0 && x < 18446744073709551616.0))
    fail(name_ + " must be in " + range + ", got " + formatNumber(x));
  return uint64_t(x);
}

std::string JsonValue::asString() const {
  if (!value_->is_string()) fail(name_ + " must be a string, not " + typeName(*value_));
  std::string s = value_->get<std::string>();
  // JSON allows \u0000; a path would be cut there by every file API, a name
  // printed short. No scene string needs one.
  if (s.find('\0') != std::string::npos)
    fail(name_ + " must not contain a NUL character (\\u0000)");
  return s;
}

std::string JsonValue::asEnum(std::initializer_list<std::string_view> allowed) const {
  return asEnum(std::vector<std::string_view>(allowed));
}

std::string JsonValue::asEnum(const std::vector<std::string_view>& allowed) const {
  const std::string s = asString();
  for (const std::string_view a : allowed)
    if (s == a) return s;
  std::string list;
  for (const std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
  fail(name_ + " must be one of " + list + ", got '" + s + "'");
}

bool JsonValue::asBool() const {
  if (!value_->is_boolean()) fail(name_ + " must be true or false, not " + typeName(*value_));
  return value_->get<bool>();
}

glm::dvec3 JsonValue::asVec3(const Range& range) const {
  if (!value_->is_array() || value_->size() != 3)
    fail(name_ + " must be an array of 3 numbers [x, y, z]");
  glm::dvec3 v;
  for (int k = 0; k < 3; ++k) {
    const JsonValue c(*doc_, (*value_)[size_t(k)], pointer_ + "/" + std::to_string(k),
                      name_ + "[" + std::to_string(k) + "]");
    v[k] = c.asNumber(range);
  }
  return v;
}

JsonObject JsonValue::asObject() const {
  return JsonObject(*this);
}

std::vector<JsonValue> JsonValue::asArray(size_t minSize, size_t maxSize) const {
  if (!value_->is_array()) fail(name_ + " must be an array, not " + typeName(*value_));
  const size_t n = value_->size();
  if (n < minSize || n > maxSize) {
    const std::string want = minSize == maxSize ? std::to_string(minSize)
                             : maxSize == std::numeric_limits<size_t>::max()
                                 ? "at least " + std::to_string(minSize)
                                 : std::to_string(minSize) + ".." + std::to_string(maxSize);
    fail(name_ + " must have " + want + " elements, has " + std::to_string(n));
  }
  std::vector<JsonValue> out;
  out.reserve(n);
  for (size_t i = 0; i < n; ++i)
    out.emplace_back(*doc_, (*value_)[i], pointer_ + "/" + std::to_string(i),
                     name_ + "[" + std::to_string(i) + "]");
  return out;
}

// ---- JsonObject ------------------------------------------------------------

JsonObject::JsonObject(const JsonValue& value) : value_(value) {
  if (!value.raw().is_object())
    value.fail(value.name() + " must be an object, not " + typeName(value.raw()));
}

JsonValue JsonObject::member(const std::string& key) const {
  return JsonValue(value_.document(), value_.raw().at(key),
                   value_.pointer() + "/" + jsonPointerEscape(key), key);
}

bool JsonObject::has(const std::string& key) {
  asked_.insert(key);
  return value_.raw().contains(key);
}

JsonValue JsonObject::get(const std::string& key) {
  if (!has(key)) {
    // A required key is often missing because it is misspelled: report the
    // misspelling, which is what the user has to fix.
    for (const auto& item : value_.raw().items()) {
      if (read_.count(item.key()) || item.key() == key) continue;
      if (closestMatch(item.key(), {key}) == key)
        value_.document().fail(value_.pointer() + "/" + jsonPointerEscape(item.key()),
                               "unknown key '" + item.key() + "' (did you mean '" + key + "'?)");
    }
    value_.document().fail(value_.pointer() + "/" + jsonPointerEscape(key),
                           "missing required key '" + key + "'");
  }
  read_.insert(key);
  return member(key);
}

std::optional<JsonValue> JsonObject::find(const std::string& key) {
  if (!has(key)) return std::nullopt;
  read_.insert(key);
  return member(key);
}

double JsonObject::number(const std::string& key, const Range& range) {
  return get(key).asNumber(range);
}
double JsonObject::number(const std::string& key, double fallback, const Range& range) {
  const auto v = find(key);
  return v ? v->asNumber(range) : fallback;
}
int64_t JsonObject::integer(const std::string& key, int64_t lo, int64_t hi) {
  return get(key).asInt(lo, hi);
}
int64_t JsonObject::integer(const std::string& key, int64_t fallback, int64_t lo, int64_t hi) {
  const auto v = find(key);
  return v ? v->asInt(lo, hi) : fallback;
}
uint64_t JsonObject::uint64(const std::string& key, uint64_t fallback) {
  const auto v = find(key);
  return v ? v->asUint64() : fallback;
}
std::string JsonObject::string(const std::string& key) {
  return get(key).asString();
}
std::string JsonObject::string(const std::string& key, const std::string& fallback) {
  const auto v = find(key);
  return v ? v->asString() : fallback;
}
std::string JsonObject::enumeration(const std::string& key,
                                    std::initializer_list<std::string_view> allowed) {
  return get(key).asEnum(allowed);
}
std::string JsonObject::enumeration(const std::string& key, const std::string& fallback,
                                    std::initializer_list<std::string_view> allowed) {
  const auto v = find(key);
  return v ? v->asEnum(allowed) : fallback;
}
bool JsonObject::boolean(const std::string& key, bool fallback) {
  const auto v = find(key);
  return v ? v->asBool() : fallback;
}
glm::dvec3 JsonObject::vec3(const std::string& key, const Range& range) {
  return get(key).asVec3(range);
}
glm::dvec3 JsonObject::vec3(const std::string& key, const glm::dvec3& fallback,
                            const Range& range) {
  const auto v = find(key);
  return v ? v->asVec3(range) : fallback;
}

std::vector<std::pair<std::string, JsonValue>> JsonObject::members() {
  std::vector<std::pair<std::string, JsonValue>> out;
  for (const auto& [key, unused] : value_.raw().items()) {
    (void)unused;
    read_.insert(key);
    out.emplace_back(key, member(key));
  }
  return out;
}

void JsonObject::finish() const {
  for (const auto& item : value_.raw().items()) {
    const std::string& key = item.key();
    if (read_.count(key)) continue;
    std::string message = "unknown key '" + key + "'";
    const std::string suggestion = closestMatch(key, asked_);
    if (!suggestion.empty()) {
      message += " (did you mean '" + suggestion + "'?)";
    } else if (!asked_.empty()) {
      std::string known;
      for (const std::string& k : asked_) known += (known.empty() ? "" : ", ") + k;
      message += " (known keys here: " + known + ")";
    }
    value_.document().fail(value_.pointer() + "/" + jsonPointerEscape(key), message);
  }
}

}  // namespace gspm
