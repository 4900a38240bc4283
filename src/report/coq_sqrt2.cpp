/// @file
/// The 45- and 30-degree grids in Coq: the kernel multiplies matrices over Q(sqrt 2) or
/// Q(sqrt 3) (pairs of rationals) and compares them, so that no lemma needs ring or field per matrix.
#include "report/coq_sqrt2.hpp"

#include "report/coq_text.hpp"

#include <cln/integer.h>
#include <cln/integer_io.h>
#include <cln/rational.h>

#include <map>
#include <sstream>
#include <stdexcept>

namespace rotproof::coq_sqrt2 {
namespace {

using namespace coq_text;

const char* const qprojections = "q11 q12 q13 q21 q22 q23 q31 q32 q33";

std::string integer_text(const cln::cl_I& value) {
  std::ostringstream out;
  cln::fprintdecimal(out, value);
  return out.str();
}

// A rational as a Coq Q literal: "0", "(-3)", "(1#2)", "(-1#4)".
std::string q_literal(const cln::cl_RA& r) {
  const std::string n = integer_text(cln::numerator(r));
  const cln::cl_I d = cln::denominator(r);
  if (d == 1) return cln::minusp(r) ? "(" + n + ")" : n;
  return "(" + n + "#" + integer_text(d) + ")";
}

// An exact value a + b sqrt r as "(Q2 a b)", r the grid's radicand; anything else is not on the grid.
std::string q2_literal(int r, const exact& value) {
  cln::cl_RA a = 0, b = 0;
  for (const auto& [basis, coefficient] : value.terms()) {
    if (basis.nested || (basis.radicand != 1 && basis.radicand != static_cast<unsigned long>(r)))
      throw std::invalid_argument("coq_script(): " + value.to_string() + " is not in Q(sqrt " + std::to_string(r) + ")");
    (basis.radicand == 1 ? a : b) = coefficient;
  }
  return "(Q2 " + q_literal(a) + " " + q_literal(b) + ")";
}

// The grid's radical: values at multiples of 45 degrees lie in Q(sqrt 2), of 30 in Q(sqrt 3).
int radicand(const coq_input& in) { return in.step == 30 ? 3 : 2; }

// text with @R@ replaced by the radicand and @S@ by the step.
std::string with_radicand(const coq_input& in, std::string text) {
  for (const auto& [mark, value] : {std::pair<std::string, std::string>{"@R@", std::to_string(radicand(in))},
                                    std::pair<std::string, std::string>{"@S@", std::to_string(in.step)}})
    for (std::size_t at = text.find(mark); at != std::string::npos; at = text.find(mark, at + value.size()))
      text.replace(at, mark.size(), value);
  return text;
}

std::string qmatrix(const coq_input& in, const exact_matrix& m) {
  std::string out = "QMat";
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out += " " + q2_literal(radicand(in), m[i][j]);
  return out;
}

// The value lemmas, numbered in order of first use: value_K : q2r (Q2 a b) = the exact text.
class value_lemmas {
 public:
  explicit value_lemmas(int r) : r_(r) {}
  const std::string& name(const exact& v) {
    const std::string text = v.to_string();
    auto found = names_.find(text);
    if (found == names_.end()) {
      found = names_.emplace(text, "value_" + std::to_string(names_.size() + 1)).first;
      text_ += "Lemma " + found->second + " : q2r " + q2_literal(r_, v) + " = " + text +
               ".\nProof. cbv [q2r qa qb Q2R Qnum Qden]. field. Qed.\n";
    }
    return found->second;
  }
  const std::string& text() const { return text_; }

