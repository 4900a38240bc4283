/// @file
/// Coq proof script: the shared definitions, then one section per theorem, each lemma proven by
/// a fixed tactic script that only checks rotproof's certificate (no tactic searches).
#include "report/coq_script.hpp"

#include "report/coq_singularities.hpp"
#include "report/coq_sqrt2.hpp"
#include "report/coq_text.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <stdexcept>

namespace rotproof {
namespace {

using namespace coq_text;

bool selected(const coq_input& in, const std::string& theorem) {
  // Off the step-90 grid the group is not stated, nor the encodings at step 30 (see coq_script.hpp).
  if ((in.step != 90 && theorem == "group") || (in.step == 30 && theorem == "encodings")) return false;
  return in.theorems.empty() || std::find(in.theorems.begin(), in.theorems.end(), theorem) != in.theorems.end();
}

void check_input(const coq_input& in) {
  if ((in.step != 90 && in.step != 45 && in.step != 30) || in.table.step != in.step)
    throw std::invalid_argument("coq_script(): step " + std::to_string(in.step) +
                                ": the Coq script is written for the step-90, 45 and 30 grids only");
}

// Definitions every section uses: 3x3 matrices as records, the elementary rotations over a
// cosine and a sine, the unit circle from Coq's sin2_cos2, and the one certificate lemma.
const char* const prelude = R"(Require Import ZArith Reals Lra List.
Import ListNotations.
Open Scope R_scope.

(* 3x3 real matrices, entry by entry. *)
Record mat : Type := Mat { m11 : R; m12 : R; m13 : R; m21 : R; m22 : R; m23 : R; m31 : R; m32 : R; m33 : R }.
Definition mmul (a b : mat) : mat := Mat
  (m11 a * m11 b + m12 a * m21 b + m13 a * m31 b) (m11 a * m12 b + m12 a * m22 b + m13 a * m32 b)
  (m11 a * m13 b + m12 a * m23 b + m13 a * m33 b)
  (m21 a * m11 b + m22 a * m21 b + m23 a * m31 b) (m21 a * m12 b + m22 a * m22 b + m23 a * m32 b)
  (m21 a * m13 b + m22 a * m23 b + m23 a * m33 b)
  (m31 a * m11 b + m32 a * m21 b + m33 a * m31 b) (m31 a * m12 b + m32 a * m22 b + m33 a * m32 b)
  (m31 a * m13 b + m32 a * m23 b + m33 a * m33 b).
Definition mtr (a : mat) : mat := Mat (m11 a) (m21 a) (m31 a) (m12 a) (m22 a) (m32 a) (m13 a) (m23 a) (m33 a).
Definition mdet (a : mat) : R :=
  m11 a * (m22 a * m33 a - m23 a * m32 a) - m12 a * (m21 a * m33 a - m23 a * m31 a)
  + m13 a * (m21 a * m32 a - m22 a * m31 a).
Definition ident : mat := Mat 1 0 0 0 1 0 0 0 1.
Lemma mat_eq : forall a b : mat, m11 a = m11 b -> m12 a = m12 b -> m13 a = m13 b -> m21 a = m21 b ->
  m22 a = m22 b -> m23 a = m23 b -> m31 a = m31 b -> m32 a = m32 b -> m33 a = m33 b -> a = b.
Proof. intros [] []; simpl; intros; subst; reflexivity. Qed.

(* Active, right-handed rotations about the coordinate axes, by the angle of cosine c and sine s. *)
Definition ex (c s : R) : mat := Mat 1 0 0 0 c (- s) 0 s c.
Definition ey (c s : R) : mat := Mat c 0 s 0 1 0 (- s) 0 c.
Definition ez (c s : R) : mat := Mat c (- s) 0 s c 0 0 0 1.

(* The unit circle, from the standard library, and the one step every identity below uses:
   p = d follows from p - d = q1 (s1^2 + c1^2 - 1) + q2 (...) + q3 (...), an identity of
   polynomials that ring checks, with the cofactors q1, q2, q3 given by rotproof. *)
Lemma unit_circle : forall t : R, sin t ^ 2 + cos t ^ 2 = 1.
Proof. intro t. pose proof (sin2_cos2 t) as H. unfold Rsqr in H. simpl. lra. Qed.
Lemma by_certificate : forall c1 s1 c2 s2 c3 s3 p d q1 q2 q3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  p - d = q1 * (s1 ^ 2 + c1 ^ 2 - 1) + q2 * (s2 ^ 2 + c2 ^ 2 - 1) + q3 * (s3 ^ 2 + c3 ^ 2 - 1) -> p = d.
Proof. intros c1 s1 c2 s2 c3 s3 p d q1 q2 q3 H1 H2 H3 H. rewrite H1, H2, H3 in H. lra. Qed.

(* Angles in degrees. *)
Definition deg (d : R) : R := d * PI / 180.
)";


// mat_eq's nine goals, each closed by the entry lemma name_ij at the angles t1, t2, t3.
std::string by_entry_lemmas(const std::string& prefix) {
  std::string out = "  apply mat_eq.\n";
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      out += "  - exact (" + prefix + "_" + std::to_string(i + 1) + std::to_string(j + 1) + " " + at_angles + ").\n";
  return out;
}

std::string closed_form_section(const coq_input& in) {
  const convention& conv = in.conv;
  const std::string product = product_term(conv, "e", "mmul", "mtr");
  std::string out = "(* The convention: " + conv.frame_string() + " " + conv.sequence_string() +
                    (conv.passive ? ", passive" : "") + ", R = " + conv.product_string() +
                    "; angles t1, t2, t3 in application order (" + conv.angle_names[0] + ", " +
                    conv.angle_names[1] + ", " + conv.angle_names[2] + "). *)\n";
  out += "Definition product (" + std::string(variables) + " : R) : mat := " + product + ".\n";
  out += "Definition rot (t1 t2 t3 : R) : mat := product (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3).\n";
  out += "(* The closed form rotproof states. *)\n";
  out += "Definition closed (" + std::string(variables) + " : R) : mat := Mat";
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out += "\n  (" + in.closed_form[i][j] + ")";
  out += ".\n\n(* closed-form: the product of the elementary rotations is the closed form, entry by entry. *)\n";
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const std::string e = entry_names[i][j];
      out += certified_lemma("closed_form_" + std::to_string(i + 1) + std::to_string(j + 1),
                             e + " (product " + variables + ")", e + " (closed " + variables + ")",
                             in.closed_form_certificate[i][j], std::string("product closed mmul mtr ex ey ez ") + projections);
    }
  }
  out += "Theorem closed_form : forall t1 t2 t3 : R,\n  rot t1 t2 t3 = closed (cos t1) (sin t1) (cos t2) (sin t2) "
         "(cos t3) (sin t3).\nProof.\n  intros t1 t2 t3. unfold rot.\n" +
         by_entry_lemmas("closed_form") + "Qed.\n\n";
  return out;
}

