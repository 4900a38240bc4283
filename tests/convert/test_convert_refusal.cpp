/// @file
/// What rotproof convert refuses (non-rotations, with validate's causes), what it accepts with
/// a note (rounded prints), and the lattice rotation a rounded input is recognised as.
#include "rotproof/exact_parser.hpp"
#include "validate/convert.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace rotproof;
using namespace rotproof::validate;

namespace {

conversion convert_texts(convert_from from, const std::vector<std::string>& texts, double tolerance = 1e-9) {
  convert_request r;
  r.from = from;
  for (const std::string& t : texts) r.values.push_back(parse_exact_number(t, false));
  r.tolerance = tolerance;
  return convert_rotation(r);
}

std::string refusal(convert_from from, const std::vector<std::string>& texts) {
  try {
    convert_texts(from, texts);
  } catch (const convert_refusal& e) {
    return e.what();
  }
  return "";  // accepted: the callers expect a refusal
}

}  // namespace

TEST_CASE("refused: a reflection (det -1)", "[convert][refusal]") {
  const std::string why = refusal(convert_from::matrix, {"1", "0", "0", "0", "1", "0", "0", "0", "-1"});
  CHECK_THAT(why, Catch::Contains("the matrix is not a rotation within the tolerance 1e-09"));
  CHECK_THAT(why, Catch::Contains("det"));
  CHECK_THAT(why, Catch::Contains("likely cause: a reflection"));
}

TEST_CASE("refused: a scaled matrix", "[convert][refusal]") {
  const std::string why = refusal(convert_from::matrix, {"2", "0", "0", "0", "2", "0", "0", "0", "2"});
  CHECK_THAT(why, Catch::Contains("not a rotation"));
  CHECK_THAT(why, Catch::Contains("scale"));
}

TEST_CASE("refused: a non-unit quaternion", "[convert][refusal]") {
  const std::string why = refusal(convert_from::quaternion, {"1", "1", "0", "0"});
  CHECK_THAT(why, Catch::Contains("the quaternion is not a rotation"));
  CHECK_THAT(why, Catch::Contains("|q|"));
  CHECK_THAT(why, Catch::Contains("not normalised"));
  CHECK_THROWS_AS(convert_texts(convert_from::quaternion, {"0", "0", "0", "0"}), convert_refusal);
}

TEST_CASE("refused: a matrix just beyond the tolerance, accepted within it", "[convert][refusal]") {
  // 1 + 2e-9 on the diagonal: off by 2e-9 > 1e-9 (the Gram entry by about 4e-9).
  const std::vector<std::string> m{"1.000000002", "0", "0", "0", "1", "0", "0", "0", "1"};
  CHECK_THROWS_AS(convert_texts(convert_from::matrix, m), convert_refusal);
  const conversion c = convert_texts(convert_from::matrix, m, 1e-8);
  REQUIRE_FALSE(c.notes.empty());
  CHECK_THAT(c.notes[0], Catch::Contains("not exactly a rotation"));
  CHECK(c.matrix[0].decimal == "1");  // its nearest rotation is the identity
}

TEST_CASE("a double's print of a lattice rotation: taken as written, recognised", "[convert][lattice]") {
  // 45 degrees about y, as numpy prints it.
  const conversion c = convert_texts(convert_from::quaternion, {"0.9238795325112867", "0", "0.3826834323650898", "0"});
  REQUIRE(c.lattice != nullptr);
  CHECK(c.lattice_description == "45 degrees about y");
  CHECK(c.matrix[0].exact.empty());                      // the input is not the exact rotation
  CHECK(c.lattice->matrix[0].exact == "sqrt(2)/2");      // the lattice rotation is
  CHECK(c.lattice->quaternion[2].exact == "(-sqrt(2 + sqrt(2)) + sqrt(2)*sqrt(2 + sqrt(2)))/2");  // sin(22.5)
  bool said = false;
  for (const std::string& n : c.notes) said = said || n.find("45 degrees about y") != std::string::npos;
  CHECK(said);
  // Farther than 1e-12 from the lattice: nothing is claimed.
  const conversion far = convert_texts(convert_from::quaternion, {"0.92388", "0", "0.38268", "0"}, 1e-4);
  CHECK(far.lattice == nullptr);
}

TEST_CASE("an exact input is not rounded: no lattice note, exact values", "[convert][lattice]") {
  const conversion c = convert_texts(convert_from::matrix, {"sqrt(2)/2", "0", "sqrt(2)/2", "0", "1", "0", "-sqrt(2)/2", "0", "sqrt(2)/2"});
  CHECK(c.lattice == nullptr);
  CHECK(c.notes.empty());
  CHECK(c.angle.exact == "45");
  CHECK(c.axis[1].exact == "1");
  CHECK(c.quaternion[0].decimal == "0.92387953251128676");
}
