/// @file
/// Atomic file replacement: temporary file in the same directory, fsync, rename.
#include "report/atomic_file.hpp"

#include "rotproof/io_error.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <climits>
#include <random>
#include <stdexcept>
#include <system_error>

namespace rotproof {
namespace {

[[noreturn]] void fail(const std::string& path, int error) {
  throw io_error("write_file_atomically(): " + path + ": " + std::generic_category().message(error));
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

// A device or pipe (/dev/null, /dev/stdout, a FIFO) cannot be replaced by renaming a file over
// it, and must not be: it is written in place.
bool is_special_file(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return false;
  if (S_ISDIR(info.st_mode)) fail(path, EISDIR);
  return !S_ISREG(info.st_mode);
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

int write_pieces(int fd, const std::vector<std::string_view>& pieces) {
  std::vector<iovec> pending;
  pending.reserve(pieces.size());
  for (const std::string_view piece : pieces)
    if (!piece.empty()) pending.push_back({const_cast<char*>(piece.data()), piece.size()});  // NOLINT: writev only reads
  std::size_t first = 0;
  while (first < pending.size()) {
    const int count = static_cast<int>(std::min<std::size_t>(pending.size() - first, IOV_MAX));
    const ssize_t written = ::writev(fd, pending.data() + first, count);
    if (written < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    if (written == 0) return EIO;  // nothing taken and no error: give up rather than spin
    // writev may write less than asked (signals, quotas, pipes): skip what went, go on from there.
    auto left = static_cast<std::size_t>(written);
    while (first < pending.size() && left >= pending[first].iov_len) left -= pending[first++].iov_len;
    if (left > 0) {
      pending[first].iov_base = static_cast<char*>(pending[first].iov_base) + left;
      pending[first].iov_len -= left;
    }
  }
  return 0;
}

void write_file_atomically(const std::string& path, const std::string& content) {
  write_file_atomically(path, std::vector<std::string_view>{content});
}

file_replacement::file_replacement(const std::string& requested_path) {
  if (is_special_file(requested_path)) {
    path_ = requested_path;
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd_ < 0) fail(path_, errno);
    return;
  }
  path_ = resolve_link(requested_path);
  fd_ = create_temporary(path_, temporary_);
  if (fd_ < 0) fail(path_, errno);
}

file_replacement::~file_replacement() {
  if (fd_ >= 0) ::close(fd_);
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
}

void file_replacement::abandon(int error) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
  temporary_.clear();
  fail(path_, error);
}

void file_replacement::write(const std::vector<std::string_view>& pieces) {
  if (fd_ < 0) fail(path_, EBADF);
  if (const int error = write_pieces(fd_, pieces); error != 0) abandon(error);
}

void file_replacement::commit() {
  if (fd_ < 0) fail(path_, EBADF);
  // Without fsync a crash right after the rename could leave path naming an empty file.
  if (!temporary_.empty() && ::fsync(fd_) != 0) abandon(errno);
  const int closed = ::close(fd_);
  fd_ = -1;
  if (closed != 0) abandon(errno);
  if (temporary_.empty()) return;
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) abandon(errno);
  temporary_.clear();
}

void write_file_atomically(const std::string& path, const std::vector<std::string_view>& pieces) {
  file_replacement file(path);
  file.write(pieces);
  file.commit();
}

}  // namespace rotproof