std::string orthogonality_section(const coq_input& in) {
  std::string out = "(* orthogonality: R^T R = I for all real angles. *)\n";
  const std::string c = std::string("(closed ") + variables + ")";
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const std::string e = entry_names[i][j];
      out += certified_lemma("orthogonality_" + std::to_string(i + 1) + std::to_string(j + 1),
                             e + " (mmul (mtr " + c + ") " + c + ")", e + " ident", in.orthogonality_certificate[i][j],
                             std::string("closed mmul mtr ident ") + projections);
    }
  }
  out += "Theorem orthogonality : forall t1 t2 t3 : R, mmul (mtr (rot t1 t2 t3)) (rot t1 t2 t3) = ident.\n"
         "Proof.\n  intros t1 t2 t3. rewrite closed_form.\n" +
         by_entry_lemmas("orthogonality") + "Qed.\n\n";
  return out;
}

std::string determinant_section(const coq_input& in) {
  std::string out = "(* unit-determinant: det R = 1 for all real angles. *)\n";
  out += certified_lemma("determinant_1", std::string("mdet (closed ") + variables + ")", "1", in.determinant_certificate,
                         std::string("closed mdet ") + projections);
  out += "Theorem unit_determinant : forall t1 t2 t3 : R, mdet (rot t1 t2 t3) = 1.\n"
         "Proof.\n  intros t1 t2 t3. rewrite closed_form.\n  exact (determinant_1 " +
         std::string(at_angles) + ").\nQed.\n\n";
  return out;
}

// cos and sin at d degrees, from Coq's values at 0 and 90 (cos_0, sin_0, cos_PI2, sin_PI2),
// the addition formulas (d = (d - 90) + 90) and, below 0, evenness and oddness.
std::string trig_value_lemmas(const std::vector<int>& degrees) {
  std::string out = "(* Coq's own cosine and sine at the angles used below. *)\n";
  if (std::find(degrees.begin(), degrees.end(), 45) != degrees.end())
    out += "Lemma inv_sqrt2 : 1 / sqrt 2 = " + cos_degrees(45).to_string() + ".\n"
           "Proof.\n  assert (H : sqrt 2 * sqrt 2 = 2) by (apply sqrt_sqrt; lra).\n"
           "  assert (N : sqrt 2 <> 0) by (intro E; rewrite E in H; lra).\n"
           "  replace (1 / sqrt 2) with (sqrt 2 / (sqrt 2 * sqrt 2)) by (field; exact N). rewrite H. reflexivity.\nQed.\n";
  for (const int d : degrees) {
    const std::string n = degrees_name(d), lit = degrees_literal(d);
    const exact c = cos_degrees(d), s = sin_degrees(d);
    for (const bool is_cos : {true, false}) {
      const std::string f = is_cos ? "cos" : "sin";
      out += "Lemma " + f + "_deg_" + n + " : " + f + " (deg " + lit + ") = " + (is_cos ? c : s).to_string() + ".\n";
      if (d == 0) {
        out += "Proof. unfold deg. replace (0 * PI / 180) with 0 by lra. rewrite " + f + "_0. reflexivity. Qed.\n";
      } else if (d == 30 || d == 60) {
        // Coq's cos_PI6, sin_PI6 (30 degrees) and cos_PI3, sin_PI3 (60): values in sqrt 3.
        const std::string angle = d == 30 ? "PI6" : "PI3";
        out += "Proof. unfold deg. replace (" + std::to_string(d) + " * PI / 180) with (PI / " + (d == 30 ? "6" : "3") +
               ") by lra. rewrite " + f + "_" + angle + ". field. Qed.\n";
      } else if (d == 45) {
        // Coq's cos_PI4 and sin_PI4 are 1 / sqrt 2.
        out += "Proof. unfold deg. replace (45 * PI / 180) with (PI / 4) by lra. rewrite " + f +
               "_PI4. exact inv_sqrt2. Qed.\n";
      } else if (d == 90) {
        out += "Proof. unfold deg. replace (90 * PI / 180) with (PI / 2) by lra. rewrite " + f +
               "_PI2. reflexivity. Qed.\n";
      } else if (d < 0) {
        out += "Proof. replace (deg " + lit + ") with (- deg " + std::to_string(-d) + ") by (unfold deg; lra). rewrite " +
               f + "_neg, " + f + "_deg_" + std::to_string(-d) + ". ring. Qed.\n";
      } else {
        const std::string prev = std::to_string(d - 90);
        // A rewrite replaces every occurrence: the values at 90 once when prev is 90 too.
        out += "Proof. replace (deg " + lit + ") with (deg " + prev + " + deg 90) by (unfold deg; lra). rewrite " + f +
               "_plus, " + (prev == "90" ? std::string() : "cos_deg_" + prev + ", sin_deg_" + prev + ", ") +
               "cos_deg_90, sin_deg_90. field. Qed.\n";
      }
    }
  }
  return out + "\n";
}

// Every angle value the grid, the lock and the lemmas need, each derived once, in an order in
// which each derivation's predecessors come first.
std::vector<int> trig_chain(const std::vector<int>& wanted) {
  // Each value with the chain it is derived from: d - 90, d - 180, ... down to 0, 30, 45, 60
  // or 90 (negative values from their opposites).
  std::vector<int> positive, negative;
  for (const int w : wanted) {
    if (w % 30 != 0 && w % 45 != 0) throw std::invalid_argument("coq_script(): no derivation of cos and sin at " + std::to_string(w));
    if (w < 0) negative.push_back(w);
    for (int d = w < 0 ? -w : w; d >= 0; d -= 90) {
      positive.push_back(d);
      if (d <= 90) break;
    }
  }
  std::sort(positive.begin(), positive.end());
  positive.erase(std::unique(positive.begin(), positive.end()), positive.end());
  std::sort(negative.begin(), negative.end(), std::greater<int>());
  negative.erase(std::unique(negative.begin(), negative.end()), negative.end());
  positive.insert(positive.end(), negative.begin(), negative.end());
  return positive;
}

std::vector<int> trig_degrees(const coq_input& in) {
  std::vector<int> wanted;
  for (int d = 0; d < 360; d += in.step) wanted.push_back(d);
  for (const int p : in.poles) wanted.push_back(p);
  if (selected(in, "encodings"))
    for (const coq_encoding& e : in.encodings)
      if (e.axis_angle) wanted.push_back(e.angle_degrees);
  return trig_chain(wanted);
}

// The angles whose values the shared library derives: every step-90 grid value, both poles of
// either kind of sequence, and the cube's rotation angles (0, 90, 120, 180).
std::vector<int> library_degrees(const coq_input& cube) {
  std::vector<int> wanted{0, 90, 180, 270, -90};
  for (const coq_encoding& e : cube.encodings) wanted.push_back(e.angle_degrees);
  return trig_chain(wanted);
}

// Integer matrices: their entries are integers, so each product is computed in Z by the
// kernel (eq_refl) and carried to R by to_r_mul, instead of nine ring calls per matrix.
const char* const integer_common = R"((* Integer matrices: products computed by the kernel, carried to R by to_r. *)
Record zmat : Type := ZMat { z11 : Z; z12 : Z; z13 : Z; z21 : Z; z22 : Z; z23 : Z; z31 : Z; z32 : Z; z33 : Z }.
Definition zmul (a b : zmat) : zmat := ZMat
  (z11 a * z11 b + z12 a * z21 b + z13 a * z31 b) (z11 a * z12 b + z12 a * z22 b + z13 a * z32 b)
  (z11 a * z13 b + z12 a * z23 b + z13 a * z33 b)
  (z21 a * z11 b + z22 a * z21 b + z23 a * z31 b) (z21 a * z12 b + z22 a * z22 b + z23 a * z32 b)
  (z21 a * z13 b + z22 a * z23 b + z23 a * z33 b)
  (z31 a * z11 b + z32 a * z21 b + z33 a * z31 b) (z31 a * z12 b + z32 a * z22 b + z33 a * z32 b)
  (z31 a * z13 b + z32 a * z23 b + z33 a * z33 b).
