/// @file
/// The readers: header names to columns, numeric fields, CSV and JSON Lines rows, block
/// reading; every error with its line, column and message.
#include "validate/block_reader.hpp"
#include "validate/columns.hpp"
#include "validate/csv_reader.hpp"
#include "validate/input_error.hpp"
#include "validate/jsonl_reader.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <unistd.h>

using namespace rotproof::validate;

namespace {

const angle_naming hab{{"heading", "attitude", "bank"}, false};

std::vector<std::string> full_header() {
  std::vector<std::string> names{"heading", "attitude", "bank"};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) names.push_back("m" + std::to_string(r) + std::to_string(c));
  return names;
}

// The message of the input_error f throws (fails the test when it throws none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const input_error& e) {
    return e.what();
  }
  FAIL("no input_error thrown");
  return "";
}

row parse(const std::string& line, bool unterminated = false) {
  const schema s = make_schema(full_header(), hab, 1);
  row r;
  parse_csv_row(line, 5, s, r, unterminated);
  return r;
}

struct temp_file {
  std::string path;
  explicit temp_file(const std::string& content) {
    char name[] = "/tmp/rotproof-reader-XXXXXX";
    const int fd = ::mkstemp(name);
    REQUIRE(fd >= 0);
    ::close(fd);
    path = name;
    std::ofstream(path, std::ios::binary) << content;
  }
  ~temp_file() { std::remove(path.c_str()); }
};

}  // namespace

TEST_CASE("make_schema maps names to slots and groups") {
  const schema s = make_schema(full_header(), hab, 1);
  CHECK(s.has_angles);
  CHECK(s.matrix_size == 3);
  CHECK_FALSE(s.has_quaternion);
  CHECK(s.slot_of_column[3] == matrix_slot(0, 0));
  CHECK(s.slot_of_column[11] == matrix_slot(2, 2));

  std::vector<std::string> four;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) four.push_back("m" + std::to_string(r) + std::to_string(c));
  CHECK(make_schema(four, hab, 1).matrix_size == 4);
  CHECK(make_schema({"qw", "qx", "qy", "qz"}, hab, 1).has_quaternion);
}

TEST_CASE("make_schema rejects unknown, repeated and missing columns with their position") {
  std::vector<std::string> names = full_header();
  names[4] = "m0l";
  CHECK(error_of([&] { make_schema(names, hab, 1); }).rfind("line 1, column 5: unknown column 'm0l'", 0) == 0);
  names = full_header();
  names.push_back("heading");
  CHECK(error_of([&] { make_schema(names, hab, 1); }) == "line 1, column 13: column 'heading' appears twice (first in column 1)");
  names = full_header();
  names.pop_back();
  CHECK(error_of([&] { make_schema(names, hab, 1); }) == "line 1: missing column 'm22' (the matrix needs all of its columns)");
  CHECK(error_of([&] { make_schema({"heading", "attitude", "bank"}, hab, 1); }).rfind("line 1: nothing to check", 0) == 0);
  CHECK(error_of([&] { make_schema({"heading", "attitude", "bank", "qw", "qx", "qy"}, hab, 1); }) ==
        "line 1: missing column 'qz' (the quaternion needs all of its columns)");
}

TEST_CASE("make_schema for detect takes the three other columns as angles, in file order") {
  const schema s = make_schema({"yaw", "m00", "m01", "m02", "pitch", "m10", "m11", "m12", "m20", "m21", "m22", "roll"},
                               angle_naming{{}, true}, 1);
  CHECK(s.angle_names == std::array<std::string, 3>{"yaw", "pitch", "roll"});
  CHECK(s.slot_of_column[4] == 1);
  CHECK(error_of([&] {
          make_schema({"a", "b", "c", "d", "qw", "qx", "qy", "qz"}, angle_naming{{}, true}, 1);
        }) == "line 1, column 4: unknown column 'd': three angle columns were already found");
}

