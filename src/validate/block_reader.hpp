/// @file
/// Reading an input (a file, or standard input for "-") in blocks of whole lines, so that
/// memory stays flat however large the file is; the first line on its own (the header).
#pragma once

#include <cstring>
#include <string>
#include <string_view>

namespace rotproof::validate {

/// Whole lines, the first numbered first_line (1 from next_block: counting lines is left to
/// the worker threads, and the in-order merge adds each block's offset). unterminated: the
/// input ended without a newline after the block's last line.
struct text_block {
  std::string data;
  long first_line = 1;
  bool unterminated = false;
};

class block_reader {
 public:
  /// Opens path ("-" for standard input). Throws input_error (line 0) when it cannot be opened.
  explicit block_reader(const std::string& path, std::size_t block_size = std::size_t{1} << 20);
  ~block_reader();
  block_reader(const block_reader&) = delete;
  block_reader& operator=(const block_reader&) = delete;

  /// The first line without its line end, a UTF-8 byte-order mark removed; false when the
  /// input is empty. Call once, before next_block.
  bool first_line(std::string& line, bool& unterminated);
  /// The next block of whole lines; false at the end of the input.
  bool next_block(text_block& block);

  long long size() const { return size_; }       ///< -1 when unknown (a pipe)
  long long consumed() const { return consumed_; }
  bool is_regular_file() const { return size_ >= 0; }

 private:
  bool fill();  // appends up to block_size bytes to carry_; false at end of input
  bool read_into(std::string& buffer);  // appends up to block_size bytes; false at end of input
  int fd_ = -1;
  bool owned_ = false;
  bool eof_ = false;
  std::size_t block_size_;
  std::string carry_;
  long long size_ = -1;
  long long consumed_ = 0;
  std::string path_;
};

/// Calls f(line, line_number, unterminated) for each line of the block, line ends (LF or
/// CRLF) removed; unterminated only for the input's last line when it has no newline.
template <class F>
void for_each_line(const text_block& block, F&& f) {
  const char* p = block.data.data();
  const char* end = p + block.data.size();
  long number = block.first_line;
  while (p < end) {
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
    const char* line_end = nl != nullptr ? nl : end;
    const char* content_end = line_end;
    if (content_end > p && content_end[-1] == '\r') --content_end;
    f(std::string_view(p, static_cast<std::size_t>(content_end - p)), number, nl == nullptr && block.unterminated);
    ++number;
    p = nl != nullptr ? nl + 1 : end;
  }
}

}  // namespace rotproof::validate
