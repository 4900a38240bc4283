/// @file
/// The detect subcommand: the fitting conventions, spelled as `rotproof conventions` spells them.
#include "detect_command.hpp"

#include "exit_codes.hpp"
#include "validate/detect.hpp"
#include "validate/input_error.hpp"
#include "validate_command.hpp"

#include <iostream>

namespace rotproof::cli {

CLI::App* setup_detect(CLI::App& app, detect_options& options) {
  CLI::App* sub = app.add_subcommand(
      "detect", "Name the conventions (of the 24, active or passive, degrees or radians) that fit every row of three "
                "angles and a matrix or quaternion");
  sub->add_option("input", options.input, "The file (CSV or JSON Lines), or - for standard input")
      ->required()
      ->type_name("FILE|-");
  sub->add_option("--tolerance", options.tolerance, "Absolute tolerance per entry (default 1e-9)")
      ->type_name("T")
      ->check(CLI::NonNegativeNumber);
  add_threads_option(sub, options.threads);
  sub->footer("The angles are the three columns that are neither m00 ... m22 nor qw qx qy qz, in file order.\n"
              "Exit status: 0 some convention fits every row, 1 none does, 2 bad input or bad command line.\n");
  return sub;
}

int run_detect(const detect_options& options) {
  validate::detect_result result;
  try {
    result = validate::detect_conventions(options.input, options.tolerance, use_threads(options.threads));
  } catch (const validate::input_error& e) {
    std::cerr << "rotproof detect: " << options.input << ": " << e.what() << "\n";
    return exit_usage;
  }
  const auto& n = result.angle_names;
  for (const validate::detect_fit& fit : result.fits) {
    const convention& c = fit.conv;
    std::cout << c.full_id() << ", " << (fit.degrees ? "degrees" : "radians") << ": R = " << c.product_string()
              << " with (" << n[0] << ", " << n[1] << ", " << n[2] << ") as (" << c.angle_names[0] << ", "
              << c.angle_names[1] << ", " << c.angle_names[2] << ")\n  also called: ";
    for (std::size_t i = 0; i < c.aliases.size(); ++i) std::cout << (i ? ", " : "") << c.aliases[i];
    std::cout << (c.passive ? " (with --passive)" : "") << "\n";
  }
  std::cout << result.fits.size() << " of 96 candidates (24 conventions, active or passive, degrees or radians) fit all "
            << result.rows << " rows\n";
  return result.fits.empty() ? exit_refuted : exit_ok;
}

}  // namespace rotproof::cli
