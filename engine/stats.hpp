// What a run did and how long it took: stage times, the plan of passes (which
// ran and why), and free-form sections (photons, gather) as JSON.
#pragma once

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace gspm {

struct PassRecord {
  std::string name;
  bool ran = false;
  std::string why;
};

class RenderStats {
 public:
  void addPass(std::string name, bool ran, std::string why);
  // Adds `seconds` to stage `stage` (stages keep their first-seen order).
  void addTime(const std::string& stage, double seconds);
  double time(const std::string& stage) const;
  const std::vector<PassRecord>& passes() const { return passes_; }
  // Sections such as "photons" that a pass fills in.
  nlohmann::json& section(const std::string& name) { return sections_[name]; }
  nlohmann::json toJson() const;  // {"time_s": {...}, "passes": [...], sections...}

 private:
  std::vector<PassRecord> passes_;
  std::vector<std::pair<std::string, double>> times_;
  nlohmann::json sections_ = nlohmann::json::object();
};

// Adds the lifetime of the object to a stage of `stats`.
class StageTimer {
 public:
  StageTimer(RenderStats& stats, std::string stage)
      : stats_(stats), stage_(std::move(stage)), start_(std::chrono::steady_clock::now()) {}
  ~StageTimer() { stats_.addTime(stage_, seconds()); }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  RenderStats& stats_;
  std::string stage_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace gspm
