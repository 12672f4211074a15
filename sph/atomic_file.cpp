#include "sph/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <system_error>

namespace sph {

namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what, int err) {
  throw std::runtime_error("cannot write '" + path.string() + "': " + what + ": " +
                           std::system_category().message(err));
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  if (path.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec) fail(path, "creating directory '" + path.parent_path().string() + "'", ec.value());
  }

  std::filesystem::path tmp = path;
  tmp += ".tmp";
  errno = 0;
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) fail(path, "opening '" + tmp.string() + "'", errno);

  // errno is not guaranteed to be set by stdio on every failure; EIO keeps the error visible.
  int err = 0;
  if (std::fwrite(content.data(), 1, content.size(), f) != content.size())
    err = errno ? errno : EIO;
  // fclose flushes the stdio buffer, so a full disk may only show up here.
  if (std::fclose(f) != 0 && err == 0) err = errno ? errno : EIO;
  if (err != 0) {
    std::remove(tmp.c_str());
    fail(path, "writing '" + tmp.string() + "'", err);
  }

  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    err = errno;
    std::remove(tmp.c_str());
    fail(path, "renaming '" + tmp.string() + "'", err);
  }
}

}  // namespace sph
