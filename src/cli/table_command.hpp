/// @file
/// `rotproof table [--format md|json|csv|tex] [-o FILE]`: the 24 orientations.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace rotproof::cli {

struct table_options {
  std::string format = "md";  ///< md, json, csv or tex
  std::string output;         ///< empty: stdout
};

void setup_table(CLI::App& app, table_options& options);
int run_table(const table_options& options);

}  // namespace rotproof::cli
