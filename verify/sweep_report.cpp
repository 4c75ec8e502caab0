#include "verify/sweep_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <sstream>
#include <stdexcept>

namespace gspm {

namespace {

std::string fileSafe(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-') c = '_';
  return s;
}

std::string number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string html(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

// A cell of a page table: its HTML (already escaped), left-aligned for text.
struct HtmlCell {
  std::string html;
  bool left = false;
};

std::string htmlCells(const std::vector<HtmlCell>& cells) {
  std::string row;
  for (const HtmlCell& c : cells) row += (c.left ? "<td class=\"l\">" : "<td>") + c.html + "</td>";
  return row;
}

std::string describe(const SweepPoint& p, const std::string& metric) {
  std::ostringstream s;
  s << p.setting.curve();
  if (p.setting.integrator == "photon") s << ", " << p.setting.photons << " photons";
  s << ", " << p.setting.spp << " spp: " << number(p.seconds) << " s, " << metric << " "
    << number(p.error);
  return s.str();
}

}  // namespace

std::string SweepSetting::id() const {
  if (integrator == "path") return "path-" + std::to_string(spp) + "spp";
  return "photon-" + std::to_string(photons) + "-" + fileSafe(samples) + "-" + fileSafe(gather) +
         "-" + std::to_string(spp) + "spp";
}

std::string SweepSetting::curve() const {
  if (integrator == "path") return "path tracer";
  return gather + " " + samples;
}

std::string SweepRun::id() const {
  return setting.id() + "-seed" + std::to_string(seed);
}

const std::vector<std::string>& sweepMetricNames() {
  static const std::vector<std::string> names = {"rmse",       "rel_mse",         "mae",
                                                 "max_error",  "masked_rmse",     "masked_rel_mse",
                                                 "masked_mae", "masked_max_error"};
  return names;
}

double metricValue(const ImageMetrics& m, const std::string& metric) {
  const bool masked = metric.rfind("masked_", 0) == 0;
  const ErrorMetrics& e = masked ? m.masked : m.full;
  const std::string name = masked ? metric.substr(7) : metric;
  if (name == "rmse") return e.rmse;
  if (name == "rel_mse") return e.relMse;
  if (name == "mae") return e.mae;
  if (name == "max_error") return e.maxError;
  throw std::invalid_argument("unknown metric '" + metric + "'");
}

std::vector<size_t> paretoFront(const std::vector<SweepPoint>& points) {
  std::vector<size_t> order;
  for (size_t i = 0; i < points.size(); ++i)
    if (std::isfinite(points[i].seconds) && std::isfinite(points[i].error)) order.push_back(i);
  // By time, then error: a point is on the front when its error is below
  // every faster (or equally fast and listed earlier) point's.
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    if (points[a].seconds != points[b].seconds) return points[a].seconds < points[b].seconds;
    return points[a].error < points[b].error;
  });
  std::vector<size_t> front;
  double best = INFINITY;
  for (size_t i : order) {
    if (points[i].error < best) {
      front.push_back(i);
      best = points[i].error;
    }
  }
  return front;
}

Recommendation recommendForBudget(const std::vector<SweepPoint>& points, double budget,
                                  const std::string& metric) {
  Recommendation r;
  const std::vector<size_t> front = paretoFront(points);
  // The front is sorted by time with falling error: the last that fits wins.
  for (size_t i : front)
    if (points[i].seconds <= budget) {
      r.found = true;
      r.point = i;
    }
  if (!r.found) {
    r.why = "no setting fits a budget of " + number(budget) + " s";
    if (!front.empty())
      r.why += "; the fastest on the Pareto front is " + describe(points[front.front()], metric);
    return r;
  }
  r.why = "lowest " + metric + " on the Pareto front within " + number(budget) +
          " s: " + describe(points[r.point], metric);
  const auto next = std::find(front.begin(), front.end(), r.point) + 1;
  if (next != front.end())
    r.why += "; the next point on the front (" + describe(points[*next], metric) +
             ") is over the budget";
  return r;
}

