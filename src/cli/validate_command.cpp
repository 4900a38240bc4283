/// @file
/// The validate subcommand: options, the run, and the mapping of bad input to exit 2.
#include "validate_command.hpp"

#include "exit_codes.hpp"
#include "validate/input_error.hpp"
#include "validate/validation.hpp"
#include "validate/verdict_report.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <exception>
#include <iostream>
#include <thread>

namespace rotproof::cli {

unsigned default_threads(unsigned requested) {
  if (requested > 0) return requested;
  const unsigned cores = std::thread::hardware_concurrency();
  return cores == 0 ? 1 : cores;
}

progress_bar::progress_bar(long long input_size) {
  // Only worth showing for inputs that take a noticeable time (about 0.1 s per 50 MB).
  active = input_size > (64LL << 20) && ::isatty(2) != 0;
}
progress_bar::~progress_bar() {
  if (active && last_percent >= 0) std::cerr << "\r\033[K" << std::flush;
}
void progress_bar::update(double fraction) {
  if (!active) return;
  const int percent = static_cast<int>(fraction * 100);
  if (percent == last_percent) return;
  last_percent = percent;
  const int filled = percent / 5;
  std::cerr << "\rrotproof: [" << std::string(static_cast<std::size_t>(filled), '#')
            << std::string(static_cast<std::size_t>(20 - filled), ' ') << "] " << percent << "%" << std::flush;
}

namespace {
long long file_size(const std::string& path) {
  struct stat st {};
  if (path == "-" || ::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return -1;
  return static_cast<long long>(st.st_size);
}
}  // namespace

CLI::App* setup_validate(CLI::App& app, validate_options& options) {
  CLI::App* sub = app.add_subcommand(
      "validate", "Check another program's rotations (CSV or JSON Lines) row by row: each representation valid, all "
                  "of a row's representations the same rotation; name the likely cause of each failure");
  sub->add_option("input", options.input, "The file to check, or - for standard input")->required()->type_name("FILE|-");
  add_convention_options(sub, options.convention);
  sub->add_option("--angles", options.angles, "Angle unit of the angle columns and the axis-angle angle (default deg)")
      ->check(CLI::IsMember({"deg", "rad"}));
  sub->add_option("--tolerance", options.tolerance,
                  "Absolute tolerance per entry (default 1e-9; float32 output needs 1e-6)")
      ->type_name("T")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            try {
              std::size_t used = 0;
              const double t = std::stod(text, &used);
              if (used == text.size() && std::isfinite(t) && t >= 0) return "";
            } catch (const std::exception&) {
            }
            return "tolerance must be a finite number >= 0, not '" + text + "'";
          },
          "T"));
  sub->add_flag("--canonical", options.canonical,
                "Angles outside the canonical ranges, or another free angle at a singularity, fail (default: notes)");
  sub->add_option("--format", options.format, "Output: text or json (default text)")->check(CLI::IsMember({"text", "json"}));
  sub->add_option("--threads", options.threads, "Worker threads (default: one per core)")->type_name("N");
  sub->footer(
      "Columns by name: the convention's angle names (heading attitude bank by default), m00 ... m22 (or m00 ... m33),\n"
      "qw qx qy qz, axis_x axis_y axis_z angle. The header is line 1.\n"
      "Exit status: 0 every row passed, 1 some row failed, 2 bad input or bad command line.\n");
  return sub;
}

int run_validate(const validate_options& options) {
  validate::validation_request request;
  request.path = options.input;
  request.options.conv = options.convention.resolve();
  request.options.degrees = options.angles == "deg";
  request.options.tolerance = options.tolerance;
  request.options.canonical = options.canonical;
  request.threads = default_threads(options.threads);
  progress_bar bar(file_size(options.input));
  if (bar.active) request.progress = [&bar](double f) { bar.update(f); };

  validate::verdict_writer writer(std::cout, options.format == "json", request.options, options.input);
  try {
    const validate::validation_summary summary = validate::run_validation(
        request, [&](const validate::schema&, validate::input_format) { writer.begin(); },
        [&](const validate::row_outcome& o) { writer.row(o); });
    writer.end(summary);
    std::cout.flush();
    return summary.failed == 0 ? exit_ok : exit_refuted;
  } catch (const validate::input_error& e) {
    writer.abort(e);
    std::cout.flush();
    std::cerr << "rotproof validate: " << options.input << ": " << e.what() << "\n";
    return exit_usage;
  } catch (const std::exception& e) {
    // Not the input's fault (main reports it, exit 4), but the JSON document still closes.
    writer.abort(validate::input_error(0, 0, e.what()));
    std::cout.flush();
    throw;
  }
}

}  // namespace rotproof::cli
