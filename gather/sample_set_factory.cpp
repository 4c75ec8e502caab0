#include "gather/sample_set_factory.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <vector>

#include "engine/error.hpp"
#include "gather/geodesic_dome.hpp"
#include "gather/random_sets.hpp"
#include "gather/sillion_puech.hpp"

namespace gspm {

namespace {

[[noreturn]] void bad(const std::string& spec, const std::string& message) {
  throw InputError("sample set \"" + spec + "\"", "", message + " (" + sampleSetSpecHelp() + ")");
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t end = s.find(sep, start);
    parts.push_back(s.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return parts;
    start = end + 1;
  }
}

// Every integer parameter: parsed into 64 bits (so "2147483647" or a
// 20-digit value is a number out of range, not a parse failure or a wrapped
// int) and range-checked before anything is computed from it.
// `note` follows the range in messages ("(2n(n-1)+1 for n = 2..1000)").
int64_t intIn(const std::string& spec, const std::string& what, const std::string& text, int64_t lo,
              int64_t hi, const std::string& note = "") {
  int64_t v = 0;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, v);
  const std::string range =
      std::to_string(lo) + ".." + std::to_string(hi) + (note.empty() ? "" : " " + note);
  if (r.ptr != end || (r.ec != std::errc() && r.ec != std::errc::result_out_of_range) ||
      text.empty())
    bad(spec, what + " must be an integer in " + range + ", got \"" + text + "\"");
  if (r.ec == std::errc::result_out_of_range || v < lo || v > hi)
    bad(spec, what + " must be in " + range + ", got " + text);
  return v;
}

bool parseDouble(const std::string& s, double& out) {
  if (s.empty()) return false;
  size_t used = 0;
  try {
    out = std::stod(s, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == s.size() && std::isfinite(out);
}

// Positional count first (kept as text: each kind checks its own range),
// then key=value options; `keys` lists the options.
struct SpecArgs {
  std::optional<std::string> count;
  std::map<std::string, std::string> options;
};
SpecArgs parseArgs(const std::string& spec, const std::vector<std::string>& args,
                   const std::vector<std::string>& keys) {
  SpecArgs out;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const size_t eq = arg.find('=');
    if (eq == std::string::npos) {
      if (i != 0) bad(spec, "expected key=value after the sample count, got \"" + arg + "\"");
      out.count = arg;
      continue;
    }
    const std::string key = arg.substr(0, eq);
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
      std::string list;
      for (const std::string& k : keys) list += (list.empty() ? "" : ", ") + k;
      bad(spec, "unknown option \"" + key + "\" (options: " + list + ")");
    }
    if (out.options.count(key)) bad(spec, "option \"" + key + "\" given twice");
    out.options[key] = arg.substr(eq + 1);
  }
  return out;
}

GeodesicDomeParams parseGeodesic(const std::string& spec, const SpecArgs& a) {
  GeodesicDomeParams p;
  std::optional<int> frequency;
  if (a.options.count("n"))
    frequency = int(intIn(spec, "n", a.options.at("n"), kDomeMinFrequency, kDomeMaxFrequency));
  if (a.options.count("a")) {
    if (!parseDouble(a.options.at("a"), p.shape) || !(p.shape >= kDomeMinShape) ||
        p.shape > kDomeMaxShape)
      bad(spec,
          "a must be a number in " + domeShapeRange() + ", got \"" + a.options.at("a") + "\"");
  }
  if (a.options.count("weights")) {
    const std::string& w = a.options.at("weights");
    if (w == "exact")
      p.weights = DomeWeights::Exact;
    else if (w == "plain")
      p.weights = DomeWeights::Plain;
    else
      bad(spec, "weights must be exact or plain");
  }
  if (a.count) {
    const int lo = geodesicDomeCount(kDomeMinFrequency), hi = geodesicDomeCount(kDomeMaxFrequency);
    const int count = int(intIn(spec, "sample count", *a.count, lo, hi,
                                "(2n(n-1)+1 for n = " + std::to_string(kDomeMinFrequency) + ".." +
                                    std::to_string(kDomeMaxFrequency) + ")"));
    const std::optional<int> f = geodesicDomeFrequency(count);
    if (!f) {
      int below = kDomeMinFrequency;
      while (geodesicDomeCount(below + 1) <= count) ++below;
      bad(spec, std::to_string(count) + " is not a geodesic dome count 2n(n-1)+1; nearest are " +
                    std::to_string(geodesicDomeCount(below)) + " and " +
                    std::to_string(geodesicDomeCount(below + 1)));
    }
    if (frequency && *frequency != *f) bad(spec, "count and n disagree");
    frequency = f;
  }
  if (!frequency) bad(spec, "needs a sample count or n=");
  p.frequency = *frequency;
  return p;
}

// One built set: its canonical name (the cache key) and how to build it.
struct ParsedSpec {
  std::string name;
  std::function<SampleSet()> build;
};

int intOption(const std::string& spec, const SpecArgs& a, const std::string& key, int lo, int hi) {
  return int(intIn(spec, key, a.options.at(key), lo, hi));
}

ParsedSpec parseSillionPuech(const std::string& spec, const std::vector<std::string>& args) {
  const SpecArgs a = parseArgs(spec, args, {"mu", "mv", "weights"});
  SillionPuechParams p;
  GridWeights weights = GridWeights::Exact;
  if (a.options.count("weights")) {
    const std::string& w = a.options.at("weights");
    if (w == "plain")
      weights = GridWeights::Plain;
    else if (w != "exact")
      bad(spec, "weights must be exact or plain");
  }
  const bool mu = a.options.count("mu"), mv = a.options.count("mv");
  if (a.count) {
    if (mu || mv) bad(spec, "give a sample count or mu= and mv=, not both");
    p = sillionPuechNearest(
        int(intIn(spec, "sample count", *a.count, kSillionPuechMinCount, kSillionPuechMaxCount)));
  } else {
    if (!mu || !mv) bad(spec, "needs a sample count or both mu= and mv=");
    p.mu = intOption(spec, a, "mu", 1, kSillionPuechMaxM);
    p.mv = intOption(spec, a, "mv", 1, kSillionPuechMaxM);
  }
  p.weights = weights;
  return {sillionPuechName(p), [p] { return makeSillionPuech(p); }};
}

ParsedSpec parseUnordered(UnorderedKind kind, const std::string& spec,
                          const std::vector<std::string>& args) {
  const SpecArgs a = parseArgs(spec, args, {"n", "seed"});
  UnorderedSetParams p;
  p.kind = kind;
  std::optional<int> count;
  if (a.count) count = int(intIn(spec, "sample count", *a.count, 1, kUnorderedMaxCount));
  if (a.options.count("n")) {
    const int n = intOption(spec, a, "n", 1, kUnorderedMaxCount);
    if (count && *count != n) bad(spec, "count and n disagree");
    count = n;
  }
  if (!count) bad(spec, "needs a sample count");
  p.count = *count;
  if (a.options.count("seed")) {
    const std::string& v = a.options.at("seed");
    const auto r = std::from_chars(v.data(), v.data() + v.size(), p.seed);
    if (r.ec != std::errc() || r.ptr != v.data() + v.size() || v.empty())
      bad(spec, "seed must be an integer in 0.." +
                    std::to_string(std::numeric_limits<uint64_t>::max()) + ", got \"" + v + "\"");
  }
  return {unorderedSetName(p), [p] { return makeUnorderedSet(p); }};
}

}  // namespace

