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

/// Adds --threads N: the threads (and, for --convention all, the worker processes) a subcommand
/// computes with; default ROTPROOF_THREADS when set to a positive number, else one per core.
void add_threads_option(CLI::App* sub, unsigned& threads,
                        const std::string& what = "Threads to compute with, and worker processes for --convention all");
/// The count --threads asks for: threads itself when given (> 0), else the default above.
/// Also caps the core's thread_budget() to it, so that everything this process runs agrees.
unsigned use_threads(unsigned threads);

/// Adds -o,--output FILE: written atomically (temporary file, then rename) instead of stdout.
void add_output_option(CLI::App* sub, std::string& path);

}  // namespace rotproof::cli
