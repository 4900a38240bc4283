/// @file
/// table_to_csv: header, one row per orientation, 23 columns, RFC 4180 quoting.
#include "report/table_csv.hpp"
#include "sample_tables.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using rotproof::table_to_csv;
using rotproof::test::real_table;
using rotproof::test::tricky_table;

namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> out(1);
  for (char c : text) {
    if (c == separator) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

// The lines of text, which must end in "\n" (the last empty piece after it is dropped).
std::vector<std::string> lines(const std::string& text) {
  REQUIRE(!text.empty());
  REQUIRE(text.back() == '\n');
  std::vector<std::string> out = split(text, '\n');
  out.pop_back();
  return out;
}

}  // namespace

TEST_CASE("table_to_csv: real table has a header and 24 rows of 25 fields", "[report][csv]") {
  const std::string text = table_to_csv(real_table());
  CHECK(text.find('\r') == std::string::npos);
  CHECK(text.find('"') == std::string::npos);  // nothing in the real table needs quoting
  const std::vector<std::string> rows = lines(text);
  REQUIRE(rows.size() == 25);
  CHECK(rows[0] ==
        "index,heading,attitude,bank,m00,m01,m02,m10,m11,m12,m20,m21,m22,qw,qx,qy,qz,axis_x,axis_y,axis_z,angle,"
        "singular,combinations,class,axis_kind");
  for (const std::string& row : rows) {
    INFO(row);
    CHECK(split(row, ',').size() == 25);
  }
  CHECK(rows[1] == "1,0,0,0,1,0,0,0,1,0,0,0,1,1,0,0,0,1,0,0,0,false,0 0 0; 180 180 180,identity,none");
  CHECK(rows[6] ==
        "6,90,90,0,0,0,1,1,0,0,0,1,0,1/2,1/2,1/2,1/2,sqrt(3)/3,sqrt(3)/3,sqrt(3)/3,120,true,"
        "0 90 90; 90 90 0; 180 90 270; 270 90 180,vertex third-turn,vertex");
  CHECK(rows[2] == "2,90,0,0,0,0,1,0,1,0,-1,0,0,sqrt(2)/2,0,sqrt(2)/2,0,0,1,0,90,false,90 0 0; 270 180 180,face quarter-turn,face");
  CHECK(rows[24].rfind("24,-90,0,-90,", 0) == 0);
}

TEST_CASE("table_to_csv: fields with commas or quotes are quoted, quotes doubled", "[report][csv]") {
  const std::string text = table_to_csv(tricky_table({"roll", "pitch, deg", "yaw \"z\""}));
  const std::vector<std::string> rows = lines(text);
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].rfind("index,roll,\"pitch, deg\",\"yaw \"\"z\"\"\",m00,", 0) == 0);
  CHECK(rows[1] ==
        "1,0,0,15,1,0,0,0,(sqrt(2) + sqrt(6))/4,(sqrt(2) - sqrt(6))/4,0,(-sqrt(2) + sqrt(6))/4,"
        "(sqrt(2) + sqrt(6))/4,1/2,-sqrt(3)/3,0,-1,1,0,0,15,false,0 0 15; 180 180 195,,");
}

TEST_CASE("table_to_csv: an empty table is just the header", "[report][csv]") {
  rotproof::orientation_table empty = tricky_table({"a", "b", "c"});
  empty.orientations.clear();
  CHECK(lines(table_to_csv(empty)).size() == 1);
}
