/// @file
/// `rotproof conventions [--format text|json]`: every convention with its aliases, angle
/// names, singular set and canonical ranges.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace rotproof::cli {

struct conventions_options {
  std::string format = "text";
};

CLI::App* setup_conventions(CLI::App& app, conventions_options& options);
int run_conventions(const conventions_options& options);

}  // namespace rotproof::cli
