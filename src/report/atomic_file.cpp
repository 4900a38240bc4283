/// @file
/// Atomic file replacement: temporary file in the same directory, fsync, rename.
#include "report/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <stdexcept>
#include <system_error>

namespace rotproof {
namespace {

[[noreturn]] void fail(const std::string& path, int error) {
  throw std::runtime_error("write_file_atomically(): " + path + ": " + std::generic_category().message(error));
}

std::string random_suffix(std::mt19937& generator) {
  static const char alphabet[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  std::uniform_int_distribution<std::size_t> pick(0, sizeof alphabet - 2);
  std::string out;
  for (int i = 0; i < 6; ++i) out += alphabet[pick(generator)];
  return out;
}

// Like mkstemp, but created with mode 0666 so that the kernel applies the umask: mkstemp's
// 0600 would leave every report readable only by its owner, and reading the umask to fix that
// up afterwards would race with other threads.
int create_temporary(const std::string& path, std::string& temporary) {
  std::mt19937 generator(std::random_device{}());
  for (int attempt = 0; attempt < 100; ++attempt) {
    temporary = path + ".tmp." + random_suffix(generator);
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  return -1;
}

void write_all(int fd, const std::string& content, const std::function<void(int)>& on_error) {
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      on_error(errno);
      return;
    }
    // write() may write less than asked (signals, quotas); keep going from where it stopped.
    data += written;
    left -= static_cast<std::size_t>(written);
  }
}

// A device or pipe (/dev/null, /dev/stdout, a FIFO) cannot be replaced by renaming a file over
// it, and must not be: it is written in place.
bool write_to_special_file(const std::string& path, const std::string& content) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return false;
  if (S_ISDIR(info.st_mode)) fail(path, EISDIR);
  if (S_ISREG(info.st_mode)) return false;
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) fail(path, errno);
  write_all(fd, content, [&](int error) {
    ::close(fd);
    fail(path, error);
  });
  if (::close(fd) != 0) fail(path, errno);
  return true;
}

// The file a symbolic link names, so that the rename replaces the target, not the link.
std::string resolve_link(const std::string& path) {
  struct stat info {};
  if (::lstat(path.c_str(), &info) != 0 || !S_ISLNK(info.st_mode)) return path;
  char* target = ::realpath(path.c_str(), nullptr);
  if (target == nullptr) return path;  // a dangling link: replaced like a missing file
  const std::string resolved = target;
  std::free(target);
  return resolved;
}

}  // namespace

void write_file_atomically(const std::string& requested_path, const std::string& content) {
  if (write_to_special_file(requested_path, content)) return;
  const std::string path = resolve_link(requested_path);
  std::string temporary;
  int fd = create_temporary(path, temporary);
  if (fd < 0) fail(path, errno);

  auto abandon = [&](int error) {
    if (fd >= 0) ::close(fd);
    ::unlink(temporary.c_str());
    fail(path, error);
  };

  write_all(fd, content, abandon);
  // Without fsync a crash right after the rename could leave path naming an empty file.
  if (::fsync(fd) != 0) abandon(errno);
  const int closed = ::close(fd);
  fd = -1;
  if (closed != 0) abandon(errno);
  if (std::rename(temporary.c_str(), path.c_str()) != 0) abandon(errno);
}

}  // namespace rotproof
