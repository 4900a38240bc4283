/// @file
/// table_to_json: shape, key order and exact strings, on the real and a hand-made table; the
/// table as an element of --convention all's array.
#include "json_keys.hpp"
#include "report/json_array.hpp"
#include "report/table_json.hpp"
#include "report/text_pieces.hpp"
#include "rotproof/convention.hpp"
#include "sample_tables.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <tuple>
#include <vector>

using rotproof::table_to_json;
using rotproof::table_to_json_element_pieces;
using rotproof::test::real_table;
using rotproof::test::tricky_table;
using ojson = nlohmann::ordered_json;
using rotproof::test::keys;

TEST_CASE("table_to_json: document header and key order", "[report][json]") {
  const std::string text = table_to_json(real_table());
  REQUIRE(text.back() == '\n');
  const std::string prefix = "{\n  \"convention\": {\n    \"name\": \"heading-attitude-bank\",\n    \"sequence\"";
  REQUIRE(text.compare(0, prefix.size(), prefix) == 0);
  const ojson doc = ojson::parse(text);
  CHECK(keys(doc) ==
        std::vector<std::string>{"convention", "step", "combinations", "distinct", "orientations", "classes", "composition"});
  REQUIRE(doc["composition"].size() == 24);
  CHECK(doc["composition"][0] == ojson::array({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24}));
  CHECK(doc["composition"][1][1] == 3);  // two quarter turns about y make the half turn #3
  REQUIRE(doc["classes"].size() == 5);
  CHECK(doc["classes"][4]["name"] == "edge half-turn");
  CHECK(doc["classes"][4]["members"] == ojson::array({7, 11, 15, 18, 20, 23}));
  CHECK(keys(ojson::parse(table_to_json(tricky_table({"a", "b", "c"})))) ==
        std::vector<std::string>{"convention", "step", "combinations", "distinct", "orientations"});
  CHECK(keys(doc["convention"]) == std::vector<std::string>{"name", "sequence", "frame", "angles"});
  CHECK(doc["convention"]["name"] == "heading-attitude-bank");
  CHECK(doc["convention"]["sequence"] == "YZX");
  CHECK(doc["convention"]["frame"] == "intrinsic");
  CHECK(doc["convention"]["angles"] == ojson::array({"heading", "attitude", "bank"}));
  CHECK(doc["step"] == 90);
  CHECK(doc["combinations"] == 64);
  CHECK(doc["distinct"] == 24);
  REQUIRE(doc["orientations"].size() == 24);
  CHECK(doc.dump(2) + "\n" == text);  // dump(2) exactly, nothing hand-formatted
}

TEST_CASE("table_to_json: orientations carry exact values and all 64 combinations", "[report][json]") {
  const ojson doc = ojson::parse(table_to_json(real_table()));
  const ojson& first = doc["orientations"][0];
  CHECK(keys(first) == std::vector<std::string>{"index", "angles", "matrix", "quaternion", "axis", "angle",
                                                "singular", "combinations"});
  CHECK(keys(first["angles"]) == std::vector<std::string>{"heading", "attitude", "bank"});
  CHECK(keys(first["quaternion"]) == std::vector<std::string>{"w", "x", "y", "z"});
  CHECK(first["index"] == 1);
  CHECK(first["angles"] == ojson::parse(R"({"heading": 0, "attitude": 0, "bank": 0})"));
  CHECK(first["matrix"] == ojson::parse(R"([["1","0","0"],["0","1","0"],["0","0","1"]])"));
  CHECK(first["quaternion"] == ojson::parse(R"({"w": "1", "x": "0", "y": "0", "z": "0"})"));
  CHECK(first["axis"] == ojson::parse(R"(["1","0","0"])"));
  CHECK(first["angle"] == 0);
  CHECK(first["singular"] == false);
  CHECK(first["combinations"] == ojson::parse("[[0,0,0],[180,180,180]]"));

  const ojson& sixth = doc["orientations"][5];
  CHECK(sixth["index"] == 6);
  CHECK(sixth["angles"] == ojson::parse(R"({"heading": 90, "attitude": 90, "bank": 0})"));
  CHECK(sixth["matrix"] == ojson::parse(R"([["0","0","1"],["1","0","0"],["0","1","0"]])"));
  CHECK(sixth["quaternion"] == ojson::parse(R"({"w": "1/2", "x": "1/2", "y": "1/2", "z": "1/2"})"));
  CHECK(sixth["axis"] == ojson::parse(R"(["sqrt(3)/3","sqrt(3)/3","sqrt(3)/3"])"));
  CHECK(sixth["angle"] == 120);
  CHECK(sixth["singular"] == true);
  CHECK(sixth["combinations"] == ojson::parse("[[0,90,90],[90,90,0],[180,90,270],[270,90,180]]"));

  CHECK(doc["orientations"][1]["quaternion"]["w"] == "sqrt(2)/2");

  std::size_t combinations = 0;
  int singular = 0;
  for (std::size_t i = 0; i < doc["orientations"].size(); ++i) {
    const ojson& o = doc["orientations"][i];
    CHECK(o["index"] == i + 1);
    combinations += o["combinations"].size();
    if (o["singular"].get<bool>()) ++singular;
  }
  CHECK(combinations == 64);
  CHECK(singular == 8);
}