Recommendation recommendForTarget(const std::vector<SweepPoint>& points, double target,
                                  const std::string& metric) {
  Recommendation r;
  const std::vector<size_t> front = paretoFront(points);
  for (size_t i : front)
    if (points[i].error <= target) {
      r.found = true;
      r.point = i;
      break;
    }
  if (!r.found) {
    r.why = "no setting reaches " + metric + " " + number(target);
    if (!front.empty())
      r.why += "; the lowest on the Pareto front is " + describe(points[front.back()], metric);
    return r;
  }
  r.why = "fastest point on the Pareto front with " + metric + " <= " + number(target) + ": " +
          describe(points[r.point], metric);
  const auto it = std::find(front.begin(), front.end(), r.point);
  if (it != front.begin())
    r.why += "; the faster point before it on the front (" + describe(points[*(it - 1)], metric) +
             ") misses the target";
  return r;
}

const std::vector<std::string>& sweepCsvColumns() {
  static const std::vector<std::string> columns = {"kind",
                                                   "id",
                                                   "integrator",
                                                   "photons",
                                                   "samples",
                                                   "gather",
                                                   "spp",
                                                   "seed",
                                                   "runs",
                                                   "ok",
                                                   "error_message",
                                                   "photon_trace_s",
                                                   "kd_build_s",
                                                   "precompute_s",
                                                   "render_s",
                                                   "gather_cpu_s",
                                                   "total_s",
                                                   "rmse",
                                                   "rel_mse",
                                                   "mae",
                                                   "max_error",
                                                   "masked_rmse",
                                                   "masked_rel_mse",
                                                   "masked_mae",
                                                   "masked_max_error",
                                                   "bias2",
                                                   "variance",
                                                   "mean_mse"};
  return columns;
}

namespace {

// One CSV row: its cells by column name; a column not named is empty.
using CsvCells = std::map<std::string, std::string>;

std::string csvLine(const CsvCells& cells) {
  std::string line;
  const auto& columns = sweepCsvColumns();
  size_t written = 0;
  for (size_t i = 0; i < columns.size(); ++i) {
    if (i) line += ",";
    const auto it = cells.find(columns[i]);
    if (it == cells.end()) continue;
    line += csvField(it->second);
    ++written;
  }
  // A misspelt name would otherwise leave its column silently empty.
  if (written != cells.size()) throw std::logic_error("sweep.csv: a cell names no column");
  return line + "\n";
}

// The columns of a row that say what was rendered: kind, id and the setting.
CsvCells settingCells(const std::string& kind, const std::string& id, const SweepSetting& st) {
  CsvCells c = {
      {"kind", kind}, {"id", id}, {"integrator", st.integrator}, {"spp", std::to_string(st.spp)}};
  if (st.integrator == "photon") {
    c["photons"] = std::to_string(st.photons);
    c["samples"] = st.samples;
    c["gather"] = st.gather;
  }
  return c;
}

}  // namespace

std::string sweepCsv(const SweepReport& r) {
  std::ostringstream s;
  const auto& cols = sweepCsvColumns();
  for (size_t i = 0; i < cols.size(); ++i) s << (i ? "," : "") << cols[i];
  s << "\n";
  for (const SweepRun& run : r.runs) {
    CsvCells c = settingCells("run", run.id(), run.setting);
    const StageSeconds& t = run.seconds;
    c.insert({{"seed", std::to_string(run.seed)},
              {"runs", "1"},
              {"ok", run.ok ? "1" : "0"},
              {"error_message", run.error},
              {"photon_trace_s", number(t.photonTrace)},
              {"kd_build_s", number(t.kdBuild)},
              {"precompute_s", number(t.precompute)},
              {"render_s", number(t.render)},
              {"gather_cpu_s", number(t.gatherCpu)},
              {"total_s", number(t.total)}});
    if (run.ok)
      for (const std::string& m : sweepMetricNames()) c[m] = number(metricValue(run.metrics, m));
    s << csvLine(c);
  }
  for (const SweepAggregate& a : r.aggregates) {
    CsvCells c = settingCells("aggregate", a.setting.id(), a.setting);
    c.insert({{"runs", std::to_string(a.runs)}, {"ok", "1"}, {"total_s", number(a.meanTotal)}});
    // The chosen metric's mean in its own column; the others stay empty.
    c[r.metric] = number(a.meanMetric);
    if (a.split) {
      c["bias2"] = number(a.split->bias2);
      c["variance"] = number(a.split->variance);
      c["mean_mse"] = number(a.split->meanMse);
    }
    s << csvLine(c);
  }
  return s.str();
}

