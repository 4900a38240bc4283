/// @file
/// The --convention and --passive options shared by every subcommand that builds matrices.
#pragma once

#include "rotproof/convention.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace rotproof::cli {

struct convention_choice {
  std::string spelling = "heading-attitude-bank";
  bool passive = false;

  /// The chosen convention (the spelling was validated while parsing).
  convention resolve() const { return find_convention(spelling, passive); }
};

/// Adds --convention NAME (any spelling `rotproof conventions` lists) and --passive.
void add_convention_options(CLI::App* sub, convention_choice& choice);

}  // namespace rotproof::cli