Definition to_r (a : zmat) : mat := Mat (IZR (z11 a)) (IZR (z12 a)) (IZR (z13 a)) (IZR (z21 a)) (IZR (z22 a))
  (IZR (z23 a)) (IZR (z31 a)) (IZR (z32 a)) (IZR (z33 a)).
Lemma to_r_mul : forall a b : zmat, to_r (zmul a b) = mmul (to_r a) (to_r b).
Proof.
  intros [] []. cbv [to_r zmul mmul z11 z12 z13 z21 z22 z23 z31 z32 z33 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  f_equal; rewrite ?plus_IZR, ?mult_IZR; ring.
Qed.
Lemma product_by_z : forall a b c : zmat, zmul a b = c -> mmul (to_r a) (to_r b) = to_r c.
Proof. intros a b c H. rewrite <- H. symmetry. apply to_r_mul. Qed.
Definition zid : zmat := ZMat 1 0 0 0 1 0 0 0 1.
Definition ztr (a : zmat) : zmat := ZMat (z11 a) (z21 a) (z31 a) (z12 a) (z22 a) (z32 a) (z13 a) (z23 a) (z33 a).
Lemma to_r_tr : forall a : zmat, to_r (ztr a) = mtr (to_r a).
Proof. intros []. reflexivity. Qed.
Definition zex (c s : Z) : zmat := ZMat 1 0 0 0 c (- s) 0 s c.
Definition zey (c s : Z) : zmat := ZMat c 0 s 0 1 0 (- s) 0 c.
Definition zez (c s : Z) : zmat := ZMat c (- s) 0 s c 0 0 0 1.
Lemma ex_z : forall c s : Z, ex (IZR c) (IZR s) = to_r (zex c s).
Proof. intros c s. cbv [ex to_r zex z11 z12 z13 z21 z22 z23 z31 z32 z33]. rewrite opp_IZR. reflexivity. Qed.
Lemma ey_z : forall c s : Z, ey (IZR c) (IZR s) = to_r (zey c s).
Proof. intros c s. cbv [ey to_r zey z11 z12 z13 z21 z22 z23 z31 z32 z33]. rewrite opp_IZR. reflexivity. Qed.
Lemma ez_z : forall c s : Z, ez (IZR c) (IZR s) = to_r (zez c s).
Proof. intros c s. cbv [ez to_r zez z11 z12 z13 z21 z22 z23 z31 z32 z33]. rewrite opp_IZR. reflexivity. Qed.
)";

// The convention's product in Z, for the step-90 grid (after the common part, here or in the
// shared library).
std::string integer_section(const coq_input& in, bool shared) {
  const convention& conv = in.conv;
  const std::string product = product_term(conv, "ze", "zmul", "ztr");
  std::string out = shared ? std::string() : integer_common;
  out += "Definition zproduct (" + std::string(variables) + " : Z) : zmat := " + product + ".\n";
  out += "Lemma product_z : forall " + std::string(variables) +
         " : Z,\n  product (IZR c1) (IZR s1) (IZR c2) (IZR s2) (IZR c3) (IZR s3) = to_r (zproduct " + variables +
         ").\nProof.\n  intros " + variables + ". unfold product, zproduct.\n"
         "  rewrite ?to_r_tr, ?to_r_mul, ?ex_z, ?ey_z, ?ez_z. reflexivity.\nQed.\n"
         "Lemma grid_by_z : forall (" + variables + " : Z) (m : zmat), zproduct " + variables +
         " = m ->\n  product (IZR c1) (IZR s1) (IZR c2) (IZR s2) (IZR c3) (IZR s3) = to_r m.\n"
         "Proof. intros " + variables + " m H. rewrite product_z, H. reflexivity. Qed.\n\n";
  return out;
}
std::string grid_section(const coq_input& in) {
  std::string out = "(* grid: each combination of multiples of " + std::to_string(in.step) +
                    " degrees gives the exact matrix of the table, from Coq's values of cos and sin. *)\n";
  for (const combination& c : combinations(in)) {
    const auto& d = c.degrees;
    out += "Lemma " + grid_name(d) + " : rot (deg " + degrees_literal(d[0]) + ") (deg " + degrees_literal(d[1]) +
           ") (deg " + degrees_literal(d[2]) + ") = " + coq_matrix(c.reaches->matrix) + ".\n";
    // After Coq's values are rewritten in, the kernel multiplies the integer matrices.
    std::string args;
    for (int k = 0; k < 3; ++k)
      args += " (" + cos_degrees(d[k]).to_string() + ") (" + sin_degrees(d[k]).to_string() + ")";
    std::string zm = "ZMat";
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) zm += " (" + c.reaches->matrix[r][k].to_string() + ")";
    out += "Proof. unfold rot. rewrite " + rewrite_values(d) + ". exact (grid_by_z" + args + " (" + zm +
           ") eq_refl). Qed.\n";
  }
  return out + "\n";
}

// The shared library's order of the 24 step-90 orientations: by their matrices' printed
// entries, the same for every convention. ranks[k] is the library index of the table's k-th.
std::vector<int> cube_ranks(const coq_input& in) {
  const auto& os = in.table.orientations;
  auto key = [](const orientation& o) {
    std::vector<std::string> k;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) k.push_back(o.matrix[r][c].to_string());
    return k;
  };
  std::vector<std::size_t> order(os.size());
  for (std::size_t k = 0; k < os.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(os[a]) < key(os[b]); });
  std::vector<int> ranks(os.size());
  for (std::size_t r = 0; r < order.size(); ++r) ranks[order[r]] = static_cast<int>(r + 1);
  return ranks;
}

// The table in the library's order: orientations renumbered, composition and encodings moved.
coq_input cube_input(const coq_input& in) {
  const std::vector<int> ranks = cube_ranks(in);
  coq_input cube = in;
  const std::size_t n = in.table.orientations.size();
  if (in.table.composition.size() != n || in.encodings.size() != n)
    throw std::invalid_argument("coq_library(): the table has no composition table or no encodings");
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t r = static_cast<std::size_t>(ranks[k] - 1);
    cube.table.orientations[r] = in.table.orientations[k];
    cube.table.orientations[r].index = ranks[k];
    cube.encodings[r] = in.encodings[k];
    for (std::size_t j = 0; j < n; ++j)
      cube.table.composition[r][static_cast<std::size_t>(ranks[j] - 1)] =
          ranks[static_cast<std::size_t>(in.table.composition[k][j] - 1)];
  }
  return cube;
}

// The library's name of the orientation at table position k.
std::string cube_name(const coq_input& in, const std::vector<int>& ranks, std::size_t k) {
  return "Cube." + orientation_name(in, ranks[k]);
}

