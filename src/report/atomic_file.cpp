/// @file
/// Atomic file replacement: temporary file in the same directory, fsync, rename.
#include "report/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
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

}  // namespace

void write_file_atomically(const std::string& path, const std::string& content) {
  std::string temporary;
  int fd = create_temporary(path, temporary);
  if (fd < 0) fail(path, errno);

  auto abandon = [&](int error) {
    if (fd >= 0) ::close(fd);
    ::unlink(temporary.c_str());
    fail(path, error);
  };

  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      abandon(errno);
    }
    // write() may write less than asked (signals, quotas); keep going from where it stopped.
    data += written;
    left -= static_cast<std::size_t>(written);
  }
  // Without fsync a crash right after the rename could leave path naming an empty file.
  if (::fsync(fd) != 0) abandon(errno);
  const int closed = ::close(fd);
  fd = -1;
  if (closed != 0) abandon(errno);
  if (std::rename(temporary.c_str(), path.c_str()) != 0) abandon(errno);
}

}  // namespace rotproof
