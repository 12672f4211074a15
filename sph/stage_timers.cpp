#include "sph/stage_timers.hpp"

namespace sph {

std::size_t StageTimers::slot(std::string_view name) {
  if (auto it = index_.find(name); it != index_.end()) return it->second;
  entries_.emplace_back(std::string(name), 0.0);
  index_.emplace(std::string(name), entries_.size() - 1);
  return entries_.size() - 1;
}

double StageTimers::seconds(std::string_view name) const {
  const auto it = index_.find(name);
  return it == index_.end() ? 0.0 : entries_[it->second].second;
}

nlohmann::json StageTimers::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, s] : entries_) j[name] = s;
  return j;
}

}  // namespace sph