TEST_CASE("table_to_json: angle names become keys, sums of radicals print canonically", "[report][json]") {
  const ojson doc = ojson::parse(table_to_json(tricky_table({"roll", "pitch", "yaw, \"really\""})));
  CHECK(doc["convention"]["angles"] == ojson::array({"roll", "pitch", "yaw, \"really\""}));
  CHECK(doc["step"] == 15);
  CHECK(doc["combinations"] == 13824);
  CHECK(doc["distinct"] == 1);
  const ojson& o = doc["orientations"][0];
  CHECK(keys(o["angles"]) == std::vector<std::string>{"roll", "pitch", "yaw, \"really\""});
  CHECK(o["angles"]["yaw, \"really\""] == 15);
  CHECK(o["matrix"][1] == ojson::array({"0", "(sqrt(2) + sqrt(6))/4", "(sqrt(2) - sqrt(6))/4"}));
  CHECK(o["matrix"][2] == ojson::array({"0", "(-sqrt(2) + sqrt(6))/4", "(sqrt(2) + sqrt(6))/4"}));
  CHECK(o["quaternion"] == ojson::parse(R"({"w": "1/2", "x": "-sqrt(3)/3", "y": "0", "z": "-1"})"));
  CHECK(o["angle"] == 15);
}

TEST_CASE("table_to_json: output is the same on every call", "[report][json]") {
  CHECK(table_to_json(real_table()) == table_to_json(rotproof::build_orientation_table(rotproof::heading_attitude_bank())));
}

TEST_CASE("table_to_json: finer grids print exactly as nlohmann's dump(2)", "[report][json]") {
  // The orientations are written without a DOM, in a fixed layout; parsing and dumping again
  // must give the same bytes, for conventions of both kinds, passive, three steps (step 15 has
  // axes beyond the fast form, such as sqrt(21)/7, and singular orientations), and angle names
  // of both kinds.
  for (const auto& [name, passive, step] : {std::tuple{"heading-attitude-bank", false, 30},
                                            std::tuple{"extrinsic-zyz", true, 30},
                                            std::tuple{"XYX", false, 45},
                                            std::tuple{"ZXZ", false, 15}}) {
    const std::string text = table_to_json(rotproof::build_orientation_table(rotproof::find_convention(name, passive), step));
    INFO(name << " step " << step);
    const ojson doc = ojson::parse(text);
    CHECK(doc["orientations"].size() == doc["distinct"]);
    CHECK(doc.dump(2) + "\n" == text);
  }
}

TEST_CASE("table_to_json: escaped angle names and an empty combination list print as nlohmann's dump(2)", "[report][json]") {
  rotproof::orientation_table table = tricky_table({"roll", "pitch", "yaw, \"really\"\t"});
  std::string text = table_to_json(table);
  CHECK(ojson::parse(text).dump(2) + "\n" == text);
  table.orientations[0].combinations.clear();
  text = table_to_json(table);
  CHECK(text.find("\"combinations\": []") != std::string::npos);
  CHECK(ojson::parse(text).dump(2) + "\n" == text);
}

TEST_CASE("table_to_json_element_pieces: the document without its final newline, framed into an array", "[report][json]") {
  const rotproof::orientation_table real = real_table();
  const rotproof::orientation_table tricky = tricky_table({"a", "b", "c"});
  const std::string element = rotproof::joined(table_to_json_element_pieces(real));
  // What `table --convention ID --format json` printed, up to its closing brace.
  CHECK(element + "\n" == table_to_json(real));
  const std::string array = std::string(rotproof::json_array_opening) + element +
                            std::string(rotproof::json_array_separator) +
                            rotproof::joined(table_to_json_element_pieces(tricky)) +
                            std::string(rotproof::json_array_closing);
  REQUIRE(array.compare(0, 3, "[\n{") == 0);
  CHECK(array.compare(array.size() - 4, 4, "}\n]\n") == 0);
  CHECK(array.find("\n},\n{\n") == element.size());  // the separator right after the first closing brace
  const ojson parsed = ojson::parse(array);
  REQUIRE(parsed.is_array());
  REQUIRE(parsed.size() == 2);
  CHECK(parsed[0] == ojson::parse(table_to_json(real)));
  CHECK(parsed[1] == ojson::parse(table_to_json(tricky)));
}
