/// @file
/// rotproof's entry point: parses the command line and dispatches to one subcommand.
#include "conventions_command.hpp"
#include "convert_command.hpp"
#include "detect_command.hpp"
#include "exit_codes.hpp"
#include "failure.hpp"
#include "handout_command.hpp"
#include "prove_command.hpp"
#include "table_command.hpp"
#include "validate_command.hpp"
#include "vectors_command.hpp"

#include "rotproof/version.hpp"

#include <CLI/CLI.hpp>

#include <csignal>
#include <exception>
#include <functional>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

int main(int argc, char** argv) {
  using namespace rotproof::cli;
  // A file over the size limit is an output that cannot be written (exit 3, the temporary file
  // removed), not a process killed half-way with its temporary file left behind.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"rotproof: the exact verifier for 3D rotations (default convention heading-attitude-bank, "
               "R = Ry(heading) Rz(attitude) Rx(bank))",
               "rotproof"};
  app.set_version_flag("--version", std::string("rotproof ") + rotproof::version_string);
  app.require_subcommand(0, 1);  // zero is reported below, more clearly than CLI11 would
  app.footer(std::string(exit_code_help) +
             "\nEnvironment: ROTPROOF_THREADS=N is the default of --threads for every subcommand that computes\n"
             "(prove, table, handout, validate, detect; one per core when unset; with --convention all, the\n"
             "worker processes); the output is the same for every N.\n");

  // One entry per subcommand: its parsed options live here, its run function is bound to them.
  prove_options prove;
  table_options table;
  conventions_options conventions;
  handout_options handout;
  vectors_options vectors;
  validate_options validate;
  detect_options detect;
  convert_options convert;
  const std::vector<std::pair<CLI::App*, std::function<int()>>> commands{
      {setup_prove(app, prove), [&] { return run_prove(prove); }},
      {setup_table(app, table), [&] { return run_table(table); }},
      {setup_conventions(app, conventions), [&] { return run_conventions(conventions); }},
      {setup_handout(app, handout), [&] { return run_handout(handout); }},
      {setup_vectors(app, vectors), [&] { return run_vectors(vectors); }},
      {setup_validate(app, validate), [&] { return run_validate(validate); }},
      {setup_detect(app, detect), [&] { return run_detect(detect); }},
      {setup_convert(app, convert), [&] { return run_convert(convert); }},
  };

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

  try {
    for (const auto& [sub, run] : commands)
      if (sub->parsed()) return run();
  } catch (...) {
    return report_current_exception();
  }
  std::cerr << "rotproof: a subcommand is required (see rotproof --help)\nRun with --help for more information.\n";
  return exit_usage;
}