// Every listed matrix is reached by a combination of the grid (the first the table names for
// it), so that the list holds the grid's orientations and nothing else: with
// grid_orientations, the grid gives exactly these.
std::string reached_claims(const coq_input& in, const std::vector<combination>& all) {
  const std::vector<orientation>& os = in.table.orientations;
  std::map<int, const combination*> first;
  for (const combination& c : all) first.emplace(c.reaches->index, &c);
  // In d grid_angles: the member at d / step.
  auto member = [&in](int d) {
    std::string t = "cbv [grid_angles In]; ";
    for (int k = 0; k < d / in.step; ++k) t += "right; ";
    return t + "left; reflexivity";
  };
  std::string out = "Definition reached (m : mat) : Prop := exists a b c : R,\n"
                    "  In a grid_angles /\\ In b grid_angles /\\ In c grid_angles /\\ rot (deg a) (deg b) (deg c) = m.\n";
  for (const orientation& o : os) {
    const auto found = first.find(o.index);
    if (found == first.end())
      throw std::logic_error("coq_script(): no grid combination reaches orientation " + orientation_name(in, o.index));
    const std::array<int, 3>& d = found->second->degrees;
    out += "Lemma reached_" + orientation_name(in, o.index) + " : reached " + orientation_name(in, o.index) +
           ".\nProof. exists " + degrees_literal(d[0]) + ", " + degrees_literal(d[1]) + ", " + degrees_literal(d[2]) +
           ". split; [" + member(d[0]) + " | split; [" + member(d[1]) + " | split; [" + member(d[2]) + " | exact " +
           grid_name(d) + "]]]. Qed.\n";
  }
  out += "Theorem orientations_reached : forall m : mat, In m orientations -> reached m.\n"
         "Proof.\n  apply (proj1 (Forall_forall reached orientations)). unfold orientations.\n";
  for (const orientation& o : os) out += "  apply Forall_cons; [exact reached_" + orientation_name(in, o.index) + " |].\n";
  out += "  apply Forall_nil.\nQed.\n";
  return out;
}

// The orientations as matrices over R: in the twenty-four section, or alone for a step-45
// file that states the quaternions only.
std::string orientation_definitions(const coq_input& in) {
  std::string out;
  for (const orientation& o : in.table.orientations)
    out += "Definition " + orientation_name(in, o.index) + " : mat := " + coq_matrix(o.matrix) + ".\n";
  return out;
}

// ranks: prove from the shared library (its Cube module) instead of here. grid_claims: state
// the count and grid_orientations (the library has no grid).
std::string twenty_four_section(const coq_input& in, const std::vector<int>* ranks, bool grid_claims) {
  const std::vector<orientation>& os = in.table.orientations;
  std::string out = "(* twenty-four: the distinct orientations of the table. *)\n" + orientation_definitions(in);
  out += "Definition orientations : list mat := [";
  for (std::size_t k = 0; k < os.size(); ++k) out += (k > 0 ? "; " : "") + orientation_name(in, os[k].index);
  out += "].\nDefinition grid_angles : list R := [";
  for (int d = 0; d < 360; d += in.step) out += (d > 0 ? "; " : "") + std::to_string(d);
  out += "].\n";
  // Membership of each, as the member at its place in the list: the kernel computes nth (a
  // proof term of nested ors costs time cubic in the length: 14 s for the 208 of step 45).
  out += "Lemma in_at : forall k : nat, Nat.ltb k (length orientations) = true -> In (nth k orientations ident) "
         "orientations.\nProof. intros k H. apply nth_In. apply Nat.ltb_lt. exact H. Qed.\n";
  for (std::size_t k = 0; k < os.size(); ++k)
    out += "Lemma in_" + orientation_name(in, os[k].index) + " : In " + orientation_name(in, os[k].index) +
           " orientations.\nProof. exact (in_at " + std::to_string(k) + " eq_refl). Qed.\n";
  if (grid_claims) {
  out += "Theorem orientations_count : length orientations = " + std::to_string(os.size()) + "%nat.\n"
         "Proof. reflexivity. Qed.\n";

  // [<- | [<- | [<- | [<- | []]]]]: one case per grid value, the last (False) closed.
  const std::string pattern = "[" + [&] {
    std::string p;
    int n = 0;
    for (int d = 0; d < 360; d += in.step, ++n) p += "<- | [";
    p += "]";
    return p + std::string(static_cast<std::size_t>(n), ']');
  }();
  // Every combination reaches one of the listed matrices: each case is its grid lemma and the
  // membership of the orientation rotproof's table says it reaches. One lemma per first two
  // angles with a case per third (one proof with all n^3 cases open at once takes time
  // quadratic in n^3: 34 s at step 30).
  const std::vector<combination> all = combinations(in);
  std::vector<std::string> rows;
  for (std::size_t k = 0; k < all.size();) {
    const int a = all[k].degrees[0], b = all[k].degrees[1];
    const std::string row = "grid_in_" + degrees_name(a) + "_" + degrees_name(b);
    rows.push_back(row);
    out += "Lemma " + row + " : forall c : R, In c grid_angles -> In (rot (deg " + degrees_literal(a) + ") (deg " +
           degrees_literal(b) + ") (deg c)) orientations.\nProof.\n  intros c Hc. cbv [grid_angles In] in Hc. destruct Hc as " +
           pattern + ".\n";
    for (; k < all.size() && all[k].degrees[0] == a && all[k].degrees[1] == b; ++k)
      out += "  - exact (eq_ind_r (fun m => In m orientations) in_" + orientation_name(in, all[k].reaches->index) + " " +
             grid_name(all[k].degrees) + ").\n";
    out += "Qed.\n";
  }
  out += "Theorem grid_orientations : forall a b c : R, In a grid_angles -> In b grid_angles -> In c grid_angles ->\n"
         "  In (rot (deg a) (deg b) (deg c)) orientations.\nProof.\n"
         "  intros a b c Ha Hb Hc. cbv [grid_angles In] in Ha, Hb.\n";
  out += "  destruct Ha as " + pattern + "; destruct Hb as " + pattern + ".\n";
  for (const std::string& row : rows) out += "  - exact (" + row + " c Hc).\n";
  out += "Qed.\n";
  out += reached_claims(in, all);
  }

  // Off the step-90 grid the kernel decides it on the matrices over Q(sqrt 2) or Q(sqrt 3):
  // 21,528 pairs at step 45 would be as many lemmas here.
  if (in.step != 90) return out + coq_sqrt2::distinct(in);
  // Pairwise different: for each pair, one entry (the first that differs) tells them apart.
  for (std::size_t i = 0; i < os.size(); ++i) {
    for (std::size_t j = i + 1; j < os.size(); ++j) {
      std::string entry;
      for (int r = 0; r < 3 && entry.empty(); ++r)
        for (int k = 0; k < 3 && entry.empty(); ++k)
          if (!(os[i].matrix[r][k] == os[j].matrix[r][k])) entry = entry_names[r][k];
      if (entry.empty()) throw std::logic_error("coq_script(): orientations " + orientation_name(in, os[i].index) + " and " +
                                                orientation_name(in, os[j].index) + " are equal");
      const std::string a = orientation_name(in, os[i].index), b = orientation_name(in, os[j].index);
      out += "Lemma distinct_" + a + "_" + b + " : " + a + " <> " + b + ".\nProof. ";
      if (ranks == nullptr) {
        out += "intro H. apply (f_equal " + entry + ") in H. cbv [" + a + " " + b + " " + entry + "] in H. lra. Qed.\n";
      } else {
        // The library's lemma for the pair in its order (a and b unfold to its matrices).
        const int ra = (*ranks)[i], rb = (*ranks)[j];
        const std::string ca = cube_name(in, *ranks, i), cb = cube_name(in, *ranks, j);
        out += ra < rb ? "exact Cube.distinct_" + orientation_name(in, ra) + "_" + orientation_name(in, rb) + ". Qed.\n"
                       : "exact (fun H => Cube.distinct_" + orientation_name(in, rb) + "_" + orientation_name(in, ra) +
                             " (eq_sym H)). Qed.\n";
      }
    }
  }
  // NoDup, element by element: a later member equal to this one contradicts their lemma.
  out += "Theorem orientations_distinct : NoDup orientations.\nProof.\n  unfold orientations.\n";
  for (std::size_t i = 0; i < os.size(); ++i) {
    out += "  apply NoDup_cons.\n  { intro H. cbv [In] in H.";
    for (std::size_t j = i + 1; j < os.size(); ++j)
      out += "\n    destruct H as [H | H]; [exact (distinct_" + orientation_name(in, os[i].index) + "_" +
             orientation_name(in, os[j].index) + " (eq_sym H)) |].";
    out += "\n    destruct H. }\n";
  }
  out += "  apply NoDup_nil.\nQed.\n\n";
  return out;
}

