/// @file
/// `rotproof vectors [--convention C] [--step S] [--random N --seed K] [--stress] [--format csv|jsonl]
/// [-o FILE]`: test vectors to feed another implementation.
#pragma once

#include "convention_option.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace rotproof::cli {

struct vectors_options {
  convention_choice convention;
  int step = 90;
  long random = 0;
  std::uint64_t seed = 1;
  bool stress = false;
  std::string format = "csv";
  std::string output;
};

CLI::App* setup_vectors(CLI::App& app, vectors_options& options);
int run_vectors(const vectors_options& options);

}  // namespace rotproof::cli
