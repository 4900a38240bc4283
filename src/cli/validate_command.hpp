/// @file
/// `rotproof validate FILE|- [--convention C] [--angles deg|rad] [--angle-columns A,B,C]
/// [--tolerance T] [--canonical] [--show N|all] [--format text|json]`: checks another
/// program's rotations row by row.
#pragma once

#include "convention_option.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <string>
#include <vector>

namespace rotproof::cli {

struct validate_options {
  std::string input;             ///< a file, or "-" for standard input
  convention_choice convention;
  std::string angles = "deg";    ///< deg or rad
  double tolerance = 1e-9;       ///< absolute, per entry
  bool canonical = false;
  std::string format = "text";   ///< text or json
  unsigned threads = 0;          ///< 0: one per core
  std::string angle_columns;     ///< "A,B,C"; empty: by the convention's names, or else by position
  std::string show = "10";       ///< failing rows shown in detail in text: a count or "all"
};

CLI::App* setup_validate(CLI::App& app, validate_options& options);
/// 0 every row passed, 1 some row failed, 2 bad input (with line and column) or usage.
int run_validate(const validate_options& options);


/// A progress bar on stderr, only when stderr is a terminal and the input is large: the
/// fraction done, the megabytes done of the total, the rate and the time left. clear() takes it
/// off the terminal before a line of output is written there; the next update redraws it.
class progress_bar {
 public:
  progress_bar(long long input_size, bool on_terminal);
  ~progress_bar();
  void update(double fraction);
  void clear();
  bool active() const { return active_; }
  /// The bar's text for `done` of `total` bytes after `seconds`:
  /// "rotproof: [#####               ] 25%  310/1240 MB  620 MB/s  1.5 s left".
  static std::string line(double fraction, long long total, double seconds);

 private:
  bool active_ = false;
  bool shown_ = false;
  long long total_ = 0;
  int last_percent_ = -1;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace rotproof::cli
