/// @file
/// certificates_to_json: key order, steps, counterexample only when refuted, summary counts.
#include "json_keys.hpp"
#include "report/certificate_json.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

using rotproof::certificate;
using rotproof::certificates_to_json;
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
