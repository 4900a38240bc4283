/// @file
/// The validate subcommand: options, the run, and the mapping of bad input to exit 2.
#include "validate_command.hpp"

#include "exit_codes.hpp"
#include "validate/input_error.hpp"
#include "validate/validation.hpp"
#include "validate/verdict_report.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <exception>
#include <iostream>

namespace rotproof::cli {


progress_bar::progress_bar(long long input_size, bool on_terminal) : total_(input_size) {
  // Only worth showing for inputs large enough to take a noticeable time.
  active_ = on_terminal && input_size > (64LL << 20);
  start_ = std::chrono::steady_clock::now();
}
progress_bar::~progress_bar() { clear(); }

void progress_bar::clear() {
  if (!shown_) return;
  std::cerr << "\r\033[K" << std::flush;
  shown_ = false;
}

std::string progress_bar::line(double fraction, long long total, double seconds) {
  const int percent = static_cast<int>(fraction * 100);
  const int filled = percent / 5;
  const double mb = 1e6, done = fraction * static_cast<double>(total);
  std::string text = "rotproof: [" + std::string(static_cast<std::size_t>(filled), '#') +
                     std::string(static_cast<std::size_t>(20 - filled), ' ') + "] " + std::to_string(percent) + "%  " +
                     fmt::format("{:.0f}/{:.0f} MB", done / mb, static_cast<double>(total) / mb);
  if (seconds > 0 && done > 0) {
    const double rate = done / seconds;
    text += fmt::format("  {:.0f} MB/s  {:.1f} s left", rate / mb, (static_cast<double>(total) - done) / rate);
  }
  return text;
}

void progress_bar::update(double fraction) {
  if (!active_) return;
  const int percent = static_cast<int>(fraction * 100);
  if (percent == last_percent_ && shown_) return;
  last_percent_ = percent;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::cerr << "\r\033[K" << line(fraction, total_, seconds) << std::flush;
  shown_ = true;
}

namespace {
// "A, B,C" -> {"A", "B", "C"}: comma-separated, spaces around each name dropped.
std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> names(1);
  for (char ch : text) {
    if (ch == ',') names.emplace_back();
    else if (ch != ' ') names.back() += ch;
  }
  return names;
}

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
  sub->add_option("--angle-columns", options.angle_columns,
                  "The angle columns, in the convention's order (default: by the convention's names, or else the "
                  "three columns of no other role, in file order)")
      ->type_name("A,B,C")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            const std::vector<std::string> names = split_names(text);
            if (names.size() == 3 && !names[0].empty() && !names[1].empty() && !names[2].empty()) return "";
            return "--angle-columns takes three column names separated by commas, not '" + text + "'";
          },
          ""));
  sub->add_option("--tolerance", options.tolerance,
                  "Every entry within T of a true rotation (default 1e-9; float32 output needs 1e-6). Comparisons "
                  "allow T per entry; orthogonality, determinant and norms allow what entries within T of a rotation "
                  "can give: (M^T M)_ij 2 sqrt(3) T + 3 T^2, det 3 sqrt(3) T + 18 T^2 + 18 sqrt(3) T^3, |q| 2 T, "
                  "|axis| sqrt(3) T, R(q) against the matrix (1 + 4 sqrt(2)) T + 4 T^2; an axis-angle against the angles 1.5 T + "
                  "T^2, the quaternion 2.5 T + T^2, the matrix (1 + 6 sqrt(2)) T + 12 T^2")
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
          ""));
  sub->add_flag("--canonical", options.canonical,
                "Angles outside the canonical ranges, or another free angle at a singularity, fail (default: notes)");
  sub->add_option("--format", options.format, "Output: text or json (default text)")->check(CLI::IsMember({"text", "json"}));
  sub->add_option("--show", options.show, "Text: the failing rows listed in detail, a count or all (default 10); the "
                                          "causes and the summary cover every row")
      ->type_name("N|all")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            if (text == "all") return "";
            if (!text.empty() && text.find_first_not_of("0123456789") == std::string::npos && text.size() < 16) return "";
            return "--show takes a count or 'all', not '" + text + "'";
          },
          ""));
  add_threads_option(sub, options.threads);
  sub->footer(
      "Columns by name: the convention's angle names (heading attitude bank by default), m00 ... m22 (or m00 ... m33),\n"
      "qw qx qy qz, axis_x axis_y axis_z angle, and family (a text label, as vectors --stress writes). When no column\n"
      "has an angle name, the three columns of no other role are the angles, in file order (said in a note).\n"
      "The header is line 1. A failing row gets the causes that explain every one of its failures; then the file's\n"
      "causes with their counts, and the failing rows by family.\n"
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
  request.threads = use_threads(options.threads);
  if (!options.angle_columns.empty()) {
    const std::vector<std::string> names = split_names(options.angle_columns);
    request.angle_columns = {names[0], names[1], names[2]};
    request.angles_named = true;
  }
  progress_bar bar(file_size(options.input), ::isatty(2) != 0);
  if (bar.active()) request.progress = [&bar](double f) { bar.update(f); };
  // A line written to the bar's terminal would land after the bar's text: clear the bar first.
  const bool output_on_terminal = bar.active() && ::isatty(1) != 0;

  const long show = options.show == "all" ? std::numeric_limits<long>::max() : std::stol(options.show);
  validate::verdict_writer writer(std::cout, options.format == "json", request.options, options.input, show);
  try {
    const validate::validation_summary summary = validate::run_validation(
        request, [&](const validate::schema& s, validate::input_format) { writer.begin(s); },
        [&](const validate::row_outcome& o) {
          if (output_on_terminal) bar.clear();
          writer.row(o);
        });
    if (output_on_terminal) bar.clear();
    writer.end(summary);
    std::cout.flush();
    return summary.failed == 0 ? exit_ok : exit_refuted;
  } catch (const validate::input_error& e) {
    bar.clear();
    writer.abort(e);
    std::cout.flush();
    std::cerr << "rotproof validate: " << options.input << ": " << e.what() << "\n";
    return exit_usage;
  } catch (const std::exception& e) {
    // Not the input's fault (main reports it, exit 4), but the JSON document still closes.
    bar.clear();
    writer.abort(validate::input_error(0, 0, e.what()));
    std::cout.flush();
    throw;
  }
}

}  // namespace rotproof::cli
