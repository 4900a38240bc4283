/// @file
/// The options shared by the subcommands that build matrices: --convention, --passive, --step, -o.
#pragma once

#include "rotproof/convention.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace rotproof::cli {

struct convention_choice {
  std::string spelling = "heading-attitude-bank";
  bool passive = false;

  /// Whether the spelling is "all" (accepted by prove and table only): every convention.
  bool all() const { return spelling == every_convention; }

  /// The chosen convention (the spelling was validated while parsing, and is not "all").
  convention resolve() const { return find_convention(spelling, passive); }

  /// The spelling that names all 24 conventions, in the order `rotproof conventions` lists them.
  static constexpr const char* every_convention = "all";
};

/// Adds --convention NAME (any spelling `rotproof conventions` lists, and "all" when
/// accepts_all) and --passive.
void add_convention_options(CLI::App* sub, convention_choice& choice, bool accepts_all = false);

/// Adds --step S: the grid spacing in degrees, a multiple of 15 that divides 360 (default 90).
void add_step_option(CLI::App* sub, int& step);

/// Adds -o,--output FILE: written atomically (temporary file, then rename) instead of stdout.
void add_output_option(CLI::App* sub, std::string& path);

}  // namespace rotproof::cli
