/// @file
/// certificates_to_json: key order, steps, counterexample only when refuted, summary counts;
/// certificates_to_json_element: "convention" first, and the array framing around elements.
#include "json_keys.hpp"
#include "report/certificate_json.hpp"
#include "report/json_array.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

using rotproof::certificate;
using rotproof::certificates_to_json;
using rotproof::certificates_to_json_element;
using rotproof::verdict;
using ojson = nlohmann::ordered_json;
using rotproof::test::keys;

namespace {

certificate json_certificate(const std::string& name, verdict outcome, const std::string& counterexample = "") {
  certificate c;
  c.name = name;
  c.statement = "the claim of " + name;
  c.method = "exact substitution";
  c.steps = {{"substitute", "[[1, 0, 0], [0, 1, 0], [0, 0, 1]]"}, {"compare", "sqrt(2)/2 \"quoted\""}};
  c.outcome = outcome;
  c.counterexample = counterexample;
  return c;
}

}  // namespace

TEST_CASE("certificates_to_json: shape and key order", "[report][certificate][json]") {
  const std::vector<certificate> certificates{json_certificate("orthogonality", verdict::proven),
                                              json_certificate("determinant", verdict::refuted, "bank = 90: det = -1"),
                                              json_certificate("singularities", verdict::undecided, "ignored")};
  const std::string text = certificates_to_json(certificates);
  REQUIRE(text.back() == '\n');
  const ojson doc = ojson::parse(text);
  CHECK(doc.dump(2) + "\n" == text);
  CHECK(keys(doc) == std::vector<std::string>{"theorems", "summary"});
  REQUIRE(doc["theorems"].size() == 3);

  const ojson& proven = doc["theorems"][0];
  CHECK(keys(proven) == std::vector<std::string>{"name", "statement", "method", "steps", "verdict"});
  CHECK(proven["name"] == "orthogonality");
  CHECK(proven["statement"] == "the claim of orthogonality");
  CHECK(proven["method"] == "exact substitution");
  CHECK(proven["verdict"] == "proven");
  REQUIRE(proven["steps"].size() == 2);
  CHECK(keys(proven["steps"][0]) == std::vector<std::string>{"description", "result"});
  CHECK(proven["steps"][0]["description"] == "substitute");
  CHECK(proven["steps"][1]["result"] == "sqrt(2)/2 \"quoted\"");

  const ojson& refuted = doc["theorems"][1];
  CHECK(keys(refuted) ==
        std::vector<std::string>{"name", "statement", "method", "steps", "verdict", "counterexample"});
  CHECK(refuted["verdict"] == "refuted");
  CHECK(refuted["counterexample"] == "bank = 90: det = -1");

  CHECK(doc["theorems"][2]["verdict"] == "undecided");
  CHECK_FALSE(doc["theorems"][2].contains("counterexample"));

  CHECK(keys(doc["summary"]) == std::vector<std::string>{"theorems", "proven", "refuted", "undecided"});
  CHECK(doc["summary"] == ojson::parse(R"({"theorems": 3, "proven": 1, "refuted": 1, "undecided": 1})"));
}

TEST_CASE("certificates_to_json: no theorems", "[report][certificate][json]") {
  CHECK(certificates_to_json({}) ==
        "{\n  \"theorems\": [],\n  \"summary\": {\n    \"theorems\": 0,\n    \"proven\": 0,\n"
        "    \"refuted\": 0,\n    \"undecided\": 0\n  }\n}\n");
}

TEST_CASE("certificates_to_json_element: \"convention\" first, then the document's members in its layout", "[report][certificate][json]") {
  const std::vector<certificate> certificates{json_certificate("orthogonality", verdict::proven),
                                              json_certificate("determinant", verdict::refuted, "bank = 90: det = -1")};
  const std::string document = certificates_to_json(certificates);
  const std::string element = certificates_to_json_element(certificates, "intrinsic-YZX, passive");
  // The element is the document with one line added after its brace and its final newline
  // gone: what `prove --convention ID --format json` printed, so that the two compare as text.
  CHECK(element == "{\n  \"convention\": \"intrinsic-YZX, passive\",\n" + document.substr(2, document.size() - 3));
  const ojson parsed = ojson::parse(element);
  CHECK(keys(parsed) == std::vector<std::string>{"convention", "theorems", "summary"});
  CHECK(parsed["convention"] == "intrinsic-YZX, passive");
  CHECK(parsed.dump(2) == element);
}

TEST_CASE("certificates_to_json_element: a convention id is a JSON string, escaped as needed", "[report][certificate][json]") {
  const std::string id = "odd \"name\"\\";
  CHECK(ojson::parse(certificates_to_json_element({}, id))["convention"] == id);
}

TEST_CASE("certificates_to_json_element: elements framed by json_array.hpp make the array of --convention all", "[report][certificate][json]") {
  const std::vector<certificate> first{json_certificate("orthogonality", verdict::proven)};
  const std::vector<certificate> second{json_certificate("determinant", verdict::undecided)};
  const std::string array = std::string(rotproof::json_array_opening) + certificates_to_json_element(first, "A") +
                            std::string(rotproof::json_array_separator) + certificates_to_json_element(second, "B") +
                            std::string(rotproof::json_array_closing);
  const ojson parsed = ojson::parse(array);
  REQUIRE(parsed.is_array());
  REQUIRE(parsed.size() == 2);
  ojson a = parsed[0];
  ojson b = parsed[1];
  CHECK(a["convention"] == "A");
  CHECK(b["convention"] == "B");
  a.erase("convention");
  b.erase("convention");
  CHECK(a == ojson::parse(certificates_to_json(first)));
  CHECK(b == ojson::parse(certificates_to_json(second)));
  // The bytes too: brackets on lines of their own, elements not indented, one final newline.
  CHECK(std::string(rotproof::json_array_opening) + certificates_to_json_element({}, "A") +
            std::string(rotproof::json_array_closing) ==
        "[\n{\n  \"convention\": \"A\",\n  \"theorems\": [],\n  \"summary\": {\n    \"theorems\": 0,\n"
        "    \"proven\": 0,\n    \"refuted\": 0,\n    \"undecided\": 0\n  }\n}\n]\n");
}