 private:
  int r_;
  std::map<std::string, std::string> names_;
  std::string text_;
};

std::string qmmul_definition() {
  std::string out = "Definition qmmul (a b : q2mat) : q2mat := QMat";
  for (int i = 1; i <= 3; ++i) {
    for (int j = 1; j <= 3; ++j) {
      std::string sum;
      for (int k = 1; k <= 3; ++k) {
        const std::string p = "(q2mul (q" + std::to_string(i) + std::to_string(k) + " a) (q" + std::to_string(k) +
                              std::to_string(j) + " b))";
        sum = sum.empty() ? p : "(q2add " + sum + " " + p + ")";
      }
      out += "\n  " + sum;
    }
  }
  return out + ".\n";
}

std::string entrywise(const std::string& head, const std::string& format_left, const std::string& join) {
  // "head (f (q11 a) (q11 b)) join ...": one term per entry, f given as a prefix.
  std::string out = head;
  for (int i = 1; i <= 3; ++i)
    for (int j = 1; j <= 3; ++j) {
      const std::string q = "q" + std::to_string(i) + std::to_string(j);
      out += std::string(i == 1 && j == 1 ? " " : join) + format_left + " (" + q + " a) (" + q + " b)";
    }
  return out;
}

}  // namespace

std::string library(const coq_input& in) {
  std::string out = with_radicand(in, R"((* The grid at multiples of @S@ degrees: numbers a + b sqrt @R@ with rational a and b. The
   kernel computes on the pairs (a, b) (exact rational arithmetic) and q2r carries the results
   to R, so each grid matrix is one computation instead of nine ring calls. *)
Lemma q2_sqrt : sqrt @R@ * sqrt @R@ = @R@.
Proof. apply sqrt_sqrt. lra. Qed.
Lemma Q2R_rad : Q2R @R@ = sqrt @R@ * sqrt @R@.
Proof. rewrite q2_sqrt. unfold Q2R. simpl. field. Qed.
Record q2 : Type := Q2 { qa : Q; qb : Q }.
Definition q2r (x : q2) : R := Q2R (qa x) + Q2R (qb x) * sqrt @R@.
Definition q2add (x y : q2) : q2 := Q2 (qa x + qa y) (qb x + qb y).
Definition q2mul (x y : q2) : q2 := Q2 (qa x * qa y + @R@ * (qb x * qb y)) (qa x * qb y + qb x * qa y).
Definition q2opp (x : q2) : q2 := Q2 (- qa x) (- qb x).
Definition q2zero : q2 := Q2 0 0.
Definition q2one : q2 := Q2 1 0.
Lemma q2r_add : forall x y : q2, q2r (q2add x y) = q2r x + q2r y.
Proof. intros [a b] [c d]. unfold q2r, q2add. simpl. rewrite !Q2R_plus. ring. Qed.
Lemma q2r_mul : forall x y : q2, q2r (q2mul x y) = q2r x * q2r y.
Proof. intros [a b] [c d]. unfold q2r, q2mul. simpl. rewrite !Q2R_plus, !Q2R_mult, Q2R_rad. ring. Qed.
Lemma q2r_opp : forall x : q2, q2r (q2opp x) = - q2r x.
Proof. intros [a b]. unfold q2r, q2opp. simpl. rewrite !Q2R_opp. ring. Qed.
Lemma q2r_zero : q2r q2zero = 0.
Proof. cbv [q2r q2zero qa qb Q2R Qnum Qden]. field. Qed.
Lemma q2r_one : q2r q2one = 1.
Proof. cbv [q2r q2one qa qb Q2R Qnum Qden]. field. Qed.
(* Equal pairs (as rationals) give equal reals. *)
Definition q2eqb (x y : q2) : bool := Qeq_bool (qa x) (qa y) && Qeq_bool (qb x) (qb y).
Lemma q2eqb_eq : forall x y : q2, q2eqb x y = true -> q2r x = q2r y.
Proof.
  intros [a b] [c d] H. unfold q2eqb in H. simpl in H. apply Bool.andb_true_iff in H. destruct H as [H1 H2].
  apply Qeq_bool_iff in H1. apply Qeq_bool_iff in H2. unfold q2r. simpl.
  rewrite (Qeq_eqR _ _ H1), (Qeq_eqR _ _ H2). reflexivity.
Qed.
(* Different reals: a + b sqrt @R@ = c + d sqrt @R@ gives (a - c)^2 = @R@ (b - d)^2 by squaring, an
   equation of rationals the kernel refutes for the given pairs (@R@ is not a rational square). *)
Definition q2diffb (x y : q2) : bool :=
  negb (Qeq_bool ((qa x - qa y) * (qa x - qa y)) (@R@ * ((qb x - qb y) * (qb x - qb y)))).
Lemma q2diffb_neq : forall x y : q2, q2diffb x y = true -> q2r x <> q2r y.
Proof.
  intros [a b] [c d] H E. unfold q2diffb in H. simpl in H. unfold q2r in E. simpl in E.
  assert (K : Q2R ((a - c) * (a - c)) = Q2R (@R@ * ((b - d) * (b - d)))).
  { rewrite !Q2R_mult, !Q2R_minus, Q2R_rad.
    replace (Q2R a - Q2R c) with ((Q2R d - Q2R b) * sqrt @R@) by lra. ring. }
  apply eqR_Qeq, Qeq_bool_iff in K. rewrite K in H. discriminate H.
Qed.
Record q2mat : Type := QMat { q11 : q2; q12 : q2; q13 : q2; q21 : q2; q22 : q2; q23 : q2; q31 : q2; q32 : q2; q33 : q2 }.
)");
  out += qmmul_definition();
  out += R"(Definition to_rq (a : q2mat) : mat := Mat (q2r (q11 a)) (q2r (q12 a)) (q2r (q13 a)) (q2r (q21 a))
  (q2r (q22 a)) (q2r (q23 a)) (q2r (q31 a)) (q2r (q32 a)) (q2r (q33 a)).
Lemma to_rq_mul : forall a b : q2mat, to_rq (qmmul a b) = mmul (to_rq a) (to_rq b).
Proof.
  intros [] []. cbv [to_rq qmmul mmul q11 q12 q13 q21 q22 q23 q31 q32 q33 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  rewrite !q2r_add, !q2r_mul. reflexivity.
Qed.
Definition qtr (a : q2mat) : q2mat := QMat (q11 a) (q21 a) (q31 a) (q12 a) (q22 a) (q32 a) (q13 a) (q23 a) (q33 a).
Lemma to_rq_tr : forall a : q2mat, to_rq (qtr a) = mtr (to_rq a).
Proof. intros []. reflexivity. Qed.
Definition qex (c s : q2) : q2mat := QMat q2one q2zero q2zero q2zero c (q2opp s) q2zero s c.
Definition qey (c s : q2) : q2mat := QMat c q2zero s q2zero q2one q2zero (q2opp s) q2zero c.
Definition qez (c s : q2) : q2mat := QMat c (q2opp s) q2zero s c q2zero q2zero q2zero q2one.
Lemma ex_q : forall c s : q2, ex (q2r c) (q2r s) = to_rq (qex c s).
Proof. intros c s. cbv [ex to_rq qex q11 q12 q13 q21 q22 q23 q31 q32 q33]. rewrite q2r_opp, q2r_zero, q2r_one. reflexivity. Qed.
Lemma ey_q : forall c s : q2, ey (q2r c) (q2r s) = to_rq (qey c s).
Proof. intros c s. cbv [ey to_rq qey q11 q12 q13 q21 q22 q23 q31 q32 q33]. rewrite q2r_opp, q2r_zero, q2r_one. reflexivity. Qed.
Lemma ez_q : forall c s : q2, ez (q2r c) (q2r s) = to_rq (qez c s).
Proof. intros c s. cbv [ez to_rq qez q11 q12 q13 q21 q22 q23 q31 q32 q33]. rewrite q2r_opp, q2r_zero, q2r_one. reflexivity. Qed.
)";
  out += entrywise("Definition qmeqb (a b : q2mat) : bool :=", "q2eqb", " &&\n  ") + ".\n";
  out += R"(Lemma qmeqb_eq : forall a b : q2mat, qmeqb a b = true -> to_rq a = to_rq b.
Proof.
  intros [] [] H. cbv [qmeqb q11 q12 q13 q21 q22 q23 q31 q32 q33] in H. repeat rewrite Bool.andb_true_iff in H.
  destruct H as [[[[[[[[H1 H2] H3] H4] H5] H6] H7] H8] H9].
  cbv [to_rq q11 q12 q13 q21 q22 q23 q31 q32 q33]. f_equal; apply q2eqb_eq; assumption.
Qed.
)";
  out += entrywise("Definition qmdiffb (a b : q2mat) : bool :=", "q2diffb", " ||\n  ") + ".\n";
  out += R"(Lemma qmdiffb_neq : forall a b : q2mat, qmdiffb a b = true -> to_rq a <> to_rq b.
