// OUT/summary.json: the machine-readable account of a run (DESIGN.md, "Output contract").
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace sph {

class Summary {
 public:
  // Starts as {"status": "running"}, so a summary written during a run, or left behind by a
  // crash, says so.
  explicit Summary(std::filesystem::path file);

  nlohmann::json& json() { return json_; }
  const nlohmann::json& json() const { return json_; }
  const std::filesystem::path& file() const { return file_; }

  // "status": "completed" (removes any "abort_reason").
  void set_status_completed();
  // "status": "aborted", "abort_reason": reason.
  void set_status_aborted(std::string reason);

  // Pretty prints (2 spaces, trailing newline) and writes atomically. Invalid UTF-8 in strings is
  // replaced rather than thrown on: a summary must get written even when a message is garbled.
  void write() const;

 private:
  std::filesystem::path file_;
  nlohmann::json json_;
};

}  // namespace sph
