/// @file
/// certificates_to_text and summary_line: layout, counts, counterexample only when refuted.
#include "report/certificate_text.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using rotproof::certificate;
using rotproof::certificates_to_text;
using rotproof::summary_line;
using rotproof::verdict;

namespace {

certificate text_certificate(const std::string& name, verdict outcome, const std::string& counterexample = "") {
  certificate c;
  c.name = name;
  c.statement = name + " holds";
  c.method = "expand and reduce";
  c.steps = {{"expand", "a + b"}, {"reduce", "0"}};
  c.outcome = outcome;
  c.counterexample = counterexample;
  return c;
}

}  // namespace

TEST_CASE("summary_line: counts each verdict", "[report][certificate]") {
  CHECK(summary_line({}) == "0 theorems: 0 proven, 0 refuted, 0 undecided");
  CHECK(summary_line({text_certificate("a", verdict::proven)}) == "1 theorem: 1 proven, 0 refuted, 0 undecided");
  std::vector<certificate> eight(8, text_certificate("p", verdict::proven));
  CHECK(summary_line(eight) == "8 theorems: 8 proven, 0 refuted, 0 undecided");
  eight[2].outcome = verdict::refuted;
  eight[5].outcome = verdict::undecided;
  eight[7].outcome = verdict::refuted;
  CHECK(summary_line(eight) == "8 theorems: 5 proven, 2 refuted, 1 undecided");
}

TEST_CASE("conventions_summary_line: counts the conventions fully proven and the others", "[report][certificate]") {
  CHECK(rotproof::conventions_summary_line(24, 24) ==
        "24 conventions: 24 with every theorem proven, 0 with a theorem refuted or undecided");
  CHECK(rotproof::conventions_summary_line(24, 21) ==
        "24 conventions: 21 with every theorem proven, 3 with a theorem refuted or undecided");
  CHECK(rotproof::conventions_summary_line(1, 0) == "1 convention: 0 with every theorem proven, 1 with a theorem refuted or undecided");
}

TEST_CASE("certificates_to_text: exact layout", "[report][certificate]") {
  const std::vector<certificate> certificates{text_certificate("orthogonality", verdict::proven),
                                              text_certificate("determinant", verdict::refuted, "heading = 90: det = -1")};
  CHECK(certificates_to_text(certificates) ==
        "theorem: orthogonality\n"
        "statement: orthogonality holds\n"
        "method: expand and reduce\n"
        "steps:\n"
        "  1. expand\n"
        "     result: a + b\n"
        "  2. reduce\n"
        "     result: 0\n"
        "verdict: proven\n"
        "\n"
        "theorem: determinant\n"
        "statement: determinant holds\n"
        "method: expand and reduce\n"
        "steps:\n"
        "  1. expand\n"
        "     result: a + b\n"
        "  2. reduce\n"
        "     result: 0\n"
        "verdict: refuted\n"
        "counterexample: heading = 90: det = -1\n"
        "\n"
        "2 theorems: 1 proven, 1 refuted, 0 undecided\n");
}

TEST_CASE("certificates_to_text: counterexample appears only when refuted", "[report][certificate]") {
  const std::string stray = "a stray witness";
  CHECK(certificates_to_text({text_certificate("p", verdict::proven, stray)}).find(stray) == std::string::npos);
  CHECK(certificates_to_text({text_certificate("u", verdict::undecided, stray)}).find(stray) == std::string::npos);
  CHECK(certificates_to_text({text_certificate("u", verdict::undecided)}).find("counterexample") == std::string::npos);
  CHECK(certificates_to_text({text_certificate("r", verdict::refuted, stray)}).find("counterexample: " + stray + "\n") !=
        std::string::npos);
}

TEST_CASE("certificates_to_text: multi-line results stay inside their step", "[report][certificate]") {
  certificate c = text_certificate("m", verdict::proven);
  c.steps = {{"expand", "line one\nline two"}};
  const std::string text = certificates_to_text({c});
  CHECK(text.find("  1. expand\n     result: line one\n             line two\nverdict: proven\n") !=
        std::string::npos);
  CHECK(certificates_to_text({}) == "0 theorems: 0 proven, 0 refuted, 0 undecided\n");
}

TEST_CASE("certificates_to_text: ten or more steps keep results aligned", "[report][certificate]") {
  certificate c = text_certificate("long", verdict::proven);
  c.steps.assign(10, {"step", "x"});
  const std::string text = certificates_to_text({c});
  CHECK(text.find("  10. step\n      result: x\n") != std::string::npos);
}