Proof.
  intros [] [] H E. cbv [qmdiffb q11 q12 q13 q21 q22 q23 q31 q32 q33] in H. repeat rewrite Bool.orb_true_iff in H.
  destruct H as [[[[[[[[H | H] | H] | H] | H] | H] | H] | H] | H].
)";
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      out += "  - exact (q2diffb_neq _ _ H (f_equal " + std::string(entry_names[i][j]) + " E)).\n";
  out += R"(Qed.
(* Pairwise different, as one computation: each member differs from every later one. *)
Fixpoint qalldiff (l : list q2mat) : bool :=
  match l with [] => true | x :: r => forallb (qmdiffb x) r && qalldiff r end.
Lemma qalldiff_nodup : forall l : list q2mat, qalldiff l = true -> NoDup (map to_rq l).
Proof.
  induction l as [| x r IH]; simpl; intro H.
  - constructor.
  - apply Bool.andb_true_iff in H. destruct H as [H1 H2]. constructor.
    + intro Hin. apply in_map_iff in Hin. destruct Hin as [y [Ey Hy]].
      rewrite forallb_forall in H1. exact (qmdiffb_neq x y (H1 y Hy) (eq_sym Ey)).
    + exact (IH H2).
Qed.
)";
  out += "Definition qproduct (" + std::string(variables) + " : q2) : q2mat := " +
         product_term(in.conv, "qe", "qmmul", "qtr") + ".\n";
  out += "Lemma product_q : forall " + std::string(variables) +
         " : q2,\n  product (q2r c1) (q2r s1) (q2r c2) (q2r s2) (q2r c3) (q2r s3) = to_rq (qproduct " + variables +
         ").\nProof.\n  intros " + variables + ". unfold product, qproduct.\n"
         "  rewrite ?to_rq_tr, ?to_rq_mul, ?ex_q, ?ey_q, ?ez_q. reflexivity.\nQed.\n"
         "Lemma grid_by_q : forall (" + variables + " : q2) (m : q2mat), qmeqb (qproduct " + variables +
         ") m = true ->\n  product (q2r c1) (q2r s1) (q2r c2) (q2r s2) (q2r c3) (q2r s3) = to_rq m.\n"
         "Proof. intros " + variables + " m H. rewrite product_q. exact (qmeqb_eq _ _ H). Qed.\n\n";
  return out;
}

