#include "pendular/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "pendular/error.hpp"

namespace pendular {
namespace {

std::string errno_text() { return std::strerror(errno); }

void write_all(int fd, const std::string& bytes, const std::string& path) {
  const char* p = bytes.data();
  size_t left = bytes.size();
  while (left > 0) {
    const ssize_t k = ::write(fd, p, left);
    if (k < 0) {
      if (errno == EINTR) continue;
      const std::string why = errno_text();
      ::close(fd);
      throw RunError("cannot write " + path + ": " + why);
    }
    p += k;
    left -= static_cast<size_t>(k);
  }
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& bytes, bool sync) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw RunError("cannot create " + tmp + ": " + errno_text());
  try {
    write_all(fd, bytes, tmp);
    if (sync && ::fsync(fd) != 0) {
      const std::string why = errno_text();
      ::close(fd);
      throw RunError("cannot flush " + tmp + " to disk: " + why);
    }
    if (::close(fd) != 0) throw RunError("cannot close " + tmp + ": " + errno_text());
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw RunError("cannot rename " + tmp + " to " + path + ": " + errno_text());
  } catch (...) {
    ::unlink(tmp.c_str());  // the old file stays as it was; no half-written temporary is left
    throw;
  }
  if (sync) {
    // The rename itself is durable only once the directory is flushed.
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    const std::string dir = parent.empty() ? std::string(".") : parent.string();
    const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
      ::fsync(dfd);
      ::close(dfd);
    }
  }
}

}  // namespace pendular
