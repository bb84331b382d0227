#include "app/output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "deixis/common/leftovers.hpp"

namespace deixis::app {

bool is_plain_file_name(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos &&
         name.find('\0') == std::string::npos;
}

void write_new_file(const std::string& path, const std::string& content, const std::string& shown) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(fmt::format("{}: cannot create a file: {}", shown, std::strerror(errno)));
  auto fail = [&](const char* doing) {
    const int err = errno;
    ::close(fd);
    ::unlink(path.c_str());
    const char* hint = err == ENOSPC || err == EDQUOT ? " (the disk is full)"
                       : err == EFBIG                 ? " (the file size limit is reached)"
                                                      : "";
    throw std::runtime_error(fmt::format("{}: {}: {}{}", shown, doing, std::strerror(err), hint));
  };
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      fail("write failed");
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) fail("flushing to disk failed");
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(path.c_str());
    throw std::runtime_error(fmt::format("{}: write failed: {}", shown, std::strerror(err)));
  }
}

void write_file_atomic(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (fs::is_directory(target, ec)) throw std::runtime_error(fmt::format("{}: is a directory", path));
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) throw std::runtime_error(fmt::format("{}: folder {} does not exist", path, dir.string()));
  const fs::path tmp = dir / fmt::format(".{}.tmp.{}", target.filename().string(), ::getpid());
  remove_stale_temporaries(dir.string(), target.filename().string(), {"tmp"});  // of killed writers (and our pid)
  write_new_file(tmp.string(), content, path);
  fs::rename(tmp, target, ec);
  if (ec) {
    std::error_code e2;
    fs::remove(tmp, e2);
    throw std::runtime_error(fmt::format("{}: cannot rename into place: {}", path, ec.message()));
  }
}

}  // namespace deixis::app
