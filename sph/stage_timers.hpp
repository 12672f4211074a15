// Named, accumulating wall-clock timers for the per-stage breakdown in summary.json.
//
// Single-threaded by design: stages are timed from the driver loop, around parallel regions, not
// inside them.
#pragma once

#include <chrono>
#include <cstddef>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sph {

class StageTimers {
 public:
  using Clock = std::chrono::steady_clock;

  // Adds the time from construction to stop() or destruction to its stage. Move-only.
  class Scope {
   public:
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;
    Scope(Scope&& other) noexcept
        : timers_(std::exchange(other.timers_, nullptr)),
          slot_(other.slot_),
          start_(other.start_) {}
    Scope& operator=(Scope&&) = delete;
    ~Scope() { stop(); }

    // Ends the measurement early; later calls (and the destructor) do nothing.
    void stop() {
      if (timers_ == nullptr) return;
      timers_->entries_[slot_].second +=
          std::chrono::duration<double>(Clock::now() - start_).count();
      timers_ = nullptr;
    }

   private:
    friend class StageTimers;
    Scope(StageTimers* timers, std::size_t slot)
        : timers_(timers), slot_(slot), start_(Clock::now()) {}

    StageTimers* timers_;
    std::size_t slot_;
    Clock::time_point start_;
  };

  // Creates the stage on first use (at 0 s). Nested scopes of the same stage count twice.
  [[nodiscard]] Scope scope(std::string_view name) { return Scope(this, slot(name)); }

  // Adds externally measured time (e.g. reported by another participant).
  void add(std::string_view name, double seconds) { entries_[slot(name)].second += seconds; }

  // 0 for a stage that never ran.
  double seconds(std::string_view name) const;

  // Stages in order of first use.
  const std::vector<std::pair<std::string, double>>& all() const { return entries_; }

  // {name: seconds}. Note nlohmann::json objects sort keys; all() keeps the order.
  nlohmann::json to_json() const;

 private:
  std::size_t slot(std::string_view name);

  std::vector<std::pair<std::string, double>> entries_;
  std::map<std::string, std::size_t, std::less<>> index_;  // transparent: no string per lookup
};

}  // namespace sph
