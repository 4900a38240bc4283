/// @file
/// `rotproof detect FILE|- [--tolerance T]`: which conventions fit rows of angles and a matrix.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace rotproof::cli {

struct detect_options {
  std::string input;
  double tolerance = 1e-9;
  unsigned threads = 0;
};

CLI::App* setup_detect(CLI::App& app, detect_options& options);
/// 0 at least one convention fits every row, 1 none does, 2 bad input or usage.
int run_detect(const detect_options& options);

}  // namespace rotproof::cli
