// One-line progress report of a run: simulated time, percent, wall time, ETA, dt and its limiter.
//
// On a terminal the line is rewritten in place a few times per second; in logs (CI, batch jobs)
// a plain line is printed rarely, so logs stay short.
#pragma once

#include <chrono>
#include <cstddef>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>

namespace sph {

// "1.23 us", "456 ms", "12.0 s": three significant digits, SI prefix from f to G.
std::string format_engineering(double value, std::string_view unit);

// "4.2s", "37s", "1m23s", "2h05m", "3d04h"; "--" for negative or non-finite input.
std::string format_duration(double seconds);

// E.g. "t 0.25 / 1 s | 25.0% | wall 10.0s | ETA 30s | dt 12.3 us (acoustic)". The ETA assumes the
// average simulated-time rate so far holds; "--" while nothing has been simulated.
std::string format_progress(double t_sim, double t_end, double wall_s, double dt,
                            std::string_view limiter);

bool stderr_is_terminal();

class ProgressLine {
 public:
  // interval_s: minimum wall time between prints; default 0.2 s interactive, 10 s otherwise.
  explicit ProgressLine(double t_end, std::ostream& out = std::cerr,
                        bool interactive = stderr_is_terminal(),
                        std::optional<double> interval_s = std::nullopt);
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  ~ProgressLine();

  // Records the state; prints on the first call and then at most once per interval. When it does
  // not print it costs one clock read.
  void update(double t_sim, double dt, std::string_view limiter);

  // Prints the latest state if not yet shown and ends the interactive line. Idempotent; also
  // called by the destructor.
  void finish();

 private:
  using Clock = std::chrono::steady_clock;

  void print(Clock::time_point now);

  double t_end_;
  std::ostream& out_;
  bool interactive_;
  Clock::duration interval_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_print_{};
  bool printed_ = false;  // anything printed yet
  bool pending_ = false;  // latest update not yet shown
  bool finished_ = false;
  std::size_t last_length_ = 0;  // of the interactive line, to blank leftovers of a longer one
  double t_sim_ = 0.0;
  double dt_ = 0.0;
  std::string limiter_;
};

}  // namespace sph
