/// @file
/// `rotproof table [--format md|json|csv|tex] [-o FILE]`: the 24 orientations.
#pragma once

#include "convention_option.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace rotproof::cli {

struct table_options {
  convention_choice convention;
  int step = 90;
  unsigned threads = 0;          ///< --threads; 0: the default (ROTPROOF_THREADS, else one per core)
  std::string format = "md";  ///< md, json, csv or tex
  std::string output;         ///< empty: stdout
};

/// Registers the subcommand; returns it so main can tell whether it was chosen.
CLI::App* setup_table(CLI::App& app, table_options& options);
int run_table(const table_options& options);

}  // namespace rotproof::cli
