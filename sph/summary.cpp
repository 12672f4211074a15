#include "sph/summary.hpp"

#include "sph/atomic_file.hpp"

namespace sph {

Summary::Summary(std::filesystem::path file) : file_(std::move(file)) {
  json_["status"] = "running";
}

void Summary::set_status_completed() {
  json_["status"] = "completed";
  json_.erase("abort_reason");
}

void Summary::set_status_aborted(std::string reason) {
  json_["status"] = "aborted";
  json_["abort_reason"] = std::move(reason);
}

void Summary::write() const {
  std::string text = json_.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
  text += '\n';
  write_file_atomically(file_, text);
}

}  // namespace sph
