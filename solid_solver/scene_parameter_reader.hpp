// ParameterReader over a scene map: range errors become SceneErrors at the key's line:column.
#pragma once

#include <sstream>

#include "solid_solver/parameter_reader.hpp"
#include "sph/scene_node.hpp"

namespace solid {

class SceneParameterReader final : public ParameterReader {
 public:
  explicit SceneParameterReader(sph::SceneNode node) : node_(std::move(node)) {}

  double required(const std::string& key, double lower, double upper) override {
    return check(key, node_.get<double>(key), lower, upper, true);
  }
  double optional(const std::string& key, double fallback, double lower, double upper) override {
    if (!node_.has(key)) return fallback;
    return check(key, node_.get<double>(key), lower, upper, false);
  }

 private:
  double check(const std::string& key, double value, double lower, double upper, bool open) {
    const bool inside =
        open ? (value > lower && value < upper) : (value >= lower && value <= upper);
    if (!inside) {
      std::ostringstream message;
      message << "expected a number in " << (open ? "(" : "[") << lower << ", " << upper
              << (open ? ")" : "]") << ", got " << value;
      node_.fail_at(key, message.str());
    }
    return value;
  }
  sph::SceneNode node_;
};

}  // namespace solid