std::string grid(const coq_input& in) {
  const int r = radicand(in);
  value_lemmas values(r);
  std::string links = "(* cos and sin at the grid angles, as values in Q(sqrt " + std::to_string(r) + "). *)\n";
  for (int d = 0; d < 360; d += in.step) {
    for (const bool is_cos : {true, false}) {
      const exact v = is_cos ? cos_degrees(d) : sin_degrees(d);
      const std::string f = is_cos ? "cos" : "sin";
      links += "Lemma " + f + "q_" + degrees_name(d) + " : " + f + " (deg " + degrees_literal(d) + ") = q2r " +
               q2_literal(r, v) + ".\nProof. rewrite " + f + "_deg_" + degrees_name(d) + ". symmetry. exact " +
               values.name(v) + ". Qed.\n";
    }
  }
  links += "(* The orientations as matrices over Q(sqrt " + std::to_string(r) + "). *)\n";
  for (const orientation& o : in.table.orientations) {
    const std::string n = orientation_name(in, o.index);
    links += "Definition z" + n + " : q2mat := " + qmatrix(in, o.matrix) + ".\n";
    links += "Lemma " + n + "_q : to_rq z" + n + " = " + n + ".\nProof.\n  apply mat_eq; cbv [to_rq z" + n + " " + n +
             " " + qprojections + " " + projections + "].\n";
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) links += "  - exact " + values.name(o.matrix[i][j]) + ".\n";
    links += "Qed.\n";
  }
  std::string out = "(* The exact values of the grid, each once. *)\n" + values.text() + links;
  out += "(* grid: each combination of multiples of " + std::to_string(in.step) +
         " degrees gives the exact matrix of the table, from Coq's values of cos and sin. *)\n";
  for (const combination& c : combinations(in)) {
    const auto& d = c.degrees;
    const std::string n = orientation_name(in, c.reaches->index);
    out += "Lemma " + grid_name(d) + " : rot (deg " + degrees_literal(d[0]) + ") (deg " + degrees_literal(d[1]) +
           ") (deg " + degrees_literal(d[2]) + ") = " + n + ".\n";
    std::string args;
    for (int k = 0; k < 3; ++k) args += " " + q2_literal(r, cos_degrees(d[k])) + " " + q2_literal(r, sin_degrees(d[k]));
    // After Coq's values are rewritten in, the kernel multiplies and compares in Q(sqrt r)
    // (vm_compute: the compiled evaluation, also in the kernel's check).
    out += "Proof. unfold rot. rewrite " + rewrite_values(d, "cosq_", "sinq_") + ", <- " + n +
           "_q. apply (grid_by_q" + args + " z" + n + "). vm_compute. reflexivity. Qed.\n";
  }
  return out + "\n";
}

std::string distinct(const coq_input& in) {
  const auto& os = in.table.orientations;
  std::string out = "Definition zorientations : list q2mat := [";
  for (std::size_t k = 0; k < os.size(); ++k) out += (k > 0 ? "; z" : "z") + orientation_name(in, os[k].index);
  // Member by member, each step on the rest of the lists (744 rewrites of the whole list took
  // 16 s at step 30, one proof term of nested Forall2_cons 25 s).
  out += "].\nLemma map_by_members : forall (zl : list q2mat) (l : list mat), Forall2 (fun z m => to_rq z = m) zl l ->\n"
         "  map to_rq zl = l.\nProof. intros zl l H. induction H as [| z m zl l E _ IH]; simpl; [reflexivity | rewrite E, IH; "
         "reflexivity]. Qed.\nLemma orientations_q : orientations = map to_rq zorientations.\nProof.\n"
         "  symmetry. apply map_by_members. cbv [zorientations orientations].\n";
  for (std::size_t k = 0; k < os.size(); ++k)
    out += "  apply Forall2_cons; [exact " + orientation_name(in, os[k].index) + "_q |].\n";
  out += "  apply Forall2_nil.\nQed.\n"
         "Theorem orientations_distinct : NoDup orientations.\n"
         "Proof. rewrite orientations_q. apply qalldiff_nodup. vm_compute. reflexivity. Qed.\n\n";
  return out;
}

}  // namespace rotproof::coq_sqrt2
