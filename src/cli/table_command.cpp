/// @file
/// The table subcommand.
#include "table_command.hpp"

#include "every_convention.hpp"
#include "exit_codes.hpp"
#include "output.hpp"
#include "report/table_csv.hpp"
#include "report/table_json.hpp"
#include "report/table_latex.hpp"
#include "report/table_markdown.hpp"
#include "rotproof/table_builder.hpp"

namespace rotproof::cli {

CLI::App* setup_table(CLI::App& app, table_options& options) {
  CLI::App* sub = app.add_subcommand(
      "table", "Write the distinct orientations of a grid (default: the 24 of the 90-degree grid) with exact matrices, "
               "quaternions, axis-angle pairs, canonical angles and the combinations reaching each");
  sub->add_option("--format", options.format, "Output format: md, json, csv or tex (default md)")
      ->check(CLI::IsMember({"md", "json", "csv", "tex"}));
  add_convention_options(sub, options.convention, true);
  add_step_option(sub, options.step);
  add_threads_option(sub, options.threads);
  add_output_option(sub, options.output);
  sub->footer("Exit status: 0 success, 2 bad command line, 3 the output file could not be written,\n"
              "4 internal error (with --convention all also: a worker process died).\n"
              "With --convention all (md or json): every convention's table in turn, the Markdown\n"
              "documents one after another, or a JSON array of the single-convention objects.\n");
  return sub;
}

namespace {

int table_every_convention(const table_options& options) {
  const bool json = options.format == "json";
  if (!json && options.format != "md")
    throw usage_error("--convention all writes md or json; for " + options.format + " name one convention");
  const part_framing framing =
      json ? json_array_framing() : part_framing{"", "\n", [](const std::vector<int>&) { return std::string(); }};
  return write_every_convention(options.convention.passive, options.output, framing, [&](const convention& conv) {
    const orientation_table table = build_orientation_table(conv, options.step);
    convention_part part;
    if (json) {
      part.pieces = table_to_json_element_pieces(table);
    } else {
      part.pieces.push_back(table_to_markdown(table));
    }
    return part;
  });
}

}  // namespace

int run_table(const table_options& options) {
  use_threads(options.threads);
  if (options.convention.all()) return end_process(table_every_convention(options));
  const orientation_table table = build_orientation_table(options.convention.resolve(), options.step);
  if (options.format == "json") {
    emit(options.output, table_to_json_pieces(table));
    return end_process(exit_ok);
  }
  std::string text;
  if (options.format == "csv") text = table_to_csv(table);
  else if (options.format == "tex") text = table_to_latex(table);
  else text = table_to_markdown(table);
  emit(options.output, text);
  return end_process(exit_ok);
}

}  // namespace rotproof::cli