nlohmann::json toJson(const SweepSetting& st) {
  nlohmann::json j = {{"integrator", st.integrator}, {"spp", st.spp}, {"curve", st.curve()}};
  if (st.integrator == "photon") {
    j["photons"] = st.photons;
    j["samples"] = st.samples;
    j["gather"] = st.gather;
  }
  return j;
}

SweepSetting settingFromJson(const nlohmann::json& j) {
  SweepSetting st;
  st.integrator = j.at("integrator").get<std::string>();
  st.spp = j.at("spp").get<int>();
  if (st.integrator == "photon") {
    st.photons = j.at("photons").get<int64_t>();
    st.samples = j.at("samples").get<std::string>();
    st.gather = j.at("gather").get<std::string>();
  }
  return st;
}

namespace {

nlohmann::json secondsJson(const StageSeconds& t) {
  return {{"photon_trace", t.photonTrace}, {"kd_build", t.kdBuild},
          {"precompute", t.precompute},    {"render", t.render},
          {"gather_cpu", t.gatherCpu},     {"total", t.total}};
}

ErrorMetrics metricsFromJson(const nlohmann::json& j) {
  ErrorMetrics m;
  m.pixels = j.at("pixels").get<size_t>();
  m.rmse = j.at("rmse").get<double>();
  m.relMse = j.at("rel_mse").get<double>();
  m.mae = j.at("mae").get<double>();
  m.maxError = j.at("max_error").get<double>();
  m.maxErrorX = j.at("max_error_x").get<int>();
  m.maxErrorY = j.at("max_error_y").get<int>();
  m.meanRelDiff = j.at("mean_rel_diff").get<double>();
  return m;
}

nlohmann::json runJson(const SweepRun& run) {
  nlohmann::json j = {{"id", run.id()},
                      {"setting", toJson(run.setting)},
                      {"seed", run.seed},
                      {"ok", run.ok},
                      {"seconds", secondsJson(run.seconds)}};
  if (run.ok) {
    j["metrics"] = toJson(run.metrics);
    j["files"] = {{"exr", run.exr}, {"png", run.png}, {"diff_png", run.diffPng}};
  } else {
    j["error"] = run.error;
  }
  return j;
}

}  // namespace

SweepRun runFromJson(const nlohmann::json& j) {
  SweepRun run;
  run.setting = settingFromJson(j.at("setting"));
  run.seed = j.at("seed").get<uint64_t>();
  run.ok = j.at("ok").get<bool>();
  const auto& t = j.at("seconds");
  run.seconds = {t.at("photon_trace"), t.at("kd_build"),   t.at("precompute"),
                 t.at("render"),       t.at("gather_cpu"), t.at("total")};
  if (run.ok) {
    const auto& m = j.at("metrics");
    run.metrics.full = metricsFromJson(m);
    run.metrics.masked = metricsFromJson(m.at("masked"));
    run.metrics.maskedOutPixels = m.at("masked_pixels").get<size_t>();
    run.exr = j.at("files").at("exr");
    run.png = j.at("files").at("png");
    run.diffPng = j.at("files").at("diff_png");
  } else {
    run.error = j.value("error", "");
  }
  return run;
}