// Shared by both encodings preludes: sqrt 2 squared, and the quaternion's rotation matrix.
const char* const sqrt2_square = R"(Lemma sqrt2_sq : sqrt 2 ^ 2 = 2.
Proof. simpl. rewrite Rmult_1_r. apply sqrt_sqrt. lra. Qed.
)";
const char* const quaternion_matrix = R"((* The rotation matrix of the unit quaternion w + x i + y j + z k. *)
Definition qmat (w x y z : R) : mat := Mat
  (1 - 2 * (y * y + z * z)) (2 * (x * y - z * w)) (2 * (x * z + y * w))
  (2 * (x * y + z * w)) (1 - 2 * (x * x + z * z)) (2 * (y * z - x * w))
  (2 * (x * z - y * w)) (2 * (y * z + x * w)) (1 - 2 * (x * x + y * y)).
)";

// The radical facts, proven from sqrt_sqrt, and the certificate step for values in sqrt 2
// and sqrt 3: p = d from p - d = q2 (sqrt 2 ^ 2 - 2) + q3 (sqrt 3 ^ 2 - 3).
const std::string radical_prelude = std::string("(* Encodings: the quaternion's matrix and Rodrigues' formula. *)\n") +
                                    sqrt2_square + R"(Lemma sqrt3_sq : sqrt 3 ^ 2 = 3.
Proof. simpl. rewrite Rmult_1_r. apply sqrt_sqrt. lra. Qed.
Lemma by_radicals : forall p d q2 q3 : R, p - d = q2 * (sqrt 2 ^ 2 - 2) + q3 * (sqrt 3 ^ 2 - 3) -> p = d.
Proof. intros p d q2 q3 H. rewrite sqrt2_sq, sqrt3_sq in H. lra. Qed.
)" + quaternion_matrix + R"((* Rodrigues: I + s K + (1 - c) K^2, K the cross-product matrix of the unit axis. *)
Definition madd (a b : mat) : mat := Mat (m11 a + m11 b) (m12 a + m12 b) (m13 a + m13 b) (m21 a + m21 b)
  (m22 a + m22 b) (m23 a + m23 b) (m31 a + m31 b) (m32 a + m32 b) (m33 a + m33 b).
Definition mscale (k : R) (a : mat) : mat := Mat (k * m11 a) (k * m12 a) (k * m13 a) (k * m21 a) (k * m22 a)
  (k * m23 a) (k * m31 a) (k * m32 a) (k * m33 a).
Definition cross (n1 n2 n3 : R) : mat := Mat 0 (- n3) n2 n3 0 (- n1) (- n2) n1 0.
Definition rodrigues (n1 n2 n3 c s : R) : mat :=
  madd ident (madd (mscale s (cross n1 n2 n3)) (mscale (1 - c) (mmul (cross n1 n2 n3) (cross n1 n2 n3)))).
)";

// At step 45: the quaternions' components lie in Q(sqrt 2, sqrt(2 + sqrt 2)) (cos and sin of
// 22.5-degree multiples); p = d from p - d = qr (sqrt(2 + sqrt 2) ^ 2 - (2 + sqrt 2)) + q2 (...).
const std::string nested_radical_prelude =
    std::string("(* Encodings: the quaternion's matrix, over sqrt 2 and sqrt(2 + sqrt 2). *)\n") + sqrt2_square +
    R"(Lemma sqrt2_nested_sq : sqrt (2 + sqrt 2) ^ 2 = 2 + sqrt 2.
Proof. simpl. rewrite Rmult_1_r. apply sqrt_sqrt. pose proof (sqrt_pos 2). lra. Qed.
Lemma by_nested_radicals : forall p d qr q2 : R,
  p - d = qr * (sqrt (2 + sqrt 2) ^ 2 - (2 + sqrt 2)) + q2 * (sqrt 2 ^ 2 - 2) -> p = d.
Proof. intros p d qr q2 H. rewrite sqrt2_nested_sq, sqrt2_sq in H. lra. Qed.
)" + quaternion_matrix;

// nested: by the step-45 lemma (sqrt 2 and sqrt(2 + sqrt 2)), else by the step-90 one (sqrt 2
// and sqrt 3); a certificate that needs the other lemma's radical is refused, not written.
std::string radical_steps(const std::array<std::array<coq_radical_cofactors, 3>, 3>& cert, bool nested) {
  std::string out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const coq_radical_cofactors& c = cert[i][j];
      if ((nested ? c.q3 : c.qr) != "0")
        throw std::invalid_argument(std::string("coq_script(): an encoding's certificate needs ") +
                                    (nested ? "sqrt 3 with sqrt(2 + sqrt 2)" : "sqrt(2 + sqrt 2) with sqrt 3") +
                                    ": not covered by this file's radical lemmas");
      out += nested ? "  - apply (by_nested_radicals _ _ (" + c.qr + ") (" + c.q2 + ")). lra.\n"
                    : "  - apply (by_radicals _ _ (" + c.q2 + ") (" + c.q3 + ")). lra.\n";
    }
  return out;
}

