/// @file
/// The shared subcommand options: --convention / --passive (with the core's spelling rules), --step, -o.
#include "convention_option.hpp"

#include "rotproof/parallel.hpp"

#include <stdexcept>

namespace rotproof::cli {

void add_convention_options(CLI::App* sub, convention_choice& choice, bool accepts_all) {
  const CLI::Validator known(
      [accepts_all](std::string& spelling) -> std::string {
        if (spelling == convention_choice::every_convention) {
          return accepts_all ? "" : "'all' is for prove and table; name one convention here (rotproof conventions lists them)";
        }
        try {
          find_convention(spelling);
          return "";
        } catch (const std::invalid_argument& e) {
          return e.what();
        }
      },
      "CONVENTION");
  sub->add_option("--convention", choice.spelling,
                  std::string("Euler convention (default heading-attitude-bank); any spelling `rotproof conventions` lists") +
                      (accepts_all ? ", or all: each of the 24 in turn, in that list's order" : ""))
      ->type_name("NAME")
      ->check(known);
  sub->add_flag("--passive", choice.passive, "Frame rotations: use the transposed (passive) matrices");
}

}  // namespace rotproof::cli

namespace rotproof::cli {

void add_threads_option(CLI::App* sub, unsigned& threads, const std::string& what) {
  sub->add_option("--threads", threads,
                  what + " (default: ROTPROOF_THREADS, else one per core); the output is the same for every N")
      ->type_name("N")
      ->check(CLI::Range(1u, 4096u));
}

unsigned use_threads(unsigned threads) {
  if (threads > 0) set_thread_cap(threads);
  return static_cast<unsigned>(thread_budget());
}

void add_step_option(CLI::App* sub, int& step) {
  const CLI::Validator lattice(
      [](std::string& text) -> std::string {
        int value = 0;
        try {
          std::size_t used = 0;
          value = std::stoi(text, &used);
          if (used != text.size()) return "step must be a whole number of degrees, not '" + text + "'";
        } catch (const std::exception&) {
          return "step must be a whole number of degrees, not '" + text + "'";
        }
        // Exact values exist for multiples of 15 degrees (and their halves, for quaternions).
        if (value <= 0 || value % 15 != 0 || 360 % value != 0) {
          return "step " + text + " is not supported: use a multiple of 15 that divides 360 (15, 30, 45, 60, 90, 120, 180, 360)";
        }
        return "";
      },
      "DEGREES");
  sub->add_option("--step", step, "Grid step in degrees: 15, 30, 45, 60, 90 (default), 120, 180 or 360")
      ->type_name("S")
      ->check(lattice);
}

void add_output_option(CLI::App* sub, std::string& path) {
  sub->add_option("-o,--output", path, "Write to FILE (replaced atomically) instead of stdout")->type_name("FILE");
}

}  // namespace rotproof::cli
