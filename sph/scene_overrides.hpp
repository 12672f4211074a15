// Command-line overrides of scene values: `--set fluids[0].density=1000`. An override edits the
// parsed YAML tree before any reader sees it, so the scene readers need no override logic of
// their own; only error messages must know that a value came from the command line, which
// OverrideOrigins records.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <string>
#include <string_view>

namespace sph {

// Which key paths (in SceneNode::path() form, e.g. "fluids[0].density") were written by which
// override, so that errors on them point at the `--set` text instead of a file position.
class OverrideOrigins {
 public:
  // `path` (and everything below it) now comes from `assignment`. Entries below `path` left by
  // earlier overrides are forgotten: their values were replaced.
  void record(const std::string& path, const std::string& assignment);

  // The assignment that wrote `path` or its nearest recorded ancestor; nullptr if none did.
  const std::string* find(std::string_view path) const;

  bool empty() const { return by_path_.empty(); }

 private:
  std::map<std::string, std::string, std::less<>> by_path_;
};

// Applies one `key.path=value` assignment to `root`. Path segments are map keys separated by
// '.', list indices are written `name[0]` or `name.0` (a numeric segment indexes a list and is a
// key on a map). The value is parsed as YAML, so `[1, 2]`, `true`, `1e-3` and `{box: ...}` work.
// Missing intermediate maps are created (the scene's consumption check then flags misspellings).
// Throws SceneError located at `--set assignment` for: no '=', an empty key, indexing a scalar or
// a missing list, an index past the end of a list, a value that is not valid YAML.
void apply_override(YAML::Node root, std::string_view assignment, OverrideOrigins& origins);
void apply_override(YAML::Node root, std::string_view assignment);

// "a.b" + "c" -> "a.b.c"; "" + "c" -> "c". The path notation shared with SceneNode.
std::string join_key_path(std::string_view parent, std::string_view key);
std::string join_index_path(std::string_view parent, std::size_t index);

// "fluids[0].density" -> "fluids[0]" -> "fluids" -> "".
std::string parent_key_path(std::string_view path);

}  // namespace sph
