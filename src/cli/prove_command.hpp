/// @file
/// `rotproof prove [NAME] [--format text|json] [-o FILE]`: run the theorems, print certificates.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace rotproof::cli {

struct prove_options {
  std::string theorem;          ///< empty: all
  std::string format = "text";  ///< text or json
  std::string output;           ///< empty: stdout
};

void setup_prove(CLI::App& app, prove_options& options);
int run_prove(const prove_options& options);

}  // namespace rotproof::cli
