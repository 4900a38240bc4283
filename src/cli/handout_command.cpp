/// @file
/// The handout subcommand: the orientations drawn as aeroplanes, for teaching.
#include "handout_command.hpp"

#include "exit_codes.hpp"
#include "output.hpp"
#include "report/handout_cairo.hpp"
#include "report/handout_html.hpp"
#include "report/handout_page.hpp"
#include "report/handout_text_extents.hpp"
#include "report/handout_tikz.hpp"
#include "rotproof/table_builder.hpp"

namespace rotproof::cli {

CLI::App* setup_handout(CLI::App& app, handout_options& options) {
  CLI::App* sub = app.add_subcommand(
      "handout", "Write a teaching handout: the convention explained on page 1, then every orientation "
                 "drawn as an aeroplane with its angles, exact matrix, quaternion and axis-angle pair");
  add_convention_options(sub, options.convention);
  add_step_option(sub, options.step);
  add_threads_option(sub, options.threads);
  sub->add_option("--format", options.format,
                  "Output format: pdf, svg (cairo, vector), tex (LaTeX + TikZ), html (one page, inline SVG) or "
                  "page (one self-contained interactive HTML file: a slider per angle over the grid, the aeroplane "
                  "redrawn, the exact values of the combination; steps 90, 45, 30 and 15 only); default pdf")
      ->check(CLI::IsMember({"pdf", "svg", "tex", "html", "page"}));
  add_output_option(sub, options.output);
  sub->footer("Exit status: 0 success, 2 bad command line, 3 the output file could not be written.\n");
  return sub;
}

int run_handout(const handout_options& options) {
  use_threads(options.threads);
  const convention conv = options.convention.resolve();
  if (options.format == "page" && !handout::page_step_supported(options.step))
    throw usage_error("handout --format page draws the steps 90, 45, 30 and 15, not " + std::to_string(options.step));
  const orientation_table table = build_orientation_table(conv, options.step);
  if (options.format == "page") {
    emit(options.output, handout::handout_to_page(table, conv));
    return exit_ok;
  }
  const handout::handout_content content = handout::build_handout(table, conv, handout::cairo_text_measurer());
  std::string bytes;
  if (options.format == "svg") bytes = handout::handout_to_svg(content);
  else if (options.format == "tex") bytes = handout::handout_to_latex(content);
  else if (options.format == "html") bytes = handout::handout_to_html(content);
  else bytes = handout::handout_to_pdf(content);
  emit(options.output, bytes);
  return exit_ok;
}

}  // namespace rotproof::cli
