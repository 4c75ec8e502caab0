#include "gather/sample_set_factory.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <mutex>
#include <vector>

#include "engine/error.hpp"
#include "gather/geodesic_dome.hpp"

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

bool parseInt(const std::string& s, int& out) {
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, out);
  return r.ec == std::errc() && r.ptr == end;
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

GeodesicDomeParams parseGeodesic(const std::string& spec, const std::vector<std::string>& args) {
  GeodesicDomeParams p;
  std::optional<int> count, frequency;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const size_t eq = arg.find('=');
    if (eq == std::string::npos) {
      int c = 0;
      if (i != 0 || !parseInt(arg, c)) bad(spec, "expected a sample count or key=value, got \"" + arg + "\"");
      count = c;
      continue;
    }
    const std::string key = arg.substr(0, eq), value = arg.substr(eq + 1);
    if (key == "n") {
      int f = 0;
      if (!parseInt(value, f) || f < 2 || f > 1000) bad(spec, "n must be an integer in 2..1000");
      frequency = f;
    } else if (key == "a") {
      if (!parseDouble(value, p.shape) || !(p.shape > 0.0) || p.shape > 100.0)
        bad(spec, "a must be a number in (0, 100]");
    } else if (key == "weights") {
      if (value == "exact") p.weights = DomeWeights::Exact;
      else if (value == "plain") p.weights = DomeWeights::Plain;
      else bad(spec, "weights must be exact or plain");
    } else {
      bad(spec, "unknown option \"" + key + "\" (options: n, a, weights)");
    }
  }
  if (count) {
    const std::optional<int> f = geodesicDomeFrequency(*count);
    if (!f) {
      int below = 2;
      while (geodesicDomeCount(below + 1) <= *count) ++below;
      bad(spec, std::to_string(*count) + " is not a geodesic dome count 2n(n-1)+1; nearest are " +
                    std::to_string(geodesicDomeCount(below)) + " and " + std::to_string(geodesicDomeCount(below + 1)));
    }
    if (frequency && *frequency != *f) bad(spec, "count and n disagree");
    frequency = f;
  }
  if (!frequency) bad(spec, "needs a sample count or n=");
  p.frequency = *frequency;
  return p;
}

}  // namespace

std::string sampleSetSpecHelp() {
  return "available: geodesic:<count> or geodesic:n=<frequency>, count 2n(n-1)+1 such as 145, 365, "
         "685, 1301, 2113; options ,a=<shape> ,weights=exact|plain";
}

std::shared_ptr<const SampleSet> sampleSetFromSpec(const std::string& spec) {
  const size_t colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::vector<std::string> args =
      colon == std::string::npos ? std::vector<std::string>{} : split(spec.substr(colon + 1), ',');

  GeodesicDomeParams params;
  if (kind == "geodesic") {
    params = parseGeodesic(spec, args);
  } else {
    bad(spec, "unknown kind \"" + kind + "\"");
  }

  // Build once per canonical description; sets are immutable and shared.
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const SampleSet>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  std::shared_ptr<const SampleSet>& cached = cache[geodesicDomeName(params)];
  if (!cached) cached = std::make_shared<const SampleSet>(makeGeodesicDome(params));
  return cached;
}

}  // namespace gspm
