// Checked reading of JSON input files. Typed getters validate every value
// (type, finiteness, range) and objects remember which keys were read, so a
// misspelled key is an error that names it and suggests the intended one
// instead of silently falling back to a default. Every error is an
// InputError carrying the file, the JSON pointer and the line of the value.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

namespace gspm {

// A parsed JSON file plus the line on which each value starts.
class JsonDocument {
 public:
  // Parses `text`; a syntax error throws InputError with the line of the error.
  JsonDocument(const std::string& text, std::string fileName);

  const nlohmann::json& root() const { return root_; }
  const std::string& fileName() const { return fileName_; }
  // Line (1-based) of the value at `pointer`; falls back to the nearest
  // ancestor that exists (a missing key reports its enclosing object).
  int lineOf(const std::string& pointer) const;
  [[noreturn]] void fail(const std::string& pointer, const std::string& message) const;

 private:
  std::string fileName_;
  nlohmann::json root_;
  std::unordered_map<std::string, int> lines_;
};

// Interval a number must lie in; the default admits every finite number.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool loOpen = false;
  bool hiOpen = false;

  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range open(double lo, double hi) { return {lo, hi, true, true}; }
  static Range atLeast(double lo) { return {lo, std::numeric_limits<double>::infinity()}; }
  static Range greaterThan(double lo) {
    return {lo, std::numeric_limits<double>::infinity(), true, false};
  }
  bool contains(double x) const;
  std::string describe() const;  // "in [0, 1]", ">= 0", "> 0", ...
};

class JsonObject;

// One value of a document, with its JSON pointer and a readable name for
// messages ("albedo", "vertices[2]").
class JsonValue {
 public:
  JsonValue(const JsonDocument& doc, const nlohmann::json& value, std::string pointer,
            std::string name);

  const nlohmann::json& raw() const { return *value_; }
  const std::string& pointer() const { return pointer_; }
  const std::string& name() const { return name_; }
  const JsonDocument& document() const { return *doc_; }
  int line() const { return doc_->lineOf(pointer_); }

  double asNumber(const Range& range = {}) const;
  int64_t asInt(int64_t lo = std::numeric_limits<int64_t>::min(),
                int64_t hi = std::numeric_limits<int64_t>::max()) const;
  // Any uint64 (a seed): a non-negative integer or integral float below 2^64.
  uint64_t asUint64() const;
  std::string asString() const;
  // A string that must be one of `allowed` ("integrator must be one of path, photon").
  std::string asEnum(std::initializer_list<std::string_view> allowed) const;
  std::string asEnum(const std::vector<std::string_view>& allowed) const;
  bool asBool() const;
  // [x, y, z], each component finite and in `range`.
  glm::dvec3 asVec3(const Range& range = {}) const;
  JsonObject asObject() const;
  std::vector<JsonValue> asArray(size_t minSize = 0,
                                 size_t maxSize = std::numeric_limits<size_t>::max()) const;

  [[noreturn]] void fail(const std::string& message) const;

 private:
  const JsonDocument* doc_;
  const nlohmann::json* value_;
  std::string pointer_;
  std::string name_;
};

// A JSON object read key by key. Call finish() once everything is read: any
// key that was never read is reported, with the closest known key suggested.
class JsonObject {
 public:
  explicit JsonObject(const JsonValue& value);

  const std::string& pointer() const { return value_.pointer(); }
  int line() const { return value_.line(); }
  // Whether `key` is present; counts as asking for it (for suggestions), not as reading it.
  bool has(const std::string& key);
  // Required key; a missing one is an error at the key's path.
  JsonValue get(const std::string& key);
  std::optional<JsonValue> find(const std::string& key);

  double number(const std::string& key, const Range& range = {});
  double number(const std::string& key, double fallback, const Range& range = {});
  int64_t integer(const std::string& key, int64_t lo, int64_t hi);
  int64_t integer(const std::string& key, int64_t fallback, int64_t lo, int64_t hi);
  uint64_t uint64(const std::string& key, uint64_t fallback);
  std::string string(const std::string& key);
  std::string string(const std::string& key, const std::string& fallback);
  std::string enumeration(const std::string& key, std::initializer_list<std::string_view> allowed);
  std::string enumeration(const std::string& key, const std::string& fallback,
                          std::initializer_list<std::string_view> allowed);
  bool boolean(const std::string& key, bool fallback);
  glm::dvec3 vec3(const std::string& key, const Range& range = {});
  glm::dvec3 vec3(const std::string& key, const glm::dvec3& fallback, const Range& range = {});

  // Every member, in key order, all marked read: for objects whose keys are
  // names chosen by the user (the materials table).
  std::vector<std::pair<std::string, JsonValue>> members();

  // Reports the first key that nobody read.
  void finish() const;
  [[noreturn]] void fail(const std::string& message) const { value_.fail(message); }

 private:
  JsonValue member(const std::string& key) const;

  JsonValue value_;
  std::set<std::string> asked_;  // keys the reader knows about, read or not
  std::set<std::string> read_;
};

// RFC 6901 escaping of one pointer segment ("a/b" -> "a~1b").
std::string jsonPointerEscape(const std::string& key);
// Closest of `candidates` to `word` by edit distance, or "" if none is close.
std::string closestMatch(const std::string& word, const std::set<std::string>& candidates);

}  // namespace gspm
