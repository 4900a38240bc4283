/// @file
/// `rotproof convert (--euler A,B,C | --matrix ... | --quaternion ... | --axis-angle ... | --rotvec ...)
/// [--to LIST] [--format text|json] [-o FILE]`: one rotation in every representation; and
/// `rotproof convert --from euler:NAME --to LIST FILE|-`: every row of a file (convert_batch.hpp).
#pragma once

#include "convention_option.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace rotproof::cli {

struct convert_options {
  convention_choice convention;  ///< of --euler
  std::string angles = "deg";
  std::string euler, matrix, quaternion, axis_angle, rotvec;
  bool column_major = false;
  bool scalar_last = false;
  double tolerance = 1e-9;
  std::string to;
  std::string format;  ///< text (default) or json; batch mode: csv or jsonl (default: the input's)
  std::string output;
  std::string from;    ///< batch mode: euler:CONVENTION
  std::string input;   ///< batch mode: the file, "-" for standard input
  unsigned threads = 0;
};

CLI::App* setup_convert(CLI::App& app, convert_options& options);
int run_convert(const convert_options& options);

}  // namespace rotproof::cli
