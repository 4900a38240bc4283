/// @file
/// The conventions subcommand.
#include "conventions_command.hpp"

#include "exit_codes.hpp"
#include "rotproof/convention.hpp"

#include <nlohmann/json.hpp>

#include <iostream>

namespace rotproof::cli {
namespace {

std::string singular_set(const convention& c) {
  return c.is_proper_euler() ? c.angle_names[1] + " = 0 or 180 (sin " + c.angle_names[1] + " = 0)"
                             : c.angle_names[1] + " = +-90 (cos " + c.angle_names[1] + " = 0)";
}

std::string ranges(const convention& c) {
  const std::string middle = c.is_proper_euler() ? " in [0, 180]" : " in [-90, 90]";
  return c.angle_names[0] + " and " + c.angle_names[2] + " in (-180, 180], " + c.angle_names[1] + middle + "; " +
         c.angle_names[2] + " = 0 when singular";
}

}  // namespace

CLI::App* setup_conventions(CLI::App& app, conventions_options& options) {
  CLI::App* sub = app.add_subcommand(
      "conventions", "List the 24 Euler conventions with their aliases, angle names, singular set and ranges");
  sub->add_option("--format", options.format, "Output format: text or json (default text)")
      ->check(CLI::IsMember({"text", "json"}));
  sub->footer("Any alias listed is accepted by --convention; add --passive for frame rotations.\n"
              "Exit status: 0 success, 2 bad command line.\n");
  return sub;
}

int run_conventions(const conventions_options& options) {
  if (options.format == "json") {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const convention& c : all_conventions()) {
      list.push_back({{"id", c.id},
                      {"name", c.name},
                      {"sequence", c.sequence_string()},
                      {"frame", c.frame_string()},
                      {"angles", c.angle_names},
                      {"matrix", c.product_string()},
                      {"aliases", c.aliases},
                      {"libraries", c.library_labels},
                      {"singular", singular_set(c)},
                      {"ranges", ranges(c)}});
    }
    std::cout << list.dump(2) << "\n";
    return exit_ok;
  }
  for (const convention& c : all_conventions()) {
    std::cout << c.id << (c.name != c.id ? "  (" + c.name + ")" : "") << "\n"
              << "  R = " << c.product_string() << "\n"
              << "  aliases: ";
    for (std::size_t i = 0; i < c.aliases.size(); ++i) std::cout << (i ? ", " : "") << c.aliases[i];
    if (!c.library_labels.empty()) std::cout << "\n  libraries: ";
    for (std::size_t i = 0; i < c.library_labels.size(); ++i) std::cout << (i ? ", " : "") << c.library_labels[i];
    std::cout << "\n  singular: " << singular_set(c) << "\n  ranges: " << ranges(c) << "\n";
  }
  std::cout << "Spellings: intrinsic-XYZ / extrinsic-xyz in any case; scipy's three letters (uppercase intrinsic, "
               "lowercase extrinsic); transforms3d's rxyz (rotating) / sxyz (static); aerospace 3-2-1 digits "
               "(1 = x, 2 = y, 3 = z, intrinsic). --passive transposes every matrix.\n"
               "Libraries: the same convention in three.js (new Euler(x, y, z, order): the angles by axis, not in "
               "order), Eigen (Matrix3d::eulerAngles(a0, a1, a2), its first angle in [0, pi]) and glm (eulerAngleXYZ "
               "and extractEulerAngleXYZ); their decoders may choose other ranges than rotproof's canonical ones.\n";
  return exit_ok;
}

}  // namespace rotproof::cli
