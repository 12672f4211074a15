#include "sph/scene_overrides.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <optional>
#include <vector>

#include "sph/scene_error.hpp"

namespace sph {
namespace {

bool is_below(std::string_view path, std::string_view ancestor) {
  return path.size() > ancestor.size() && path.starts_with(ancestor) &&
         (path[ancestor.size()] == '.' || path[ancestor.size()] == '[');
}

std::string_view trim(std::string_view text) {
  const auto space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  while (!text.empty() && space(text.front())) text.remove_prefix(1);
  while (!text.empty() && space(text.back())) text.remove_suffix(1);
  return text;
}

// One step of an override path: `name`, `name.0` (index or key, decided by the node found) or
// `[0]` (always an index).
struct Segment {
  std::string key;
  std::optional<std::size_t> index;  // set if the segment is all digits
  bool bracketed = false;            // written [i]: must index a list
};

std::optional<std::size_t> parse_index(std::string_view digits) {
  if (digits.empty() ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return std::nullopt;
  }
  std::size_t value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
  return value;
}

class OverrideWriter {
 public:
  OverrideWriter(std::string_view assignment, OverrideOrigins* origins)
      : assignment_(assignment), origins_(origins) {}

  void apply(YAML::Node root) {
    const std::size_t equals = assignment_.find('=');
    if (equals == std::string::npos) {
      fail("", "expected KEY.PATH=VALUE, e.g. --set fluids[0].density=1000");
    }
    const std::string_view key_text = trim(std::string_view(assignment_).substr(0, equals));
    const std::string_view value_text = trim(std::string_view(assignment_).substr(equals + 1));
    const std::vector<Segment> segments = split(key_text);
    const YAML::Node value = parse_value(value_text);

    // Walk with reset(), never operator=: assigning one YAML::Node to another overwrites the
    // referenced node in the tree instead of rebinding the handle.
    YAML::Node current;
    current.reset(root);
    std::string path;
    for (std::size_t i = 0; i < segments.size(); ++i) {
      const bool last = i + 1 == segments.size();
      const Segment& segment = segments[i];
      if (use_as_index(current, segment, path)) {
        const std::size_t index = *segment.index;
        path = join_index_path(path, index);
        if (last) {
          YAML::Node element = current[index];
          element = value;  // replaces the list element in place
          record(path);
        } else {
          YAML::Node next = current[index];
          current.reset(next);
        }
        continue;
      }
      if (!(current.IsMap() || current.IsNull())) {
        fail(path, "cannot set '" + segment.key + "' inside '" + path + "': it is " +
                       kind_of(current) + ", not a map" +
                       (current.IsSequence() ? " (index a list as " + path + "[0])" : ""));
      }
      path = join_key_path(path, segment.key);
      const bool existed = static_cast<const YAML::Node&>(current)[segment.key].IsDefined();
      if (last) {
        current[segment.key] = value;
        record(path);
      } else {
        if (!existed) {
          // Everything below is created from here on; check first that it can be, so that a
          // failing override leaves the tree untouched.
          require_no_index_below(segments, i, path);
          current[segment.key] = YAML::Node(YAML::NodeType::Map);
          record(path);  // created here, so errors on it (a misspelling?) point at --set
        }
        YAML::Node next = current[segment.key];
        current.reset(next);
      }
    }
  }

 private:
  // Overrides create maps only: a list index below a missing key has no list to index.
  void require_no_index_below(const std::vector<Segment>& segments, std::size_t created,
                              std::string path) const {
    for (std::size_t j = created + 1; j < segments.size(); ++j) {
      if (segments[j].bracketed) {
        fail(path, "cannot index [" + segments[j].key + "]: there is no list '" + path +
                       "' (overrides create maps, not lists)");
      }
      path = join_key_path(path, segments[j].key);
    }
  }

  [[noreturn]] void fail(const std::string& path, const std::string& message) const {
    throw SceneError::in_override(assignment_, path, message);
  }

  void record(const std::string& path) {
    if (origins_ != nullptr) origins_->record(path, assignment_);
  }

  static std::string kind_of(const YAML::Node& node) {
    if (node.IsScalar()) return "the single value '" + node.Scalar() + "'";
    if (node.IsSequence()) return "a list";
    if (node.IsMap()) return "a map";
    return "empty";
  }

