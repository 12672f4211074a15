#include "sph/scene_error.hpp"

#include <algorithm>
#include <utility>

namespace sph {
namespace {

std::string file_location(const std::string& file, int line, int column) {
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(std::max(column, 1));
}

std::string compose(const std::string& location, const std::string& key_path,
                    const std::string& message) {
  std::string text = location + ": ";
  if (!key_path.empty()) text += key_path + ": ";
  return text + message;
}

}  // namespace

SceneError::SceneError(std::string file, int line, int column, std::string key_path,
                       std::string message)
    : SceneError(file_location(file, line, column), file, line, column, "", std::move(key_path),
                 std::move(message)) {}

SceneError SceneError::in_override(std::string assignment, std::string key_path,
                                   std::string message) {
  std::string location = "--set " + assignment;
  return SceneError(std::move(location), "", 0, 0, std::move(assignment), std::move(key_path),
                    std::move(message));
}

SceneError::SceneError(std::string location, std::string file, int line, int column,
                       std::string override, std::string key_path, std::string message)
    : std::runtime_error(compose(location, key_path, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      override_(std::move(override)),
      key_path_(std::move(key_path)),
      message_(std::move(message)) {}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // One row of the dynamic-programming table suffices.
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

std::optional<std::string> closest_name(std::string_view given,
                                        const std::vector<std::string>& candidates) {
  const std::string* best = nullptr;
  std::size_t best_distance = 0;
  for (const std::string& candidate : candidates) {
    const std::size_t d = edit_distance(given, candidate);
    if (best == nullptr || d < best_distance) {
      best = &candidate;
      best_distance = d;
    }
  }
  // A third of the length (at least 1, at most 3) keeps suggestions to plausible typos; beyond
  // that, and for names of one or two letters, a suggestion misleads more often than it helps.
  const std::size_t limit = given.size() < 3 ? 0 : std::clamp<std::size_t>(given.size() / 3, 1, 3);
  if (best != nullptr && best_distance > 0 && best_distance <= limit) return *best;
  // An abbreviation ("wendland" for "wendland_c2").
  if (given.size() >= 3) {
    for (const std::string& candidate : candidates) {
      if (candidate.size() > given.size() && candidate.starts_with(given)) return candidate;
    }
  }
  return std::nullopt;
}

std::string join_names(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) {
    if (!text.empty()) text += ", ";
    text += name;
  }
  return text;
}

std::string join_names(std::initializer_list<std::string_view> names) {
  return join_names(std::vector<std::string>(names.begin(), names.end()));
}

}  // namespace sph
