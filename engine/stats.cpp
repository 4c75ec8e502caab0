#include "engine/stats.hpp"

namespace gspm {

void RenderStats::addPass(std::string name, bool ran, std::string why) {
  passes_.push_back({std::move(name), ran, std::move(why)});
}

void RenderStats::addTime(const std::string& stage, double seconds) {
  for (auto& [name, t] : times_) {
    if (name == stage) {
      t += seconds;
      return;
    }
  }
  times_.emplace_back(stage, seconds);
}

double RenderStats::time(const std::string& stage) const {
  for (const auto& [name, t] : times_)
    if (name == stage) return t;
  return 0.0;
}

nlohmann::json RenderStats::toJson() const {
  nlohmann::json j = sections_;
  nlohmann::json times = nlohmann::json::object();
  for (const auto& [name, t] : times_) times[name] = t;
  j["time_s"] = times;
  nlohmann::json passes = nlohmann::json::array();
  for (const PassRecord& p : passes_)
    passes.push_back({{"name", p.name}, {"ran", p.ran}, {"why", p.why}});
  j["passes"] = passes;
  return j;
}

}  // namespace gspm