  // Whether `segment` indexes `current` (a list) rather than naming a map key; validates the
  // index when it does.
  bool use_as_index(const YAML::Node& current, const Segment& segment,
                    const std::string& path) const {
    if (!segment.index) return false;
    if (!current.IsSequence()) {
      if (!segment.bracketed && (current.IsMap() || current.IsNull())) return false;
      if (!current.IsDefined() || current.IsNull()) {
        fail(path, "cannot index [" + std::to_string(*segment.index) + "]: there is no list '" +
                       path + "' (overrides create maps, not lists)");
      }
      fail(path, "cannot index [" + std::to_string(*segment.index) + "]: '" + path + "' is " +
                     kind_of(current) + ", not a list");
    }
    if (*segment.index >= current.size()) {
      fail(join_index_path(path, *segment.index), "index " + std::to_string(*segment.index) +
                                                      " is past the end of '" + path + "' (" +
                                                      std::to_string(current.size()) + " items)");
    }
    return true;
  }

  std::vector<Segment> split(std::string_view key_text) const {
    if (key_text.empty()) fail("", "empty key before '='");
    std::vector<Segment> segments;
    std::size_t pos = 0;
    const auto empty_segment = [&] {
      fail("", "empty key segment in '" + std::string(key_text) + "'");
    };
    while (pos < key_text.size()) {
      if (key_text[pos] == '[') {
        if (segments.empty()) empty_segment();
        const std::size_t close = key_text.find(']', pos);
        if (close == std::string_view::npos) {
          fail("", "missing ']' in '" + std::string(key_text) + "'");
        }
        const std::string_view digits = key_text.substr(pos + 1, close - pos - 1);
        const std::optional<std::size_t> index = parse_index(digits);
        if (!index) {
          fail("", "list index must be a non-negative integer, got '[" + std::string(digits) +
                       "]' in '" + std::string(key_text) + "'");
        }
        segments.push_back({std::string(digits), index, true});
        pos = close + 1;
        if (pos < key_text.size() && key_text[pos] != '.' && key_text[pos] != '[') {
          fail("", "expected '.' or '[' after ']' in '" + std::string(key_text) + "'");
        }
      } else {
        if (!segments.empty() && key_text[pos] == '.') ++pos;  // the separator
        const std::size_t end = std::min(key_text.find_first_of(".[", pos), key_text.size());
        if (end == pos) empty_segment();
        const std::string_view name = key_text.substr(pos, end - pos);
        segments.push_back({std::string(name), parse_index(name), false});
        pos = end;
        if (pos == key_text.size() - 1 && key_text[pos] == '.') empty_segment();
      }
    }
    return segments;
  }

  YAML::Node parse_value(std::string_view text) const {
    try {
      return YAML::Load(std::string(text));
    } catch (const YAML::Exception& e) {
      fail("", "value is not valid YAML: " + e.msg);
    }
  }

  std::string assignment_;
  OverrideOrigins* origins_;
};

}  // namespace

void OverrideOrigins::record(const std::string& path, const std::string& assignment) {
  for (auto it = by_path_.begin(); it != by_path_.end();) {
    it = is_below(it->first, path) ? by_path_.erase(it) : std::next(it);
  }
  by_path_[path] = assignment;
}

const std::string* OverrideOrigins::find(std::string_view path) const {
  std::string current(path);
  while (true) {
    const auto it = by_path_.find(current);
    if (it != by_path_.end()) return &it->second;
    if (current.empty()) return nullptr;
    current = parent_key_path(current);
  }
}

void apply_override(YAML::Node root, std::string_view assignment, OverrideOrigins& origins) {
  OverrideWriter(assignment, &origins).apply(root);
}

void apply_override(YAML::Node root, std::string_view assignment) {
  OverrideWriter(assignment, nullptr).apply(root);
}

std::string join_key_path(std::string_view parent, std::string_view key) {
  if (parent.empty()) return std::string(key);
  std::string path(parent);
  path += '.';
  path += key;
  return path;
}

std::string join_index_path(std::string_view parent, std::size_t index) {
  return std::string(parent) + "[" + std::to_string(index) + "]";
}

std::string parent_key_path(std::string_view path) {
  const std::size_t cut = path.find_last_of(".[");
  return cut == std::string_view::npos ? std::string() : std::string(path.substr(0, cut));
}

}  // namespace sph
