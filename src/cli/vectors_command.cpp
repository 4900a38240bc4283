/// @file
/// The vectors subcommand.
#include "vectors_command.hpp"

#include "exit_codes.hpp"
#include "output.hpp"
#include "validate/vectors.hpp"

namespace rotproof::cli {

CLI::App* setup_vectors(CLI::App& app, vectors_options& options) {
  CLI::App* sub = app.add_subcommand(
      "vectors", "Write test vectors: every grid combination of angles (and optionally random ones) with the expected "
                 "matrix and quaternion, in the columns validate reads");
  add_convention_options(sub, options.convention);
  add_step_option(sub, options.step);
  sub->add_option("--random", options.random, "Also N random angle triples in the canonical ranges (default 0)")
      ->type_name("N")
      ->check(CLI::Range(0L, 100000000L));
  sub->add_option("--seed", options.seed, "Seed of the random triples (default 1); the same seed gives the same file")
      ->type_name("K");
  sub->add_flag("--stress", options.stress,
                "Also the rows where decoders break (middle angle 1e-1 ... 1e-9 degrees from each pole, at the poles, "
                "half turns, the 24 signed permutations, near the identity), and a first column 'family' on every row");
  sub->add_option("--format", options.format, "Output: csv or jsonl (default csv)")->check(CLI::IsMember({"csv", "jsonl"}));
  add_output_option(sub, options.output);
  sub->footer("Numbers have 17 significant digits; jsonl adds the exact values of grid rows as strings.\n"
              "Exit status: 0 success, 2 bad command line, 3 the output file could not be written.\n");
  return sub;
}

int run_vectors(const vectors_options& options) {
  validate::vectors_request request;
  request.conv = options.convention.resolve();
  request.step = options.step;
  request.random = options.random;
  request.seed = options.seed;
  request.jsonl = options.format == "jsonl";
  request.stress = options.stress;
  emit(options.output, validate::make_vectors(request));
  return exit_ok;
}

}  // namespace rotproof::cli
