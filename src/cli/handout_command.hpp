/// @file
/// `rotproof handout [--convention C] [--passive] [--step S] [--format pdf|svg|tex|html|page] [-o FILE]`.
#pragma once

#include "convention_option.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace rotproof::cli {

struct handout_options {
  convention_choice convention;
  int step = 90;                ///< grid step in degrees (validated by add_step_option)
  unsigned threads = 0;         ///< --threads; 0: the default (ROTPROOF_THREADS, else one per core)
  std::string format = "pdf";   ///< pdf, svg, tex, html or page
  std::string output;           ///< empty: stdout
};

/// Registers the subcommand; returns it so main can tell whether it was chosen.
CLI::App* setup_handout(CLI::App& app, handout_options& options);
int run_handout(const handout_options& options);

}  // namespace rotproof::cli