// with_radicals: the radical facts and the encodings' definitions first (in the shared library they
// come before its Cube module). ranks: each lemma from the library's. Off the step-90 grid
// (step 45) the quaternions only: their axes and angles need radicals (such as
// sqrt((7 + 4 sqrt 2)/16), sqrt 7, sqrt 14) and arc cosines off the lattice.
std::string encodings_section(const coq_input& in, bool with_radicals, const std::vector<int>* ranks) {
  const bool nested = in.step != 90;
  std::string out = with_radicals ? (nested ? nested_radical_prelude : radical_prelude)
                                  : "(* encodings: each orientation's quaternion and axis-angle pair. *)\n";
  if (nested) out += "(* encodings: each orientation's quaternion (the axis-angle pairs are not stated at this step). *)\n";
  for (std::size_t k = 0; k < in.encodings.size(); ++k) {
    const coq_encoding& e = in.encodings[k];
    const std::string o = orientation_name(in, in.table.orientations[k].index);
    out += "Lemma quaternion_" + o + " : qmat (" + e.quaternion[0] + ") (" + e.quaternion[1] + ") (" + e.quaternion[2] +
           ") (" + e.quaternion[3] + ") = " + o + ".\nProof.";
    if (ranks != nullptr) {
      out += " exact Cube.quaternion_" + orientation_name(in, (*ranks)[k]) + ". Qed.\n";
    } else {
      out += "\n  apply mat_eq; cbv [qmat " + o + " " + projections + "].\n" +
             radical_steps(e.quaternion_certificate, nested) + "Qed.\n";
    }
    if (!e.axis_angle) continue;
    const std::string t = degrees_name(e.angle_degrees);
    out += "Lemma axis_angle_" + o + " : rodrigues (" + e.axis[0] + ") (" + e.axis[1] + ") (" + e.axis[2] +
           ") (cos (deg " + degrees_literal(e.angle_degrees) + ")) (sin (deg " + degrees_literal(e.angle_degrees) +
           ")) = " + o + ".\nProof.";
    if (ranks != nullptr) {
      out += " exact Cube.axis_angle_" + orientation_name(in, (*ranks)[k]) + ". Qed.\n";
    } else {
      out += "\n  rewrite cos_deg_" + t + ", sin_deg_" + t + ". apply mat_eq; cbv [rodrigues madd mscale cross mmul ident " +
             o + " " + projections + "].\n" + radical_steps(e.axis_angle_certificate, false) + "Qed.\n";
    }
  }
  return out + "\n";
}

std::string gimbal_lock_section(const coq_input& in) {
  std::string out = "(* gimbal-lock: at each pole of the middle angle only t1 + t3 or t1 - t3 matters. *)\n";
  for (int k = 0; k < 2; ++k) {
    const int pole = in.poles[k];
    const bool plus = in.pole_signs[k] > 0;
    const std::string lit = degrees_literal(pole), n = degrees_name(pole);
    out += "Theorem gimbal_lock_at_" + n + " : forall t1 t3 : R,\n  rot t1 (deg " + lit + ") t3 = rot (t1 " +
           (plus ? "+" : "-") + " t3) (deg " + lit + ") 0.\n";
    out += "Proof.\n  intros t1 t3. rewrite !closed_form, cos_deg_" + n + ", sin_deg_" + n + ", " +
           (plus ? "cos_plus, sin_plus" : "cos_minus, sin_minus") + ", cos_0, sin_0.\n";
    out += "  apply mat_eq; cbv [closed " + std::string(projections) + "]; ring.\nQed.\n";
  }
  return out + "\n";
}

std::string group_section(const coq_input& in) {
  const std::vector<orientation>& os = in.table.orientations;
  if (in.table.composition.size() != os.size())
    throw std::invalid_argument("coq_script(): the table has no composition table");
  std::string out = "(* group: the composition table (each product of two orientations is the tabulated one),\n"
                    "   and every inverse (the transpose, by orthogonality) is among them. *)\n";
  // The quarter-turn matrices are integer: each product is computed in Z by the kernel
  // (eq_refl, see integer_section) and carried to R by to_r_mul.
  for (const orientation& o : os) {
    out += "Definition z" + orientation_name(in, o.index) + " : zmat := ZMat";
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) out += " (" + o.matrix[r][k].to_string() + ")";
    out += ".\n";
  }
  for (std::size_t i = 0; i < os.size(); ++i) {
    for (std::size_t j = 0; j < os.size(); ++j) {
      const std::string a = orientation_name(in, os[i].index), b = orientation_name(in, os[j].index);
      const std::string p = orientation_name(in, in.table.composition[i][j]);
      out += "Lemma product_" + a + "_" + b + " : mmul " + a + " " + b + " = " + p + ".\nProof. exact (product_by_z z" +
             a + " z" + b + " z" + p + " eq_refl). Qed.\n";
    }
  }
  // The inverse of o_i: the o_k with o_i o_k = I, read off the composition table.
  for (std::size_t i = 0; i < os.size(); ++i) {
    std::size_t k = 0;
    while (k < os.size() && !is_identity(os[static_cast<std::size_t>(in.table.composition[i][k] - 1)].matrix)) ++k;
    if (k == os.size()) throw std::logic_error("coq_script(): " + orientation_name(in, os[i].index) + " has no inverse");
    const std::string a = orientation_name(in, os[i].index), b = orientation_name(in, os[k].index);
    out += "Lemma inverse_" + a + " : mmul " + a + " " + b + " = ident /\\ mmul " + b + " " + a + " = ident.\n" +
           "Proof. exact (conj (product_by_z z" + a + " z" + b + " zid eq_refl) (product_by_z z" + b + " z" + a +
           " zid eq_refl)). Qed.\n";
  }
  // Closure: every product of two members is a member. The composition table above names
  // each product; closure over the whole list is one computation in Z (zclosed, checked by
  // the kernel), carried to R by zmem_in.
  out += R"(Definition zeqb (a b : zmat) : bool :=
  Z.eqb (z11 a) (z11 b) && Z.eqb (z12 a) (z12 b) && Z.eqb (z13 a) (z13 b) && Z.eqb (z21 a) (z21 b) &&
  Z.eqb (z22 a) (z22 b) && Z.eqb (z23 a) (z23 b) && Z.eqb (z31 a) (z31 b) && Z.eqb (z32 a) (z32 b) &&
  Z.eqb (z33 a) (z33 b).
Lemma zeqb_eq : forall a b : zmat, zeqb a b = true -> a = b.
Proof.
  intros [] [] H. cbv [zeqb z11 z12 z13 z21 z22 z23 z31 z32 z33] in H.
  repeat rewrite Bool.andb_true_iff in H.
  destruct H as [[[[[[[[H1 H2] H3] H4] H5] H6] H7] H8] H9].
  rewrite Z.eqb_eq in H1, H2, H3, H4, H5, H6, H7, H8, H9. subst. reflexivity.
Qed.
Fixpoint zmem (m : zmat) (l : list zmat) : bool :=
  match l with [] => false | x :: r => zeqb x m || zmem m r end.
Lemma zmem_in : forall (m : zmat) (l : list zmat), zmem m l = true -> In (to_r m) (map to_r l).
Proof.
  intros m l. induction l as [| x r IH]; simpl; intro H.
  - discriminate H.
  - apply Bool.orb_true_iff in H. destruct H as [H | H].
    + left. rewrite (zeqb_eq x m H). reflexivity.
    + right. apply IH. exact H.
Qed.
)";
  out += "Definition zorientations : list zmat := [";
  for (std::size_t k = 0; k < os.size(); ++k) out += (k > 0 ? "; " : "") + std::string("z") + orientation_name(in, os[k].index);
  out += R"(].
Lemma orientations_z : orientations = map to_r zorientations.
Proof. reflexivity. Qed.
Lemma zclosed : forallb (fun a => forallb (fun b => zmem (zmul a b) zorientations) zorientations) zorientations = true.
Proof. reflexivity. Qed.
Theorem group_closed : forall a b : mat, In a orientations -> In b orientations -> In (mmul a b) orientations.
Proof.
  intros a b Ha Hb. rewrite orientations_z in *.
  apply in_map_iff in Ha. destruct Ha as [za [<- Ha]].
  apply in_map_iff in Hb. destruct Hb as [zb [<- Hb]].
  rewrite <- to_r_mul. apply zmem_in.
  pose proof zclosed as H. rewrite forallb_forall in H. specialize (H za Ha).
  rewrite forallb_forall in H. exact (H zb Hb).
