/// @file
/// `rotproof convert (--euler A,B,C | --matrix ... | --quaternion ... | --axis-angle ... | --rotvec ...)
/// [--to LIST] [--format text|json] [-o FILE]`: one rotation in every representation.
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
  std::string format = "text";
  std::string output;
};

CLI::App* setup_convert(CLI::App& app, convert_options& options);
int run_convert(const convert_options& options);

}  // namespace rotproof::cli
