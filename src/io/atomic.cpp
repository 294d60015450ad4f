// Atomic file writes (see atomic.hpp).
#include "io/atomic.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace talus {

void write_atomic_with(const std::string& path, const std::function<void(const std::string& tmp)>& fill) {
  std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  const std::string tmp = path + ".tmp." + std::to_string(getpid());
  std::error_code ec;
  try {
    fill(tmp);
  } catch (...) {
    std::filesystem::remove(tmp, ec);
    throw;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + why);
  }
}

namespace {
// The reason of the last failed call (a stream keeps errno from the write that failed).
std::string reason() { return errno ? std::strerror(errno) : "unknown error"; }
}  // namespace

void write_atomic(const std::string& path, const std::string& content) {
  write_atomic_with(path, [&](const std::string& tmp) {
    errno = 0;
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("cannot write " + tmp + ": " + reason());
    f << content;
    f.flush();
    if (!f) throw std::runtime_error("write failed: " + tmp + ": " + reason());
  });
}

}  // namespace talus