Qed.
)";
  const std::string pattern = [&] {
    std::string p = "[";
    for (std::size_t k = 0; k < os.size(); ++k) p += "<- | [";
    p += "]";
    return p + std::string(os.size(), ']');
  }();
  out += "Theorem group_inverses : forall a : mat, In a orientations -> exists b : mat, In b orientations /\\ "
         "mmul a b = ident /\\ mmul b a = ident.\n"
         "Proof.\n  intros a Ha. cbv [orientations In] in Ha.\n  destruct Ha as " + pattern + ".\n";
  for (std::size_t i = 0; i < os.size(); ++i) {
    std::size_t k = 0;
    while (!is_identity(os[static_cast<std::size_t>(in.table.composition[i][k] - 1)].matrix)) ++k;
    out += "  - exact (ex_intro _ " + orientation_name(in, os[k].index) + " (conj in_" + orientation_name(in, os[k].index) +
           " inverse_" + orientation_name(in, os[i].index) + ")).\n";
  }
  out += "Qed.\n\n";
  return out;
}

// The group from the shared library: each product and inverse is the library's lemma for the
// same matrices, and closure and inverses carry over because the two lists have the same members.
std::string group_from_library(const coq_input& in, const std::vector<int>& ranks) {
  const std::vector<orientation>& os = in.table.orientations;
  if (in.table.composition.size() != os.size())
    throw std::invalid_argument("coq_script(): the table has no composition table");
  std::string out = "(* group: the composition table (each product of two orientations is the tabulated one),\n"
                    "   and every inverse (the transpose, by orthogonality) is among them; from the library. *)\n";
  for (std::size_t i = 0; i < os.size(); ++i) {
    for (std::size_t j = 0; j < os.size(); ++j) {
      const std::string a = orientation_name(in, os[i].index), b = orientation_name(in, os[j].index);
      const std::string p = orientation_name(in, in.table.composition[i][j]);
      out += "Lemma product_" + a + "_" + b + " : mmul " + a + " " + b + " = " + p + ".\nProof. exact Cube.product_" +
             orientation_name(in, ranks[i]) + "_" + orientation_name(in, ranks[j]) + ". Qed.\n";
    }
  }
  for (std::size_t i = 0; i < os.size(); ++i) {
    std::size_t k = 0;
    while (k < os.size() && !is_identity(os[static_cast<std::size_t>(in.table.composition[i][k] - 1)].matrix)) ++k;
    if (k == os.size()) throw std::logic_error("coq_script(): " + orientation_name(in, os[i].index) + " has no inverse");
    const std::string a = orientation_name(in, os[i].index), b = orientation_name(in, os[k].index);
    out += "Lemma inverse_" + a + " : mmul " + a + " " + b + " = ident /\\ mmul " + b + " " + a + " = ident.\n" +
           "Proof. exact Cube.inverse_" + orientation_name(in, ranks[i]) + ". Qed.\n";
  }
  const std::string pattern = [&] {
    std::string p = "[";
    for (std::size_t k = 0; k < os.size(); ++k) p += "<- | [";
    p += "]";
    return p + std::string(os.size(), ']');
  }();
  std::vector<std::size_t> at_rank(os.size());
  for (std::size_t k = 0; k < os.size(); ++k) at_rank[static_cast<std::size_t>(ranks[k] - 1)] = k;
  out += "Lemma in_cube : forall m : mat, In m orientations -> In m Cube.orientations.\n"
         "Proof.\n  intros m H. cbv [orientations In] in H.\n  destruct H as " + pattern + ".\n";
  for (std::size_t k = 0; k < os.size(); ++k) out += "  - exact " + cube_name(in, ranks, k).insert(5, "in_") + ".\n";
  out += "Qed.\nLemma from_cube : forall m : mat, In m Cube.orientations -> In m orientations.\n"
         "Proof.\n  intros m H. cbv [Cube.orientations In] in H.\n  destruct H as " + pattern + ".\n";
  for (std::size_t r = 0; r < os.size(); ++r) out += "  - exact in_" + orientation_name(in, os[at_rank[r]].index) + ".\n";
  out += R"(Qed.
Theorem group_closed : forall a b : mat, In a orientations -> In b orientations -> In (mmul a b) orientations.
Proof. intros a b Ha Hb. apply from_cube. apply Cube.group_closed; apply in_cube; assumption. Qed.
Theorem group_inverses : forall a : mat, In a orientations -> exists b : mat, In b orientations /\ mmul a b = ident /\ mmul b a = ident.
Proof.
  intros a Ha. destruct (Cube.group_inverses a (in_cube a Ha)) as [b [Hb E]].
  exists b. split; [apply from_cube; exact Hb | exact E].
Qed.

)";
  return out;
}

}  // namespace

const std::vector<std::string>& coq_supported_theorems() {
  static const std::vector<std::string> names{"closed-form", "orthogonality", "unit-determinant", "grid",
                                              "twenty-four", "singularities", "gimbal-lock", "encodings", "group"};
  return names;
}

std::vector<std::string> coq_theorem_names(const coq_input& in) {
  check_input(in);
  std::vector<std::string> out{"closed_form"};  // every other theorem rests on it
  if (selected(in, "orthogonality")) out.push_back("orthogonality");
  if (selected(in, "unit-determinant")) out.push_back("unit_determinant");
  if (selected(in, "grid") && !selected(in, "twenty-four"))  // else grid_orientations gathers them
    for (const combination& c : combinations(in)) out.push_back(grid_name(c.degrees));
  if (selected(in, "twenty-four")) {
    out.push_back("orientations_count");
    out.push_back("grid_orientations");
    out.push_back("orientations_reached");
    out.push_back("orientations_distinct");
  }
  if (selected(in, "singularities"))
    for (const std::string& name : coq_singularities_text::theorem_names()) out.push_back(name);
  if (selected(in, "gimbal-lock"))
    for (const int p : in.poles) out.push_back("gimbal_lock_at_" + degrees_name(p));
  if (selected(in, "encodings")) {
    for (std::size_t k = 0; k < in.encodings.size(); ++k) {
      const int index = in.table.orientations[k].index;
      out.push_back("quaternion_" + orientation_name(in, index));
      if (in.encodings[k].axis_angle) out.push_back("axis_angle_" + orientation_name(in, index));
    }
  }
  if (selected(in, "group")) {
    out.push_back("group_closed");
    out.push_back("group_inverses");
  }
  return out;
}

namespace {

// The shared library's module name (the file RotproofCube.v, compiled to RotproofCube.vo).
const char* const library_module = "RotproofCube";

// Whether the script rests on the shared library: at step 90, for the claims about the 24
// orientations (their encodings and group are the same for every convention).
bool uses_library(const coq_input& in) {
  return in.step == 90 && (selected(in, "twenty-four") || selected(in, "encodings") || selected(in, "group"));
}

}  // namespace

