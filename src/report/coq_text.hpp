/// @file
/// Names and small pieces of Coq text shared by the sections of the Coq proof script.
#pragma once

#include "rotproof/coq_input.hpp"

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace rotproof::coq_text {

inline const char* const entry_names[3][3] = {{"m11", "m12", "m13"}, {"m21", "m22", "m23"}, {"m31", "m32", "m33"}};
inline const char* const projections = "m11 m12 m13 m21 m22 m23 m31 m32 m33";
// The polynomial variables: cosine and sine of the angles in application order.
inline const char* const variables = "c1 s1 c2 s2 c3 s3";
// The unit circle for each angle: the hypotheses of every polynomial lemma.
inline const char* const unit_hypotheses =
    "  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->\n";
// The three hypotheses of a polynomial lemma, instantiated at angles t1, t2, t3.
inline const char* const at_angles = "(cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) "
                                     "(unit_circle t1) (unit_circle t2) (unit_circle t3)";

// A lemma over the polynomial variables: lhs = rhs given the unit circle for each angle,
// proven by the certificate and ring.
inline std::string certified_lemma(const std::string& name, const std::string& lhs, const std::string& rhs,
                                   const coq_cofactors& q, const std::string& unfold) {
  std::string out = "Lemma " + name + " : forall " + variables + " : R,\n" + unit_hypotheses + "  " + lhs + " = " +
                    rhs + ".\nProof.\n  intros " + variables + " H1 H2 H3.\n";
  out += "  apply (by_certificate " + std::string(variables) + " _ _\n    (" + q.q[0] + ")\n    (" + q.q[1] +
         ")\n    (" + q.q[2] + ")\n    H1 H2 H3).\n";
  out += "  cbv [" + unfold + "]. ring.\nQed.\n";
  return out;
}

// Degrees as a Coq real literal, parenthesised when negative: "90", "(-90)".
inline std::string degrees_literal(int d) { return d < 0 ? "(" + std::to_string(d) + ")" : std::to_string(d); }
// ... and as part of a name: "90", "m90".
inline std::string degrees_name(int d) { return d < 0 ? "m" + std::to_string(-d) : std::to_string(d); }

inline std::string coq_matrix(const exact_matrix& m) {
  std::string out = "Mat";
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out += " (" + m[i][j].to_string() + ")";
  return out;
}

// Orientation index, zero-padded to the width of the table's largest index so that names sort
// in table order: "o07" among 24, "o007" among 208.
inline std::string orientation_name(const coq_input& in, int index) {
  std::string digits = std::to_string(index);
  const std::size_t width = std::to_string(std::max<std::size_t>(in.table.orientations.size(), 10)).size();
  if (digits.size() < width) digits.insert(0, width - digits.size(), '0');
  return "o" + digits;
}

inline std::string axis_letter(axis a) {
  switch (a) {
    case axis::x: return "x";
    case axis::y: return "y";
    case axis::z: break;
  }
  return "z";
}

// The product of the convention's elementary rotations, each written prefix + axis letter
// applied to c_k s_k, multiplied with mul and transposed with tr when passive.
inline std::string product_term(const convention& conv, const std::string& prefix, const std::string& mul,
                                const std::string& tr) {
  std::array<std::string, 3> factor;
  for (int i = 0; i < 3; ++i) {
    const std::string k = std::to_string(i + 1);
    factor[i] = "(" + prefix + axis_letter(conv.sequence[i]) + " c" + k + " s" + k + ")";
  }
  // Intrinsic rotations compose on the right (about the rotated axes), extrinsic ones on the left.
  if (conv.kind == frame::extrinsic) std::swap(factor[0], factor[2]);
  std::string product = mul + " (" + mul + " " + factor[0] + " " + factor[1] + ") " + factor[2];
  // A passive convention rotates the frame: the transposed matrix.
  if (conv.passive) product = tr + " (" + product + ")";
  return product;
}

// "cos_deg_45, sin_deg_45, cos_deg_0, sin_deg_0": the value lemmas (prefix cos_deg_ or cosq_)
// of the angles d, each once (a rewrite replaces every occurrence).
inline std::string rewrite_values(const std::array<int, 3>& d, const std::string& cos_prefix = "cos_deg_",
                                  const std::string& sin_prefix = "sin_deg_") {
  std::vector<int> seen;
  std::string out;
  for (const int v : d) {
    if (std::find(seen.begin(), seen.end(), v) != seen.end()) continue;
    seen.push_back(v);
    out += std::string(out.empty() ? "" : ", ") + cos_prefix + degrees_name(v) + ", " + sin_prefix + degrees_name(v);
  }
  return out;
}

inline std::string grid_name(const std::array<int, 3>& d) {
  return "grid_" + degrees_name(d[0]) + "_" + degrees_name(d[1]) + "_" + degrees_name(d[2]);
}

// Each grid combination, in grid order, with the orientation it reaches.
struct combination {
  std::array<int, 3> degrees;
  const orientation* reaches;
};

inline std::vector<combination> combinations(const coq_input& in) {
  std::vector<combination> out;
  for (const orientation& o : in.table.orientations)
    for (const auto& d : o.combinations) out.push_back({d, &o});
  std::sort(out.begin(), out.end(), [](const combination& a, const combination& b) { return a.degrees < b.degrees; });
  return out;
}

}  // namespace rotproof::coq_text
