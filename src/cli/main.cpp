/// @file
/// rotproof's entry point: parses the command line and dispatches to one subcommand.
#include "exit_codes.hpp"
#include "prove_command.hpp"
#include "table_command.hpp"

#include "rotproof/version.hpp"

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
  using namespace rotproof::cli;
  CLI::App app{"rotproof: the exact verifier for 3D rotations (heading-attitude-bank, "
               "R = Ry(heading) Rz(attitude) Rx(bank))",
               "rotproof"};
  app.set_version_flag("--version", std::string("rotproof ") + rotproof::version_string);
  app.require_subcommand(0, 1);  // zero is reported below, more clearly than CLI11 would
  app.footer(exit_code_help);
  prove_options prove;
  table_options table;
  setup_prove(app, prove);
  setup_table(app, table);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message and a pointer to --help
    return exit_usage;
  }

  if (app.get_subcommands().empty()) {
    std::cerr << "rotproof: a subcommand is required: prove or table\nRun with --help for more information.\n";
    return exit_usage;
  }
  try {
    if (app.got_subcommand("prove")) return run_prove(prove);
    return run_table(table);
  } catch (const std::runtime_error& e) {
    std::cerr << "rotproof: " << e.what() << "\n";
    return exit_io;
  } catch (const std::exception& e) {
    std::cerr << "rotproof: internal error: " << e.what() << "\n";
    return exit_internal;
  }
}