std::string coq_script(const coq_input& in, const coq_input* library_source) {
  const std::vector<std::string> main = coq_theorem_names(in);
  const convention& conv = in.conv;
  const bool shared = uses_library(in);
  const bool included = shared && library_source != nullptr;
  std::string out = "(* rotproof: a Coq proof of what `rotproof prove` certifies for " + conv.name + " (" +
                    conv.full_id() + ", R = " + conv.product_string() + "), step " + std::to_string(in.step) +
                    ".\n   Check it: " +
                    (included ? std::string("coqc FILE. Its first part is the convention-free library (the 24\n"
                                            "   orientations, their encodings and group, the same for every convention; rotproof\n"
                                            "   prove --emit coq-library writes it alone as ") + library_module +
                                    ".v, and --require-library writes\n   this file requiring " + library_module +
                                    ".vo instead of including it)"
                     : shared ? std::string("coqc FILE, with ") + library_module + ".vo in the same folder (rotproof prove --emit\n"
                              "   coq-library -o " + library_module + ".v; coqc " + library_module +
                              ".v: the 24 orientations' encodings and group,\n   the same for every convention)"
                            : std::string("coqc FILE")) +
                    ". The main theorems are gathered in all_claims at the end (" +
                    std::to_string(main.size()) + " of them).\n   Every identity carries rotproof's certificate (cofactors of s^2 + c^2 - 1, computed by GiNaC);\n"
         "   the tactics only check it (ring, field, lra, and the kernel computing in Z), none searches\n"
         "   for a proof." +
         (in.step == 90 ? std::string()
                        : "\n   At step " + std::to_string(in.step) +
                              " the grid values lie in Q(sqrt " + (in.step == 30 ? "3" : "2") +
                              "): the kernel computes on pairs of rationals\n   (a, b) for a + b sqrt " +
                              (in.step == 30 ? "3" : "2") + "." +
                              (in.step == 45
                                   ? std::string(" The quaternions are stated, with certificates in sqrt(2) and\n"
                                                 "   sqrt(2 + sqrt(2)) (r^2 = 2 + sqrt 2 from sqrt_sqrt). Not stated at this step: the\n"
                                                 "   axis-angle pairs (their axes need radicals such as sqrt((7 + 4 sqrt(2))/16), sqrt(7)\n"
                                                 "   and sqrt(14), their angles arc cosines of cosines off the lattice, such as\n"
                                                 "   acos((2 sqrt(2) - 1)/4), which these certificates do not cover)\n")
                                   : std::string(" Not stated at this step: the encodings (the\n"
                                                 "   axis-angle pairs need radicals such as sqrt(5) and sqrt(13) and arc cosines off\n"
                                                 "   the lattice, which these certificates do not cover; the quaternions, in sqrt(2)\n"
                                                 "   and sqrt(3), are not stated yet)\n")) +
                              "   and the group (a theorem about the 24 orientations of the step-90 grid, proven in\n"
                              "   the step-90 file).") +
         " *)\n";
  const bool grid = selected(in, "grid") || selected(in, "twenty-four") || selected(in, "group");
  if (included) {
    // The library's text itself: what requiring it would bring, in this file.
    out += coq_library(*library_source);
    out += "Import ListNotations.\nOpen Scope R_scope.\n";
  } else if (shared) {
    // The library exports ZArith, Reals, Lra and List, and holds the definitions of the prelude.
    out += std::string("Require Import ") + library_module + ".\nImport ListNotations.\nOpen Scope R_scope.\n";
  } else if (in.step == 90 || !grid) {
    out += prelude;
  } else {
    // Q and its embedding into R (Q2R) for the values in Q(sqrt 2) or Q(sqrt 3).
    std::string p = prelude;
    const std::string first = "Require Import ZArith Reals Lra List.";
    p.replace(p.find(first), first.size(), "Require Import ZArith Reals Lra List QArith Qreals.");
    out += p;
  }
  out += closed_form_section(in);
  if (selected(in, "orthogonality")) out += orthogonality_section(in);
  if (selected(in, "unit-determinant")) out += determinant_section(in);
  // The axis-angle pairs (step 90 only) need cos and sin at their angles; the quaternions none.
  const bool orientations = grid || (in.step == 90 && selected(in, "encodings"));
  // The library derives every value a step-90 script needs.
  if (!shared && (orientations || selected(in, "gimbal-lock"))) out += trig_value_lemmas(trig_degrees(in));
  const std::vector<int> ranks = shared ? cube_ranks(in) : std::vector<int>{};
  const std::vector<int>* from = shared ? &ranks : nullptr;
  if (in.step != 90) {
    if (grid) {
      // The orientations are defined first: the grid lemmas name them.
      out += coq_sqrt2::library(in);
      const std::string section = twenty_four_section(in, nullptr, true);
      const std::size_t claims = section.find("Theorem orientations_count");
      out += section.substr(0, claims) + coq_sqrt2::grid(in);
      if (selected(in, "twenty-four")) out += section.substr(claims);
    } else if (selected(in, "encodings")) {
      out += "(* The orientations of the table. *)\n" + orientation_definitions(in);
    }
  } else {
    if (grid) out += integer_section(in, shared);
    if (selected(in, "grid") || selected(in, "twenty-four")) out += grid_section(in);
    if (selected(in, "twenty-four") || selected(in, "group") || selected(in, "encodings")) {
      // The orientation definitions live in the twenty-four section; the group and the encodings
      // need them.
      std::string section = twenty_four_section(in, from, true);
      if (!selected(in, "twenty-four")) {
        // Only the definitions, not the grid claims.
        section = section.substr(0, section.find("Theorem orientations_count"));
      }
      out += section;
    }
  }
  if (selected(in, "singularities")) out += coq_singularities_text::section(in);
  if (selected(in, "gimbal-lock")) out += gimbal_lock_section(in);
  if (selected(in, "encodings")) out += encodings_section(in, !shared, from);
  if (selected(in, "group")) out += shared ? group_from_library(in, ranks) : group_section(in);
  // Every main theorem in one term, so that one `Print Assumptions all_claims.` lists the
  // axioms of them all. The script does not print it itself: that costs about 1.5 s (it
  // walks the Reals library), so tests/coq asks for it once, not in every convention's run.
  out += "(* The main theorems together: append Print Assumptions all_claims. to see their axioms. *)\n";
  out += "Definition all_claims := (";
  for (std::size_t k = 0; k < main.size(); ++k) out += (k > 0 ? ", " : "") + main[k];
  out += ").\n";
  return out;
}

std::string coq_library(const coq_input& in) {
  if (in.step != 90 || in.table.step != 90)
    throw std::invalid_argument("coq_library(): the library holds the step-90 orientations (not step " +
                                std::to_string(in.step) + ")");
  const coq_input cube = cube_input(in);
  std::string out = std::string("(* rotproof: the shared part of the step-90 Coq proofs (") + library_module +
                    ".v), the same for every convention:\n"
                    "   the 24 orientations in one order (by their entries), that they are pairwise different,\n"
                    "   each one's quaternion and axis-angle pair, and the group (composition table, closure,\n"
                    "   inverses). Compile it with coqc " + library_module +
                    ".v; each convention's file (rotproof prove --emit coq)\n"
                    "   requires it and maps its own orientations onto these. *)\n";
  std::string p = prelude;
  const std::string first = "Require Import ZArith Reals Lra List.";
  p.replace(p.find(first), first.size(), "Require Export ZArith Reals Lra List.");
  out += p;
  out += radical_prelude;
  out += trig_value_lemmas(library_degrees(cube));
  out += integer_common;
  out += "\nModule Cube.\n";
  out += twenty_four_section(cube, nullptr, false);
  out += encodings_section(cube, false, nullptr);
  out += group_section(cube);
  out += "End Cube.\n";
  return out;
}

}  // namespace rotproof
