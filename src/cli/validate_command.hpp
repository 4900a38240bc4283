/// @file
/// `rotproof validate FILE|- [--convention C] [--angles deg|rad] [--tolerance T] [--canonical]
/// [--format text|json]`: checks another program's rotations row by row.
#pragma once

#include "convention_option.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace rotproof::cli {

struct validate_options {
  std::string input;             ///< a file, or "-" for standard input
  convention_choice convention;
  std::string angles = "deg";    ///< deg or rad
  double tolerance = 1e-9;       ///< absolute, per entry
  bool canonical = false;
  std::string format = "text";   ///< text or json
  unsigned threads = 0;          ///< 0: one per core
};

CLI::App* setup_validate(CLI::App& app, validate_options& options);
/// 0 every row passed, 1 some row failed, 2 bad input (with line and column) or usage.
int run_validate(const validate_options& options);

/// The thread count for --threads 0 (one per core).
unsigned default_threads(unsigned requested);

/// A progress bar on stderr, only when stderr is a terminal and the input is large.
struct progress_bar {
  explicit progress_bar(long long input_size);
  ~progress_bar();
  void update(double fraction);
  bool active = false;
  int last_percent = -1;
};

}  // namespace rotproof::cli