TEST_CASE("validate takes the angles by position only when no column has an angle name and three have none") {
  const angle_naming fallback{{"heading", "attitude", "bank"}, false, true};
  const std::vector<std::string> m{"m00", "m01", "m02", "m10", "m11", "m12", "m20", "m21", "m22"};
  const auto with = [&](std::vector<std::string> front) {
    front.insert(front.end(), m.begin(), m.end());
    return front;
  };
  for (const std::vector<std::string>& names : {std::vector<std::string>{"a1", "a2", "a3"}, {"alpha", "beta", "gamma"}, {"x", "y", "z"}}) {
    const schema s = make_schema(with(names), fallback, 1);
    CHECK(s.angles_by_position);
    CHECK(s.has_angles);
    CHECK(s.angle_names == std::array<std::string, 3>{names[0], names[1], names[2]});
  }
  const schema named = make_schema(with({"heading", "attitude", "bank"}), fallback, 1);
  CHECK_FALSE(named.angles_by_position);
  // Ambiguous: four unnamed columns, or unnamed columns beside named ones.
  CHECK(error_of([&] { make_schema(with({"a", "b", "c", "d"}), fallback, 1); })
            .rfind("line 1, column 1: unknown column 'a' (expected heading, attitude, bank, m00 ... m22 or m00 ... m33, qw qx "
                   "qy qz, axis_x axis_y axis_z angle, family; 4 columns have no known name",
                   0) == 0);
  CHECK(error_of([&] { make_schema(with({"heading", "b", "c"}), fallback, 1); }).rfind("line 1, column 2: unknown column 'b'", 0) == 0);
  // Named by the user: those names, and no fallback.
  const schema user = make_schema(with({"x", "y", "z"}), angle_naming{{"z", "y", "x"}, false, false}, 1);
  CHECK_FALSE(user.angles_by_position);
  CHECK(user.slot_of_column[0] == 2);
  CHECK(user.slot_of_column[2] == 0);
}

TEST_CASE("a family column: a text label read beside the numbers, in CSV and JSON Lines") {
  const schema s = make_schema({"family", "heading", "attitude", "bank", "qw", "qx", "qy", "qz"}, hab, 1);
  CHECK(s.has_family);
  CHECK(s.slot_of_column[0] == slot_family);
  row r;
  parse_csv_row(" \"near-pole-1e-7\" ,1,2,3,1,0,0,0", 4, s, r, false);
  CHECK(r.family == "near-pole-1e-7");
  CHECK(r.v[0] == 1);
  CHECK(r.v[slot_qw] == 1);
  const jsonl_parser parser(s);
  parser.parse(R"({"family": "pole", "heading": 1, "attitude": 2, "bank": 3, "qw": 1, "qx": 0, "qy": 0, "qz": 0})", 2, r, false);
  CHECK(r.family == "pole");
  CHECK(error_of([&] {
          parser.parse(R"({"family": 7, "heading": 1, "attitude": 2, "bank": 3, "qw": 1, "qx": 0, "qy": 0, "qz": 0})", 3, r, false);
        }) == "line 3, column 12: expected a string (family)");
}

TEST_CASE("split_csv_header trims spaces and quotes") {
  CHECK(split_csv_header(" \"heading\" , attitude,bank ", 1) == std::vector<std::string>{"heading", "attitude", "bank"});
  CHECK(error_of([] { split_csv_header(" , ", 1); }) == "line 1: empty header line (expected column names)");
}

TEST_CASE("CSV fields: -0, exponents, quotes, spaces and a leading plus are numbers") {
  const row r = parse("-0, 6.1232339957367660e-17 ,\"90\",\" 1 \",+0.5,1E2,-1e-300,0,0,0,0,1");
  CHECK(r.line == 5);
  CHECK(r.v[0] == 0.0);
  CHECK(std::signbit(r.v[0]));
  CHECK(r.v[1] == 6.1232339957367660e-17);
  CHECK(r.v[2] == 90);
  CHECK(r.v[matrix_slot(0, 0)] == 1);
  CHECK(r.v[matrix_slot(0, 1)] == 0.5);
  CHECK(r.v[matrix_slot(0, 2)] == 100);
  CHECK(r.v[matrix_slot(1, 0)] == -1e-300);
  CHECK(r.v[matrix_slot(2, 2)] == 1);
}

TEST_CASE("CSV field errors name the line, the column and the column's name") {
  CHECK(error_of([] { parse("0,abc,0,1,0,0,0,1,0,0,0,1"); }) == "line 5, column 2: not a number (attitude): 'abc'");
  CHECK(error_of([] { parse("0,0,0,1,0,0,0,1,0,0,0,nan"); }) == "line 5, column 12: NaN or infinity is not a value (m22)");
  CHECK(error_of([] { parse("0,0,0,1,0,-inf,0,1,0,0,0,1"); }) == "line 5, column 6: NaN or infinity is not a value (m02)");
  CHECK(error_of([] { parse("0,0,0,1,0,1e999,0,1,0,0,0,1"); }) == "line 5, column 6: out of the double range (m02)");
  CHECK(error_of([] { parse("0,0,,1,0,0,0,1,0,0,0,1"); }) == "line 5, column 3: empty field (bank)");
  CHECK(error_of([] { parse("0,0,0,1,0,0,0,1,0,0,0"); }) == "line 5: wrong number of fields: 11 fields, expected 12");
  CHECK(error_of([] { parse("0,0,0,1,0,0,0,1,0,0,0,1,7"); }) == "line 5: wrong number of fields: 13 fields, expected 12");
  CHECK(error_of([] { parse("0,0,0,1,0,0,0,1,0", true); }) ==
        "line 5: truncated last line: 9 fields, expected 12 (the file ends without a newline)");
  CHECK(error_of([] { parse("0,0,0,1,0,0,0,1,0,0,0,1.5.2"); }) == "line 5, column 12: not a number (m22): '1.5.2'");
  CHECK(error_of([] { parse("0,\"0,0,1,0,0,0,1,0,0,0,1"); }).rfind("line 5, column 2: ", 0) == 0);
  CHECK(error_of([] { parse(""); }) == "line 5: empty line (expected 12 fields)");
}

