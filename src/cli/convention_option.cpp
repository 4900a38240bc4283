/// @file
/// --convention / --passive: parsed and validated with the core's spelling rules.
#include "convention_option.hpp"

#include <stdexcept>

namespace rotproof::cli {

void add_convention_options(CLI::App* sub, convention_choice& choice) {
  const CLI::Validator known(
      [](std::string& spelling) -> std::string {
        try {
          find_convention(spelling);
          return "";
        } catch (const std::invalid_argument& e) {
          return e.what();
        }
      },
      "CONVENTION");
  sub->add_option("--convention", choice.spelling,
                  "Euler convention (default heading-attitude-bank); any spelling `rotproof conventions` lists")
      ->type_name("NAME")
      ->check(known);
  sub->add_flag("--passive", choice.passive, "Frame rotations: use the transposed (passive) matrices");
}

}  // namespace rotproof::cli
