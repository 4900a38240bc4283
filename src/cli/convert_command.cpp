/// @file
/// The convert subcommand: options, reading the exact values, refusals, output.
#include "convert_command.hpp"

#include "convert_batch.hpp"

#include "convert_output.hpp"
#include "exit_codes.hpp"
#include "output.hpp"
#include "rotproof/exact_parser.hpp"
#include "validate/arrays.hpp"
#include "validate/convert.hpp"

#include <iostream>
#include <stdexcept>

namespace rotproof::cli {
namespace {

/// Bad input on the command line: the message (with the argument and column) is printed as
/// it is, exit 2.
struct input_error : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// "A,B,C" -> the parsed values, each error naming the option, the argument, the value's
// position and the column in the argument, with a caret under it.
std::vector<parsed_number> parse_values(const std::string& option, const std::string& text, std::size_t count,
                                        const std::vector<bool>& allow_pi) {
  std::vector<parsed_number> out;
  std::size_t start = 0;
  for (std::size_t index = 0;; ++index) {
    const std::size_t comma = text.find(',', start);
    const std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (index >= count) {
      throw input_error(option + " '" + text + "': expected " + std::to_string(count) + " comma-separated values, got more");
    }
    try {
      out.push_back(parse_exact_number(part, allow_pi[index]));
    } catch (const expression_error& e) {
      const std::size_t column = start + e.column;
      throw input_error(option + " '" + text + "': value " + std::to_string(index + 1) + ", column " +
                        std::to_string(column) + ": " + e.what() + "\n  " + option + " " + text + "\n  " +
                        std::string(option.size() + column, ' ') + "^");
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (out.size() != count)
    throw input_error(option + " '" + text + "': expected " + std::to_string(count) + " comma-separated values, got " +
                      std::to_string(out.size()));
  return out;
}

}  // namespace

CLI::App* setup_convert(CLI::App& app, convert_options& options) {
  CLI::App* sub = app.add_subcommand(
      "convert", "Convert one rotation, given exactly, to every representation: matrix, quaternion (both orders), "
                 "axis-angle, rotation vector, and the Euler angles of all 24 conventions, active and passive; or, "
                 "with --from, every row of a file");
  CLI::Option_group* input = sub->add_option_group("input", "The rotation (exactly one, unless --from reads a file)");
  CLI::Option* euler =
      input->add_option("--euler", options.euler, "Euler angles A,B,C in the order of --convention")->type_name("A,B,C");
  CLI::Option* matrix = input->add_option("--matrix", options.matrix, "Rotation matrix m00,m01,...,m22 (row-major; see --column-major)")
      ->type_name("M00,...,M22");
  CLI::Option* quaternion =
      input->add_option("--quaternion", options.quaternion, "Unit quaternion w,x,y,z (see --scalar-last)")->type_name("W,X,Y,Z");
  input->add_option("--axis-angle", options.axis_angle, "Axis x,y,z (any length) and the angle")->type_name("X,Y,Z,ANGLE");
  input->add_option("--rotvec", options.rotvec, "Rotation vector x,y,z: the axis times the angle (scipy as_rotvec)")
      ->type_name("X,Y,Z");
  input->require_option(0, 1);
  add_convention_options(sub, options.convention);
  sub->add_option("--angles", options.angles, "Angle unit of input and output: deg (default) or rad")
      ->check(CLI::IsMember({"deg", "rad"}));
  // Options of one input kind are refused with another, not silently ignored.
  sub->get_option("--convention")->needs(euler);
  // --passive goes with --euler or --from (checked in run_convert: needs() cannot say "or").
  sub->add_flag("--column-major", options.column_major, "--matrix is m00,m10,m20,m01,... (Eigen, glm, three.js storage)")
      ->needs(matrix);
  sub->add_flag("--scalar-last", options.scalar_last, "--quaternion is x,y,z,w (scipy, Eigen coeffs(), three.js)")
      ->needs(quaternion);
  sub->add_option("--tolerance", options.tolerance,
                  "A matrix or quaternion is refused unless every entry is within T of a rotation (default 1e-9, "
                  "validate's meaning); within it, its nearest rotation is converted, with a note")
      ->type_name("T")
      ->check(CLI::Range(0.0, 0.1));
  sub->add_option("--to", options.to,
                  "Only these parts, comma-separated: matrix, quaternion, axis-angle, rotvec, euler (all conventions), "
                  "euler:CONVENTION (one, active and passive); batch mode: the columns to write (below)")
      ->type_name("LIST");
  sub->add_option("--format", options.format,
                  "Output: text or json (default text); batch mode: csv or jsonl (default: the input's format)")
      ->check(CLI::IsMember({"text", "json", "csv", "jsonl"}));
  add_output_option(sub, options.output);
  CLI::Option* from = sub->add_option("--from", options.from,
                                      "Batch mode: the input file's rows are Euler angles of a convention "
                                      "(euler:CONVENTION, --passive and --angles apply; columns named by its angles, or "
                                      "the only three columns), quaternions (quaternion: qw, qx, qy, qz) or 3x3 matrices "
                                      "(matrix: m00 ... m22); --to is then required")
                          ->type_name("euler:CONVENTION|quaternion|matrix");
  sub->add_option("input", options.input, "Batch mode: the CSV or JSON Lines file to convert, - for standard input")
      ->type_name("FILE")
      ->needs(from);
  add_threads_option(sub, options.threads, "Batch mode: threads to convert with");
  sub->footer(
      "Batch mode (--from euler:CONVENTION|quaternion|matrix --to LIST FILE): every row converted, written as CSV (or JSON Lines) "
      "with the --to columns: matrix (m00..m22), quaternion (qw,qx,qy,qz), quaternion-xyzw (qx,qy,qz,qw), "
      "axis-angle (axis_x,axis_y,axis_z,angle), rotvec (rotvec_x,rotvec_y,rotvec_z), euler:CONVENTION or "
      "euler:CONVENTION:passive (its angle names; when two conventions share them, every Euler column is prefixed by its target, as in ZYX.yaw). Each input number is the exact value of the double it reads as "
      "(as validate reads files); every output is its correctly rounded 17-digit decimal, and at a singularity the "
      "canonical angles (third angle 0). A quaternion or matrix row that is not a rotation within --tolerance "
      "stops the run with its line and the reason; within it, its nearest rotation is converted.\n"
      "Values are exact expressions: integers, decimals (22.5 is 45/2; 0.7071067811865476 is taken as written), "
      "fractions, sqrt(...), + - * / ^ and parentheses; in radians also multiples of pi (pi/6). Write a leading minus "
      "as --euler=-30,0,0.\nEvery value is given exactly where it is exact and always as a correctly rounded "
      "17-digit decimal; at a singularity of a convention its canonical angles (third angle 0), SINGULAR and the "
      "family of all its angles.\n"
      "Exit status: 0 success, 2 bad command line or input (a non-rotation is refused with the reason; batch mode: a "
      "row that cannot be read, with its line and column), 3 the "
      "output file could not be written.\n");
  return sub;
}

int run_convert(const convert_options& options) {
  const bool one_rotation = !options.euler.empty() || !options.matrix.empty() || !options.quaternion.empty() ||
                            !options.axis_angle.empty() || !options.rotvec.empty();
  if (!options.from.empty()) {
    if (one_rotation) throw usage_error("--from reads a file: give it no --euler, --matrix, --quaternion, --axis-angle or --rotvec");
    if (options.input.empty()) throw usage_error("--from: name the file to convert (or - for standard input)");
    return run_convert_batch(options);
  }
  if (!one_rotation)
    throw usage_error("give one rotation (--euler, --matrix, --quaternion, --axis-angle or --rotvec), or --from with a file");
  if (options.convention.passive && options.euler.empty()) throw usage_error("--passive needs --euler or --from");
  if (options.format == "csv" || options.format == "jsonl")
    throw usage_error("--format " + options.format + " is for batch mode (--from); one rotation prints text or json");
  const convert_selection selection = parse_selection(options.to);
  validate::convert_request request;
  request.radians = options.angles == "rad";
  request.tolerance = options.tolerance;
  const std::vector<bool> no_pi(9, false);
  std::string input;
  try {
    if (!options.euler.empty()) {
      request.from = validate::convert_from::euler;
      request.conv = options.convention.resolve();
      request.values = parse_values("--euler", options.euler, 3, std::vector<bool>(3, request.radians));
      input = "Euler angles (" + options.euler + ") " + (request.radians ? "radians" : "degrees") + ", " +
              request.conv.full_id();
    } else if (!options.matrix.empty()) {
      request.from = validate::convert_from::matrix;
      std::vector<parsed_number> v = parse_values("--matrix", options.matrix, 9, no_pi);
      if (options.column_major) v = {v[0], v[3], v[6], v[1], v[4], v[7], v[2], v[5], v[8]};
      request.values = v;
      input = "matrix " + options.matrix + (options.column_major ? " (column-major)" : " (row-major)");
    } else if (!options.quaternion.empty()) {
      request.from = validate::convert_from::quaternion;
      std::vector<parsed_number> v = parse_values("--quaternion", options.quaternion, 4, no_pi);
      if (options.scalar_last) v = {v[3], v[0], v[1], v[2]};
      request.values = v;
      input = "quaternion " + options.quaternion + (options.scalar_last ? " (x, y, z, w)" : " (w, x, y, z)");
    } else if (!options.axis_angle.empty()) {
      request.from = validate::convert_from::axis_angle;
      request.values = parse_values("--axis-angle", options.axis_angle, 4, {false, false, false, request.radians});
      input = "axis-angle " + options.axis_angle + (request.radians ? " (radians)" : " (degrees)");
    } else {
      request.from = validate::convert_from::rotvec;
      request.values = parse_values("--rotvec", options.rotvec, 3, std::vector<bool>(3, request.radians));
      input = "rotation vector " + options.rotvec + (request.radians ? " (radians)" : " (degrees)");
    }
    // --to without euler: only the named conventions' angles are computed (both frames, as printed).
    if (!selection.all_conventions) {
      request.only_conventions.emplace();
      for (const std::string& id : selection.convention_ids)
        for (const bool passive : {false, true}) request.only_conventions->push_back(find_convention(id, passive));
    }
    const validate::conversion result = validate::convert_rotation(request);
    emit(options.output, options.format == "json" ? convert_json(result, selection, input)
                                                  : convert_text(result, selection, input));
  } catch (const input_error& e) {
    std::cerr << "rotproof: " << e.what() << "\n";
    return exit_usage;
  } catch (const validate::convert_refusal& e) {
    std::cerr << "rotproof: " << e.what() << "\n";
    return exit_usage;
  } catch (const validate::array_error& e) {
    std::cerr << "rotproof: " << e.what() << "\n";
    return exit_usage;
  }
  return exit_ok;
}

}  // namespace rotproof::cli
