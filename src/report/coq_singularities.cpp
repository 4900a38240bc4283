/// @file
/// Singularities in Coq: each Jacobian entry is the derivative (derivable_pt_lim) of a closed-form
/// entry, from the derivatives of cos and sin; det(J^T J) is checked by certificates.
#include "report/coq_singularities.hpp"

#include "report/coq_text.hpp"

namespace rotproof::coq_singularities_text {
namespace {

using namespace coq_text;

// The six polynomial arguments with angle k's cosine and sine taken at x: "c1 s1 (cos x) (sin x) c3 s3".
std::string arguments_at(int k, const std::string& x) {
  std::string out;
  for (int a = 0; a < 3; ++a) {
    const std::string n = std::to_string(a + 1);
    out += (a > 0 ? " " : "") +
           (a == k ? "(cos " + x + ") (sin " + x + ")" : "c" + n + " s" + n);
  }
  return out;
}

// The angles t1 t2 t3 with t_k replaced by x.
std::string angles_at(int k, const std::string& x) {
  std::string out;
  for (int a = 0; a < 3; ++a) out += (a > 0 ? " " : "") + (a == k ? x : "t" + std::to_string(a + 1));
  return out;
}

const char* const cos_sin_at_angles = "(cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3)";

}  // namespace

std::vector<std::string> theorem_names() {
  return {"jacobian_1", "jacobian_2", "jacobian_3", "gram_determinant", "singular_exactly", "singular_angles"};
}

std::string section(const coq_input& in) {
  const coq_singularities& sg = in.singularities;
  const std::string t = sg.sine ? "s2" : "c2";
  const std::string trig = sg.sine ? "sin" : "cos";
  std::string out =
      "(* singularities: column k of the Jacobian J of (t1, t2, t3) -> R is the derivative of R in t_k\n"
      "   (proven with derivable_pt_lim from the derivatives of cos and sin); det(J^T J) = 8 " + trig +
      "(t2)^2,\n   so J loses rank exactly where " + trig + " t2 = 0. *)\n";
  out += R"(Lemma deriv_trig : forall A B E t : R,
  derivable_pt_lim (fun x => A * cos x + B * sin x + E) t (B * cos t - A * sin t).
Proof.
  intros A B E t.
  replace (B * cos t - A * sin t) with (A * - sin t + B * cos t + 0) by ring.
  apply (derivable_pt_lim_ext (fun x => ((mult_real_fct A cos + mult_real_fct B sin) + fct_cte E)%F x)).
  - intro z. reflexivity.
  - apply derivable_pt_lim_plus; [apply derivable_pt_lim_plus | apply derivable_pt_lim_const].
    + apply derivable_pt_lim_scal, derivable_pt_lim_cos.
    + apply derivable_pt_lim_scal, derivable_pt_lim_sin.
Qed.
)";
  for (int k = 0; k < 3; ++k) {
    out += "Definition jac" + std::to_string(k + 1) + " (" + variables + " : R) : mat := Mat";
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) out += "\n  (" + sg.derivative[k][i][j] + ")";
    out += ".\n";
  }
  for (int k = 0; k < 3; ++k) {
    const std::string jac = "jac" + std::to_string(k + 1);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        const std::string e = entry_names[i][j];
        const auto& l = sg.linear[k][i][j];
        out += "Lemma jacobian_" + std::to_string(k + 1) + "_" + std::to_string(i + 1) + std::to_string(j + 1) +
               " : forall " + variables + " t : R,\n  derivable_pt_lim (fun x => " + e + " (closed " +
               arguments_at(k, "x") + ")) t (" + e + " (" + jac + " " + arguments_at(k, "t") + ")).\n";
        out += "Proof.\n  intros " + std::string(variables) + " t.\n  apply (derivable_pt_lim_ext (fun x => (" + l[0] +
               ") * cos x + (" + l[1] + ") * sin x + (" + l[2] + "))).\n  - intro z. cbv [closed " + e +
               "]. ring.\n  - replace (" + e + " (" + jac + " " + arguments_at(k, "t") + ")) with ((" + l[1] +
               ") * cos t - (" + l[0] + ") * sin t) by (cbv [" + jac + " " + e + "]; ring).\n    apply deriv_trig.\nQed.\n";
      }
    }
    const std::string tk = "t" + std::to_string(k + 1);
    out += "Theorem jacobian_" + std::to_string(k + 1) + " : forall t1 t2 t3 : R,";
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        out += std::string(i + j > 0 ? " /\\" : "") + "\n  derivable_pt_lim (fun x => " + entry_names[i][j] +
               " (rot " + angles_at(k, "x") + ")) " + tk + " (" + entry_names[i][j] + " (" + jac + " " +
               cos_sin_at_angles + "))";
    out += ".\nProof.\n  intros t1 t2 t3. repeat split.\n";
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        std::string closed_args;
        for (int a = 0; a < 3; ++a) {
          const std::string ta = a == k ? "x" : "t" + std::to_string(a + 1);
          closed_args += (a > 0 ? " " : "") + std::string("(cos ") + ta + ") (sin " + ta + ")";
        }
        out += "  - apply (derivable_pt_lim_ext (fun x => " + std::string(entry_names[i][j]) + " (closed " +
               closed_args + "))).\n    + intro z. cbv beta. rewrite closed_form. reflexivity.\n    + exact (jacobian_" +
               std::to_string(k + 1) + "_" + std::to_string(i + 1) + std::to_string(j + 1) + " " +
               cos_sin_at_angles + " " + tk + ").\n";
      }
    }
    out += "Qed.\n";
  }
  out += "(* The Gram matrix J^T J of the three columns, and its normal form modulo s^2 + c^2 = 1. *)\n"
         "Definition dot (a b : mat) : R :=\n  m11 a * m11 b + m12 a * m12 b + m13 a * m13 b + m21 a * m21 b + "
         "m22 a * m22 b + m23 a * m23 b\n  + m31 a * m31 b + m32 a * m32 b + m33 a * m33 b.\n";
  out += "Definition gram (" + std::string(variables) + " : R) : mat := Mat";
  for (int k = 1; k <= 3; ++k)
    for (int l = 1; l <= 3; ++l)
      out += "\n  (dot (jac" + std::to_string(k) + " " + variables + ") (jac" + std::to_string(l) + " " + variables + "))";
  out += ".\nDefinition gram_normal (" + std::string(variables) + " : R) : mat := Mat";
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l) out += "\n  (" + sg.gram[k][l] + ")";
  out += ".\n";
  for (int k = 0; k < 3; ++k) {
    for (int l = 0; l < 3; ++l) {
      const std::string e = entry_names[k][l];
      out += certified_lemma("gram_" + std::to_string(k + 1) + std::to_string(l + 1),
                             e + " (gram " + variables + ")", e + " (gram_normal " + variables + ")",
                             sg.gram_certificate[k][l], std::string("gram gram_normal dot jac1 jac2 jac3 ") + projections);
    }
  }
  out += certified_lemma("gram_det", std::string("mdet (gram_normal ") + variables + ")", "8 * " + t + " ^ 2",
                         sg.determinant_certificate, std::string("gram_normal mdet ") + projections);
  out += "Theorem gram_determinant : forall t1 t2 t3 : R,\n  mdet (gram " + std::string(cos_sin_at_angles) +
         ") = 8 * " + trig + " t2 ^ 2.\nProof.\n  intros t1 t2 t3.\n  replace (gram " + cos_sin_at_angles +
         ") with (gram_normal " + cos_sin_at_angles + ").\n  - exact (gram_det " + at_angles +
         ").\n  - symmetry. apply mat_eq.\n";
  for (int k = 1; k <= 3; ++k)
    for (int l = 1; l <= 3; ++l)
      out += "    + exact (gram_" + std::to_string(k) + std::to_string(l) + " " + at_angles + ").\n";
  out += "Qed.\n";
  out += "Theorem singular_exactly : forall t1 t2 t3 : R,\n  mdet (gram " + std::string(cos_sin_at_angles) +
         ") = 0 <-> " + trig + " t2 = 0.\nProof.\n  intros t1 t2 t3. rewrite gram_determinant. split; intro H.\n"
         "  - apply Rsqr_0_uniq. unfold Rsqr. simpl in H. lra.\n  - rewrite H. ring.\nQed.\n";
  // The singular set as angles: the middle angle at a pole (90 or -90 degrees for Tait-Bryan,
  // 0 or 180 for proper Euler), up to whole turns; from the standard library's zeros of cos, sin.
  const std::string at_pole = sg.sine ? "IZR k * PI" : "IZR k * PI + PI / 2";
  out += "Theorem singular_angles : forall t1 t2 t3 : R,\n  mdet (gram " + std::string(cos_sin_at_angles) +
         ") = 0 <-> exists k : Z, t2 = " + at_pole + ".\nProof.\n  intros t1 t2 t3. rewrite (singular_exactly t1 t2 t3). split.\n"
         "  - apply " + trig + "_eq_0_0.\n  - apply " + trig + "_eq_0_1.\nQed.\n\n";
  return out;
}

}  // namespace rotproof::coq_singularities_text