nlohmann::json sweepJson(const SweepReport& r) {
  nlohmann::json j = {{"scene", r.scene},
                      {"resolution", {r.width, r.height}},
                      {"threads", r.threads},
                      {"reference", r.reference},
                      {"reference_id", r.referenceId},
                      {"reference_png", r.referencePng},
                      {"metric", r.metric},
                      {"runs", nlohmann::json::array()},
                      {"aggregates", nlohmann::json::array()},
                      {"pareto_front", nlohmann::json::array()}};
  for (const SweepRun& run : r.runs) j["runs"].push_back(runJson(run));
  for (const SweepAggregate& a : r.aggregates) {
    nlohmann::json aj = {{"id", a.setting.id()},
                         {"setting", toJson(a.setting)},
                         {"runs", a.runs},
                         {"mean_total_s", a.meanTotal},
                         {"mean_" + r.metric, a.meanMetric}};
    if (a.split) aj["bias_variance"] = toJson(*a.split);
    j["aggregates"].push_back(aj);
  }
  for (size_t i : r.front) {
    const SweepPoint& p = r.points[i];
    j["pareto_front"].push_back({{"id", p.setting.id()},
                                 {"setting", toJson(p.setting)},
                                 {"seconds", p.seconds},
                                 {r.metric, p.error}});
  }
  if (r.recommendation) {
    nlohmann::json rec = {{"asked", r.recommendationAsked},
                          {"found", r.recommendation->found},
                          {"why", r.recommendation->why}};
    if (r.recommendation->found) {
      const SweepPoint& p = r.points[r.recommendation->point];
      rec["id"] = p.setting.id();
      rec["setting"] = toJson(p.setting);
      rec["seconds"] = p.seconds;
      rec[r.metric] = p.error;
    }
    j["recommendation"] = rec;
  }
  return j;
}

