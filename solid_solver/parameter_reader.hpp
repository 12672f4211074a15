// Where a constitutive model or an effect reads its numbers from.
//
// The scene loader implements this over a YAML node (errors carry file:line:col); tests and
// benchmarks use MapParameters. Keeping the physics units behind this small interface means a
// model never depends on the scene format.
#pragma once

#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

namespace solid {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

class ParameterReader {
 public:
  virtual ~ParameterReader() = default;
  // A required number in the open interval (lower, upper).
  virtual double required(const std::string& key, double lower, double upper) = 0;
  // An optional number in the closed interval [lower, upper]; `fallback` when absent.
  virtual double optional(const std::string& key, double fallback, double lower, double upper) = 0;
};

class MapParameters final : public ParameterReader {
 public:
  MapParameters(std::map<std::string, double> values) : values_(std::move(values)) {}

  double required(const std::string& key, double lower, double upper) override {
    const auto it = values_.find(key);
    if (it == values_.end()) throw std::invalid_argument("missing parameter '" + key + "'");
    if (!(it->second > lower && it->second < upper))
      throw std::invalid_argument("parameter '" + key + "' out of range");
    return it->second;
  }
  double optional(const std::string& key, double fallback, double lower, double upper) override {
    const auto it = values_.find(key);
    if (it == values_.end()) return fallback;
    if (!(it->second >= lower && it->second <= upper))
      throw std::invalid_argument("parameter '" + key + "' out of range");
    return it->second;
  }

 private:
  std::map<std::string, double> values_;
};

}  // namespace solid
