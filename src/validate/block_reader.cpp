/// @file
/// Block reading with read(2): no mapping of the whole file, one block of carry-over at most.
#include "validate/block_reader.hpp"

#include "validate/input_error.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace rotproof::validate {

block_reader::block_reader(const std::string& path, std::size_t block_size) : block_size_(block_size), path_(path) {
  if (path == "-") {
    fd_ = 0;
  } else {
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) throw input_error(0, 0, "cannot open '" + path + "': " + std::strerror(errno));
    owned_ = true;
  }
  struct stat st {};
  if (::fstat(fd_, &st) == 0 && S_ISREG(st.st_mode)) size_ = static_cast<long long>(st.st_size);
  if (::fstat(fd_, &st) == 0 && S_ISDIR(st.st_mode)) {
    if (owned_) ::close(fd_);
    throw input_error(0, 0, "'" + path + "' is a directory");
  }
}

block_reader::~block_reader() {
  if (owned_) ::close(fd_);
}

bool block_reader::fill() { return read_into(carry_); }

bool block_reader::read_into(std::string& buffer) {
  if (eof_) return false;
  const std::size_t old = buffer.size();
  buffer.resize(old + block_size_);
  ssize_t got = 0;
  for (;;) {
    got = ::read(fd_, &buffer[old], block_size_);
    if (got >= 0 || errno != EINTR) break;
  }
  if (got < 0) {
    buffer.resize(old);
    throw input_error(0, 0, "cannot read '" + path_ + "': " + std::strerror(errno));
  }
  buffer.resize(old + static_cast<std::size_t>(got));
  consumed_ += got;
  if (got == 0) eof_ = true;
  return got > 0;
}

bool block_reader::first_line(std::string& line, bool& unterminated) {
  std::size_t nl = std::string::npos;
  while ((nl = carry_.find('\n')) == std::string::npos && fill()) {
  }
  if (carry_.empty()) return false;
  unterminated = nl == std::string::npos;
  line = carry_.substr(0, unterminated ? carry_.size() : nl);
  carry_.erase(0, unterminated ? carry_.size() : nl + 1);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);  // UTF-8 byte-order mark
  return true;
}

bool block_reader::next_block(text_block& block) {
  // The carried partial line first, then reads straight into the block (no large copies),
  // until it holds a block's worth; the partial last line goes back to the carry.
  block.data.clear();
  block.data.swap(carry_);
  while (block.data.size() < block_size_ && read_into(block.data)) {
  }
  std::size_t last = block.data.rfind('\n');
  while (last == std::string::npos && read_into(block.data)) last = block.data.rfind('\n');  // a line longer than a block
  if (block.data.empty()) return false;
  block.first_line = 1;  // the workers number lines within the block; the merge adds the offset
  block.unterminated = eof_ && block.data.back() != '\n';  // the input's end: everything left
  if (!block.unterminated && last + 1 < block.data.size()) {
    carry_.assign(block.data, last + 1, std::string::npos);
    block.data.resize(last + 1);
  }
  return true;
}

}  // namespace rotproof::validate