std::string sweepHtml(const SweepReport& r, const std::string& plotPng) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>gspm sweep: " << html(r.scene)
    << "</title>\n<style>\n"
    << "body{font-family:sans-serif;margin:1em}table{border-collapse:collapse;font-size:13px}\n"
    << "th,td{border:1px solid #bbb;padding:2px 6px;text-align:right}th{cursor:pointer;"
       "background:#eee}\n"
    << "td.l{text-align:left}tr.failed{background:#fdd}tr.front{background:#dfd}\n"
    << ".run{display:inline-block;margin:6px;vertical-align:top;font-size:12px}"
       ".run img{width:192px;image-rendering:pixelated}\n"
    << "</style></head><body>\n";
  h << "<h1>gspm sweep: " << html(r.scene) << "</h1>\n<p>" << r.width << "x" << r.height << ", "
    << r.threads << " threads; reference " << html(r.reference) << "; metric " << html(r.metric)
    << ". Rows on the Pareto front are green; click a column header to sort.</p>\n";
  if (r.recommendation)
    h << "<p><b>Recommendation (" << html(r.recommendationAsked) << "):</b> "
      << html(r.recommendation->why) << "</p>\n";
  h << "<p><img src=\"" << html(plotPng) << "\" alt=\"error against time\" style=\"max-width:"
    << "100%\"></p>\n";
  std::vector<std::string> front;
  for (size_t i : r.front) front.push_back(r.points[i].setting.id());
  const auto onFront = [&](const SweepSetting& s) {
    return std::find(front.begin(), front.end(), s.id()) != front.end();
  };
  h << "<table id=\"runs\"><thead><tr>";
  const char* heads[] = {"run",      "curve",          "photons",   "spp",
                         "seed",     "trace s",        "kd-tree s", "precompute s",
                         "render s", "total s",        "rmse",      "masked rmse",
                         "rel mse",  "masked rel mse", "mae",       "error"};
  for (size_t i = 0; i < std::size(heads); ++i)
    h << "<th onclick=\"sortBy(" << i << ")\">" << heads[i] << "</th>";
  h << "</tr></thead><tbody>\n";
  for (const SweepRun& run : r.runs) {
    const bool photon = run.setting.integrator == "photon";
    const std::string id = html(run.id());
    std::vector<HtmlCell> cells = {{"<a href=\"#" + id + "\">" + id + "</a>", true},
                                   {html(run.setting.curve()), true},
                                   {photon ? std::to_string(run.setting.photons) : ""},
                                   {std::to_string(run.setting.spp)},
                                   {std::to_string(run.seed)}};
    const StageSeconds& t = run.seconds;
    for (double v : {t.photonTrace, t.kdBuild, t.precompute, t.render, t.total})
      cells.push_back({number(v)});
    for (const char* m : {"rmse", "masked_rmse", "rel_mse", "masked_rel_mse", "mae"})
      cells.push_back({run.ok ? number(metricValue(run.metrics, m)) : ""});
    cells.push_back({html(run.error), true});
    const char* cls = !run.ok ? "failed" : onFront(run.setting) ? "front" : "";
    h << "<tr class=\"" << cls << "\">" << htmlCells(cells) << "</tr>\n";
  }
  h << "</tbody></table>\n";
  if (!r.aggregates.empty()) {
    h << "<h2>Over seeds</h2>\n<table><tr><th>setting</th><th>runs</th><th>mean total s</th>"
      << "<th>mean " << html(r.metric) << "</th><th>bias&sup2;</th><th>variance</th></tr>\n";
    for (const SweepAggregate& a : r.aggregates)
      h << "<tr>"
        << htmlCells({{html(a.setting.id()), true},
                      {std::to_string(a.runs)},
                      {number(a.meanTotal)},
                      {number(a.meanMetric)},
                      {a.split ? number(a.split->bias2) : ""},
                      {a.split ? number(a.split->variance) : ""}})
        << "</tr>\n";
    h << "</table>\n";
  }
  h << "<h2>Images: run, reference, difference</h2>\n";
  for (const SweepRun& run : r.runs) {
    if (!run.ok) continue;
    h << "<div class=\"run\" id=\"" << html(run.id()) << "\"><div>" << html(run.id()) << " ("
      << number(run.seconds.total) << " s, " << html(r.metric) << " "
      << number(metricValue(run.metrics, r.metric)) << ")</div>"
      << "<img src=\"" << html(run.png) << "\" alt=\"run\"> <img src=\"" << html(r.referencePng)
      << "\" alt=\"reference\"> <img src=\"" << html(run.diffPng) << "\" alt=\"difference\""
      << " style=\"width:252px\"></div>\n";
  }
  // Sorting: numbers as numbers, empty cells last, a second click reverses.
  h << "<script>\nlet last=-1,asc=true;\nfunction sortBy(c){\n"
    << " const b=document.querySelector('#runs tbody');\n"
    << " asc=(c===last)?!asc:true;last=c;\n"
    << " const key=r=>{const t=r.cells[c].textContent;const n=parseFloat(t);"
       "return t===''?null:(isNaN(n)?t:n);};\n"
    << " const rows=[...b.rows].sort((x,y)=>{const a=key(x),d=key(y);"
       "if(a===null)return 1;if(d===null)return -1;"
       "const s=(typeof a==='number'&&typeof d==='number')?a-d:String(a).localeCompare(String(d));"
       "return asc?s:-s;});\n"
    << " rows.forEach(r=>b.appendChild(r));\n}\n</script>\n</body></html>\n";
  return h.str();
}

std::string imageId(const Image& image) {
  uint64_t h = 0xcbf29ce484222325ull;
  const auto mix = [&](const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  };
  mix(&image.width, sizeof image.width);
  mix(&image.height, sizeof image.height);
  mix(image.pixels.data(), image.pixels.size() * sizeof(Color));
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace gspm