std::string domeShapeRange() {
  // (Appended, not "[" + ...: GCC 12 warns falsely of an overlapping
  // memcpy in operator+(const char*, std::string&&), -Wrestrict.)
  std::string range = "[";
  range += formatNumber(kDomeMinShape);
  range += ", ";
  range += formatNumber(kDomeMaxShape);
  range += "]";
  return range;
}

std::string sampleSetSpecHelp() {
  const std::string n =
      std::to_string(kDomeMinFrequency) + ".." + std::to_string(kDomeMaxFrequency);
  return "available: geodesic:<count> or geodesic:n=<frequency>, n in " + n +
         ", count 2n(n-1)+1 such as 145, 365, 685, 1301, 2113, options ,a=<shape> in " +
         domeShapeRange() +
         " ,weights=exact|plain ,order=lines|bins; sillion-puech:<count> (count in " +
         std::to_string(kSillionPuechMinCount) + ".." + std::to_string(kSillionPuechMaxCount) +
         ", the nearest (2m+1)x(2m+1) or (2m+1)x(2m+3) grid) or sillion-puech:mu=<m>,mv=<m'> (in "
         "1.." +
         std::to_string(kSillionPuechMaxM) + "), option ,weights=exact|plain; random:<count> and " +
         "poisson:<count> (in 1.." + std::to_string(kUnorderedMaxCount) + "), option ,seed=<seed>";
}

namespace {

ParsedSpec parseSpec(const std::string& spec) {
  const size_t colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::vector<std::string> args =
      colon == std::string::npos ? std::vector<std::string>{} : split(spec.substr(colon + 1), ',');

  // The one table of kinds.
  ParsedSpec parsed;
  if (kind == "geodesic") {
    // order=bins drops the line structure: the same samples and weights,
    // sampled through the projection's 2D bin grid, to measure what the
    // lines buy. Lines are the default: on the Cornell box (gather_bench
    // Scheme/*, interleaved) they take 0.86-0.88 of Poisson's time at 145
    // against the grid's 0.96-0.99, and further ahead above.
    const SpecArgs a = parseArgs(spec, args, {"n", "a", "weights", "order"});
    const std::string order = a.options.count("order") ? a.options.at("order") : "lines";
    if (order != "lines" && order != "bins") bad(spec, "order must be lines or bins");
    const GeodesicDomeParams params = parseGeodesic(spec, a);
    const bool bins = order == "bins";
    const std::string name = geodesicDomeName(params) + (bins ? ",order=bins" : "");
    parsed = {
        name, [params, bins, name] {
          SampleSet dome = makeGeodesicDome(params);
          if (!bins) return dome;
          return SampleSet(SampleSet::Desc{name, dome.positions(), dome.weights(), std::nullopt});
        }};
  } else if (kind == "sillion-puech") {
    parsed = parseSillionPuech(spec, args);
  } else if (kind == "random") {
    parsed = parseUnordered(UnorderedKind::Random, spec, args);
  } else if (kind == "poisson") {
    parsed = parseUnordered(UnorderedKind::Poisson, spec, args);
  } else {
    bad(spec, "unknown kind \"" + kind + "\"");
  }
  return parsed;
}

}  // namespace

void checkSampleSetSpec(const std::string& spec) {
  parseSpec(spec);
}

std::shared_ptr<const SampleSet> sampleSetFromSpec(const std::string& spec) {
  const ParsedSpec parsed = parseSpec(spec);

  // Build once per canonical description (count, seed, options); sets are
  // immutable and shared.
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const SampleSet>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  std::shared_ptr<const SampleSet>& cached = cache[parsed.name];
  if (!cached) cached = std::make_shared<const SampleSet>(parsed.build());
  return cached;
}

}  // namespace gspm
