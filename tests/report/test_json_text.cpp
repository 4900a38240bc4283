/// @file
/// json_text against nlohmann: the same document written both ways must give the same bytes.
#include "report/json_text.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <string>

using rotproof::json_text;
using ojson = nlohmann::ordered_json;

namespace {

// A document with every kind of value, empty and nested containers, and strings JSON must escape.
ojson sample_document() {
  return ojson::parse(R"({"index": 7, "empty object": {}, "empty array": [], "negative": -42,
    "nested": [[1, [2, []]], {"a": {"b": null}}], "truth": [true, false],
    "escaped": ["quote \" and backslash \\", "tab\tnewline\n", "caf\u00e9", "\u0001"],
    "plain": "(sqrt(2) + sqrt(6))/4"})");
}

// Writes the sample document with json_text, in its key order.
void write_sample(json_text& out) {
  out.begin_object();
  out.key("index");
  out.value(7L);
  out.key("empty object");
  out.begin_object();
  out.end_object();
  out.key("empty array");
  out.begin_array();
  out.end_array();
  out.key("negative");
  out.value(-42L);
  out.key("nested");
  out.begin_array();
  out.begin_array();
  out.value(1L);
  out.begin_array();
  out.value(2L);
  out.begin_array();
  out.end_array();
  out.end_array();
  out.end_array();
  out.begin_object();
  out.key("a");
  out.begin_object();
  out.key("b");
  out.null();
  out.end_object();
  out.end_object();
  out.end_array();
  out.key("truth");
  out.begin_array();
  out.value(true);
  out.value(false);
  out.end_array();
  out.key("escaped");
  out.begin_array();
  out.value("quote \" and backslash \\");
  out.value("tab\tnewline\n");
  out.value("caf\xc3\xa9");
  out.value("\x01");
  out.end_array();
  out.key("plain");
  out.value("(sqrt(2) + sqrt(6))/4");
  out.end_object();
}

}  // namespace

TEST_CASE("json_text writes what nlohmann's dump(2) writes", "[report][json]") {
  std::string text;
  json_text out(text, 0);
  write_sample(out);
  CHECK(text == sample_document().dump(2));
}

TEST_CASE("json_text started deeper matches the dump of the enclosing document", "[report][json]") {
  // Two levels deep, as an element of "orientations": {"outer": [<here>]}.
  std::string inner;
  json_text out(inner, 2);
  write_sample(out);
  const std::string whole = ojson{{"outer", ojson::array({sample_document()})}}.dump(2);
  CHECK(whole == "{\n  \"outer\": [\n    " + inner + "\n  ]\n}");
}

TEST_CASE("json_text differs from nlohmann when the document differs", "[report][json]") {
  // The comparison above can fail: one value changed gives other bytes.
  std::string text;
  json_text out(text, 0);
  write_sample(out);
  ojson changed = sample_document();
  changed["negative"] = -43;
  CHECK(text != changed.dump(2));
}
