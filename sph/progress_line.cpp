#include "sph/progress_line.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace sph {

namespace {

template <class... Args>
std::string printf_string(const char* format, Args... args) {
  char buf[128];
  const int n = std::snprintf(buf, sizeof buf, format, args...);
  return std::string(buf, n < 0 ? 0 : std::min<std::size_t>(n, sizeof buf - 1));
}

}  // namespace

std::string format_engineering(double value, std::string_view unit) {
  const std::string u(unit);
  if (!std::isfinite(value)) return printf_string("%g %s", value, u.c_str());
  if (value == 0.0) return "0 " + u;

  // Round to three significant digits first, so 999.7 us becomes "1.00 ms", not "1000 us".
  const std::string sci = printf_string("%.2e", value);
  const double rounded = std::strtod(sci.c_str(), nullptr);
  const int exponent = std::atoi(std::strchr(sci.c_str(), 'e') + 1);
  const int group = exponent >= 0 ? exponent / 3 * 3 : -((-exponent + 2) / 3 * 3);
  static constexpr const char* kPrefixes[] = {"f", "p", "n", "u", "m", "", "k", "M", "G"};
  const int index = group / 3 + 5;
  if (index < 0 || index > 8) return sci + " " + u;

  const double mantissa = rounded / std::pow(10.0, group);
  const int decimals = 2 - (exponent - group);
  return printf_string("%.*f %s%s", decimals, mantissa, kPrefixes[index], u.c_str());
}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "--";
  if (seconds < 10.0) return printf_string("%.1fs", seconds);
  const long long s = std::llround(seconds);
  if (s < 60) return printf_string("%llds", s);
  if (s < 3600) return printf_string("%lldm%02llds", s / 60, s % 60);
  const long long m = (s + 30) / 60;  // minutes, rounded
  if (m < 24 * 60) return printf_string("%lldh%02lldm", m / 60, m % 60);
  const long long h = (m + 30) / 60;
  return printf_string("%lldd%02lldh", h / 24, h % 24);
}

std::string format_progress(double t_sim, double t_end, double wall_s, double dt,
                            std::string_view limiter) {
  std::string line = printf_string("t %.4g / %.4g s | ", t_sim, t_end);
  line += t_end > 0.0 ? printf_string("%.1f%%", 100.0 * t_sim / t_end) : std::string("--%");
  line += " | wall " + format_duration(wall_s);

  double eta = -1.0;  // unknown
  if (t_sim >= t_end)
    eta = 0.0;
  else if (t_sim > 0.0 && wall_s > 0.0)
    eta = wall_s * (t_end - t_sim) / t_sim;
  line += " | ETA " + format_duration(eta);

  line += " | dt " + format_engineering(dt, "s");
  if (!limiter.empty()) {
    line += " (";
    line += limiter;
    line += ')';
  }
  return line;
}

bool stderr_is_terminal() {
  return ::isatty(::fileno(stderr)) == 1;
}

ProgressLine::ProgressLine(double t_end, std::ostream& out, bool interactive,
                           std::optional<double> interval_s)
    : t_end_(t_end),
      out_(out),
      interactive_(interactive),
      interval_(std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(interval_s.value_or(interactive ? 0.2 : 10.0)))) {}

ProgressLine::~ProgressLine() {
  try {
    finish();
  } catch (...) {
    // A failing stream must not turn unwinding into termination.
  }
}

void ProgressLine::update(double t_sim, double dt, std::string_view limiter) {
  t_sim_ = t_sim;
  dt_ = dt;
  limiter_.assign(limiter);  // limiter names fit the small-string buffer: no allocation
  pending_ = true;
  const auto now = Clock::now();
  if (printed_ && now - last_print_ < interval_) return;
  print(now);
}

void ProgressLine::finish() {
  if (finished_) return;
  finished_ = true;
  if (pending_) print(Clock::now());
  if (interactive_ && printed_) out_ << '\n' << std::flush;
}

void ProgressLine::print(Clock::time_point now) {
  const double wall = std::chrono::duration<double>(now - start_).count();
  const std::string line = format_progress(t_sim_, t_end_, wall, dt_, limiter_);
  if (interactive_) {
    out_ << '\r' << line;
    if (line.size() < last_length_) out_ << std::string(last_length_ - line.size(), ' ');
    out_ << std::flush;
    last_length_ = line.size();
  } else {
    out_ << line << '\n' << std::flush;
  }
  last_print_ = now;
  printed_ = true;
  pending_ = false;
}

}  // namespace sph
