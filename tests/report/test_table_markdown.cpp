/// @file
/// table_to_markdown: intro counts, a well-formed GitHub table, escaped pipes.
#include "report/table_markdown.hpp"
#include "sample_tables.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using rotproof::table_to_markdown;
using rotproof::test::real_table;
using rotproof::test::tricky_table;

namespace {

std::vector<std::string> table_rows(const std::string& text) {
  std::vector<std::string> out;
  std::string line;
  for (char c : text) {
    if (c != '\n') {
      line += c;
      continue;
    }
    if (!line.empty() && line.front() == '|') out.push_back(line);
    line.clear();
  }
  return out;
}

// Cell borders as GitHub sees them: pipes not preceded by a backslash.
int unescaped_pipes(const std::string& row) {
  int n = 0;
  for (std::size_t i = 0; i < row.size(); ++i) {
    if (row[i] == '|' && (i == 0 || row[i - 1] != '\\')) ++n;
  }
  return n;
}

}  // namespace

TEST_CASE("table_to_markdown: real table intro and rows", "[report][markdown]") {
  const std::string text = table_to_markdown(real_table());
  CHECK(text.rfind("# Orientations: heading-attitude-bank\n\n", 0) == 0);
  CHECK(text.find("sequence YZX, intrinsic frame") != std::string::npos);
  CHECK(text.find("grid step 90 degrees") != std::string::npos);
  CHECK(text.find("64 combinations, 24 distinct orientations, 8 singular.") != std::string::npos);

  const std::vector<std::string> rows = table_rows(text);
  REQUIRE(rows.size() == 26 + 26);  // header, separator, 24 orientations; then the composition table
  CHECK(rows[0] ==
        "| # | heading | attitude | bank | matrix | quaternion (w, x, y, z) | axis | angle | singular | combinations | class |");
  CHECK(rows[1] == "|---:|---:|---:|---:|---|---|---|---:|---|---|---|");
  for (std::size_t i = 0; i < 26; ++i) {
    INFO(rows[i]);
    CHECK(unescaped_pipes(rows[i]) == 12);
  }
  for (std::size_t i = 26; i < rows.size(); ++i) CHECK(unescaped_pipes(rows[i]) == 26);
  CHECK(text.find("- vertex third-turn (axis through opposite vertices): 8 elements: #6, #8, #10, #12, #14, #16, #22, #24\n") !=
        std::string::npos);
  CHECK(rows[2] ==
        "| 1 | 0 | 0 | 0 | `[1, 0, 0; 0, 1, 0; 0, 0, 1]` | `(1, 0, 0, 0)` | `(1, 0, 0)` | 0 | no | "
        "(0, 0, 0), (180, 180, 180) | identity |");
  CHECK(rows[7] ==
        "| 6 | 90 | 90 | 0 | `[0, 0, 1; 1, 0, 0; 0, 1, 0]` | `(1/2, 1/2, 1/2, 1/2)` | "
        "`(sqrt(3)/3, sqrt(3)/3, sqrt(3)/3)` | 120 | yes | (0, 90, 90), (90, 90, 0), (180, 90, 270), (270, 90, 180) | "
        "vertex third-turn |");
  CHECK(rows[25].rfind("| 24 | -90 | 0 | -90 | ", 0) == 0);
}

TEST_CASE("table_to_markdown: pipes in names do not split cells", "[report][markdown]") {
  const std::string text = table_to_markdown(tricky_table({"roll|x", "pitch", "yaw"}));
  CHECK(text.find("13824 combinations, 1 distinct orientation, 0 singular.") != std::string::npos);
  const std::vector<std::string> rows = table_rows(text);
  REQUIRE(rows.size() == 3);
  CHECK(rows[0].rfind("| # | roll\\|x | pitch | yaw |", 0) == 0);
  for (const std::string& row : rows) {
    INFO(row);
    CHECK(unescaped_pipes(row) == 11);
  }
  CHECK(rows[2].find("`[1, 0, 0; 0, (sqrt(2) + sqrt(6))/4, (sqrt(2) - sqrt(6))/4; "
                     "0, (-sqrt(2) + sqrt(6))/4, (sqrt(2) + sqrt(6))/4]`") != std::string::npos);
}