TEST_CASE("JSON Lines rows: keys by name, any order, the exact object skipped") {
  const std::string first = R"({"heading": 0, "attitude": 0, "bank": 0, "qw": 1, "qx": 0, "qy": 0, "qz": 0, "exact": {"qw": "1"}})";
  const std::vector<std::string> keys = jsonl_keys(first, 1, false);
  CHECK(keys.size() == 8);
  const schema s = make_schema(keys, hab, 1, {"exact"});
  const jsonl_parser parser(s);
  row r;
  parser.parse(R"( {"qz": -0.5, "qy": "0.5", "qx": 0.5, "qw": 5e-1, "bank": 1, "attitude": 2, "heading": 3} )", 2, r, false);
  CHECK(r.v[0] == 3);
  CHECK(r.v[slot_qw] == 0.5);
  CHECK(r.v[slot_qw + 2] == 0.5);
  CHECK(r.v[slot_qw + 3] == -0.5);
  CHECK(error_of([&] { parser.parse(R"({"heading": 0, "attitude": 0, "bank": 0, "qw": 1, "qx": 0, "qy": 0})", 3, r, false); }) ==
        "line 3: missing key 'qz'");
  CHECK(error_of([&] { parser.parse(R"({"heading": 0, "attitude": 0, "bank": 0, "qw": 1, "qx": 0, "qy": 0, "qz": null})", 4, r, false); }) ==
        "line 4, column 75: expected a number (qz)");
  CHECK(error_of([&] { parser.parse(R"({"heading": 0, "atitude": 0})", 5, r, false); }) ==
        "line 5, column 16: unknown key 'atitude' (the first line has no such key)");
  CHECK(error_of([&] { parser.parse(R"({"heading": 0, "heading": 0})", 6, r, false); }) == "line 6, column 16: key 'heading' appears twice");
  CHECK(error_of([&] { parser.parse(R"({"heading": 0 "attitude": 0})", 7, r, false); }) == "line 7, column 15: expected ',' or '}'");
  CHECK(error_of([&] { parser.parse(R"({"heading": 0, "attitude": 0, "ba)", 8, r, true); }) ==
        "line 8, column 34: truncated last line: unterminated string (the file ends without a newline)");
  CHECK(error_of([&] { parser.parse(R"({"heading": NaN})", 9, r, false); }) == "line 9, column 13: NaN or infinity is not a value (heading)");
  CHECK(error_of([&] { parser.parse("[1, 2]", 10, r, false); }) == "line 10, column 1: expected '{' (each line must be one JSON object)");
}

TEST_CASE("block_reader: BOM and CRLF removed, lines numbered within blocks, last line without newline") {
  const temp_file f("\xEF\xBB\xBFheading,attitude\r\n1,2\r\n3,4\n5,6\r\n7,8");
  block_reader reader(f.path, 5);  // tiny blocks: every boundary case
  std::string header;
  bool unterminated = true;
  REQUIRE(reader.first_line(header, unterminated));
  CHECK(header == "heading,attitude");
  CHECK_FALSE(unterminated);
  std::vector<std::pair<long, std::string>> lines;
  bool last_unterminated = false;
  text_block b;
  long offset = 1;  // lines before the block: as the merge in validation.cpp counts them
  while (reader.next_block(b)) {
    long in_block = 0;
    for_each_line(b, [&](std::string_view line, long n, bool u) {
      lines.emplace_back(offset + n, std::string(line));
      last_unterminated = u;
      in_block = n;
    });
    offset += in_block;
  }
  CHECK(lines == std::vector<std::pair<long, std::string>>{{2, "1,2"}, {3, "3,4"}, {4, "5,6"}, {5, "7,8"}});
  CHECK(last_unterminated);
}

TEST_CASE("block_reader: an empty file has no first line; a missing file is an input error") {
  const temp_file f("");
  block_reader reader(f.path);
  std::string header;
  bool unterminated = false;
  CHECK_FALSE(reader.first_line(header, unterminated));
  CHECK(error_of([] { block_reader missing("/nonexistent/rotproof.csv"); }).rfind("cannot open '/nonexistent/rotproof.csv'", 0) == 0);
}
