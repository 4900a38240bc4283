/// @file
/// The prove subcommand.
#include "prove_command.hpp"

#include "every_convention.hpp"
#include "exit_codes.hpp"
#include "output.hpp"
#include "report/certificate_json.hpp"
#include "report/certificate_text.hpp"
#include "report/coq_script.hpp"
#include "report/maxima_script.hpp"
#include "coq_input.hpp"
#include "maxima_input.hpp"
#include "theorem.hpp"

#include <algorithm>

namespace rotproof::cli {

CLI::App* setup_prove(CLI::App& app, prove_options& options) {
  std::vector<std::string> names;
  std::string listing;
  for (const theorem& t : all_theorems()) {
    names.push_back(t.name);
    listing += (listing.empty() ? "" : ", ") + t.name;
  }
  CLI::App* sub = app.add_subcommand(
      "prove", "Prove the theorems about a convention (default heading-attitude-bank) and print their certificates");
  sub->add_option("name", options.theorem, "Run only this theorem: " + listing)
      ->type_name("NAME")
      ->check(CLI::IsMember(names));
  CLI::Option* format = sub->add_option("--format", options.format, "Output format: text or json (default text)")
                            ->check(CLI::IsMember({"text", "json"}));
  sub->add_option("--emit", options.emit,
                  "Instead of certificates, write a script another system checks. maxima: a batch\n"
                  "script that re-derives every claim on its own and prints PASS or FAIL per claim;\n"
                  "run it with maxima -q -r 'batchload(\"FILE\")$' </dev/null. coq: a Coq proof of\n"
                  "the closed form, orthogonality, determinant, grid, distinct orientations,\n"
                  "singularities (Jacobian and Gram determinant), gimbal lock, encodings\n"
                  "(quaternion, axis-angle) and group theorems, each step carrying rotproof's\n"
                  "certificate; check it with coqc FILE. Step 90, 45 or 30; at 45 and 30 without\n"
                  "the group (a theorem of the step-90 grid) and the axis-angle pairs (radicals such\n"
                  "as sqrt(7) at 45, and arc cosines off the lattice, are not certified); at 45 with\n"
                  "the quaternions (in sqrt(2) and sqrt(2 + sqrt(2))), at 30 without them. The\n"
                  "step-90 file includes the convention-free library (the 24 orientations, their\n"
                  "encodings and group); coq-library writes that library alone as RotproofCube.v\n"
                  "(compile it with coqc RotproofCube.v; no theorem name, --step 90 only), for files\n"
                  "written with --require-library. Not with --format")
      ->check(CLI::IsMember({"maxima", "coq", "coq-library"}))
      ->excludes(format);
  sub->add_flag("--require-library", options.require_library,
                "With --emit coq at step 90: a file that states the orientations (all theorems, or\n"
                "twenty-four, encodings, group) requires RotproofCube.vo from its folder instead of\n"
                "including the library, so that the files of many conventions share one\n"
                "compiled library (about 2.6 s of coqc each instead of 5.5)");
  add_convention_options(sub, options.convention, true);
  add_step_option(sub, options.step);
  add_threads_option(sub, options.threads);
  add_output_option(sub, options.output);
  sub->footer("Exit status: 0 when every theorem is proven, 1 when any is refuted or undecided,\n"
              "2 bad command line, 3 the output file could not be written, 4 internal error (with\n"
              "--convention all also: a worker process died).\n"
              "With --convention all: each convention's certificates in turn, as text headed\n"
              "\"convention: ID\" and a last line counting the conventions fully proven, or as a JSON\n"
              "array of the single-convention objects with \"convention\" added; exit 1 when any\n"
              "theorem of any convention is refuted or undecided.\n");
  return sub;
}

namespace {

// Every convention's certificates: text sections headed "convention: ID", or a JSON array of
// the single-convention objects, each with "convention" first.
int prove_every_convention(const prove_options& options, const std::vector<const theorem*>& chosen) {
  const bool json = options.format == "json";
  const part_framing framing = json ? json_array_framing()
                                    : part_framing{"", "\n", [](const std::vector<int>& codes) {
                                                     const auto proven = static_cast<std::size_t>(
                                                         std::count(codes.begin(), codes.end(), exit_ok));
                                                     return "\n" + conventions_summary_line(codes.size(), proven) + "\n";
                                                   }};
  return write_every_convention(options.convention.passive, options.output, framing, [&](const convention& conv) {
    const auto [input, certificates] = prove_on_genuine_input(conv, options.step, chosen);
    convention_part part;
    for (const certificate& c : certificates)
      if (c.outcome != verdict::proven) part.code = exit_refuted;
    if (json) {
      part.pieces.push_back(certificates_to_json_element(certificates, conv.full_id()));
    } else {
      part.pieces = certificates_to_text_pieces(certificates);
      part.pieces.insert(part.pieces.begin(), "convention: " + conv.full_id() + "\n\n");
    }
    return part;
  });
}

}  // namespace

int run_prove(const prove_options& options) {
  use_threads(options.threads);
  std::vector<const theorem*> chosen;
  std::vector<std::string> ran;
  for (const theorem& t : all_theorems()) {
    if (!options.theorem.empty() && options.theorem != t.name) continue;
    chosen.push_back(&t);
    ran.push_back(t.name);
  }
  if (options.convention.all()) {
    if (!options.emit.empty())
      throw usage_error("--emit " + options.emit + " writes the script of one convention: name it with --convention");
    return end_process(prove_every_convention(options, chosen));
  }
  if (options.emit == "coq-library") {
    if (!options.theorem.empty() || options.step != 90)
      throw usage_error("--emit coq-library writes the whole step-90 library: no theorem name, no --step other than 90");
  }
  if (options.require_library && (options.emit != "coq" || options.step != 90))
    throw usage_error("--require-library is for --emit coq at step 90 (the file that rests on the library)");
  if (options.emit == "coq") {
    if (options.step != 90 && options.step != 45 && options.step != 30)
      throw usage_error("--emit coq writes the proofs of the step-90, 45 and 30 grids only (not --step " +
                        std::to_string(options.step) + ")");
    // At step 45 `encodings` states the quaternions only (the axis-angle pairs are left out,
    // as the file's header says); at step 30 neither.
    if ((options.step != 90 && options.theorem == "group") || (options.step == 30 && options.theorem == "encodings"))
      throw usage_error("--emit coq --step " + std::to_string(options.step) + " does not state the " + options.theorem +
                        " theorem (" +
                        (options.theorem == "group" ? std::string("it is about the step-90 grid: use --step 90")
                                                    : std::string("its radicals are not certified at this step; "
                                                                  "--step 90 states it, --step 45 its quaternions")) +
                        ")");
    const auto& supported = coq_supported_theorems();
    if (!options.theorem.empty() && std::find(supported.begin(), supported.end(), options.theorem) == supported.end())
      throw usage_error("--emit coq does not state the " + options.theorem + " theorem (it states " +
                        [&] {
                          std::string list;
                          for (const std::string& t : supported) list += (list.empty() ? "" : ", ") + t;
                          return list;
                        }() +
                        ")");
  }
  const auto [input, certificates] = prove_on_genuine_input(options.convention.resolve(), options.step, chosen);
  if (options.emit == "maxima") {
    // The script restates the claims of the theorems just run, from the same input.
    emit(options.output, maxima_script(make_maxima_input(input, ran)));
  } else if (options.emit == "coq") {
    // The Coq proof of the theorems just run, with certificates from the same input.
    const coq_input in = make_coq_input(input, options.theorem.empty() ? std::vector<std::string>{} : ran);
    if (options.require_library || options.step != 90) {
      emit(options.output, coq_script(in, nullptr));
    } else if (options.theorem.empty()) {
      emit(options.output, coq_script(in, &in));
    } else {
      // The library states every step-90 orientation's encodings and group: it is made from
      // every theorem's input, whichever theorem the file is about.
      std::vector<const theorem*> every;
      for (const theorem& t : all_theorems()) every.push_back(&t);
      const coq_input library = make_coq_input(prove_on_genuine_input(input.conv, 90, every).input, {});
      emit(options.output, coq_script(in, &library));
    }
  } else if (options.emit == "coq-library") {
    // The convention-free part of the step-90 proofs (the same bytes from every convention).
    emit(options.output, coq_library(make_coq_input(input, {})));
  } else if (options.format == "json") {
    emit(options.output, certificates_to_json(certificates));
  } else {
    emit(options.output, certificates_to_text_pieces(certificates));
  }
  int code = exit_ok;
  for (const certificate& c : certificates)
    if (c.outcome != verdict::proven) code = exit_refuted;
  return end_process(code);
}

}  // namespace rotproof::cli
