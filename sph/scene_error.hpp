// The one error type for bad scene input. Every message names where the bad value came from (a
// file position or a command-line override) and the key path, so a user can fix the scene
// without reading code. Callers catch it at main() and exit with code 2.
#pragma once

#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sph {

class SceneError : public std::runtime_error {
 public:
  // An error at a position in a scene file. line and column are 1-based; 0 means unknown (then
  // what() names the file only). An empty key_path means the document as a whole.
  SceneError(std::string file, int line, int column, std::string key_path, std::string message);

  // An error on a value that a command-line override `--set ASSIGNMENT` put into the scene.
  static SceneError in_override(std::string assignment, std::string key_path, std::string message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& key_path() const { return key_path_; }
  const std::string& message() const { return message_; }
  // The override text (without "--set "), or empty if the value came from the file.
  const std::string& override_assignment() const { return override_; }

 private:
  SceneError(std::string location, std::string file, int line, int column, std::string override,
             std::string key_path, std::string message);

  std::string file_;
  int line_ = 0;
  int column_ = 0;
  std::string override_;
  std::string key_path_;
  std::string message_;
};

// Levenshtein distance, used to suggest the intended spelling of a misspelt key or value.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate `given` most plausibly is a typo of (small edit distance, or `given` is a
// prefix of it), for "did you mean" hints; nullopt if none is close.
std::optional<std::string> closest_name(std::string_view given,
                                        const std::vector<std::string>& candidates);

// "a, b, c": the list form used in messages.
std::string join_names(const std::vector<std::string>& names);
std::string join_names(std::initializer_list<std::string_view> names);

}  // namespace sph
