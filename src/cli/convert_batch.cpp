/// @file
/// Batch mode: --from and --to read into a batch request, rows read by validate's readers
/// block by block on worker threads, each block's text written in file order.
#include "convert_batch.hpp"

#include "exit_codes.hpp"
#include "output.hpp"
#include "validate/batch_convert.hpp"
#include "validate/convert.hpp"
#include "validate/input_error.hpp"
#include "validate/validation.hpp"

#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

namespace rotproof::cli {
namespace {

convention convention_named(const std::string& option, const std::string& spelling, bool passive) {
  try {
    return find_convention(spelling, passive);
  } catch (const std::invalid_argument& e) {
    throw usage_error(option + " " + spelling + ": " + e.what());
  }
}

// --from: euler:NAME, quaternion or matrix (with the request's convention for euler).
void read_from(const convert_options& options, validate::batch_request& request) {
  const std::string& from = options.from;
  if (from == "quaternion" || from == "matrix") {
    if (options.convention.passive) throw usage_error("--passive goes with --from euler:CONVENTION (a " + from + " has no frame)");
    request.from = from == "quaternion" ? validate::convert_from::quaternion : validate::convert_from::matrix;
    return;
  }
  if (from.rfind("euler:", 0) != 0)
    throw usage_error("--from '" + from + "': expected euler:CONVENTION, quaternion or matrix");
  request.from = validate::convert_from::euler;
  request.conv = convention_named("--from", from.substr(6), options.convention.passive);
}

// --to items: matrix, quaternion, quaternion-xyzw, axis-angle, rotvec, euler:NAME[:passive].
std::vector<validate::batch_target> batch_targets(const std::string& list) {
  using kind = validate::batch_target::kind;
  std::vector<validate::batch_target> targets;
  std::string item;
  for (const char ch : list + ",") {
    if (ch != ',') {
      if (ch != ' ') item += ch;  // "quaternion, euler:ZYX" as people type it
      continue;
    }
    if (item.empty()) continue;
    if (item == "matrix") targets.push_back({kind::matrix, {}, {}});
    else if (item == "quaternion") targets.push_back({kind::quaternion, {}, {}});
    else if (item == "quaternion-xyzw") targets.push_back({kind::quaternion_xyzw, {}, {}});
    else if (item == "axis-angle") targets.push_back({kind::axis_angle, {}, {}});
    else if (item == "rotvec") targets.push_back({kind::rotvec, {}, {}});
    else if (item.rfind("euler:", 0) == 0) {
      std::string name = item.substr(6);
      const std::string suffix = ":passive";
      const bool passive = name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
      if (passive) name.resize(name.size() - suffix.size());
      targets.push_back({kind::euler, convention_named("--to", name, passive), item.substr(6)});
    } else {
      throw usage_error("--to: unknown part '" + item +
                        "' for batch mode (known: matrix, quaternion, quaternion-xyzw, axis-angle, rotvec, "
                        "euler:CONVENTION, euler:CONVENTION:passive)");
    }
    item.clear();
  }
  if (targets.empty()) throw usage_error("--to: batch mode needs the columns to write, e.g. --to quaternion,euler:ZYX");
  return targets;
}

// One output line: CSV fields, or a JSON object with the columns as keys (the decimals are
// valid JSON numbers as they stand).
void append_line(std::string& out, const std::vector<std::string>& columns, const std::vector<std::string>& fields,
                 bool json) {
  if (json) out += '{';
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) out += ',';
    if (json) {
      out += '"';
      out += columns[i];
      out += "\":";
    }
    out += fields[i];
  }
  out += json ? "}\n" : "\n";
}

}  // namespace

int run_convert_batch(const convert_options& options) {
  validate::batch_request request;
  read_from(options, request);
  request.radians = options.angles == "rad";
  request.tolerance = options.tolerance;
  request.targets = batch_targets(options.to);
  std::vector<std::string> columns;
  try {
    columns = validate::batch_columns(request);
  } catch (const std::invalid_argument& e) {
    throw usage_error(std::string("--to ") + options.to + ": " + e.what());
  }
  if (!options.format.empty() && options.format != "csv" && options.format != "jsonl")
    throw usage_error("--format " + options.format + ": batch mode writes csv or jsonl");
  const validate::batch_converter converter(request);

  output_destination out(options.output);
  const validate::row_stream stream{options.input, {request.conv.angle_names, false, true, true},
                                    use_threads(options.threads), {}};
  validate::input_format format = validate::input_format::csv;
  bool json = false;
  std::string header;  // CSV: written before the first block's rows
  try {
    validate::for_each_row_block(
        stream, format,
        [&](const validate::schema& s) {
          if (request.from == validate::convert_from::euler && !s.has_angles)
            throw validate::input_error(1, 0, "no angle columns: expected " + request.conv.angle_names[0] + ", " +
                                                  request.conv.angle_names[1] + ", " + request.conv.angle_names[2] +
                                                  " (the angles of " + request.conv.full_id() + ")");
          if (request.from == validate::convert_from::quaternion && !s.has_quaternion)
            throw validate::input_error(1, 0, "no quaternion columns: expected qw, qx, qy, qz");
          if (request.from == validate::convert_from::matrix && s.matrix_size != 3)
            throw validate::input_error(1, 0, s.matrix_size == 4 ? "a 4x4 matrix: batch mode reads 3x3 matrices (m00 ... m22)"
                                                                 : "no matrix columns: expected m00, m01, ... m22");
          json = options.format.empty() ? format == validate::input_format::jsonl : options.format == "jsonl";
          if (!json)
            for (std::size_t i = 0; i < columns.size(); ++i) header += (i > 0 ? "," : "") + columns[i] + (i + 1 == columns.size() ? "\n" : "");
        },
        [&](std::vector<validate::row>&& rows) -> validate::merge_step {
          auto text = std::make_shared<std::string>();
          text->reserve(rows.size() * columns.size() * 21);
          std::vector<std::string> fields;
          // A row that is no rotation ends the run when its block's turn comes (its line is
          // known then): the rows before it are written (standard output; -o is not replaced
          // by a run that fails), nothing after.
          std::optional<validate::input_error> refused;
          for (const validate::row& r : rows) {
            fields.clear();
            try {
              converter.convert(r, fields);
            } catch (const validate::convert_refusal& e) {
              refused.emplace(r.line, 0, e.what());
              break;
            }
            append_line(*text, columns, fields, json);
          }
          // The header goes out with the first block, so that a file rejected in its first
          // block leaves nothing on standard output.
          return [text, refused, &out, &header](long offset) {
            out.write({header, *text});
            header.clear();
            if (refused) throw validate::input_error(refused->line + offset, 0, refused->reason);
          };
        });
  } catch (const validate::input_error& e) {
    std::cerr << "rotproof convert: " << options.input << ": " << e.what() << "\n";
    return exit_usage;
  }
  out.commit();
  return exit_ok;
}

}  // namespace rotproof::cli
