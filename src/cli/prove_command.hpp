/// @file
/// `rotproof prove [NAME] [--format text|json | --emit maxima|coq] [-o FILE]`: run the theorems, print
/// their certificates, or a Maxima script that re-checks their claims.
#pragma once

#include "convention_option.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace rotproof::cli {

struct prove_options {
  convention_choice convention;
  int step = 90;
  unsigned threads = 0;          ///< --threads; 0: the default (ROTPROOF_THREADS, else one per core)
  std::string theorem;          ///< empty: all
  std::string format = "text";  ///< text or json
  std::string emit;             ///< "maxima": the re-check script, "coq": the Coq proof, instead of certificates
  std::string output;           ///< empty: stdout
  bool require_library = false; ///< --emit coq at step 90: require RotproofCube.vo instead of including it
};

/// Registers the subcommand; returns it so main can tell whether it was chosen.
CLI::App* setup_prove(CLI::App& app, prove_options& options);
int run_prove(const prove_options& options);

}  // namespace rotproof::cli
