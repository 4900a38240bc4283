(* rotproof: a Coq proof of what `rotproof prove` certifies for heading-attitude-bank (intrinsic-YZX, R = Ry(heading) Rz(attitude) Rx(bank)), step 90.
   Check it: coqc FILE. Its first part is the convention-free library (the 24
   orientations, their encodings and group, the same for every convention; rotproof
   prove --emit coq-library writes it alone as RotproofCube.v, and --require-library writes
   this file requiring RotproofCube.vo instead of including it). The main theorems are gathered in all_claims at the end (65 of them).
   Every identity carries rotproof's certificate (cofactors of s^2 + c^2 - 1, computed by GiNaC);
   the tactics only check it (ring, field, lra, and the kernel computing in Z), none searches
   for a proof. *)
(* rotproof: the shared part of the step-90 Coq proofs (RotproofCube.v), the same for every convention:
   the 24 orientations in one order (by their entries), that they are pairwise different,
   each one's quaternion and axis-angle pair, and the group (composition table, closure,
   inverses). Compile it with coqc RotproofCube.v; each convention's file (rotproof prove --emit coq)
   requires it and maps its own orientations onto these. *)
Require Export ZArith Reals Lra List.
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
(* Encodings: the quaternion's matrix and Rodrigues' formula. *)
Lemma sqrt2_sq : sqrt 2 ^ 2 = 2.
Proof. simpl. rewrite Rmult_1_r. apply sqrt_sqrt. lra. Qed.
Lemma sqrt3_sq : sqrt 3 ^ 2 = 3.
Proof. simpl. rewrite Rmult_1_r. apply sqrt_sqrt. lra. Qed.
Lemma by_radicals : forall p d q2 q3 : R, p - d = q2 * (sqrt 2 ^ 2 - 2) + q3 * (sqrt 3 ^ 2 - 3) -> p = d.
Proof. intros p d q2 q3 H. rewrite sqrt2_sq, sqrt3_sq in H. lra. Qed.
(* The rotation matrix of the unit quaternion w + x i + y j + z k. *)
Definition qmat (w x y z : R) : mat := Mat
  (1 - 2 * (y * y + z * z)) (2 * (x * y - z * w)) (2 * (x * z + y * w))
  (2 * (x * y + z * w)) (1 - 2 * (x * x + z * z)) (2 * (y * z - x * w))
  (2 * (x * z - y * w)) (2 * (y * z + x * w)) (1 - 2 * (x * x + y * y)).
(* Rodrigues: I + s K + (1 - c) K^2, K the cross-product matrix of the unit axis. *)
Definition madd (a b : mat) : mat := Mat (m11 a + m11 b) (m12 a + m12 b) (m13 a + m13 b) (m21 a + m21 b)
  (m22 a + m22 b) (m23 a + m23 b) (m31 a + m31 b) (m32 a + m32 b) (m33 a + m33 b).
Definition mscale (k : R) (a : mat) : mat := Mat (k * m11 a) (k * m12 a) (k * m13 a) (k * m21 a) (k * m22 a)
  (k * m23 a) (k * m31 a) (k * m32 a) (k * m33 a).
Definition cross (n1 n2 n3 : R) : mat := Mat 0 (- n3) n2 n3 0 (- n1) (- n2) n1 0.
Definition rodrigues (n1 n2 n3 c s : R) : mat :=
  madd ident (madd (mscale s (cross n1 n2 n3)) (mscale (1 - c) (mmul (cross n1 n2 n3) (cross n1 n2 n3)))).
(* Coq's own cosine and sine at the angles used below. *)
Lemma cos_deg_0 : cos (deg 0) = 1.
Proof. unfold deg. replace (0 * PI / 180) with 0 by lra. rewrite cos_0. reflexivity. Qed.
Lemma sin_deg_0 : sin (deg 0) = 0.
Proof. unfold deg. replace (0 * PI / 180) with 0 by lra. rewrite sin_0. reflexivity. Qed.
Lemma cos_deg_30 : cos (deg 30) = sqrt(3)/2.
Proof. unfold deg. replace (30 * PI / 180) with (PI / 6) by lra. rewrite cos_PI6. field. Qed.
Lemma sin_deg_30 : sin (deg 30) = 1/2.
Proof. unfold deg. replace (30 * PI / 180) with (PI / 6) by lra. rewrite sin_PI6. field. Qed.
Lemma cos_deg_90 : cos (deg 90) = 0.
Proof. unfold deg. replace (90 * PI / 180) with (PI / 2) by lra. rewrite cos_PI2. reflexivity. Qed.
Lemma sin_deg_90 : sin (deg 90) = 1.
Proof. unfold deg. replace (90 * PI / 180) with (PI / 2) by lra. rewrite sin_PI2. reflexivity. Qed.
Lemma cos_deg_120 : cos (deg 120) = -1/2.
Proof. replace (deg 120) with (deg 30 + deg 90) by (unfold deg; lra). rewrite cos_plus, cos_deg_30, sin_deg_30, cos_deg_90, sin_deg_90. field. Qed.
Lemma sin_deg_120 : sin (deg 120) = sqrt(3)/2.
Proof. replace (deg 120) with (deg 30 + deg 90) by (unfold deg; lra). rewrite sin_plus, cos_deg_30, sin_deg_30, cos_deg_90, sin_deg_90. field. Qed.
Lemma cos_deg_180 : cos (deg 180) = -1.
Proof. replace (deg 180) with (deg 90 + deg 90) by (unfold deg; lra). rewrite cos_plus, cos_deg_90, sin_deg_90. field. Qed.
Lemma sin_deg_180 : sin (deg 180) = 0.
Proof. replace (deg 180) with (deg 90 + deg 90) by (unfold deg; lra). rewrite sin_plus, cos_deg_90, sin_deg_90. field. Qed.
Lemma cos_deg_270 : cos (deg 270) = 0.
Proof. replace (deg 270) with (deg 180 + deg 90) by (unfold deg; lra). rewrite cos_plus, cos_deg_180, sin_deg_180, cos_deg_90, sin_deg_90. field. Qed.
Lemma sin_deg_270 : sin (deg 270) = -1.
Proof. replace (deg 270) with (deg 180 + deg 90) by (unfold deg; lra). rewrite sin_plus, cos_deg_180, sin_deg_180, cos_deg_90, sin_deg_90. field. Qed.
Lemma cos_deg_m90 : cos (deg (-90)) = 0.
Proof. replace (deg (-90)) with (- deg 90) by (unfold deg; lra). rewrite cos_neg, cos_deg_90. ring. Qed.
Lemma sin_deg_m90 : sin (deg (-90)) = -1.
Proof. replace (deg (-90)) with (- deg 90) by (unfold deg; lra). rewrite sin_neg, sin_deg_90. ring. Qed.

(* Integer matrices: products computed by the kernel, carried to R by to_r. *)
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

Module Cube.
(* twenty-four: the distinct orientations of the table. *)
Definition o01 : mat := Mat (-1) (0) (0) (0) (-1) (0) (0) (0) (1).
Definition o02 : mat := Mat (-1) (0) (0) (0) (0) (-1) (0) (-1) (0).
Definition o03 : mat := Mat (-1) (0) (0) (0) (0) (1) (0) (1) (0).
Definition o04 : mat := Mat (-1) (0) (0) (0) (1) (0) (0) (0) (-1).
Definition o05 : mat := Mat (0) (-1) (0) (-1) (0) (0) (0) (0) (-1).
Definition o06 : mat := Mat (0) (-1) (0) (0) (0) (-1) (1) (0) (0).
Definition o07 : mat := Mat (0) (-1) (0) (0) (0) (1) (-1) (0) (0).
Definition o08 : mat := Mat (0) (-1) (0) (1) (0) (0) (0) (0) (1).
Definition o09 : mat := Mat (0) (0) (-1) (-1) (0) (0) (0) (1) (0).
Definition o10 : mat := Mat (0) (0) (-1) (0) (-1) (0) (-1) (0) (0).
Definition o11 : mat := Mat (0) (0) (-1) (0) (1) (0) (1) (0) (0).
Definition o12 : mat := Mat (0) (0) (-1) (1) (0) (0) (0) (-1) (0).
Definition o13 : mat := Mat (0) (0) (1) (-1) (0) (0) (0) (-1) (0).
Definition o14 : mat := Mat (0) (0) (1) (0) (-1) (0) (1) (0) (0).
Definition o15 : mat := Mat (0) (0) (1) (0) (1) (0) (-1) (0) (0).
Definition o16 : mat := Mat (0) (0) (1) (1) (0) (0) (0) (1) (0).
Definition o17 : mat := Mat (0) (1) (0) (-1) (0) (0) (0) (0) (1).
Definition o18 : mat := Mat (0) (1) (0) (0) (0) (-1) (-1) (0) (0).
Definition o19 : mat := Mat (0) (1) (0) (0) (0) (1) (1) (0) (0).
Definition o20 : mat := Mat (0) (1) (0) (1) (0) (0) (0) (0) (-1).
Definition o21 : mat := Mat (1) (0) (0) (0) (-1) (0) (0) (0) (-1).
Definition o22 : mat := Mat (1) (0) (0) (0) (0) (-1) (0) (1) (0).
Definition o23 : mat := Mat (1) (0) (0) (0) (0) (1) (0) (-1) (0).
Definition o24 : mat := Mat (1) (0) (0) (0) (1) (0) (0) (0) (1).
Definition orientations : list mat := [o01; o02; o03; o04; o05; o06; o07; o08; o09; o10; o11; o12; o13; o14; o15; o16; o17; o18; o19; o20; o21; o22; o23; o24].
Definition grid_angles : list R := [0; 90; 180; 270].
Lemma in_at : forall k : nat, Nat.ltb k (length orientations) = true -> In (nth k orientations ident) orientations.
Proof. intros k H. apply nth_In. apply Nat.ltb_lt. exact H. Qed.
Lemma in_o01 : In o01 orientations.
Proof. exact (in_at 0 eq_refl). Qed.
Lemma in_o02 : In o02 orientations.
Proof. exact (in_at 1 eq_refl). Qed.
Lemma in_o03 : In o03 orientations.
Proof. exact (in_at 2 eq_refl). Qed.
Lemma in_o04 : In o04 orientations.
Proof. exact (in_at 3 eq_refl). Qed.
Lemma in_o05 : In o05 orientations.
Proof. exact (in_at 4 eq_refl). Qed.
Lemma in_o06 : In o06 orientations.
Proof. exact (in_at 5 eq_refl). Qed.
Lemma in_o07 : In o07 orientations.
Proof. exact (in_at 6 eq_refl). Qed.
Lemma in_o08 : In o08 orientations.
Proof. exact (in_at 7 eq_refl). Qed.
Lemma in_o09 : In o09 orientations.
Proof. exact (in_at 8 eq_refl). Qed.
Lemma in_o10 : In o10 orientations.
Proof. exact (in_at 9 eq_refl). Qed.
Lemma in_o11 : In o11 orientations.
Proof. exact (in_at 10 eq_refl). Qed.
Lemma in_o12 : In o12 orientations.
Proof. exact (in_at 11 eq_refl). Qed.
Lemma in_o13 : In o13 orientations.
Proof. exact (in_at 12 eq_refl). Qed.
Lemma in_o14 : In o14 orientations.
Proof. exact (in_at 13 eq_refl). Qed.
Lemma in_o15 : In o15 orientations.
Proof. exact (in_at 14 eq_refl). Qed.
Lemma in_o16 : In o16 orientations.
Proof. exact (in_at 15 eq_refl). Qed.
Lemma in_o17 : In o17 orientations.
Proof. exact (in_at 16 eq_refl). Qed.
Lemma in_o18 : In o18 orientations.
Proof. exact (in_at 17 eq_refl). Qed.
Lemma in_o19 : In o19 orientations.
Proof. exact (in_at 18 eq_refl). Qed.
Lemma in_o20 : In o20 orientations.
Proof. exact (in_at 19 eq_refl). Qed.
Lemma in_o21 : In o21 orientations.
Proof. exact (in_at 20 eq_refl). Qed.
Lemma in_o22 : In o22 orientations.
Proof. exact (in_at 21 eq_refl). Qed.
Lemma in_o23 : In o23 orientations.
Proof. exact (in_at 22 eq_refl). Qed.
Lemma in_o24 : In o24 orientations.
Proof. exact (in_at 23 eq_refl). Qed.
Lemma distinct_o01_o02 : o01 <> o02.
Proof. intro H. apply (f_equal m22) in H. cbv [o01 o02 m22] in H. lra. Qed.
Lemma distinct_o01_o03 : o01 <> o03.
Proof. intro H. apply (f_equal m22) in H. cbv [o01 o03 m22] in H. lra. Qed.
Lemma distinct_o01_o04 : o01 <> o04.
Proof. intro H. apply (f_equal m22) in H. cbv [o01 o04 m22] in H. lra. Qed.
Lemma distinct_o01_o05 : o01 <> o05.
Proof. intro H. apply (f_equal m11) in H. cbv [o01 o05 m11] in H. lra. Qed.
Lemma distinct_o01_o06 : o01 <> o06.
Proof. intro H. apply (f_equal m11) in H. cbv [o01 o06 m11] in H. lra. Qed.
Lemma distinct_o01_o07 : o01 <> o07.
Proof. intro H. apply (f_equal m11) in H. cbv [o01 o07 m11] in H. lra. Qed.
Lemma distinct_o01_o08 : o01 <> o08.
Proof. intro H. apply (f_equal m11) in H. cbv [o01 o08 m11] in H. lra. Qed.
Lemma distinct_o01_o09 : o01 <> o09.
Proof. intro H. apply (f_equal m11) in H. cbv [o01 o09 m11] in H. lra. Qed.
Lemma distinct_o01_o10 : o01 <> o10.
Proof. intro H. apply (f_equal m11) in H. cbv [o01 o10 m11] in H. lra. Qed.
Lemma distinct_o01_o11 : o01 <> o11.
Proof. intro H. apply (f_equal m11) in H. cbv [o01 o11 m11] in H. lra. Qed.
Lemma distinct_o01_o12 : o01 <> o12.
Proof. intro H. apply (f_equal m11) in H. cbv [o01 o12 m11] in H. lra. Qed.
Lemma distinct_o01_o13 : o01 <> o13.
Proof. intro H. apply (f_equal m11) in H. cbv [o01 o13 m11] in H. lra. Qed.
Lemma distinct_o01_o14 : o01 <> o14.
Proof. intro H. apply (f_equal m11) in H. cbv [o01 o14 m11] in H. lra. Qed.
Lemma distinct_o01_o15 : o01 <> o15.
Proof. intro H. apply (f_equal m11) in H. cbv [o01 o15 m11] in H. lra. Qed.
Lemma distinct_o01_o16 : o01 <> o16.
Proof. intro H. apply (f_equal m11) in H. cbv [o01 o16 m11] in H. lra. Qed.
Lemma distinct_o01_o17 : o01 <> o17.
Proof. intro H. apply (f_equal m11) in H. cbv [o01 o17 m11] in H. lra. Qed.
Lemma distinct_o01_o18 : o01 <> o18.
Proof. intro H. apply (f_equal m11) in H. cbv [o01 o18 m11] in H. lra. Qed.
Lemma distinct_o01_o19 : o01 <> o19.
Proof. intro H. apply (f_equal m11) in H. cbv [o01 o19 m11] in H. lra. Qed.
Lemma distinct_o01_o20 : o01 <> o20.
Proof. intro H. apply (f_equal m11) in H. cbv [o01 o20 m11] in H. lra. Qed.
Lemma distinct_o01_o21 : o01 <> o21.
Proof. intro H. apply (f_equal m11) in H. cbv [o01 o21 m11] in H. lra. Qed.
Lemma distinct_o01_o22 : o01 <> o22.
Proof. intro H. apply (f_equal m11) in H. cbv [o01 o22 m11] in H. lra. Qed.
Lemma distinct_o01_o23 : o01 <> o23.
Proof. intro H. apply (f_equal m11) in H. cbv [o01 o23 m11] in H. lra. Qed.
Lemma distinct_o01_o24 : o01 <> o24.
Proof. intro H. apply (f_equal m11) in H. cbv [o01 o24 m11] in H. lra. Qed.
Lemma distinct_o02_o03 : o02 <> o03.
Proof. intro H. apply (f_equal m23) in H. cbv [o02 o03 m23] in H. lra. Qed.
Lemma distinct_o02_o04 : o02 <> o04.
Proof. intro H. apply (f_equal m22) in H. cbv [o02 o04 m22] in H. lra. Qed.
Lemma distinct_o02_o05 : o02 <> o05.
Proof. intro H. apply (f_equal m11) in H. cbv [o02 o05 m11] in H. lra. Qed.
Lemma distinct_o02_o06 : o02 <> o06.
Proof. intro H. apply (f_equal m11) in H. cbv [o02 o06 m11] in H. lra. Qed.
Lemma distinct_o02_o07 : o02 <> o07.
Proof. intro H. apply (f_equal m11) in H. cbv [o02 o07 m11] in H. lra. Qed.
Lemma distinct_o02_o08 : o02 <> o08.
Proof. intro H. apply (f_equal m11) in H. cbv [o02 o08 m11] in H. lra. Qed.
Lemma distinct_o02_o09 : o02 <> o09.
Proof. intro H. apply (f_equal m11) in H. cbv [o02 o09 m11] in H. lra. Qed.
Lemma distinct_o02_o10 : o02 <> o10.
Proof. intro H. apply (f_equal m11) in H. cbv [o02 o10 m11] in H. lra. Qed.
Lemma distinct_o02_o11 : o02 <> o11.
Proof. intro H. apply (f_equal m11) in H. cbv [o02 o11 m11] in H. lra. Qed.
Lemma distinct_o02_o12 : o02 <> o12.
Proof. intro H. apply (f_equal m11) in H. cbv [o02 o12 m11] in H. lra. Qed.
Lemma distinct_o02_o13 : o02 <> o13.
Proof. intro H. apply (f_equal m11) in H. cbv [o02 o13 m11] in H. lra. Qed.
Lemma distinct_o02_o14 : o02 <> o14.
Proof. intro H. apply (f_equal m11) in H. cbv [o02 o14 m11] in H. lra. Qed.
Lemma distinct_o02_o15 : o02 <> o15.
Proof. intro H. apply (f_equal m11) in H. cbv [o02 o15 m11] in H. lra. Qed.
Lemma distinct_o02_o16 : o02 <> o16.
Proof. intro H. apply (f_equal m11) in H. cbv [o02 o16 m11] in H. lra. Qed.
Lemma distinct_o02_o17 : o02 <> o17.
Proof. intro H. apply (f_equal m11) in H. cbv [o02 o17 m11] in H. lra. Qed.
Lemma distinct_o02_o18 : o02 <> o18.
Proof. intro H. apply (f_equal m11) in H. cbv [o02 o18 m11] in H. lra. Qed.
Lemma distinct_o02_o19 : o02 <> o19.
Proof. intro H. apply (f_equal m11) in H. cbv [o02 o19 m11] in H. lra. Qed.
Lemma distinct_o02_o20 : o02 <> o20.
Proof. intro H. apply (f_equal m11) in H. cbv [o02 o20 m11] in H. lra. Qed.
Lemma distinct_o02_o21 : o02 <> o21.
Proof. intro H. apply (f_equal m11) in H. cbv [o02 o21 m11] in H. lra. Qed.
Lemma distinct_o02_o22 : o02 <> o22.
Proof. intro H. apply (f_equal m11) in H. cbv [o02 o22 m11] in H. lra. Qed.
Lemma distinct_o02_o23 : o02 <> o23.
Proof. intro H. apply (f_equal m11) in H. cbv [o02 o23 m11] in H. lra. Qed.
Lemma distinct_o02_o24 : o02 <> o24.
Proof. intro H. apply (f_equal m11) in H. cbv [o02 o24 m11] in H. lra. Qed.
Lemma distinct_o03_o04 : o03 <> o04.
Proof. intro H. apply (f_equal m22) in H. cbv [o03 o04 m22] in H. lra. Qed.
Lemma distinct_o03_o05 : o03 <> o05.
Proof. intro H. apply (f_equal m11) in H. cbv [o03 o05 m11] in H. lra. Qed.
Lemma distinct_o03_o06 : o03 <> o06.
Proof. intro H. apply (f_equal m11) in H. cbv [o03 o06 m11] in H. lra. Qed.
Lemma distinct_o03_o07 : o03 <> o07.
Proof. intro H. apply (f_equal m11) in H. cbv [o03 o07 m11] in H. lra. Qed.
Lemma distinct_o03_o08 : o03 <> o08.
Proof. intro H. apply (f_equal m11) in H. cbv [o03 o08 m11] in H. lra. Qed.
Lemma distinct_o03_o09 : o03 <> o09.
Proof. intro H. apply (f_equal m11) in H. cbv [o03 o09 m11] in H. lra. Qed.
Lemma distinct_o03_o10 : o03 <> o10.
Proof. intro H. apply (f_equal m11) in H. cbv [o03 o10 m11] in H. lra. Qed.
Lemma distinct_o03_o11 : o03 <> o11.
Proof. intro H. apply (f_equal m11) in H. cbv [o03 o11 m11] in H. lra. Qed.
Lemma distinct_o03_o12 : o03 <> o12.
Proof. intro H. apply (f_equal m11) in H. cbv [o03 o12 m11] in H. lra. Qed.
Lemma distinct_o03_o13 : o03 <> o13.
Proof. intro H. apply (f_equal m11) in H. cbv [o03 o13 m11] in H. lra. Qed.
Lemma distinct_o03_o14 : o03 <> o14.
Proof. intro H. apply (f_equal m11) in H. cbv [o03 o14 m11] in H. lra. Qed.
Lemma distinct_o03_o15 : o03 <> o15.
Proof. intro H. apply (f_equal m11) in H. cbv [o03 o15 m11] in H. lra. Qed.
Lemma distinct_o03_o16 : o03 <> o16.
Proof. intro H. apply (f_equal m11) in H. cbv [o03 o16 m11] in H. lra. Qed.
Lemma distinct_o03_o17 : o03 <> o17.
Proof. intro H. apply (f_equal m11) in H. cbv [o03 o17 m11] in H. lra. Qed.
Lemma distinct_o03_o18 : o03 <> o18.
Proof. intro H. apply (f_equal m11) in H. cbv [o03 o18 m11] in H. lra. Qed.
Lemma distinct_o03_o19 : o03 <> o19.
Proof. intro H. apply (f_equal m11) in H. cbv [o03 o19 m11] in H. lra. Qed.
Lemma distinct_o03_o20 : o03 <> o20.
Proof. intro H. apply (f_equal m11) in H. cbv [o03 o20 m11] in H. lra. Qed.
Lemma distinct_o03_o21 : o03 <> o21.
Proof. intro H. apply (f_equal m11) in H. cbv [o03 o21 m11] in H. lra. Qed.
Lemma distinct_o03_o22 : o03 <> o22.
Proof. intro H. apply (f_equal m11) in H. cbv [o03 o22 m11] in H. lra. Qed.
Lemma distinct_o03_o23 : o03 <> o23.
Proof. intro H. apply (f_equal m11) in H. cbv [o03 o23 m11] in H. lra. Qed.
Lemma distinct_o03_o24 : o03 <> o24.
Proof. intro H. apply (f_equal m11) in H. cbv [o03 o24 m11] in H. lra. Qed.
Lemma distinct_o04_o05 : o04 <> o05.
Proof. intro H. apply (f_equal m11) in H. cbv [o04 o05 m11] in H. lra. Qed.
Lemma distinct_o04_o06 : o04 <> o06.
Proof. intro H. apply (f_equal m11) in H. cbv [o04 o06 m11] in H. lra. Qed.
Lemma distinct_o04_o07 : o04 <> o07.
Proof. intro H. apply (f_equal m11) in H. cbv [o04 o07 m11] in H. lra. Qed.
Lemma distinct_o04_o08 : o04 <> o08.
Proof. intro H. apply (f_equal m11) in H. cbv [o04 o08 m11] in H. lra. Qed.
Lemma distinct_o04_o09 : o04 <> o09.
Proof. intro H. apply (f_equal m11) in H. cbv [o04 o09 m11] in H. lra. Qed.
Lemma distinct_o04_o10 : o04 <> o10.
Proof. intro H. apply (f_equal m11) in H. cbv [o04 o10 m11] in H. lra. Qed.
Lemma distinct_o04_o11 : o04 <> o11.
Proof. intro H. apply (f_equal m11) in H. cbv [o04 o11 m11] in H. lra. Qed.
Lemma distinct_o04_o12 : o04 <> o12.
Proof. intro H. apply (f_equal m11) in H. cbv [o04 o12 m11] in H. lra. Qed.
Lemma distinct_o04_o13 : o04 <> o13.
Proof. intro H. apply (f_equal m11) in H. cbv [o04 o13 m11] in H. lra. Qed.
Lemma distinct_o04_o14 : o04 <> o14.
Proof. intro H. apply (f_equal m11) in H. cbv [o04 o14 m11] in H. lra. Qed.
Lemma distinct_o04_o15 : o04 <> o15.
Proof. intro H. apply (f_equal m11) in H. cbv [o04 o15 m11] in H. lra. Qed.
Lemma distinct_o04_o16 : o04 <> o16.
Proof. intro H. apply (f_equal m11) in H. cbv [o04 o16 m11] in H. lra. Qed.
Lemma distinct_o04_o17 : o04 <> o17.
Proof. intro H. apply (f_equal m11) in H. cbv [o04 o17 m11] in H. lra. Qed.
Lemma distinct_o04_o18 : o04 <> o18.
Proof. intro H. apply (f_equal m11) in H. cbv [o04 o18 m11] in H. lra. Qed.
Lemma distinct_o04_o19 : o04 <> o19.
Proof. intro H. apply (f_equal m11) in H. cbv [o04 o19 m11] in H. lra. Qed.
Lemma distinct_o04_o20 : o04 <> o20.
Proof. intro H. apply (f_equal m11) in H. cbv [o04 o20 m11] in H. lra. Qed.
Lemma distinct_o04_o21 : o04 <> o21.
Proof. intro H. apply (f_equal m11) in H. cbv [o04 o21 m11] in H. lra. Qed.
Lemma distinct_o04_o22 : o04 <> o22.
Proof. intro H. apply (f_equal m11) in H. cbv [o04 o22 m11] in H. lra. Qed.
Lemma distinct_o04_o23 : o04 <> o23.
Proof. intro H. apply (f_equal m11) in H. cbv [o04 o23 m11] in H. lra. Qed.
Lemma distinct_o04_o24 : o04 <> o24.
Proof. intro H. apply (f_equal m11) in H. cbv [o04 o24 m11] in H. lra. Qed.
Lemma distinct_o05_o06 : o05 <> o06.
Proof. intro H. apply (f_equal m21) in H. cbv [o05 o06 m21] in H. lra. Qed.
Lemma distinct_o05_o07 : o05 <> o07.
Proof. intro H. apply (f_equal m21) in H. cbv [o05 o07 m21] in H. lra. Qed.
Lemma distinct_o05_o08 : o05 <> o08.
Proof. intro H. apply (f_equal m21) in H. cbv [o05 o08 m21] in H. lra. Qed.
Lemma distinct_o05_o09 : o05 <> o09.
Proof. intro H. apply (f_equal m12) in H. cbv [o05 o09 m12] in H. lra. Qed.
Lemma distinct_o05_o10 : o05 <> o10.
Proof. intro H. apply (f_equal m12) in H. cbv [o05 o10 m12] in H. lra. Qed.
Lemma distinct_o05_o11 : o05 <> o11.
Proof. intro H. apply (f_equal m12) in H. cbv [o05 o11 m12] in H. lra. Qed.
Lemma distinct_o05_o12 : o05 <> o12.
Proof. intro H. apply (f_equal m12) in H. cbv [o05 o12 m12] in H. lra. Qed.
Lemma distinct_o05_o13 : o05 <> o13.
Proof. intro H. apply (f_equal m12) in H. cbv [o05 o13 m12] in H. lra. Qed.
Lemma distinct_o05_o14 : o05 <> o14.
Proof. intro H. apply (f_equal m12) in H. cbv [o05 o14 m12] in H. lra. Qed.
Lemma distinct_o05_o15 : o05 <> o15.
Proof. intro H. apply (f_equal m12) in H. cbv [o05 o15 m12] in H. lra. Qed.
Lemma distinct_o05_o16 : o05 <> o16.
Proof. intro H. apply (f_equal m12) in H. cbv [o05 o16 m12] in H. lra. Qed.
Lemma distinct_o05_o17 : o05 <> o17.
Proof. intro H. apply (f_equal m12) in H. cbv [o05 o17 m12] in H. lra. Qed.
Lemma distinct_o05_o18 : o05 <> o18.
Proof. intro H. apply (f_equal m12) in H. cbv [o05 o18 m12] in H. lra. Qed.
Lemma distinct_o05_o19 : o05 <> o19.
Proof. intro H. apply (f_equal m12) in H. cbv [o05 o19 m12] in H. lra. Qed.
Lemma distinct_o05_o20 : o05 <> o20.
Proof. intro H. apply (f_equal m12) in H. cbv [o05 o20 m12] in H. lra. Qed.
Lemma distinct_o05_o21 : o05 <> o21.
Proof. intro H. apply (f_equal m11) in H. cbv [o05 o21 m11] in H. lra. Qed.
Lemma distinct_o05_o22 : o05 <> o22.
Proof. intro H. apply (f_equal m11) in H. cbv [o05 o22 m11] in H. lra. Qed.
Lemma distinct_o05_o23 : o05 <> o23.
Proof. intro H. apply (f_equal m11) in H. cbv [o05 o23 m11] in H. lra. Qed.
Lemma distinct_o05_o24 : o05 <> o24.
Proof. intro H. apply (f_equal m11) in H. cbv [o05 o24 m11] in H. lra. Qed.
Lemma distinct_o06_o07 : o06 <> o07.
Proof. intro H. apply (f_equal m23) in H. cbv [o06 o07 m23] in H. lra. Qed.
Lemma distinct_o06_o08 : o06 <> o08.
Proof. intro H. apply (f_equal m21) in H. cbv [o06 o08 m21] in H. lra. Qed.
Lemma distinct_o06_o09 : o06 <> o09.
Proof. intro H. apply (f_equal m12) in H. cbv [o06 o09 m12] in H. lra. Qed.
Lemma distinct_o06_o10 : o06 <> o10.
Proof. intro H. apply (f_equal m12) in H. cbv [o06 o10 m12] in H. lra. Qed.
Lemma distinct_o06_o11 : o06 <> o11.
Proof. intro H. apply (f_equal m12) in H. cbv [o06 o11 m12] in H. lra. Qed.
Lemma distinct_o06_o12 : o06 <> o12.
Proof. intro H. apply (f_equal m12) in H. cbv [o06 o12 m12] in H. lra. Qed.
Lemma distinct_o06_o13 : o06 <> o13.
Proof. intro H. apply (f_equal m12) in H. cbv [o06 o13 m12] in H. lra. Qed.
Lemma distinct_o06_o14 : o06 <> o14.
Proof. intro H. apply (f_equal m12) in H. cbv [o06 o14 m12] in H. lra. Qed.
Lemma distinct_o06_o15 : o06 <> o15.
Proof. intro H. apply (f_equal m12) in H. cbv [o06 o15 m12] in H. lra. Qed.
Lemma distinct_o06_o16 : o06 <> o16.
Proof. intro H. apply (f_equal m12) in H. cbv [o06 o16 m12] in H. lra. Qed.
Lemma distinct_o06_o17 : o06 <> o17.
Proof. intro H. apply (f_equal m12) in H. cbv [o06 o17 m12] in H. lra. Qed.
Lemma distinct_o06_o18 : o06 <> o18.
Proof. intro H. apply (f_equal m12) in H. cbv [o06 o18 m12] in H. lra. Qed.
Lemma distinct_o06_o19 : o06 <> o19.
Proof. intro H. apply (f_equal m12) in H. cbv [o06 o19 m12] in H. lra. Qed.
Lemma distinct_o06_o20 : o06 <> o20.
Proof. intro H. apply (f_equal m12) in H. cbv [o06 o20 m12] in H. lra. Qed.
Lemma distinct_o06_o21 : o06 <> o21.
Proof. intro H. apply (f_equal m11) in H. cbv [o06 o21 m11] in H. lra. Qed.
Lemma distinct_o06_o22 : o06 <> o22.
Proof. intro H. apply (f_equal m11) in H. cbv [o06 o22 m11] in H. lra. Qed.
Lemma distinct_o06_o23 : o06 <> o23.
Proof. intro H. apply (f_equal m11) in H. cbv [o06 o23 m11] in H. lra. Qed.
Lemma distinct_o06_o24 : o06 <> o24.
Proof. intro H. apply (f_equal m11) in H. cbv [o06 o24 m11] in H. lra. Qed.
Lemma distinct_o07_o08 : o07 <> o08.
Proof. intro H. apply (f_equal m21) in H. cbv [o07 o08 m21] in H. lra. Qed.
Lemma distinct_o07_o09 : o07 <> o09.
Proof. intro H. apply (f_equal m12) in H. cbv [o07 o09 m12] in H. lra. Qed.
Lemma distinct_o07_o10 : o07 <> o10.
Proof. intro H. apply (f_equal m12) in H. cbv [o07 o10 m12] in H. lra. Qed.
Lemma distinct_o07_o11 : o07 <> o11.
Proof. intro H. apply (f_equal m12) in H. cbv [o07 o11 m12] in H. lra. Qed.
Lemma distinct_o07_o12 : o07 <> o12.
Proof. intro H. apply (f_equal m12) in H. cbv [o07 o12 m12] in H. lra. Qed.
Lemma distinct_o07_o13 : o07 <> o13.
Proof. intro H. apply (f_equal m12) in H. cbv [o07 o13 m12] in H. lra. Qed.
Lemma distinct_o07_o14 : o07 <> o14.
Proof. intro H. apply (f_equal m12) in H. cbv [o07 o14 m12] in H. lra. Qed.
Lemma distinct_o07_o15 : o07 <> o15.
Proof. intro H. apply (f_equal m12) in H. cbv [o07 o15 m12] in H. lra. Qed.
Lemma distinct_o07_o16 : o07 <> o16.
Proof. intro H. apply (f_equal m12) in H. cbv [o07 o16 m12] in H. lra. Qed.
Lemma distinct_o07_o17 : o07 <> o17.
Proof. intro H. apply (f_equal m12) in H. cbv [o07 o17 m12] in H. lra. Qed.
Lemma distinct_o07_o18 : o07 <> o18.
Proof. intro H. apply (f_equal m12) in H. cbv [o07 o18 m12] in H. lra. Qed.
Lemma distinct_o07_o19 : o07 <> o19.
Proof. intro H. apply (f_equal m12) in H. cbv [o07 o19 m12] in H. lra. Qed.
Lemma distinct_o07_o20 : o07 <> o20.
Proof. intro H. apply (f_equal m12) in H. cbv [o07 o20 m12] in H. lra. Qed.
Lemma distinct_o07_o21 : o07 <> o21.
Proof. intro H. apply (f_equal m11) in H. cbv [o07 o21 m11] in H. lra. Qed.
Lemma distinct_o07_o22 : o07 <> o22.
Proof. intro H. apply (f_equal m11) in H. cbv [o07 o22 m11] in H. lra. Qed.
Lemma distinct_o07_o23 : o07 <> o23.
Proof. intro H. apply (f_equal m11) in H. cbv [o07 o23 m11] in H. lra. Qed.
Lemma distinct_o07_o24 : o07 <> o24.
Proof. intro H. apply (f_equal m11) in H. cbv [o07 o24 m11] in H. lra. Qed.
Lemma distinct_o08_o09 : o08 <> o09.
Proof. intro H. apply (f_equal m12) in H. cbv [o08 o09 m12] in H. lra. Qed.
Lemma distinct_o08_o10 : o08 <> o10.
Proof. intro H. apply (f_equal m12) in H. cbv [o08 o10 m12] in H. lra. Qed.
Lemma distinct_o08_o11 : o08 <> o11.
Proof. intro H. apply (f_equal m12) in H. cbv [o08 o11 m12] in H. lra. Qed.
Lemma distinct_o08_o12 : o08 <> o12.
Proof. intro H. apply (f_equal m12) in H. cbv [o08 o12 m12] in H. lra. Qed.
Lemma distinct_o08_o13 : o08 <> o13.
Proof. intro H. apply (f_equal m12) in H. cbv [o08 o13 m12] in H. lra. Qed.
Lemma distinct_o08_o14 : o08 <> o14.
Proof. intro H. apply (f_equal m12) in H. cbv [o08 o14 m12] in H. lra. Qed.
Lemma distinct_o08_o15 : o08 <> o15.
Proof. intro H. apply (f_equal m12) in H. cbv [o08 o15 m12] in H. lra. Qed.
Lemma distinct_o08_o16 : o08 <> o16.
Proof. intro H. apply (f_equal m12) in H. cbv [o08 o16 m12] in H. lra. Qed.
Lemma distinct_o08_o17 : o08 <> o17.
Proof. intro H. apply (f_equal m12) in H. cbv [o08 o17 m12] in H. lra. Qed.
Lemma distinct_o08_o18 : o08 <> o18.
Proof. intro H. apply (f_equal m12) in H. cbv [o08 o18 m12] in H. lra. Qed.
Lemma distinct_o08_o19 : o08 <> o19.
Proof. intro H. apply (f_equal m12) in H. cbv [o08 o19 m12] in H. lra. Qed.
Lemma distinct_o08_o20 : o08 <> o20.
Proof. intro H. apply (f_equal m12) in H. cbv [o08 o20 m12] in H. lra. Qed.
Lemma distinct_o08_o21 : o08 <> o21.
Proof. intro H. apply (f_equal m11) in H. cbv [o08 o21 m11] in H. lra. Qed.
Lemma distinct_o08_o22 : o08 <> o22.
Proof. intro H. apply (f_equal m11) in H. cbv [o08 o22 m11] in H. lra. Qed.
Lemma distinct_o08_o23 : o08 <> o23.
Proof. intro H. apply (f_equal m11) in H. cbv [o08 o23 m11] in H. lra. Qed.
Lemma distinct_o08_o24 : o08 <> o24.
Proof. intro H. apply (f_equal m11) in H. cbv [o08 o24 m11] in H. lra. Qed.
Lemma distinct_o09_o10 : o09 <> o10.
Proof. intro H. apply (f_equal m21) in H. cbv [o09 o10 m21] in H. lra. Qed.
Lemma distinct_o09_o11 : o09 <> o11.
Proof. intro H. apply (f_equal m21) in H. cbv [o09 o11 m21] in H. lra. Qed.
Lemma distinct_o09_o12 : o09 <> o12.
Proof. intro H. apply (f_equal m21) in H. cbv [o09 o12 m21] in H. lra. Qed.
Lemma distinct_o09_o13 : o09 <> o13.
Proof. intro H. apply (f_equal m13) in H. cbv [o09 o13 m13] in H. lra. Qed.
Lemma distinct_o09_o14 : o09 <> o14.
Proof. intro H. apply (f_equal m13) in H. cbv [o09 o14 m13] in H. lra. Qed.
Lemma distinct_o09_o15 : o09 <> o15.
Proof. intro H. apply (f_equal m13) in H. cbv [o09 o15 m13] in H. lra. Qed.
Lemma distinct_o09_o16 : o09 <> o16.
Proof. intro H. apply (f_equal m13) in H. cbv [o09 o16 m13] in H. lra. Qed.
Lemma distinct_o09_o17 : o09 <> o17.
Proof. intro H. apply (f_equal m12) in H. cbv [o09 o17 m12] in H. lra. Qed.
Lemma distinct_o09_o18 : o09 <> o18.
Proof. intro H. apply (f_equal m12) in H. cbv [o09 o18 m12] in H. lra. Qed.
Lemma distinct_o09_o19 : o09 <> o19.
Proof. intro H. apply (f_equal m12) in H. cbv [o09 o19 m12] in H. lra. Qed.
Lemma distinct_o09_o20 : o09 <> o20.
Proof. intro H. apply (f_equal m12) in H. cbv [o09 o20 m12] in H. lra. Qed.
Lemma distinct_o09_o21 : o09 <> o21.
Proof. intro H. apply (f_equal m11) in H. cbv [o09 o21 m11] in H. lra. Qed.
Lemma distinct_o09_o22 : o09 <> o22.
Proof. intro H. apply (f_equal m11) in H. cbv [o09 o22 m11] in H. lra. Qed.
Lemma distinct_o09_o23 : o09 <> o23.
Proof. intro H. apply (f_equal m11) in H. cbv [o09 o23 m11] in H. lra. Qed.
Lemma distinct_o09_o24 : o09 <> o24.
Proof. intro H. apply (f_equal m11) in H. cbv [o09 o24 m11] in H. lra. Qed.
Lemma distinct_o10_o11 : o10 <> o11.
Proof. intro H. apply (f_equal m22) in H. cbv [o10 o11 m22] in H. lra. Qed.
Lemma distinct_o10_o12 : o10 <> o12.
Proof. intro H. apply (f_equal m21) in H. cbv [o10 o12 m21] in H. lra. Qed.
Lemma distinct_o10_o13 : o10 <> o13.
Proof. intro H. apply (f_equal m13) in H. cbv [o10 o13 m13] in H. lra. Qed.
Lemma distinct_o10_o14 : o10 <> o14.
Proof. intro H. apply (f_equal m13) in H. cbv [o10 o14 m13] in H. lra. Qed.
Lemma distinct_o10_o15 : o10 <> o15.
Proof. intro H. apply (f_equal m13) in H. cbv [o10 o15 m13] in H. lra. Qed.
Lemma distinct_o10_o16 : o10 <> o16.
Proof. intro H. apply (f_equal m13) in H. cbv [o10 o16 m13] in H. lra. Qed.
Lemma distinct_o10_o17 : o10 <> o17.
Proof. intro H. apply (f_equal m12) in H. cbv [o10 o17 m12] in H. lra. Qed.
Lemma distinct_o10_o18 : o10 <> o18.
Proof. intro H. apply (f_equal m12) in H. cbv [o10 o18 m12] in H. lra. Qed.
Lemma distinct_o10_o19 : o10 <> o19.
Proof. intro H. apply (f_equal m12) in H. cbv [o10 o19 m12] in H. lra. Qed.
Lemma distinct_o10_o20 : o10 <> o20.
Proof. intro H. apply (f_equal m12) in H. cbv [o10 o20 m12] in H. lra. Qed.
Lemma distinct_o10_o21 : o10 <> o21.
Proof. intro H. apply (f_equal m11) in H. cbv [o10 o21 m11] in H. lra. Qed.
Lemma distinct_o10_o22 : o10 <> o22.
Proof. intro H. apply (f_equal m11) in H. cbv [o10 o22 m11] in H. lra. Qed.
Lemma distinct_o10_o23 : o10 <> o23.
Proof. intro H. apply (f_equal m11) in H. cbv [o10 o23 m11] in H. lra. Qed.
Lemma distinct_o10_o24 : o10 <> o24.
Proof. intro H. apply (f_equal m11) in H. cbv [o10 o24 m11] in H. lra. Qed.
Lemma distinct_o11_o12 : o11 <> o12.
Proof. intro H. apply (f_equal m21) in H. cbv [o11 o12 m21] in H. lra. Qed.
Lemma distinct_o11_o13 : o11 <> o13.
Proof. intro H. apply (f_equal m13) in H. cbv [o11 o13 m13] in H. lra. Qed.
Lemma distinct_o11_o14 : o11 <> o14.
Proof. intro H. apply (f_equal m13) in H. cbv [o11 o14 m13] in H. lra. Qed.
Lemma distinct_o11_o15 : o11 <> o15.
Proof. intro H. apply (f_equal m13) in H. cbv [o11 o15 m13] in H. lra. Qed.
Lemma distinct_o11_o16 : o11 <> o16.
Proof. intro H. apply (f_equal m13) in H. cbv [o11 o16 m13] in H. lra. Qed.
Lemma distinct_o11_o17 : o11 <> o17.
Proof. intro H. apply (f_equal m12) in H. cbv [o11 o17 m12] in H. lra. Qed.
Lemma distinct_o11_o18 : o11 <> o18.
Proof. intro H. apply (f_equal m12) in H. cbv [o11 o18 m12] in H. lra. Qed.
Lemma distinct_o11_o19 : o11 <> o19.
Proof. intro H. apply (f_equal m12) in H. cbv [o11 o19 m12] in H. lra. Qed.
Lemma distinct_o11_o20 : o11 <> o20.
Proof. intro H. apply (f_equal m12) in H. cbv [o11 o20 m12] in H. lra. Qed.
Lemma distinct_o11_o21 : o11 <> o21.
Proof. intro H. apply (f_equal m11) in H. cbv [o11 o21 m11] in H. lra. Qed.
Lemma distinct_o11_o22 : o11 <> o22.
Proof. intro H. apply (f_equal m11) in H. cbv [o11 o22 m11] in H. lra. Qed.
Lemma distinct_o11_o23 : o11 <> o23.
Proof. intro H. apply (f_equal m11) in H. cbv [o11 o23 m11] in H. lra. Qed.
Lemma distinct_o11_o24 : o11 <> o24.
Proof. intro H. apply (f_equal m11) in H. cbv [o11 o24 m11] in H. lra. Qed.
Lemma distinct_o12_o13 : o12 <> o13.
Proof. intro H. apply (f_equal m13) in H. cbv [o12 o13 m13] in H. lra. Qed.
Lemma distinct_o12_o14 : o12 <> o14.
Proof. intro H. apply (f_equal m13) in H. cbv [o12 o14 m13] in H. lra. Qed.
Lemma distinct_o12_o15 : o12 <> o15.
Proof. intro H. apply (f_equal m13) in H. cbv [o12 o15 m13] in H. lra. Qed.
Lemma distinct_o12_o16 : o12 <> o16.
Proof. intro H. apply (f_equal m13) in H. cbv [o12 o16 m13] in H. lra. Qed.
Lemma distinct_o12_o17 : o12 <> o17.
Proof. intro H. apply (f_equal m12) in H. cbv [o12 o17 m12] in H. lra. Qed.
Lemma distinct_o12_o18 : o12 <> o18.
Proof. intro H. apply (f_equal m12) in H. cbv [o12 o18 m12] in H. lra. Qed.
Lemma distinct_o12_o19 : o12 <> o19.
Proof. intro H. apply (f_equal m12) in H. cbv [o12 o19 m12] in H. lra. Qed.
Lemma distinct_o12_o20 : o12 <> o20.
Proof. intro H. apply (f_equal m12) in H. cbv [o12 o20 m12] in H. lra. Qed.
Lemma distinct_o12_o21 : o12 <> o21.
Proof. intro H. apply (f_equal m11) in H. cbv [o12 o21 m11] in H. lra. Qed.
Lemma distinct_o12_o22 : o12 <> o22.
Proof. intro H. apply (f_equal m11) in H. cbv [o12 o22 m11] in H. lra. Qed.
Lemma distinct_o12_o23 : o12 <> o23.
Proof. intro H. apply (f_equal m11) in H. cbv [o12 o23 m11] in H. lra. Qed.
Lemma distinct_o12_o24 : o12 <> o24.
Proof. intro H. apply (f_equal m11) in H. cbv [o12 o24 m11] in H. lra. Qed.
Lemma distinct_o13_o14 : o13 <> o14.
Proof. intro H. apply (f_equal m21) in H. cbv [o13 o14 m21] in H. lra. Qed.
Lemma distinct_o13_o15 : o13 <> o15.
Proof. intro H. apply (f_equal m21) in H. cbv [o13 o15 m21] in H. lra. Qed.
Lemma distinct_o13_o16 : o13 <> o16.
Proof. intro H. apply (f_equal m21) in H. cbv [o13 o16 m21] in H. lra. Qed.
Lemma distinct_o13_o17 : o13 <> o17.
Proof. intro H. apply (f_equal m12) in H. cbv [o13 o17 m12] in H. lra. Qed.
Lemma distinct_o13_o18 : o13 <> o18.
Proof. intro H. apply (f_equal m12) in H. cbv [o13 o18 m12] in H. lra. Qed.
Lemma distinct_o13_o19 : o13 <> o19.
Proof. intro H. apply (f_equal m12) in H. cbv [o13 o19 m12] in H. lra. Qed.
Lemma distinct_o13_o20 : o13 <> o20.
Proof. intro H. apply (f_equal m12) in H. cbv [o13 o20 m12] in H. lra. Qed.
Lemma distinct_o13_o21 : o13 <> o21.
Proof. intro H. apply (f_equal m11) in H. cbv [o13 o21 m11] in H. lra. Qed.
Lemma distinct_o13_o22 : o13 <> o22.
Proof. intro H. apply (f_equal m11) in H. cbv [o13 o22 m11] in H. lra. Qed.
Lemma distinct_o13_o23 : o13 <> o23.
Proof. intro H. apply (f_equal m11) in H. cbv [o13 o23 m11] in H. lra. Qed.
Lemma distinct_o13_o24 : o13 <> o24.
Proof. intro H. apply (f_equal m11) in H. cbv [o13 o24 m11] in H. lra. Qed.
Lemma distinct_o14_o15 : o14 <> o15.
Proof. intro H. apply (f_equal m22) in H. cbv [o14 o15 m22] in H. lra. Qed.
Lemma distinct_o14_o16 : o14 <> o16.
Proof. intro H. apply (f_equal m21) in H. cbv [o14 o16 m21] in H. lra. Qed.
Lemma distinct_o14_o17 : o14 <> o17.
Proof. intro H. apply (f_equal m12) in H. cbv [o14 o17 m12] in H. lra. Qed.
Lemma distinct_o14_o18 : o14 <> o18.
Proof. intro H. apply (f_equal m12) in H. cbv [o14 o18 m12] in H. lra. Qed.
Lemma distinct_o14_o19 : o14 <> o19.
Proof. intro H. apply (f_equal m12) in H. cbv [o14 o19 m12] in H. lra. Qed.
Lemma distinct_o14_o20 : o14 <> o20.
Proof. intro H. apply (f_equal m12) in H. cbv [o14 o20 m12] in H. lra. Qed.
Lemma distinct_o14_o21 : o14 <> o21.
Proof. intro H. apply (f_equal m11) in H. cbv [o14 o21 m11] in H. lra. Qed.
Lemma distinct_o14_o22 : o14 <> o22.
Proof. intro H. apply (f_equal m11) in H. cbv [o14 o22 m11] in H. lra. Qed.
Lemma distinct_o14_o23 : o14 <> o23.
Proof. intro H. apply (f_equal m11) in H. cbv [o14 o23 m11] in H. lra. Qed.
Lemma distinct_o14_o24 : o14 <> o24.
Proof. intro H. apply (f_equal m11) in H. cbv [o14 o24 m11] in H. lra. Qed.
Lemma distinct_o15_o16 : o15 <> o16.
Proof. intro H. apply (f_equal m21) in H. cbv [o15 o16 m21] in H. lra. Qed.
Lemma distinct_o15_o17 : o15 <> o17.
Proof. intro H. apply (f_equal m12) in H. cbv [o15 o17 m12] in H. lra. Qed.
Lemma distinct_o15_o18 : o15 <> o18.
Proof. intro H. apply (f_equal m12) in H. cbv [o15 o18 m12] in H. lra. Qed.
Lemma distinct_o15_o19 : o15 <> o19.
Proof. intro H. apply (f_equal m12) in H. cbv [o15 o19 m12] in H. lra. Qed.
Lemma distinct_o15_o20 : o15 <> o20.
Proof. intro H. apply (f_equal m12) in H. cbv [o15 o20 m12] in H. lra. Qed.
Lemma distinct_o15_o21 : o15 <> o21.
Proof. intro H. apply (f_equal m11) in H. cbv [o15 o21 m11] in H. lra. Qed.
Lemma distinct_o15_o22 : o15 <> o22.
Proof. intro H. apply (f_equal m11) in H. cbv [o15 o22 m11] in H. lra. Qed.
Lemma distinct_o15_o23 : o15 <> o23.
Proof. intro H. apply (f_equal m11) in H. cbv [o15 o23 m11] in H. lra. Qed.
Lemma distinct_o15_o24 : o15 <> o24.
Proof. intro H. apply (f_equal m11) in H. cbv [o15 o24 m11] in H. lra. Qed.
Lemma distinct_o16_o17 : o16 <> o17.
Proof. intro H. apply (f_equal m12) in H. cbv [o16 o17 m12] in H. lra. Qed.
Lemma distinct_o16_o18 : o16 <> o18.
Proof. intro H. apply (f_equal m12) in H. cbv [o16 o18 m12] in H. lra. Qed.
Lemma distinct_o16_o19 : o16 <> o19.
Proof. intro H. apply (f_equal m12) in H. cbv [o16 o19 m12] in H. lra. Qed.
Lemma distinct_o16_o20 : o16 <> o20.
Proof. intro H. apply (f_equal m12) in H. cbv [o16 o20 m12] in H. lra. Qed.
Lemma distinct_o16_o21 : o16 <> o21.
Proof. intro H. apply (f_equal m11) in H. cbv [o16 o21 m11] in H. lra. Qed.
Lemma distinct_o16_o22 : o16 <> o22.
Proof. intro H. apply (f_equal m11) in H. cbv [o16 o22 m11] in H. lra. Qed.
Lemma distinct_o16_o23 : o16 <> o23.
Proof. intro H. apply (f_equal m11) in H. cbv [o16 o23 m11] in H. lra. Qed.
Lemma distinct_o16_o24 : o16 <> o24.
Proof. intro H. apply (f_equal m11) in H. cbv [o16 o24 m11] in H. lra. Qed.
Lemma distinct_o17_o18 : o17 <> o18.
Proof. intro H. apply (f_equal m21) in H. cbv [o17 o18 m21] in H. lra. Qed.
Lemma distinct_o17_o19 : o17 <> o19.
Proof. intro H. apply (f_equal m21) in H. cbv [o17 o19 m21] in H. lra. Qed.
Lemma distinct_o17_o20 : o17 <> o20.
Proof. intro H. apply (f_equal m21) in H. cbv [o17 o20 m21] in H. lra. Qed.
Lemma distinct_o17_o21 : o17 <> o21.
Proof. intro H. apply (f_equal m11) in H. cbv [o17 o21 m11] in H. lra. Qed.
Lemma distinct_o17_o22 : o17 <> o22.
Proof. intro H. apply (f_equal m11) in H. cbv [o17 o22 m11] in H. lra. Qed.
Lemma distinct_o17_o23 : o17 <> o23.
Proof. intro H. apply (f_equal m11) in H. cbv [o17 o23 m11] in H. lra. Qed.
Lemma distinct_o17_o24 : o17 <> o24.
Proof. intro H. apply (f_equal m11) in H. cbv [o17 o24 m11] in H. lra. Qed.
Lemma distinct_o18_o19 : o18 <> o19.
Proof. intro H. apply (f_equal m23) in H. cbv [o18 o19 m23] in H. lra. Qed.
Lemma distinct_o18_o20 : o18 <> o20.
Proof. intro H. apply (f_equal m21) in H. cbv [o18 o20 m21] in H. lra. Qed.
Lemma distinct_o18_o21 : o18 <> o21.
Proof. intro H. apply (f_equal m11) in H. cbv [o18 o21 m11] in H. lra. Qed.
Lemma distinct_o18_o22 : o18 <> o22.
Proof. intro H. apply (f_equal m11) in H. cbv [o18 o22 m11] in H. lra. Qed.
Lemma distinct_o18_o23 : o18 <> o23.
Proof. intro H. apply (f_equal m11) in H. cbv [o18 o23 m11] in H. lra. Qed.
Lemma distinct_o18_o24 : o18 <> o24.
Proof. intro H. apply (f_equal m11) in H. cbv [o18 o24 m11] in H. lra. Qed.
Lemma distinct_o19_o20 : o19 <> o20.
Proof. intro H. apply (f_equal m21) in H. cbv [o19 o20 m21] in H. lra. Qed.
Lemma distinct_o19_o21 : o19 <> o21.
Proof. intro H. apply (f_equal m11) in H. cbv [o19 o21 m11] in H. lra. Qed.
Lemma distinct_o19_o22 : o19 <> o22.
Proof. intro H. apply (f_equal m11) in H. cbv [o19 o22 m11] in H. lra. Qed.
Lemma distinct_o19_o23 : o19 <> o23.
Proof. intro H. apply (f_equal m11) in H. cbv [o19 o23 m11] in H. lra. Qed.
Lemma distinct_o19_o24 : o19 <> o24.
Proof. intro H. apply (f_equal m11) in H. cbv [o19 o24 m11] in H. lra. Qed.
Lemma distinct_o20_o21 : o20 <> o21.
Proof. intro H. apply (f_equal m11) in H. cbv [o20 o21 m11] in H. lra. Qed.
Lemma distinct_o20_o22 : o20 <> o22.
Proof. intro H. apply (f_equal m11) in H. cbv [o20 o22 m11] in H. lra. Qed.
Lemma distinct_o20_o23 : o20 <> o23.
Proof. intro H. apply (f_equal m11) in H. cbv [o20 o23 m11] in H. lra. Qed.
Lemma distinct_o20_o24 : o20 <> o24.
Proof. intro H. apply (f_equal m11) in H. cbv [o20 o24 m11] in H. lra. Qed.
Lemma distinct_o21_o22 : o21 <> o22.
Proof. intro H. apply (f_equal m22) in H. cbv [o21 o22 m22] in H. lra. Qed.
Lemma distinct_o21_o23 : o21 <> o23.
Proof. intro H. apply (f_equal m22) in H. cbv [o21 o23 m22] in H. lra. Qed.
Lemma distinct_o21_o24 : o21 <> o24.
Proof. intro H. apply (f_equal m22) in H. cbv [o21 o24 m22] in H. lra. Qed.
Lemma distinct_o22_o23 : o22 <> o23.
Proof. intro H. apply (f_equal m23) in H. cbv [o22 o23 m23] in H. lra. Qed.
Lemma distinct_o22_o24 : o22 <> o24.
Proof. intro H. apply (f_equal m22) in H. cbv [o22 o24 m22] in H. lra. Qed.
Lemma distinct_o23_o24 : o23 <> o24.
Proof. intro H. apply (f_equal m22) in H. cbv [o23 o24 m22] in H. lra. Qed.
Theorem orientations_distinct : NoDup orientations.
Proof.
  unfold orientations.
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o01_o02 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o03 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o04 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o05 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o06 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o07 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o08 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o09 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o10 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o11 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o12 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o13 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o02_o03 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o04 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o05 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o06 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o07 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o08 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o09 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o10 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o11 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o12 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o13 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o03_o04 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o05 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o06 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o07 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o08 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o09 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o10 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o11 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o12 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o13 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o04_o05 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o06 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o07 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o08 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o09 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o10 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o11 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o12 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o13 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o05_o06 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o07 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o08 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o09 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o10 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o11 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o12 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o13 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o06_o07 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o08 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o09 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o10 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o11 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o12 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o13 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o07_o08 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o09 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o10 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o11 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o12 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o13 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o08_o09 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o10 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o11 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o12 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o13 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o09_o10 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o11 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o12 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o13 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o10_o11 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o12 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o13 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o11_o12 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o11_o13 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o11_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o11_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o11_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o11_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o11_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o11_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o11_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o11_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o11_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o11_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o11_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o12_o13 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o12_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o12_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o12_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o12_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o12_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o12_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o12_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o12_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o12_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o12_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o12_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o13_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o13_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o13_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o13_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o13_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o13_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o13_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o13_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o13_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o13_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o13_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o14_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o14_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o14_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o14_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o14_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o14_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o14_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o14_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o14_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o14_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o15_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o15_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o15_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o15_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o15_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o15_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o15_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o15_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o15_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o16_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o16_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o16_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o16_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o16_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o16_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o16_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o16_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o17_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o17_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o17_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o17_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o17_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o17_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o17_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o18_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o18_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o18_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o18_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o18_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o18_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o19_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o19_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o19_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o19_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o19_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o20_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o20_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o20_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o20_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o21_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o21_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o21_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o22_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o22_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o23_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H. }
  apply NoDup_nil.
Qed.

(* encodings: each orientation's quaternion and axis-angle pair. *)
Lemma quaternion_o01 : qmat (0) (0) (0) (1) = o01.
Proof.
  apply mat_eq; cbv [qmat o01 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
Qed.
Lemma axis_angle_o01 : rodrigues (0) (0) (1) (cos (deg 180)) (sin (deg 180)) = o01.
Proof.
  rewrite cos_deg_180, sin_deg_180. apply mat_eq; cbv [rodrigues madd mscale cross mmul ident o01 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
Qed.
Lemma quaternion_o02 : qmat (0) (0) (sqrt(2)/2) (-sqrt(2)/2) = o02.
Proof.
  apply mat_eq; cbv [qmat o02 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (-1) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
Qed.
Lemma axis_angle_o02 : rodrigues (0) (sqrt(2)/2) (-sqrt(2)/2) (cos (deg 180)) (sin (deg 180)) = o02.
Proof.
  rewrite cos_deg_180, sin_deg_180. apply mat_eq; cbv [rodrigues madd mscale cross mmul ident o02 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (-1) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
Qed.
Lemma quaternion_o03 : qmat (0) (0) (sqrt(2)/2) (sqrt(2)/2) = o03.
Proof.
  apply mat_eq; cbv [qmat o03 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (-1) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (1/2) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
Qed.
Lemma axis_angle_o03 : rodrigues (0) (sqrt(2)/2) (sqrt(2)/2) (cos (deg 180)) (sin (deg 180)) = o03.
Proof.
  rewrite cos_deg_180, sin_deg_180. apply mat_eq; cbv [rodrigues madd mscale cross mmul ident o03 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (-1) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (1/2) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
Qed.
Lemma quaternion_o04 : qmat (0) (0) (1) (0) = o04.
Proof.
  apply mat_eq; cbv [qmat o04 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
Qed.
Lemma axis_angle_o04 : rodrigues (0) (1) (0) (cos (deg 180)) (sin (deg 180)) = o04.
Proof.
  rewrite cos_deg_180, sin_deg_180. apply mat_eq; cbv [rodrigues madd mscale cross mmul ident o04 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
Qed.
Lemma quaternion_o05 : qmat (0) (sqrt(2)/2) (-sqrt(2)/2) (0) = o05.
Proof.
  apply mat_eq; cbv [qmat o05 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1) (0)). lra.
Qed.
Lemma axis_angle_o05 : rodrigues (sqrt(2)/2) (-sqrt(2)/2) (0) (cos (deg 180)) (sin (deg 180)) = o05.
Proof.
  rewrite cos_deg_180, sin_deg_180. apply mat_eq; cbv [rodrigues madd mscale cross mmul ident o05 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1) (0)). lra.
Qed.
Lemma quaternion_o06 : qmat (1/2) (1/2) (-1/2) (1/2) = o06.
Proof.
  apply mat_eq; cbv [qmat o06 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
Qed.
Lemma axis_angle_o06 : rodrigues (sqrt(3)/3) (-sqrt(3)/3) (sqrt(3)/3) (cos (deg 120)) (sin (deg 120)) = o06.
Proof.
  rewrite cos_deg_120, sin_deg_120. apply mat_eq; cbv [rodrigues madd mscale cross mmul ident o06 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (1/3)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
Qed.
Lemma quaternion_o07 : qmat (1/2) (-1/2) (1/2) (1/2) = o07.
Proof.
  apply mat_eq; cbv [qmat o07 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
Qed.
Lemma axis_angle_o07 : rodrigues (-sqrt(3)/3) (sqrt(3)/3) (sqrt(3)/3) (cos (deg 120)) (sin (deg 120)) = o07.
Proof.
  rewrite cos_deg_120, sin_deg_120. apply mat_eq; cbv [rodrigues madd mscale cross mmul ident o07 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (1/3)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
Qed.
Lemma quaternion_o08 : qmat (sqrt(2)/2) (0) (0) (sqrt(2)/2) = o08.
Proof.
  apply mat_eq; cbv [qmat o08 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (1/2) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
Qed.
Lemma axis_angle_o08 : rodrigues (0) (0) (1) (cos (deg 90)) (sin (deg 90)) = o08.
Proof.
  rewrite cos_deg_90, sin_deg_90. apply mat_eq; cbv [rodrigues madd mscale cross mmul ident o08 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
Qed.
Lemma quaternion_o09 : qmat (1/2) (1/2) (-1/2) (-1/2) = o09.
Proof.
  apply mat_eq; cbv [qmat o09 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
Qed.
Lemma axis_angle_o09 : rodrigues (sqrt(3)/3) (-sqrt(3)/3) (-sqrt(3)/3) (cos (deg 120)) (sin (deg 120)) = o09.
Proof.
  rewrite cos_deg_120, sin_deg_120. apply mat_eq; cbv [rodrigues madd mscale cross mmul ident o09 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (1/3)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
Qed.
Lemma quaternion_o10 : qmat (0) (sqrt(2)/2) (0) (-sqrt(2)/2) = o10.
Proof.
  apply mat_eq; cbv [qmat o10 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
Qed.
Lemma axis_angle_o10 : rodrigues (sqrt(2)/2) (0) (-sqrt(2)/2) (cos (deg 180)) (sin (deg 180)) = o10.
Proof.
  rewrite cos_deg_180, sin_deg_180. apply mat_eq; cbv [rodrigues madd mscale cross mmul ident o10 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
Qed.
Lemma quaternion_o11 : qmat (sqrt(2)/2) (0) (-sqrt(2)/2) (0) = o11.
Proof.
  apply mat_eq; cbv [qmat o11 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
Qed.
Lemma axis_angle_o11 : rodrigues (0) (-1) (0) (cos (deg 90)) (sin (deg 90)) = o11.
Proof.
  rewrite cos_deg_90, sin_deg_90. apply mat_eq; cbv [rodrigues madd mscale cross mmul ident o11 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
Qed.
Lemma quaternion_o12 : qmat (1/2) (-1/2) (-1/2) (1/2) = o12.
Proof.
  apply mat_eq; cbv [qmat o12 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
Qed.
Lemma axis_angle_o12 : rodrigues (-sqrt(3)/3) (-sqrt(3)/3) (sqrt(3)/3) (cos (deg 120)) (sin (deg 120)) = o12.
Proof.
  rewrite cos_deg_120, sin_deg_120. apply mat_eq; cbv [rodrigues madd mscale cross mmul ident o12 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (1/3)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
Qed.
Lemma quaternion_o13 : qmat (1/2) (-1/2) (1/2) (-1/2) = o13.
Proof.
  apply mat_eq; cbv [qmat o13 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
Qed.
Lemma axis_angle_o13 : rodrigues (-sqrt(3)/3) (sqrt(3)/3) (-sqrt(3)/3) (cos (deg 120)) (sin (deg 120)) = o13.
Proof.
  rewrite cos_deg_120, sin_deg_120. apply mat_eq; cbv [rodrigues madd mscale cross mmul ident o13 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (1/3)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
Qed.
Lemma quaternion_o14 : qmat (0) (sqrt(2)/2) (0) (sqrt(2)/2) = o14.
Proof.
  apply mat_eq; cbv [qmat o14 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
Qed.
Lemma axis_angle_o14 : rodrigues (sqrt(2)/2) (0) (sqrt(2)/2) (cos (deg 180)) (sin (deg 180)) = o14.
Proof.
  rewrite cos_deg_180, sin_deg_180. apply mat_eq; cbv [rodrigues madd mscale cross mmul ident o14 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
Qed.
Lemma quaternion_o15 : qmat (sqrt(2)/2) (0) (sqrt(2)/2) (0) = o15.
Proof.
  apply mat_eq; cbv [qmat o15 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
Qed.
Lemma axis_angle_o15 : rodrigues (0) (1) (0) (cos (deg 90)) (sin (deg 90)) = o15.
Proof.
  rewrite cos_deg_90, sin_deg_90. apply mat_eq; cbv [rodrigues madd mscale cross mmul ident o15 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
Qed.
Lemma quaternion_o16 : qmat (1/2) (1/2) (1/2) (1/2) = o16.
Proof.
  apply mat_eq; cbv [qmat o16 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
Qed.
Lemma axis_angle_o16 : rodrigues (sqrt(3)/3) (sqrt(3)/3) (sqrt(3)/3) (cos (deg 120)) (sin (deg 120)) = o16.
Proof.
  rewrite cos_deg_120, sin_deg_120. apply mat_eq; cbv [rodrigues madd mscale cross mmul ident o16 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (1/3)). lra.
  - apply (by_radicals _ _ (0) (1/3)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (1/3)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
Qed.
Lemma quaternion_o17 : qmat (sqrt(2)/2) (0) (0) (-sqrt(2)/2) = o17.
Proof.
  apply mat_eq; cbv [qmat o17 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
Qed.
Lemma axis_angle_o17 : rodrigues (0) (0) (-1) (cos (deg 90)) (sin (deg 90)) = o17.
Proof.
  rewrite cos_deg_90, sin_deg_90. apply mat_eq; cbv [rodrigues madd mscale cross mmul ident o17 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
Qed.
Lemma quaternion_o18 : qmat (1/2) (1/2) (1/2) (-1/2) = o18.
Proof.
  apply mat_eq; cbv [qmat o18 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
Qed.
Lemma axis_angle_o18 : rodrigues (sqrt(3)/3) (sqrt(3)/3) (-sqrt(3)/3) (cos (deg 120)) (sin (deg 120)) = o18.
Proof.
  rewrite cos_deg_120, sin_deg_120. apply mat_eq; cbv [rodrigues madd mscale cross mmul ident o18 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (1/3)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
Qed.
Lemma quaternion_o19 : qmat (1/2) (-1/2) (-1/2) (-1/2) = o19.
Proof.
  apply mat_eq; cbv [qmat o19 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
Qed.
Lemma axis_angle_o19 : rodrigues (-sqrt(3)/3) (-sqrt(3)/3) (-sqrt(3)/3) (cos (deg 120)) (sin (deg 120)) = o19.
Proof.
  rewrite cos_deg_120, sin_deg_120. apply mat_eq; cbv [rodrigues madd mscale cross mmul ident o19 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (1/3)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
  - apply (by_radicals _ _ (0) (1/3)). lra.
  - apply (by_radicals _ _ (0) (1/3)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (-1/3)). lra.
Qed.
Lemma quaternion_o20 : qmat (0) (sqrt(2)/2) (sqrt(2)/2) (0) = o20.
Proof.
  apply mat_eq; cbv [qmat o20 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (1/2) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1) (0)). lra.
Qed.
Lemma axis_angle_o20 : rodrigues (sqrt(2)/2) (sqrt(2)/2) (0) (cos (deg 180)) (sin (deg 180)) = o20.
Proof.
  rewrite cos_deg_180, sin_deg_180. apply mat_eq; cbv [rodrigues madd mscale cross mmul ident o20 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (1/2) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1) (0)). lra.
Qed.
Lemma quaternion_o21 : qmat (0) (1) (0) (0) = o21.
Proof.
  apply mat_eq; cbv [qmat o21 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
Qed.
Lemma axis_angle_o21 : rodrigues (1) (0) (0) (cos (deg 180)) (sin (deg 180)) = o21.
Proof.
  rewrite cos_deg_180, sin_deg_180. apply mat_eq; cbv [rodrigues madd mscale cross mmul ident o21 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
Qed.
Lemma quaternion_o22 : qmat (sqrt(2)/2) (sqrt(2)/2) (0) (0) = o22.
Proof.
  apply mat_eq; cbv [qmat o22 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (1/2) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
Qed.
Lemma axis_angle_o22 : rodrigues (1) (0) (0) (cos (deg 90)) (sin (deg 90)) = o22.
Proof.
  rewrite cos_deg_90, sin_deg_90. apply mat_eq; cbv [rodrigues madd mscale cross mmul ident o22 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
Qed.
Lemma quaternion_o23 : qmat (sqrt(2)/2) (-sqrt(2)/2) (0) (0) = o23.
Proof.
  apply mat_eq; cbv [qmat o23 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (1/2) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
  - apply (by_radicals _ _ (-1/2) (0)). lra.
Qed.
Lemma axis_angle_o23 : rodrigues (-1) (0) (0) (cos (deg 90)) (sin (deg 90)) = o23.
Proof.
  rewrite cos_deg_90, sin_deg_90. apply mat_eq; cbv [rodrigues madd mscale cross mmul ident o23 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
Qed.
Lemma quaternion_o24 : qmat (1) (0) (0) (0) = o24.
Proof.
  apply mat_eq; cbv [qmat o24 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
Qed.
Lemma axis_angle_o24 : rodrigues (1) (0) (0) (cos (deg 0)) (sin (deg 0)) = o24.
Proof.
  rewrite cos_deg_0, sin_deg_0. apply mat_eq; cbv [rodrigues madd mscale cross mmul ident o24 m11 m12 m13 m21 m22 m23 m31 m32 m33].
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
  - apply (by_radicals _ _ (0) (0)). lra.
Qed.

(* group: the composition table (each product of two orientations is the tabulated one),
   and every inverse (the transpose, by orthogonality) is among them. *)
Definition zo01 : zmat := ZMat (-1) (0) (0) (0) (-1) (0) (0) (0) (1).
Definition zo02 : zmat := ZMat (-1) (0) (0) (0) (0) (-1) (0) (-1) (0).
Definition zo03 : zmat := ZMat (-1) (0) (0) (0) (0) (1) (0) (1) (0).
Definition zo04 : zmat := ZMat (-1) (0) (0) (0) (1) (0) (0) (0) (-1).
Definition zo05 : zmat := ZMat (0) (-1) (0) (-1) (0) (0) (0) (0) (-1).
Definition zo06 : zmat := ZMat (0) (-1) (0) (0) (0) (-1) (1) (0) (0).
Definition zo07 : zmat := ZMat (0) (-1) (0) (0) (0) (1) (-1) (0) (0).
Definition zo08 : zmat := ZMat (0) (-1) (0) (1) (0) (0) (0) (0) (1).
Definition zo09 : zmat := ZMat (0) (0) (-1) (-1) (0) (0) (0) (1) (0).
Definition zo10 : zmat := ZMat (0) (0) (-1) (0) (-1) (0) (-1) (0) (0).
Definition zo11 : zmat := ZMat (0) (0) (-1) (0) (1) (0) (1) (0) (0).
Definition zo12 : zmat := ZMat (0) (0) (-1) (1) (0) (0) (0) (-1) (0).
Definition zo13 : zmat := ZMat (0) (0) (1) (-1) (0) (0) (0) (-1) (0).
Definition zo14 : zmat := ZMat (0) (0) (1) (0) (-1) (0) (1) (0) (0).
Definition zo15 : zmat := ZMat (0) (0) (1) (0) (1) (0) (-1) (0) (0).
Definition zo16 : zmat := ZMat (0) (0) (1) (1) (0) (0) (0) (1) (0).
Definition zo17 : zmat := ZMat (0) (1) (0) (-1) (0) (0) (0) (0) (1).
Definition zo18 : zmat := ZMat (0) (1) (0) (0) (0) (-1) (-1) (0) (0).
Definition zo19 : zmat := ZMat (0) (1) (0) (0) (0) (1) (1) (0) (0).
Definition zo20 : zmat := ZMat (0) (1) (0) (1) (0) (0) (0) (0) (-1).
Definition zo21 : zmat := ZMat (1) (0) (0) (0) (-1) (0) (0) (0) (-1).
Definition zo22 : zmat := ZMat (1) (0) (0) (0) (0) (-1) (0) (1) (0).
Definition zo23 : zmat := ZMat (1) (0) (0) (0) (0) (1) (0) (-1) (0).
Definition zo24 : zmat := ZMat (1) (0) (0) (0) (1) (0) (0) (0) (1).
Lemma product_o01_o01 : mmul o01 o01 = o24.
Proof. exact (product_by_z zo01 zo01 zo24 eq_refl). Qed.
Lemma product_o01_o02 : mmul o01 o02 = o23.
Proof. exact (product_by_z zo01 zo02 zo23 eq_refl). Qed.
Lemma product_o01_o03 : mmul o01 o03 = o22.
Proof. exact (product_by_z zo01 zo03 zo22 eq_refl). Qed.
Lemma product_o01_o04 : mmul o01 o04 = o21.
Proof. exact (product_by_z zo01 zo04 zo21 eq_refl). Qed.
Lemma product_o01_o05 : mmul o01 o05 = o20.
Proof. exact (product_by_z zo01 zo05 zo20 eq_refl). Qed.
Lemma product_o01_o06 : mmul o01 o06 = o19.
Proof. exact (product_by_z zo01 zo06 zo19 eq_refl). Qed.
Lemma product_o01_o07 : mmul o01 o07 = o18.
Proof. exact (product_by_z zo01 zo07 zo18 eq_refl). Qed.
Lemma product_o01_o08 : mmul o01 o08 = o17.
Proof. exact (product_by_z zo01 zo08 zo17 eq_refl). Qed.
Lemma product_o01_o09 : mmul o01 o09 = o16.
Proof. exact (product_by_z zo01 zo09 zo16 eq_refl). Qed.
Lemma product_o01_o10 : mmul o01 o10 = o15.
Proof. exact (product_by_z zo01 zo10 zo15 eq_refl). Qed.
Lemma product_o01_o11 : mmul o01 o11 = o14.
Proof. exact (product_by_z zo01 zo11 zo14 eq_refl). Qed.
Lemma product_o01_o12 : mmul o01 o12 = o13.
Proof. exact (product_by_z zo01 zo12 zo13 eq_refl). Qed.
Lemma product_o01_o13 : mmul o01 o13 = o12.
Proof. exact (product_by_z zo01 zo13 zo12 eq_refl). Qed.
Lemma product_o01_o14 : mmul o01 o14 = o11.
Proof. exact (product_by_z zo01 zo14 zo11 eq_refl). Qed.
Lemma product_o01_o15 : mmul o01 o15 = o10.
Proof. exact (product_by_z zo01 zo15 zo10 eq_refl). Qed.
Lemma product_o01_o16 : mmul o01 o16 = o09.
Proof. exact (product_by_z zo01 zo16 zo09 eq_refl). Qed.
Lemma product_o01_o17 : mmul o01 o17 = o08.
Proof. exact (product_by_z zo01 zo17 zo08 eq_refl). Qed.
Lemma product_o01_o18 : mmul o01 o18 = o07.
Proof. exact (product_by_z zo01 zo18 zo07 eq_refl). Qed.
Lemma product_o01_o19 : mmul o01 o19 = o06.
Proof. exact (product_by_z zo01 zo19 zo06 eq_refl). Qed.
Lemma product_o01_o20 : mmul o01 o20 = o05.
Proof. exact (product_by_z zo01 zo20 zo05 eq_refl). Qed.
Lemma product_o01_o21 : mmul o01 o21 = o04.
Proof. exact (product_by_z zo01 zo21 zo04 eq_refl). Qed.
Lemma product_o01_o22 : mmul o01 o22 = o03.
Proof. exact (product_by_z zo01 zo22 zo03 eq_refl). Qed.
Lemma product_o01_o23 : mmul o01 o23 = o02.
Proof. exact (product_by_z zo01 zo23 zo02 eq_refl). Qed.
Lemma product_o01_o24 : mmul o01 o24 = o01.
Proof. exact (product_by_z zo01 zo24 zo01 eq_refl). Qed.
Lemma product_o02_o01 : mmul o02 o01 = o22.
Proof. exact (product_by_z zo02 zo01 zo22 eq_refl). Qed.
Lemma product_o02_o02 : mmul o02 o02 = o24.
Proof. exact (product_by_z zo02 zo02 zo24 eq_refl). Qed.
Lemma product_o02_o03 : mmul o02 o03 = o21.
Proof. exact (product_by_z zo02 zo03 zo21 eq_refl). Qed.
Lemma product_o02_o04 : mmul o02 o04 = o23.
Proof. exact (product_by_z zo02 zo04 zo23 eq_refl). Qed.
Lemma product_o02_o05 : mmul o02 o05 = o19.
Proof. exact (product_by_z zo02 zo05 zo19 eq_refl). Qed.
Lemma product_o02_o06 : mmul o02 o06 = o17.
Proof. exact (product_by_z zo02 zo06 zo17 eq_refl). Qed.
Lemma product_o02_o07 : mmul o02 o07 = o20.
Proof. exact (product_by_z zo02 zo07 zo20 eq_refl). Qed.
Lemma product_o02_o08 : mmul o02 o08 = o18.
Proof. exact (product_by_z zo02 zo08 zo18 eq_refl). Qed.
Lemma product_o02_o09 : mmul o02 o09 = o14.
Proof. exact (product_by_z zo02 zo09 zo14 eq_refl). Qed.
Lemma product_o02_o10 : mmul o02 o10 = o16.
Proof. exact (product_by_z zo02 zo10 zo16 eq_refl). Qed.
Lemma product_o02_o11 : mmul o02 o11 = o13.
Proof. exact (product_by_z zo02 zo11 zo13 eq_refl). Qed.
Lemma product_o02_o12 : mmul o02 o12 = o15.
Proof. exact (product_by_z zo02 zo12 zo15 eq_refl). Qed.
Lemma product_o02_o13 : mmul o02 o13 = o11.
Proof. exact (product_by_z zo02 zo13 zo11 eq_refl). Qed.
Lemma product_o02_o14 : mmul o02 o14 = o09.
Proof. exact (product_by_z zo02 zo14 zo09 eq_refl). Qed.
Lemma product_o02_o15 : mmul o02 o15 = o12.
Proof. exact (product_by_z zo02 zo15 zo12 eq_refl). Qed.
Lemma product_o02_o16 : mmul o02 o16 = o10.
Proof. exact (product_by_z zo02 zo16 zo10 eq_refl). Qed.
Lemma product_o02_o17 : mmul o02 o17 = o06.
Proof. exact (product_by_z zo02 zo17 zo06 eq_refl). Qed.
Lemma product_o02_o18 : mmul o02 o18 = o08.
Proof. exact (product_by_z zo02 zo18 zo08 eq_refl). Qed.
Lemma product_o02_o19 : mmul o02 o19 = o05.
Proof. exact (product_by_z zo02 zo19 zo05 eq_refl). Qed.
Lemma product_o02_o20 : mmul o02 o20 = o07.
Proof. exact (product_by_z zo02 zo20 zo07 eq_refl). Qed.
Lemma product_o02_o21 : mmul o02 o21 = o03.
Proof. exact (product_by_z zo02 zo21 zo03 eq_refl). Qed.
Lemma product_o02_o22 : mmul o02 o22 = o01.
Proof. exact (product_by_z zo02 zo22 zo01 eq_refl). Qed.
Lemma product_o02_o23 : mmul o02 o23 = o04.
Proof. exact (product_by_z zo02 zo23 zo04 eq_refl). Qed.
Lemma product_o02_o24 : mmul o02 o24 = o02.
Proof. exact (product_by_z zo02 zo24 zo02 eq_refl). Qed.
Lemma product_o03_o01 : mmul o03 o01 = o23.
Proof. exact (product_by_z zo03 zo01 zo23 eq_refl). Qed.
Lemma product_o03_o02 : mmul o03 o02 = o21.
Proof. exact (product_by_z zo03 zo02 zo21 eq_refl). Qed.
Lemma product_o03_o03 : mmul o03 o03 = o24.
Proof. exact (product_by_z zo03 zo03 zo24 eq_refl). Qed.
Lemma product_o03_o04 : mmul o03 o04 = o22.
Proof. exact (product_by_z zo03 zo04 zo22 eq_refl). Qed.
Lemma product_o03_o05 : mmul o03 o05 = o18.
Proof. exact (product_by_z zo03 zo05 zo18 eq_refl). Qed.
Lemma product_o03_o06 : mmul o03 o06 = o20.
Proof. exact (product_by_z zo03 zo06 zo20 eq_refl). Qed.
Lemma product_o03_o07 : mmul o03 o07 = o17.
Proof. exact (product_by_z zo03 zo07 zo17 eq_refl). Qed.
Lemma product_o03_o08 : mmul o03 o08 = o19.
Proof. exact (product_by_z zo03 zo08 zo19 eq_refl). Qed.
Lemma product_o03_o09 : mmul o03 o09 = o15.
Proof. exact (product_by_z zo03 zo09 zo15 eq_refl). Qed.
Lemma product_o03_o10 : mmul o03 o10 = o13.
Proof. exact (product_by_z zo03 zo10 zo13 eq_refl). Qed.
Lemma product_o03_o11 : mmul o03 o11 = o16.
Proof. exact (product_by_z zo03 zo11 zo16 eq_refl). Qed.
Lemma product_o03_o12 : mmul o03 o12 = o14.
Proof. exact (product_by_z zo03 zo12 zo14 eq_refl). Qed.
Lemma product_o03_o13 : mmul o03 o13 = o10.
Proof. exact (product_by_z zo03 zo13 zo10 eq_refl). Qed.
Lemma product_o03_o14 : mmul o03 o14 = o12.
Proof. exact (product_by_z zo03 zo14 zo12 eq_refl). Qed.
Lemma product_o03_o15 : mmul o03 o15 = o09.
Proof. exact (product_by_z zo03 zo15 zo09 eq_refl). Qed.
Lemma product_o03_o16 : mmul o03 o16 = o11.
Proof. exact (product_by_z zo03 zo16 zo11 eq_refl). Qed.
Lemma product_o03_o17 : mmul o03 o17 = o07.
Proof. exact (product_by_z zo03 zo17 zo07 eq_refl). Qed.
Lemma product_o03_o18 : mmul o03 o18 = o05.
Proof. exact (product_by_z zo03 zo18 zo05 eq_refl). Qed.
Lemma product_o03_o19 : mmul o03 o19 = o08.
Proof. exact (product_by_z zo03 zo19 zo08 eq_refl). Qed.
Lemma product_o03_o20 : mmul o03 o20 = o06.
Proof. exact (product_by_z zo03 zo20 zo06 eq_refl). Qed.
Lemma product_o03_o21 : mmul o03 o21 = o02.
Proof. exact (product_by_z zo03 zo21 zo02 eq_refl). Qed.
Lemma product_o03_o22 : mmul o03 o22 = o04.
Proof. exact (product_by_z zo03 zo22 zo04 eq_refl). Qed.
Lemma product_o03_o23 : mmul o03 o23 = o01.
Proof. exact (product_by_z zo03 zo23 zo01 eq_refl). Qed.
Lemma product_o03_o24 : mmul o03 o24 = o03.
Proof. exact (product_by_z zo03 zo24 zo03 eq_refl). Qed.
Lemma product_o04_o01 : mmul o04 o01 = o21.
Proof. exact (product_by_z zo04 zo01 zo21 eq_refl). Qed.
Lemma product_o04_o02 : mmul o04 o02 = o22.
Proof. exact (product_by_z zo04 zo02 zo22 eq_refl). Qed.
Lemma product_o04_o03 : mmul o04 o03 = o23.
Proof. exact (product_by_z zo04 zo03 zo23 eq_refl). Qed.
Lemma product_o04_o04 : mmul o04 o04 = o24.
Proof. exact (product_by_z zo04 zo04 zo24 eq_refl). Qed.
Lemma product_o04_o05 : mmul o04 o05 = o17.
Proof. exact (product_by_z zo04 zo05 zo17 eq_refl). Qed.
Lemma product_o04_o06 : mmul o04 o06 = o18.
Proof. exact (product_by_z zo04 zo06 zo18 eq_refl). Qed.
Lemma product_o04_o07 : mmul o04 o07 = o19.
Proof. exact (product_by_z zo04 zo07 zo19 eq_refl). Qed.
Lemma product_o04_o08 : mmul o04 o08 = o20.
Proof. exact (product_by_z zo04 zo08 zo20 eq_refl). Qed.
Lemma product_o04_o09 : mmul o04 o09 = o13.
Proof. exact (product_by_z zo04 zo09 zo13 eq_refl). Qed.
Lemma product_o04_o10 : mmul o04 o10 = o14.
Proof. exact (product_by_z zo04 zo10 zo14 eq_refl). Qed.
Lemma product_o04_o11 : mmul o04 o11 = o15.
Proof. exact (product_by_z zo04 zo11 zo15 eq_refl). Qed.
Lemma product_o04_o12 : mmul o04 o12 = o16.
Proof. exact (product_by_z zo04 zo12 zo16 eq_refl). Qed.
Lemma product_o04_o13 : mmul o04 o13 = o09.
Proof. exact (product_by_z zo04 zo13 zo09 eq_refl). Qed.
Lemma product_o04_o14 : mmul o04 o14 = o10.
Proof. exact (product_by_z zo04 zo14 zo10 eq_refl). Qed.
Lemma product_o04_o15 : mmul o04 o15 = o11.
Proof. exact (product_by_z zo04 zo15 zo11 eq_refl). Qed.
Lemma product_o04_o16 : mmul o04 o16 = o12.
Proof. exact (product_by_z zo04 zo16 zo12 eq_refl). Qed.
Lemma product_o04_o17 : mmul o04 o17 = o05.
Proof. exact (product_by_z zo04 zo17 zo05 eq_refl). Qed.
Lemma product_o04_o18 : mmul o04 o18 = o06.
Proof. exact (product_by_z zo04 zo18 zo06 eq_refl). Qed.
Lemma product_o04_o19 : mmul o04 o19 = o07.
Proof. exact (product_by_z zo04 zo19 zo07 eq_refl). Qed.
Lemma product_o04_o20 : mmul o04 o20 = o08.
Proof. exact (product_by_z zo04 zo20 zo08 eq_refl). Qed.
Lemma product_o04_o21 : mmul o04 o21 = o01.
Proof. exact (product_by_z zo04 zo21 zo01 eq_refl). Qed.
Lemma product_o04_o22 : mmul o04 o22 = o02.
Proof. exact (product_by_z zo04 zo22 zo02 eq_refl). Qed.
Lemma product_o04_o23 : mmul o04 o23 = o03.
Proof. exact (product_by_z zo04 zo23 zo03 eq_refl). Qed.
Lemma product_o04_o24 : mmul o04 o24 = o04.
Proof. exact (product_by_z zo04 zo24 zo04 eq_refl). Qed.
Lemma product_o05_o01 : mmul o05 o01 = o20.
Proof. exact (product_by_z zo05 zo01 zo20 eq_refl). Qed.
Lemma product_o05_o02 : mmul o05 o02 = o16.
Proof. exact (product_by_z zo05 zo02 zo16 eq_refl). Qed.
Lemma product_o05_o03 : mmul o05 o03 = o12.
Proof. exact (product_by_z zo05 zo03 zo12 eq_refl). Qed.
Lemma product_o05_o04 : mmul o05 o04 = o08.
Proof. exact (product_by_z zo05 zo04 zo08 eq_refl). Qed.
Lemma product_o05_o05 : mmul o05 o05 = o24.
Proof. exact (product_by_z zo05 zo05 zo24 eq_refl). Qed.
Lemma product_o05_o06 : mmul o05 o06 = o15.
Proof. exact (product_by_z zo05 zo06 zo15 eq_refl). Qed.
Lemma product_o05_o07 : mmul o05 o07 = o11.
Proof. exact (product_by_z zo05 zo07 zo11 eq_refl). Qed.
Lemma product_o05_o08 : mmul o05 o08 = o04.
Proof. exact (product_by_z zo05 zo08 zo04 eq_refl). Qed.
Lemma product_o05_o09 : mmul o05 o09 = o23.
Proof. exact (product_by_z zo05 zo09 zo23 eq_refl). Qed.
Lemma product_o05_o10 : mmul o05 o10 = o19.
Proof. exact (product_by_z zo05 zo10 zo19 eq_refl). Qed.
Lemma product_o05_o11 : mmul o05 o11 = o07.
Proof. exact (product_by_z zo05 zo11 zo07 eq_refl). Qed.
Lemma product_o05_o12 : mmul o05 o12 = o03.
Proof. exact (product_by_z zo05 zo12 zo03 eq_refl). Qed.
Lemma product_o05_o13 : mmul o05 o13 = o22.
Proof. exact (product_by_z zo05 zo13 zo22 eq_refl). Qed.
Lemma product_o05_o14 : mmul o05 o14 = o18.
Proof. exact (product_by_z zo05 zo14 zo18 eq_refl). Qed.
Lemma product_o05_o15 : mmul o05 o15 = o06.
Proof. exact (product_by_z zo05 zo15 zo06 eq_refl). Qed.
Lemma product_o05_o16 : mmul o05 o16 = o02.
Proof. exact (product_by_z zo05 zo16 zo02 eq_refl). Qed.
Lemma product_o05_o17 : mmul o05 o17 = o21.
Proof. exact (product_by_z zo05 zo17 zo21 eq_refl). Qed.
Lemma product_o05_o18 : mmul o05 o18 = o14.
Proof. exact (product_by_z zo05 zo18 zo14 eq_refl). Qed.
Lemma product_o05_o19 : mmul o05 o19 = o10.
Proof. exact (product_by_z zo05 zo19 zo10 eq_refl). Qed.
Lemma product_o05_o20 : mmul o05 o20 = o01.
Proof. exact (product_by_z zo05 zo20 zo01 eq_refl). Qed.
Lemma product_o05_o21 : mmul o05 o21 = o17.
Proof. exact (product_by_z zo05 zo21 zo17 eq_refl). Qed.
Lemma product_o05_o22 : mmul o05 o22 = o13.
Proof. exact (product_by_z zo05 zo22 zo13 eq_refl). Qed.
Lemma product_o05_o23 : mmul o05 o23 = o09.
Proof. exact (product_by_z zo05 zo23 zo09 eq_refl). Qed.
Lemma product_o05_o24 : mmul o05 o24 = o05.
Proof. exact (product_by_z zo05 zo24 zo05 eq_refl). Qed.
Lemma product_o06_o01 : mmul o06 o01 = o18.
Proof. exact (product_by_z zo06 zo01 zo18 eq_refl). Qed.
Lemma product_o06_o02 : mmul o06 o02 = o15.
Proof. exact (product_by_z zo06 zo02 zo15 eq_refl). Qed.
Lemma product_o06_o03 : mmul o06 o03 = o10.
Proof. exact (product_by_z zo06 zo03 zo10 eq_refl). Qed.
Lemma product_o06_o04 : mmul o06 o04 = o07.
Proof. exact (product_by_z zo06 zo04 zo07 eq_refl). Qed.
Lemma product_o06_o05 : mmul o06 o05 = o23.
Proof. exact (product_by_z zo06 zo05 zo23 eq_refl). Qed.
Lemma product_o06_o06 : mmul o06 o06 = o13.
Proof. exact (product_by_z zo06 zo06 zo13 eq_refl). Qed.
Lemma product_o06_o07 : mmul o06 o07 = o12.
Proof. exact (product_by_z zo06 zo07 zo12 eq_refl). Qed.
Lemma product_o06_o08 : mmul o06 o08 = o02.
Proof. exact (product_by_z zo06 zo08 zo02 eq_refl). Qed.
Lemma product_o06_o09 : mmul o06 o09 = o21.
Proof. exact (product_by_z zo06 zo09 zo21 eq_refl). Qed.
Lemma product_o06_o10 : mmul o06 o10 = o20.
Proof. exact (product_by_z zo06 zo10 zo20 eq_refl). Qed.
Lemma product_o06_o11 : mmul o06 o11 = o05.
Proof. exact (product_by_z zo06 zo11 zo05 eq_refl). Qed.
Lemma product_o06_o12 : mmul o06 o12 = o04.
Proof. exact (product_by_z zo06 zo12 zo04 eq_refl). Qed.
Lemma product_o06_o13 : mmul o06 o13 = o24.
Proof. exact (product_by_z zo06 zo13 zo24 eq_refl). Qed.
Lemma product_o06_o14 : mmul o06 o14 = o17.
Proof. exact (product_by_z zo06 zo14 zo17 eq_refl). Qed.
Lemma product_o06_o15 : mmul o06 o15 = o08.
Proof. exact (product_by_z zo06 zo15 zo08 eq_refl). Qed.
Lemma product_o06_o16 : mmul o06 o16 = o01.
Proof. exact (product_by_z zo06 zo16 zo01 eq_refl). Qed.
Lemma product_o06_o17 : mmul o06 o17 = o22.
Proof. exact (product_by_z zo06 zo17 zo22 eq_refl). Qed.
Lemma product_o06_o18 : mmul o06 o18 = o16.
Proof. exact (product_by_z zo06 zo18 zo16 eq_refl). Qed.
Lemma product_o06_o19 : mmul o06 o19 = o09.
Proof. exact (product_by_z zo06 zo19 zo09 eq_refl). Qed.
Lemma product_o06_o20 : mmul o06 o20 = o03.
Proof. exact (product_by_z zo06 zo20 zo03 eq_refl). Qed.
Lemma product_o06_o21 : mmul o06 o21 = o19.
Proof. exact (product_by_z zo06 zo21 zo19 eq_refl). Qed.
Lemma product_o06_o22 : mmul o06 o22 = o14.
Proof. exact (product_by_z zo06 zo22 zo14 eq_refl). Qed.
Lemma product_o06_o23 : mmul o06 o23 = o11.
Proof. exact (product_by_z zo06 zo23 zo11 eq_refl). Qed.
Lemma product_o06_o24 : mmul o06 o24 = o06.
Proof. exact (product_by_z zo06 zo24 zo06 eq_refl). Qed.
Lemma product_o07_o01 : mmul o07 o01 = o19.
Proof. exact (product_by_z zo07 zo01 zo19 eq_refl). Qed.
Lemma product_o07_o02 : mmul o07 o02 = o14.
Proof. exact (product_by_z zo07 zo02 zo14 eq_refl). Qed.
Lemma product_o07_o03 : mmul o07 o03 = o11.
Proof. exact (product_by_z zo07 zo03 zo11 eq_refl). Qed.
Lemma product_o07_o04 : mmul o07 o04 = o06.
Proof. exact (product_by_z zo07 zo04 zo06 eq_refl). Qed.
Lemma product_o07_o05 : mmul o07 o05 = o22.
Proof. exact (product_by_z zo07 zo05 zo22 eq_refl). Qed.
Lemma product_o07_o06 : mmul o07 o06 = o16.
Proof. exact (product_by_z zo07 zo06 zo16 eq_refl). Qed.
Lemma product_o07_o07 : mmul o07 o07 = o09.
Proof. exact (product_by_z zo07 zo07 zo09 eq_refl). Qed.
Lemma product_o07_o08 : mmul o07 o08 = o03.
Proof. exact (product_by_z zo07 zo08 zo03 eq_refl). Qed.
Lemma product_o07_o09 : mmul o07 o09 = o24.
Proof. exact (product_by_z zo07 zo09 zo24 eq_refl). Qed.
Lemma product_o07_o10 : mmul o07 o10 = o17.
Proof. exact (product_by_z zo07 zo10 zo17 eq_refl). Qed.
Lemma product_o07_o11 : mmul o07 o11 = o08.
Proof. exact (product_by_z zo07 zo11 zo08 eq_refl). Qed.
Lemma product_o07_o12 : mmul o07 o12 = o01.
Proof. exact (product_by_z zo07 zo12 zo01 eq_refl). Qed.
Lemma product_o07_o13 : mmul o07 o13 = o21.
Proof. exact (product_by_z zo07 zo13 zo21 eq_refl). Qed.
Lemma product_o07_o14 : mmul o07 o14 = o20.
Proof. exact (product_by_z zo07 zo14 zo20 eq_refl). Qed.
Lemma product_o07_o15 : mmul o07 o15 = o05.
Proof. exact (product_by_z zo07 zo15 zo05 eq_refl). Qed.
Lemma product_o07_o16 : mmul o07 o16 = o04.
Proof. exact (product_by_z zo07 zo16 zo04 eq_refl). Qed.
Lemma product_o07_o17 : mmul o07 o17 = o23.
Proof. exact (product_by_z zo07 zo17 zo23 eq_refl). Qed.
Lemma product_o07_o18 : mmul o07 o18 = o13.
Proof. exact (product_by_z zo07 zo18 zo13 eq_refl). Qed.
Lemma product_o07_o19 : mmul o07 o19 = o12.
Proof. exact (product_by_z zo07 zo19 zo12 eq_refl). Qed.
Lemma product_o07_o20 : mmul o07 o20 = o02.
Proof. exact (product_by_z zo07 zo20 zo02 eq_refl). Qed.
Lemma product_o07_o21 : mmul o07 o21 = o18.
Proof. exact (product_by_z zo07 zo21 zo18 eq_refl). Qed.
Lemma product_o07_o22 : mmul o07 o22 = o15.
Proof. exact (product_by_z zo07 zo22 zo15 eq_refl). Qed.
Lemma product_o07_o23 : mmul o07 o23 = o10.
Proof. exact (product_by_z zo07 zo23 zo10 eq_refl). Qed.
Lemma product_o07_o24 : mmul o07 o24 = o07.
Proof. exact (product_by_z zo07 zo24 zo07 eq_refl). Qed.
Lemma product_o08_o01 : mmul o08 o01 = o17.
Proof. exact (product_by_z zo08 zo01 zo17 eq_refl). Qed.
Lemma product_o08_o02 : mmul o08 o02 = o13.
Proof. exact (product_by_z zo08 zo02 zo13 eq_refl). Qed.
Lemma product_o08_o03 : mmul o08 o03 = o09.
Proof. exact (product_by_z zo08 zo03 zo09 eq_refl). Qed.
Lemma product_o08_o04 : mmul o08 o04 = o05.
Proof. exact (product_by_z zo08 zo04 zo05 eq_refl). Qed.
Lemma product_o08_o05 : mmul o08 o05 = o21.
Proof. exact (product_by_z zo08 zo05 zo21 eq_refl). Qed.
Lemma product_o08_o06 : mmul o08 o06 = o14.
Proof. exact (product_by_z zo08 zo06 zo14 eq_refl). Qed.
Lemma product_o08_o07 : mmul o08 o07 = o10.
Proof. exact (product_by_z zo08 zo07 zo10 eq_refl). Qed.
Lemma product_o08_o08 : mmul o08 o08 = o01.
Proof. exact (product_by_z zo08 zo08 zo01 eq_refl). Qed.
Lemma product_o08_o09 : mmul o08 o09 = o22.
Proof. exact (product_by_z zo08 zo09 zo22 eq_refl). Qed.
Lemma product_o08_o10 : mmul o08 o10 = o18.
Proof. exact (product_by_z zo08 zo10 zo18 eq_refl). Qed.
Lemma product_o08_o11 : mmul o08 o11 = o06.
Proof. exact (product_by_z zo08 zo11 zo06 eq_refl). Qed.
Lemma product_o08_o12 : mmul o08 o12 = o02.
Proof. exact (product_by_z zo08 zo12 zo02 eq_refl). Qed.
Lemma product_o08_o13 : mmul o08 o13 = o23.
Proof. exact (product_by_z zo08 zo13 zo23 eq_refl). Qed.
Lemma product_o08_o14 : mmul o08 o14 = o19.
Proof. exact (product_by_z zo08 zo14 zo19 eq_refl). Qed.
Lemma product_o08_o15 : mmul o08 o15 = o07.
Proof. exact (product_by_z zo08 zo15 zo07 eq_refl). Qed.
Lemma product_o08_o16 : mmul o08 o16 = o03.
Proof. exact (product_by_z zo08 zo16 zo03 eq_refl). Qed.
Lemma product_o08_o17 : mmul o08 o17 = o24.
Proof. exact (product_by_z zo08 zo17 zo24 eq_refl). Qed.
Lemma product_o08_o18 : mmul o08 o18 = o15.
Proof. exact (product_by_z zo08 zo18 zo15 eq_refl). Qed.
Lemma product_o08_o19 : mmul o08 o19 = o11.
Proof. exact (product_by_z zo08 zo19 zo11 eq_refl). Qed.
Lemma product_o08_o20 : mmul o08 o20 = o04.
Proof. exact (product_by_z zo08 zo20 zo04 eq_refl). Qed.
Lemma product_o08_o21 : mmul o08 o21 = o20.
Proof. exact (product_by_z zo08 zo21 zo20 eq_refl). Qed.
Lemma product_o08_o22 : mmul o08 o22 = o16.
Proof. exact (product_by_z zo08 zo22 zo16 eq_refl). Qed.
Lemma product_o08_o23 : mmul o08 o23 = o12.
Proof. exact (product_by_z zo08 zo23 zo12 eq_refl). Qed.
Lemma product_o08_o24 : mmul o08 o24 = o08.
Proof. exact (product_by_z zo08 zo24 zo08 eq_refl). Qed.
Lemma product_o09_o01 : mmul o09 o01 = o12.
Proof. exact (product_by_z zo09 zo01 zo12 eq_refl). Qed.
Lemma product_o09_o02 : mmul o09 o02 = o20.
Proof. exact (product_by_z zo09 zo02 zo20 eq_refl). Qed.
Lemma product_o09_o03 : mmul o09 o03 = o08.
Proof. exact (product_by_z zo09 zo03 zo08 eq_refl). Qed.
Lemma product_o09_o04 : mmul o09 o04 = o16.
Proof. exact (product_by_z zo09 zo04 zo16 eq_refl). Qed.
Lemma product_o09_o05 : mmul o09 o05 = o15.
Proof. exact (product_by_z zo09 zo05 zo15 eq_refl). Qed.
Lemma product_o09_o06 : mmul o09 o06 = o04.
Proof. exact (product_by_z zo09 zo06 zo04 eq_refl). Qed.
Lemma product_o09_o07 : mmul o09 o07 = o24.
Proof. exact (product_by_z zo09 zo07 zo24 eq_refl). Qed.
Lemma product_o09_o08 : mmul o09 o08 = o11.
Proof. exact (product_by_z zo09 zo08 zo11 eq_refl). Qed.
Lemma product_o09_o09 : mmul o09 o09 = o07.
Proof. exact (product_by_z zo09 zo09 zo07 eq_refl). Qed.
Lemma product_o09_o10 : mmul o09 o10 = o23.
Proof. exact (product_by_z zo09 zo10 zo23 eq_refl). Qed.
Lemma product_o09_o11 : mmul o09 o11 = o03.
Proof. exact (product_by_z zo09 zo11 zo03 eq_refl). Qed.
Lemma product_o09_o12 : mmul o09 o12 = o19.
Proof. exact (product_by_z zo09 zo12 zo19 eq_refl). Qed.
Lemma product_o09_o13 : mmul o09 o13 = o18.
Proof. exact (product_by_z zo09 zo13 zo18 eq_refl). Qed.
Lemma product_o09_o14 : mmul o09 o14 = o02.
Proof. exact (product_by_z zo09 zo14 zo02 eq_refl). Qed.
Lemma product_o09_o15 : mmul o09 o15 = o22.
Proof. exact (product_by_z zo09 zo15 zo22 eq_refl). Qed.
Lemma product_o09_o16 : mmul o09 o16 = o06.
Proof. exact (product_by_z zo09 zo16 zo06 eq_refl). Qed.
Lemma product_o09_o17 : mmul o09 o17 = o10.
Proof. exact (product_by_z zo09 zo17 zo10 eq_refl). Qed.
Lemma product_o09_o18 : mmul o09 o18 = o21.
Proof. exact (product_by_z zo09 zo18 zo21 eq_refl). Qed.
Lemma product_o09_o19 : mmul o09 o19 = o01.
Proof. exact (product_by_z zo09 zo19 zo01 eq_refl). Qed.
Lemma product_o09_o20 : mmul o09 o20 = o14.
Proof. exact (product_by_z zo09 zo20 zo14 eq_refl). Qed.
Lemma product_o09_o21 : mmul o09 o21 = o13.
Proof. exact (product_by_z zo09 zo21 zo13 eq_refl). Qed.
Lemma product_o09_o22 : mmul o09 o22 = o05.
Proof. exact (product_by_z zo09 zo22 zo05 eq_refl). Qed.
Lemma product_o09_o23 : mmul o09 o23 = o17.
Proof. exact (product_by_z zo09 zo23 zo17 eq_refl). Qed.
Lemma product_o09_o24 : mmul o09 o24 = o09.
Proof. exact (product_by_z zo09 zo24 zo09 eq_refl). Qed.
Lemma product_o10_o01 : mmul o10 o01 = o11.
Proof. exact (product_by_z zo10 zo01 zo11 eq_refl). Qed.
Lemma product_o10_o02 : mmul o10 o02 = o19.
Proof. exact (product_by_z zo10 zo02 zo19 eq_refl). Qed.
Lemma product_o10_o03 : mmul o10 o03 = o06.
Proof. exact (product_by_z zo10 zo03 zo06 eq_refl). Qed.
Lemma product_o10_o04 : mmul o10 o04 = o14.
Proof. exact (product_by_z zo10 zo04 zo14 eq_refl). Qed.
Lemma product_o10_o05 : mmul o10 o05 = o16.
Proof. exact (product_by_z zo10 zo05 zo16 eq_refl). Qed.
Lemma product_o10_o06 : mmul o10 o06 = o03.
Proof. exact (product_by_z zo10 zo06 zo03 eq_refl). Qed.
Lemma product_o10_o07 : mmul o10 o07 = o22.
Proof. exact (product_by_z zo10 zo07 zo22 eq_refl). Qed.
Lemma product_o10_o08 : mmul o10 o08 = o09.
Proof. exact (product_by_z zo10 zo08 zo09 eq_refl). Qed.
Lemma product_o10_o09 : mmul o10 o09 = o08.
Proof. exact (product_by_z zo10 zo09 zo08 eq_refl). Qed.
Lemma product_o10_o10 : mmul o10 o10 = o24.
Proof. exact (product_by_z zo10 zo10 zo24 eq_refl). Qed.
Lemma product_o10_o11 : mmul o10 o11 = o01.
Proof. exact (product_by_z zo10 zo11 zo01 eq_refl). Qed.
Lemma product_o10_o12 : mmul o10 o12 = o17.
Proof. exact (product_by_z zo10 zo12 zo17 eq_refl). Qed.
Lemma product_o10_o13 : mmul o10 o13 = o20.
Proof. exact (product_by_z zo10 zo13 zo20 eq_refl). Qed.
Lemma product_o10_o14 : mmul o10 o14 = o04.
Proof. exact (product_by_z zo10 zo14 zo04 eq_refl). Qed.
Lemma product_o10_o15 : mmul o10 o15 = o21.
Proof. exact (product_by_z zo10 zo15 zo21 eq_refl). Qed.
Lemma product_o10_o16 : mmul o10 o16 = o05.
Proof. exact (product_by_z zo10 zo16 zo05 eq_refl). Qed.
Lemma product_o10_o17 : mmul o10 o17 = o12.
Proof. exact (product_by_z zo10 zo17 zo12 eq_refl). Qed.
Lemma product_o10_o18 : mmul o10 o18 = o23.
Proof. exact (product_by_z zo10 zo18 zo23 eq_refl). Qed.
Lemma product_o10_o19 : mmul o10 o19 = o02.
Proof. exact (product_by_z zo10 zo19 zo02 eq_refl). Qed.
Lemma product_o10_o20 : mmul o10 o20 = o13.
Proof. exact (product_by_z zo10 zo20 zo13 eq_refl). Qed.
Lemma product_o10_o21 : mmul o10 o21 = o15.
Proof. exact (product_by_z zo10 zo21 zo15 eq_refl). Qed.
Lemma product_o10_o22 : mmul o10 o22 = o07.
Proof. exact (product_by_z zo10 zo22 zo07 eq_refl). Qed.
Lemma product_o10_o23 : mmul o10 o23 = o18.
Proof. exact (product_by_z zo10 zo23 zo18 eq_refl). Qed.
Lemma product_o10_o24 : mmul o10 o24 = o10.
Proof. exact (product_by_z zo10 zo24 zo10 eq_refl). Qed.
Lemma product_o11_o01 : mmul o11 o01 = o10.
Proof. exact (product_by_z zo11 zo01 zo10 eq_refl). Qed.
Lemma product_o11_o02 : mmul o11 o02 = o18.
Proof. exact (product_by_z zo11 zo02 zo18 eq_refl). Qed.
Lemma product_o11_o03 : mmul o11 o03 = o07.
Proof. exact (product_by_z zo11 zo03 zo07 eq_refl). Qed.
Lemma product_o11_o04 : mmul o11 o04 = o15.
Proof. exact (product_by_z zo11 zo04 zo15 eq_refl). Qed.
Lemma product_o11_o05 : mmul o11 o05 = o13.
Proof. exact (product_by_z zo11 zo05 zo13 eq_refl). Qed.
Lemma product_o11_o06 : mmul o11 o06 = o02.
Proof. exact (product_by_z zo11 zo06 zo02 eq_refl). Qed.
Lemma product_o11_o07 : mmul o11 o07 = o23.
Proof. exact (product_by_z zo11 zo07 zo23 eq_refl). Qed.
Lemma product_o11_o08 : mmul o11 o08 = o12.
Proof. exact (product_by_z zo11 zo08 zo12 eq_refl). Qed.
Lemma product_o11_o09 : mmul o11 o09 = o05.
Proof. exact (product_by_z zo11 zo09 zo05 eq_refl). Qed.
Lemma product_o11_o10 : mmul o11 o10 = o21.
Proof. exact (product_by_z zo11 zo10 zo21 eq_refl). Qed.
Lemma product_o11_o11 : mmul o11 o11 = o04.
Proof. exact (product_by_z zo11 zo11 zo04 eq_refl). Qed.
Lemma product_o11_o12 : mmul o11 o12 = o20.
Proof. exact (product_by_z zo11 zo12 zo20 eq_refl). Qed.
Lemma product_o11_o13 : mmul o11 o13 = o17.
Proof. exact (product_by_z zo11 zo13 zo17 eq_refl). Qed.
Lemma product_o11_o14 : mmul o11 o14 = o01.
Proof. exact (product_by_z zo11 zo14 zo01 eq_refl). Qed.
Lemma product_o11_o15 : mmul o11 o15 = o24.
Proof. exact (product_by_z zo11 zo15 zo24 eq_refl). Qed.
Lemma product_o11_o16 : mmul o11 o16 = o08.
Proof. exact (product_by_z zo11 zo16 zo08 eq_refl). Qed.
Lemma product_o11_o17 : mmul o11 o17 = o09.
Proof. exact (product_by_z zo11 zo17 zo09 eq_refl). Qed.
Lemma product_o11_o18 : mmul o11 o18 = o22.
Proof. exact (product_by_z zo11 zo18 zo22 eq_refl). Qed.
Lemma product_o11_o19 : mmul o11 o19 = o03.
Proof. exact (product_by_z zo11 zo19 zo03 eq_refl). Qed.
Lemma product_o11_o20 : mmul o11 o20 = o16.
Proof. exact (product_by_z zo11 zo20 zo16 eq_refl). Qed.
Lemma product_o11_o21 : mmul o11 o21 = o14.
Proof. exact (product_by_z zo11 zo21 zo14 eq_refl). Qed.
Lemma product_o11_o22 : mmul o11 o22 = o06.
Proof. exact (product_by_z zo11 zo22 zo06 eq_refl). Qed.
Lemma product_o11_o23 : mmul o11 o23 = o19.
Proof. exact (product_by_z zo11 zo23 zo19 eq_refl). Qed.
Lemma product_o11_o24 : mmul o11 o24 = o11.
Proof. exact (product_by_z zo11 zo24 zo11 eq_refl). Qed.
Lemma product_o12_o01 : mmul o12 o01 = o09.
Proof. exact (product_by_z zo12 zo01 zo09 eq_refl). Qed.
Lemma product_o12_o02 : mmul o12 o02 = o17.
Proof. exact (product_by_z zo12 zo02 zo17 eq_refl). Qed.
Lemma product_o12_o03 : mmul o12 o03 = o05.
Proof. exact (product_by_z zo12 zo03 zo05 eq_refl). Qed.
Lemma product_o12_o04 : mmul o12 o04 = o13.
Proof. exact (product_by_z zo12 zo04 zo13 eq_refl). Qed.
Lemma product_o12_o05 : mmul o12 o05 = o14.
Proof. exact (product_by_z zo12 zo05 zo14 eq_refl). Qed.
Lemma product_o12_o06 : mmul o12 o06 = o01.
Proof. exact (product_by_z zo12 zo06 zo01 eq_refl). Qed.
Lemma product_o12_o07 : mmul o12 o07 = o21.
Proof. exact (product_by_z zo12 zo07 zo21 eq_refl). Qed.
Lemma product_o12_o08 : mmul o12 o08 = o10.
Proof. exact (product_by_z zo12 zo08 zo10 eq_refl). Qed.
Lemma product_o12_o09 : mmul o12 o09 = o06.
Proof. exact (product_by_z zo12 zo09 zo06 eq_refl). Qed.
Lemma product_o12_o10 : mmul o12 o10 = o22.
Proof. exact (product_by_z zo12 zo10 zo22 eq_refl). Qed.
Lemma product_o12_o11 : mmul o12 o11 = o02.
Proof. exact (product_by_z zo12 zo11 zo02 eq_refl). Qed.
Lemma product_o12_o12 : mmul o12 o12 = o18.
Proof. exact (product_by_z zo12 zo12 zo18 eq_refl). Qed.
Lemma product_o12_o13 : mmul o12 o13 = o19.
Proof. exact (product_by_z zo12 zo13 zo19 eq_refl). Qed.
Lemma product_o12_o14 : mmul o12 o14 = o03.
Proof. exact (product_by_z zo12 zo14 zo03 eq_refl). Qed.
Lemma product_o12_o15 : mmul o12 o15 = o23.
Proof. exact (product_by_z zo12 zo15 zo23 eq_refl). Qed.
Lemma product_o12_o16 : mmul o12 o16 = o07.
Proof. exact (product_by_z zo12 zo16 zo07 eq_refl). Qed.
Lemma product_o12_o17 : mmul o12 o17 = o11.
Proof. exact (product_by_z zo12 zo17 zo11 eq_refl). Qed.
Lemma product_o12_o18 : mmul o12 o18 = o24.
Proof. exact (product_by_z zo12 zo18 zo24 eq_refl). Qed.
Lemma product_o12_o19 : mmul o12 o19 = o04.
Proof. exact (product_by_z zo12 zo19 zo04 eq_refl). Qed.
Lemma product_o12_o20 : mmul o12 o20 = o15.
Proof. exact (product_by_z zo12 zo20 zo15 eq_refl). Qed.
Lemma product_o12_o21 : mmul o12 o21 = o16.
Proof. exact (product_by_z zo12 zo21 zo16 eq_refl). Qed.
Lemma product_o12_o22 : mmul o12 o22 = o08.
Proof. exact (product_by_z zo12 zo22 zo08 eq_refl). Qed.
Lemma product_o12_o23 : mmul o12 o23 = o20.
Proof. exact (product_by_z zo12 zo23 zo20 eq_refl). Qed.
Lemma product_o12_o24 : mmul o12 o24 = o12.
Proof. exact (product_by_z zo12 zo24 zo12 eq_refl). Qed.
Lemma product_o13_o01 : mmul o13 o01 = o16.
Proof. exact (product_by_z zo13 zo01 zo16 eq_refl). Qed.
Lemma product_o13_o02 : mmul o13 o02 = o08.
Proof. exact (product_by_z zo13 zo02 zo08 eq_refl). Qed.
Lemma product_o13_o03 : mmul o13 o03 = o20.
Proof. exact (product_by_z zo13 zo03 zo20 eq_refl). Qed.
Lemma product_o13_o04 : mmul o13 o04 = o12.
Proof. exact (product_by_z zo13 zo04 zo12 eq_refl). Qed.
Lemma product_o13_o05 : mmul o13 o05 = o11.
Proof. exact (product_by_z zo13 zo05 zo11 eq_refl). Qed.
Lemma product_o13_o06 : mmul o13 o06 = o24.
Proof. exact (product_by_z zo13 zo06 zo24 eq_refl). Qed.
Lemma product_o13_o07 : mmul o13 o07 = o04.
Proof. exact (product_by_z zo13 zo07 zo04 eq_refl). Qed.
Lemma product_o13_o08 : mmul o13 o08 = o15.
Proof. exact (product_by_z zo13 zo08 zo15 eq_refl). Qed.
Lemma product_o13_o09 : mmul o13 o09 = o19.
Proof. exact (product_by_z zo13 zo09 zo19 eq_refl). Qed.
Lemma product_o13_o10 : mmul o13 o10 = o03.
Proof. exact (product_by_z zo13 zo10 zo03 eq_refl). Qed.
Lemma product_o13_o11 : mmul o13 o11 = o23.
Proof. exact (product_by_z zo13 zo11 zo23 eq_refl). Qed.
Lemma product_o13_o12 : mmul o13 o12 = o07.
Proof. exact (product_by_z zo13 zo12 zo07 eq_refl). Qed.
Lemma product_o13_o13 : mmul o13 o13 = o06.
Proof. exact (product_by_z zo13 zo13 zo06 eq_refl). Qed.
Lemma product_o13_o14 : mmul o13 o14 = o22.
Proof. exact (product_by_z zo13 zo14 zo22 eq_refl). Qed.
Lemma product_o13_o15 : mmul o13 o15 = o02.
Proof. exact (product_by_z zo13 zo15 zo02 eq_refl). Qed.
Lemma product_o13_o16 : mmul o13 o16 = o18.
Proof. exact (product_by_z zo13 zo16 zo18 eq_refl). Qed.
Lemma product_o13_o17 : mmul o13 o17 = o14.
Proof. exact (product_by_z zo13 zo17 zo14 eq_refl). Qed.
Lemma product_o13_o18 : mmul o13 o18 = o01.
Proof. exact (product_by_z zo13 zo18 zo01 eq_refl). Qed.
Lemma product_o13_o19 : mmul o13 o19 = o21.
Proof. exact (product_by_z zo13 zo19 zo21 eq_refl). Qed.
Lemma product_o13_o20 : mmul o13 o20 = o10.
Proof. exact (product_by_z zo13 zo20 zo10 eq_refl). Qed.
Lemma product_o13_o21 : mmul o13 o21 = o09.
Proof. exact (product_by_z zo13 zo21 zo09 eq_refl). Qed.
Lemma product_o13_o22 : mmul o13 o22 = o17.
Proof. exact (product_by_z zo13 zo22 zo17 eq_refl). Qed.
Lemma product_o13_o23 : mmul o13 o23 = o05.
Proof. exact (product_by_z zo13 zo23 zo05 eq_refl). Qed.
Lemma product_o13_o24 : mmul o13 o24 = o13.
Proof. exact (product_by_z zo13 zo24 zo13 eq_refl). Qed.
Lemma product_o14_o01 : mmul o14 o01 = o15.
Proof. exact (product_by_z zo14 zo01 zo15 eq_refl). Qed.
Lemma product_o14_o02 : mmul o14 o02 = o07.
Proof. exact (product_by_z zo14 zo02 zo07 eq_refl). Qed.
Lemma product_o14_o03 : mmul o14 o03 = o18.
Proof. exact (product_by_z zo14 zo03 zo18 eq_refl). Qed.
Lemma product_o14_o04 : mmul o14 o04 = o10.
Proof. exact (product_by_z zo14 zo04 zo10 eq_refl). Qed.
Lemma product_o14_o05 : mmul o14 o05 = o12.
Proof. exact (product_by_z zo14 zo05 zo12 eq_refl). Qed.
Lemma product_o14_o06 : mmul o14 o06 = o23.
Proof. exact (product_by_z zo14 zo06 zo23 eq_refl). Qed.
Lemma product_o14_o07 : mmul o14 o07 = o02.
Proof. exact (product_by_z zo14 zo07 zo02 eq_refl). Qed.
Lemma product_o14_o08 : mmul o14 o08 = o13.
Proof. exact (product_by_z zo14 zo08 zo13 eq_refl). Qed.
Lemma product_o14_o09 : mmul o14 o09 = o20.
Proof. exact (product_by_z zo14 zo09 zo20 eq_refl). Qed.
Lemma product_o14_o10 : mmul o14 o10 = o04.
Proof. exact (product_by_z zo14 zo10 zo04 eq_refl). Qed.
Lemma product_o14_o11 : mmul o14 o11 = o21.
Proof. exact (product_by_z zo14 zo11 zo21 eq_refl). Qed.
Lemma product_o14_o12 : mmul o14 o12 = o05.
Proof. exact (product_by_z zo14 zo12 zo05 eq_refl). Qed.
Lemma product_o14_o13 : mmul o14 o13 = o08.
Proof. exact (product_by_z zo14 zo13 zo08 eq_refl). Qed.
Lemma product_o14_o14 : mmul o14 o14 = o24.
Proof. exact (product_by_z zo14 zo14 zo24 eq_refl). Qed.
Lemma product_o14_o15 : mmul o14 o15 = o01.
Proof. exact (product_by_z zo14 zo15 zo01 eq_refl). Qed.
Lemma product_o14_o16 : mmul o14 o16 = o17.
Proof. exact (product_by_z zo14 zo16 zo17 eq_refl). Qed.
Lemma product_o14_o17 : mmul o14 o17 = o16.
Proof. exact (product_by_z zo14 zo17 zo16 eq_refl). Qed.
Lemma product_o14_o18 : mmul o14 o18 = o03.
Proof. exact (product_by_z zo14 zo18 zo03 eq_refl). Qed.
Lemma product_o14_o19 : mmul o14 o19 = o22.
Proof. exact (product_by_z zo14 zo19 zo22 eq_refl). Qed.
Lemma product_o14_o20 : mmul o14 o20 = o09.
Proof. exact (product_by_z zo14 zo20 zo09 eq_refl). Qed.
Lemma product_o14_o21 : mmul o14 o21 = o11.
Proof. exact (product_by_z zo14 zo21 zo11 eq_refl). Qed.
Lemma product_o14_o22 : mmul o14 o22 = o19.
Proof. exact (product_by_z zo14 zo22 zo19 eq_refl). Qed.
Lemma product_o14_o23 : mmul o14 o23 = o06.
Proof. exact (product_by_z zo14 zo23 zo06 eq_refl). Qed.
Lemma product_o14_o24 : mmul o14 o24 = o14.
Proof. exact (product_by_z zo14 zo24 zo14 eq_refl). Qed.
Lemma product_o15_o01 : mmul o15 o01 = o14.
Proof. exact (product_by_z zo15 zo01 zo14 eq_refl). Qed.
Lemma product_o15_o02 : mmul o15 o02 = o06.
Proof. exact (product_by_z zo15 zo02 zo06 eq_refl). Qed.
Lemma product_o15_o03 : mmul o15 o03 = o19.
Proof. exact (product_by_z zo15 zo03 zo19 eq_refl). Qed.
Lemma product_o15_o04 : mmul o15 o04 = o11.
Proof. exact (product_by_z zo15 zo04 zo11 eq_refl). Qed.
Lemma product_o15_o05 : mmul o15 o05 = o09.
Proof. exact (product_by_z zo15 zo05 zo09 eq_refl). Qed.
Lemma product_o15_o06 : mmul o15 o06 = o22.
Proof. exact (product_by_z zo15 zo06 zo22 eq_refl). Qed.
Lemma product_o15_o07 : mmul o15 o07 = o03.
Proof. exact (product_by_z zo15 zo07 zo03 eq_refl). Qed.
Lemma product_o15_o08 : mmul o15 o08 = o16.
Proof. exact (product_by_z zo15 zo08 zo16 eq_refl). Qed.
Lemma product_o15_o09 : mmul o15 o09 = o17.
Proof. exact (product_by_z zo15 zo09 zo17 eq_refl). Qed.
Lemma product_o15_o10 : mmul o15 o10 = o01.
Proof. exact (product_by_z zo15 zo10 zo01 eq_refl). Qed.
Lemma product_o15_o11 : mmul o15 o11 = o24.
Proof. exact (product_by_z zo15 zo11 zo24 eq_refl). Qed.
Lemma product_o15_o12 : mmul o15 o12 = o08.
Proof. exact (product_by_z zo15 zo12 zo08 eq_refl). Qed.
Lemma product_o15_o13 : mmul o15 o13 = o05.
Proof. exact (product_by_z zo15 zo13 zo05 eq_refl). Qed.
Lemma product_o15_o14 : mmul o15 o14 = o21.
Proof. exact (product_by_z zo15 zo14 zo21 eq_refl). Qed.
Lemma product_o15_o15 : mmul o15 o15 = o04.
Proof. exact (product_by_z zo15 zo15 zo04 eq_refl). Qed.
Lemma product_o15_o16 : mmul o15 o16 = o20.
Proof. exact (product_by_z zo15 zo16 zo20 eq_refl). Qed.
Lemma product_o15_o17 : mmul o15 o17 = o13.
Proof. exact (product_by_z zo15 zo17 zo13 eq_refl). Qed.
Lemma product_o15_o18 : mmul o15 o18 = o02.
Proof. exact (product_by_z zo15 zo18 zo02 eq_refl). Qed.
Lemma product_o15_o19 : mmul o15 o19 = o23.
Proof. exact (product_by_z zo15 zo19 zo23 eq_refl). Qed.
Lemma product_o15_o20 : mmul o15 o20 = o12.
Proof. exact (product_by_z zo15 zo20 zo12 eq_refl). Qed.
Lemma product_o15_o21 : mmul o15 o21 = o10.
Proof. exact (product_by_z zo15 zo21 zo10 eq_refl). Qed.
Lemma product_o15_o22 : mmul o15 o22 = o18.
Proof. exact (product_by_z zo15 zo22 zo18 eq_refl). Qed.
Lemma product_o15_o23 : mmul o15 o23 = o07.
Proof. exact (product_by_z zo15 zo23 zo07 eq_refl). Qed.
Lemma product_o15_o24 : mmul o15 o24 = o15.
Proof. exact (product_by_z zo15 zo24 zo15 eq_refl). Qed.
Lemma product_o16_o01 : mmul o16 o01 = o13.
Proof. exact (product_by_z zo16 zo01 zo13 eq_refl). Qed.
Lemma product_o16_o02 : mmul o16 o02 = o05.
Proof. exact (product_by_z zo16 zo02 zo05 eq_refl). Qed.
Lemma product_o16_o03 : mmul o16 o03 = o17.
Proof. exact (product_by_z zo16 zo03 zo17 eq_refl). Qed.
Lemma product_o16_o04 : mmul o16 o04 = o09.
Proof. exact (product_by_z zo16 zo04 zo09 eq_refl). Qed.
Lemma product_o16_o05 : mmul o16 o05 = o10.
Proof. exact (product_by_z zo16 zo05 zo10 eq_refl). Qed.
Lemma product_o16_o06 : mmul o16 o06 = o21.
Proof. exact (product_by_z zo16 zo06 zo21 eq_refl). Qed.
Lemma product_o16_o07 : mmul o16 o07 = o01.
Proof. exact (product_by_z zo16 zo07 zo01 eq_refl). Qed.
Lemma product_o16_o08 : mmul o16 o08 = o14.
Proof. exact (product_by_z zo16 zo08 zo14 eq_refl). Qed.
Lemma product_o16_o09 : mmul o16 o09 = o18.
Proof. exact (product_by_z zo16 zo09 zo18 eq_refl). Qed.
Lemma product_o16_o10 : mmul o16 o10 = o02.
Proof. exact (product_by_z zo16 zo10 zo02 eq_refl). Qed.
Lemma product_o16_o11 : mmul o16 o11 = o22.
Proof. exact (product_by_z zo16 zo11 zo22 eq_refl). Qed.
Lemma product_o16_o12 : mmul o16 o12 = o06.
Proof. exact (product_by_z zo16 zo12 zo06 eq_refl). Qed.
Lemma product_o16_o13 : mmul o16 o13 = o07.
Proof. exact (product_by_z zo16 zo13 zo07 eq_refl). Qed.
Lemma product_o16_o14 : mmul o16 o14 = o23.
Proof. exact (product_by_z zo16 zo14 zo23 eq_refl). Qed.
Lemma product_o16_o15 : mmul o16 o15 = o03.
Proof. exact (product_by_z zo16 zo15 zo03 eq_refl). Qed.
Lemma product_o16_o16 : mmul o16 o16 = o19.
Proof. exact (product_by_z zo16 zo16 zo19 eq_refl). Qed.
Lemma product_o16_o17 : mmul o16 o17 = o15.
Proof. exact (product_by_z zo16 zo17 zo15 eq_refl). Qed.
Lemma product_o16_o18 : mmul o16 o18 = o04.
Proof. exact (product_by_z zo16 zo18 zo04 eq_refl). Qed.
Lemma product_o16_o19 : mmul o16 o19 = o24.
Proof. exact (product_by_z zo16 zo19 zo24 eq_refl). Qed.
Lemma product_o16_o20 : mmul o16 o20 = o11.
Proof. exact (product_by_z zo16 zo20 zo11 eq_refl). Qed.
Lemma product_o16_o21 : mmul o16 o21 = o12.
Proof. exact (product_by_z zo16 zo21 zo12 eq_refl). Qed.
Lemma product_o16_o22 : mmul o16 o22 = o20.
Proof. exact (product_by_z zo16 zo22 zo20 eq_refl). Qed.
Lemma product_o16_o23 : mmul o16 o23 = o08.
Proof. exact (product_by_z zo16 zo23 zo08 eq_refl). Qed.
Lemma product_o16_o24 : mmul o16 o24 = o16.
Proof. exact (product_by_z zo16 zo24 zo16 eq_refl). Qed.
Lemma product_o17_o01 : mmul o17 o01 = o08.
Proof. exact (product_by_z zo17 zo01 zo08 eq_refl). Qed.
Lemma product_o17_o02 : mmul o17 o02 = o12.
Proof. exact (product_by_z zo17 zo02 zo12 eq_refl). Qed.
Lemma product_o17_o03 : mmul o17 o03 = o16.
Proof. exact (product_by_z zo17 zo03 zo16 eq_refl). Qed.
Lemma product_o17_o04 : mmul o17 o04 = o20.
Proof. exact (product_by_z zo17 zo04 zo20 eq_refl). Qed.
Lemma product_o17_o05 : mmul o17 o05 = o04.
Proof. exact (product_by_z zo17 zo05 zo04 eq_refl). Qed.
Lemma product_o17_o06 : mmul o17 o06 = o11.
Proof. exact (product_by_z zo17 zo06 zo11 eq_refl). Qed.
Lemma product_o17_o07 : mmul o17 o07 = o15.
Proof. exact (product_by_z zo17 zo07 zo15 eq_refl). Qed.
Lemma product_o17_o08 : mmul o17 o08 = o24.
Proof. exact (product_by_z zo17 zo08 zo24 eq_refl). Qed.
Lemma product_o17_o09 : mmul o17 o09 = o03.
Proof. exact (product_by_z zo17 zo09 zo03 eq_refl). Qed.
Lemma product_o17_o10 : mmul o17 o10 = o07.
Proof. exact (product_by_z zo17 zo10 zo07 eq_refl). Qed.
Lemma product_o17_o11 : mmul o17 o11 = o19.
Proof. exact (product_by_z zo17 zo11 zo19 eq_refl). Qed.
Lemma product_o17_o12 : mmul o17 o12 = o23.
Proof. exact (product_by_z zo17 zo12 zo23 eq_refl). Qed.
Lemma product_o17_o13 : mmul o17 o13 = o02.
Proof. exact (product_by_z zo17 zo13 zo02 eq_refl). Qed.
Lemma product_o17_o14 : mmul o17 o14 = o06.
Proof. exact (product_by_z zo17 zo14 zo06 eq_refl). Qed.
Lemma product_o17_o15 : mmul o17 o15 = o18.
Proof. exact (product_by_z zo17 zo15 zo18 eq_refl). Qed.
Lemma product_o17_o16 : mmul o17 o16 = o22.
Proof. exact (product_by_z zo17 zo16 zo22 eq_refl). Qed.
Lemma product_o17_o17 : mmul o17 o17 = o01.
Proof. exact (product_by_z zo17 zo17 zo01 eq_refl). Qed.
Lemma product_o17_o18 : mmul o17 o18 = o10.
Proof. exact (product_by_z zo17 zo18 zo10 eq_refl). Qed.
Lemma product_o17_o19 : mmul o17 o19 = o14.
Proof. exact (product_by_z zo17 zo19 zo14 eq_refl). Qed.
Lemma product_o17_o20 : mmul o17 o20 = o21.
Proof. exact (product_by_z zo17 zo20 zo21 eq_refl). Qed.
Lemma product_o17_o21 : mmul o17 o21 = o05.
Proof. exact (product_by_z zo17 zo21 zo05 eq_refl). Qed.
Lemma product_o17_o22 : mmul o17 o22 = o09.
Proof. exact (product_by_z zo17 zo22 zo09 eq_refl). Qed.
Lemma product_o17_o23 : mmul o17 o23 = o13.
Proof. exact (product_by_z zo17 zo23 zo13 eq_refl). Qed.
Lemma product_o17_o24 : mmul o17 o24 = o17.
Proof. exact (product_by_z zo17 zo24 zo17 eq_refl). Qed.
Lemma product_o18_o01 : mmul o18 o01 = o06.
Proof. exact (product_by_z zo18 zo01 zo06 eq_refl). Qed.
Lemma product_o18_o02 : mmul o18 o02 = o11.
Proof. exact (product_by_z zo18 zo02 zo11 eq_refl). Qed.
Lemma product_o18_o03 : mmul o18 o03 = o14.
Proof. exact (product_by_z zo18 zo03 zo14 eq_refl). Qed.
Lemma product_o18_o04 : mmul o18 o04 = o19.
Proof. exact (product_by_z zo18 zo04 zo19 eq_refl). Qed.
Lemma product_o18_o05 : mmul o18 o05 = o03.
Proof. exact (product_by_z zo18 zo05 zo03 eq_refl). Qed.
Lemma product_o18_o06 : mmul o18 o06 = o09.
Proof. exact (product_by_z zo18 zo06 zo09 eq_refl). Qed.
Lemma product_o18_o07 : mmul o18 o07 = o16.
Proof. exact (product_by_z zo18 zo07 zo16 eq_refl). Qed.
Lemma product_o18_o08 : mmul o18 o08 = o22.
Proof. exact (product_by_z zo18 zo08 zo22 eq_refl). Qed.
Lemma product_o18_o09 : mmul o18 o09 = o01.
Proof. exact (product_by_z zo18 zo09 zo01 eq_refl). Qed.
Lemma product_o18_o10 : mmul o18 o10 = o08.
Proof. exact (product_by_z zo18 zo10 zo08 eq_refl). Qed.
Lemma product_o18_o11 : mmul o18 o11 = o17.
Proof. exact (product_by_z zo18 zo11 zo17 eq_refl). Qed.
Lemma product_o18_o12 : mmul o18 o12 = o24.
Proof. exact (product_by_z zo18 zo12 zo24 eq_refl). Qed.
Lemma product_o18_o13 : mmul o18 o13 = o04.
Proof. exact (product_by_z zo18 zo13 zo04 eq_refl). Qed.
Lemma product_o18_o14 : mmul o18 o14 = o05.
Proof. exact (product_by_z zo18 zo14 zo05 eq_refl). Qed.
Lemma product_o18_o15 : mmul o18 o15 = o20.
Proof. exact (product_by_z zo18 zo15 zo20 eq_refl). Qed.
Lemma product_o18_o16 : mmul o18 o16 = o21.
Proof. exact (product_by_z zo18 zo16 zo21 eq_refl). Qed.
Lemma product_o18_o17 : mmul o18 o17 = o02.
Proof. exact (product_by_z zo18 zo17 zo02 eq_refl). Qed.
Lemma product_o18_o18 : mmul o18 o18 = o12.
Proof. exact (product_by_z zo18 zo18 zo12 eq_refl). Qed.
Lemma product_o18_o19 : mmul o18 o19 = o13.
Proof. exact (product_by_z zo18 zo19 zo13 eq_refl). Qed.
Lemma product_o18_o20 : mmul o18 o20 = o23.
Proof. exact (product_by_z zo18 zo20 zo23 eq_refl). Qed.
Lemma product_o18_o21 : mmul o18 o21 = o07.
Proof. exact (product_by_z zo18 zo21 zo07 eq_refl). Qed.
Lemma product_o18_o22 : mmul o18 o22 = o10.
Proof. exact (product_by_z zo18 zo22 zo10 eq_refl). Qed.
Lemma product_o18_o23 : mmul o18 o23 = o15.
Proof. exact (product_by_z zo18 zo23 zo15 eq_refl). Qed.
Lemma product_o18_o24 : mmul o18 o24 = o18.
Proof. exact (product_by_z zo18 zo24 zo18 eq_refl). Qed.
Lemma product_o19_o01 : mmul o19 o01 = o07.
Proof. exact (product_by_z zo19 zo01 zo07 eq_refl). Qed.
Lemma product_o19_o02 : mmul o19 o02 = o10.
Proof. exact (product_by_z zo19 zo02 zo10 eq_refl). Qed.
Lemma product_o19_o03 : mmul o19 o03 = o15.
Proof. exact (product_by_z zo19 zo03 zo15 eq_refl). Qed.
Lemma product_o19_o04 : mmul o19 o04 = o18.
Proof. exact (product_by_z zo19 zo04 zo18 eq_refl). Qed.
Lemma product_o19_o05 : mmul o19 o05 = o02.
Proof. exact (product_by_z zo19 zo05 zo02 eq_refl). Qed.
Lemma product_o19_o06 : mmul o19 o06 = o12.
Proof. exact (product_by_z zo19 zo06 zo12 eq_refl). Qed.
Lemma product_o19_o07 : mmul o19 o07 = o13.
Proof. exact (product_by_z zo19 zo07 zo13 eq_refl). Qed.
Lemma product_o19_o08 : mmul o19 o08 = o23.
Proof. exact (product_by_z zo19 zo08 zo23 eq_refl). Qed.
Lemma product_o19_o09 : mmul o19 o09 = o04.
Proof. exact (product_by_z zo19 zo09 zo04 eq_refl). Qed.
Lemma product_o19_o10 : mmul o19 o10 = o05.
Proof. exact (product_by_z zo19 zo10 zo05 eq_refl). Qed.
Lemma product_o19_o11 : mmul o19 o11 = o20.
Proof. exact (product_by_z zo19 zo11 zo20 eq_refl). Qed.
Lemma product_o19_o12 : mmul o19 o12 = o21.
Proof. exact (product_by_z zo19 zo12 zo21 eq_refl). Qed.
Lemma product_o19_o13 : mmul o19 o13 = o01.
Proof. exact (product_by_z zo19 zo13 zo01 eq_refl). Qed.
Lemma product_o19_o14 : mmul o19 o14 = o08.
Proof. exact (product_by_z zo19 zo14 zo08 eq_refl). Qed.
Lemma product_o19_o15 : mmul o19 o15 = o17.
Proof. exact (product_by_z zo19 zo15 zo17 eq_refl). Qed.
Lemma product_o19_o16 : mmul o19 o16 = o24.
Proof. exact (product_by_z zo19 zo16 zo24 eq_refl). Qed.
Lemma product_o19_o17 : mmul o19 o17 = o03.
Proof. exact (product_by_z zo19 zo17 zo03 eq_refl). Qed.
Lemma product_o19_o18 : mmul o19 o18 = o09.
Proof. exact (product_by_z zo19 zo18 zo09 eq_refl). Qed.
Lemma product_o19_o19 : mmul o19 o19 = o16.
Proof. exact (product_by_z zo19 zo19 zo16 eq_refl). Qed.
Lemma product_o19_o20 : mmul o19 o20 = o22.
Proof. exact (product_by_z zo19 zo20 zo22 eq_refl). Qed.
Lemma product_o19_o21 : mmul o19 o21 = o06.
Proof. exact (product_by_z zo19 zo21 zo06 eq_refl). Qed.
Lemma product_o19_o22 : mmul o19 o22 = o11.
Proof. exact (product_by_z zo19 zo22 zo11 eq_refl). Qed.
Lemma product_o19_o23 : mmul o19 o23 = o14.
Proof. exact (product_by_z zo19 zo23 zo14 eq_refl). Qed.
Lemma product_o19_o24 : mmul o19 o24 = o19.
Proof. exact (product_by_z zo19 zo24 zo19 eq_refl). Qed.
Lemma product_o20_o01 : mmul o20 o01 = o05.
Proof. exact (product_by_z zo20 zo01 zo05 eq_refl). Qed.
Lemma product_o20_o02 : mmul o20 o02 = o09.
Proof. exact (product_by_z zo20 zo02 zo09 eq_refl). Qed.
Lemma product_o20_o03 : mmul o20 o03 = o13.
Proof. exact (product_by_z zo20 zo03 zo13 eq_refl). Qed.
Lemma product_o20_o04 : mmul o20 o04 = o17.
Proof. exact (product_by_z zo20 zo04 zo17 eq_refl). Qed.
Lemma product_o20_o05 : mmul o20 o05 = o01.
Proof. exact (product_by_z zo20 zo05 zo01 eq_refl). Qed.
Lemma product_o20_o06 : mmul o20 o06 = o10.
Proof. exact (product_by_z zo20 zo06 zo10 eq_refl). Qed.
Lemma product_o20_o07 : mmul o20 o07 = o14.
Proof. exact (product_by_z zo20 zo07 zo14 eq_refl). Qed.
Lemma product_o20_o08 : mmul o20 o08 = o21.
Proof. exact (product_by_z zo20 zo08 zo21 eq_refl). Qed.
Lemma product_o20_o09 : mmul o20 o09 = o02.
Proof. exact (product_by_z zo20 zo09 zo02 eq_refl). Qed.
Lemma product_o20_o10 : mmul o20 o10 = o06.
Proof. exact (product_by_z zo20 zo10 zo06 eq_refl). Qed.
Lemma product_o20_o11 : mmul o20 o11 = o18.
Proof. exact (product_by_z zo20 zo11 zo18 eq_refl). Qed.
Lemma product_o20_o12 : mmul o20 o12 = o22.
Proof. exact (product_by_z zo20 zo12 zo22 eq_refl). Qed.
Lemma product_o20_o13 : mmul o20 o13 = o03.
Proof. exact (product_by_z zo20 zo13 zo03 eq_refl). Qed.
Lemma product_o20_o14 : mmul o20 o14 = o07.
Proof. exact (product_by_z zo20 zo14 zo07 eq_refl). Qed.
Lemma product_o20_o15 : mmul o20 o15 = o19.
Proof. exact (product_by_z zo20 zo15 zo19 eq_refl). Qed.
Lemma product_o20_o16 : mmul o20 o16 = o23.
Proof. exact (product_by_z zo20 zo16 zo23 eq_refl). Qed.
Lemma product_o20_o17 : mmul o20 o17 = o04.
Proof. exact (product_by_z zo20 zo17 zo04 eq_refl). Qed.
Lemma product_o20_o18 : mmul o20 o18 = o11.
Proof. exact (product_by_z zo20 zo18 zo11 eq_refl). Qed.
Lemma product_o20_o19 : mmul o20 o19 = o15.
Proof. exact (product_by_z zo20 zo19 zo15 eq_refl). Qed.
Lemma product_o20_o20 : mmul o20 o20 = o24.
Proof. exact (product_by_z zo20 zo20 zo24 eq_refl). Qed.
Lemma product_o20_o21 : mmul o20 o21 = o08.
Proof. exact (product_by_z zo20 zo21 zo08 eq_refl). Qed.
Lemma product_o20_o22 : mmul o20 o22 = o12.
Proof. exact (product_by_z zo20 zo22 zo12 eq_refl). Qed.
Lemma product_o20_o23 : mmul o20 o23 = o16.
Proof. exact (product_by_z zo20 zo23 zo16 eq_refl). Qed.
Lemma product_o20_o24 : mmul o20 o24 = o20.
Proof. exact (product_by_z zo20 zo24 zo20 eq_refl). Qed.
Lemma product_o21_o01 : mmul o21 o01 = o04.
Proof. exact (product_by_z zo21 zo01 zo04 eq_refl). Qed.
Lemma product_o21_o02 : mmul o21 o02 = o03.
Proof. exact (product_by_z zo21 zo02 zo03 eq_refl). Qed.
Lemma product_o21_o03 : mmul o21 o03 = o02.
Proof. exact (product_by_z zo21 zo03 zo02 eq_refl). Qed.
Lemma product_o21_o04 : mmul o21 o04 = o01.
Proof. exact (product_by_z zo21 zo04 zo01 eq_refl). Qed.
Lemma product_o21_o05 : mmul o21 o05 = o08.
Proof. exact (product_by_z zo21 zo05 zo08 eq_refl). Qed.
Lemma product_o21_o06 : mmul o21 o06 = o07.
Proof. exact (product_by_z zo21 zo06 zo07 eq_refl). Qed.
Lemma product_o21_o07 : mmul o21 o07 = o06.
Proof. exact (product_by_z zo21 zo07 zo06 eq_refl). Qed.
Lemma product_o21_o08 : mmul o21 o08 = o05.
Proof. exact (product_by_z zo21 zo08 zo05 eq_refl). Qed.
Lemma product_o21_o09 : mmul o21 o09 = o12.
Proof. exact (product_by_z zo21 zo09 zo12 eq_refl). Qed.
Lemma product_o21_o10 : mmul o21 o10 = o11.
Proof. exact (product_by_z zo21 zo10 zo11 eq_refl). Qed.
Lemma product_o21_o11 : mmul o21 o11 = o10.
Proof. exact (product_by_z zo21 zo11 zo10 eq_refl). Qed.
Lemma product_o21_o12 : mmul o21 o12 = o09.
Proof. exact (product_by_z zo21 zo12 zo09 eq_refl). Qed.
Lemma product_o21_o13 : mmul o21 o13 = o16.
Proof. exact (product_by_z zo21 zo13 zo16 eq_refl). Qed.
Lemma product_o21_o14 : mmul o21 o14 = o15.
Proof. exact (product_by_z zo21 zo14 zo15 eq_refl). Qed.
Lemma product_o21_o15 : mmul o21 o15 = o14.
Proof. exact (product_by_z zo21 zo15 zo14 eq_refl). Qed.
Lemma product_o21_o16 : mmul o21 o16 = o13.
Proof. exact (product_by_z zo21 zo16 zo13 eq_refl). Qed.
Lemma product_o21_o17 : mmul o21 o17 = o20.
Proof. exact (product_by_z zo21 zo17 zo20 eq_refl). Qed.
Lemma product_o21_o18 : mmul o21 o18 = o19.
Proof. exact (product_by_z zo21 zo18 zo19 eq_refl). Qed.
Lemma product_o21_o19 : mmul o21 o19 = o18.
Proof. exact (product_by_z zo21 zo19 zo18 eq_refl). Qed.
Lemma product_o21_o20 : mmul o21 o20 = o17.
Proof. exact (product_by_z zo21 zo20 zo17 eq_refl). Qed.
Lemma product_o21_o21 : mmul o21 o21 = o24.
Proof. exact (product_by_z zo21 zo21 zo24 eq_refl). Qed.
Lemma product_o21_o22 : mmul o21 o22 = o23.
Proof. exact (product_by_z zo21 zo22 zo23 eq_refl). Qed.
Lemma product_o21_o23 : mmul o21 o23 = o22.
Proof. exact (product_by_z zo21 zo23 zo22 eq_refl). Qed.
Lemma product_o21_o24 : mmul o21 o24 = o21.
Proof. exact (product_by_z zo21 zo24 zo21 eq_refl). Qed.
Lemma product_o22_o01 : mmul o22 o01 = o02.
Proof. exact (product_by_z zo22 zo01 zo02 eq_refl). Qed.
Lemma product_o22_o02 : mmul o22 o02 = o04.
Proof. exact (product_by_z zo22 zo02 zo04 eq_refl). Qed.
Lemma product_o22_o03 : mmul o22 o03 = o01.
Proof. exact (product_by_z zo22 zo03 zo01 eq_refl). Qed.
Lemma product_o22_o04 : mmul o22 o04 = o03.
Proof. exact (product_by_z zo22 zo04 zo03 eq_refl). Qed.
Lemma product_o22_o05 : mmul o22 o05 = o07.
Proof. exact (product_by_z zo22 zo05 zo07 eq_refl). Qed.
Lemma product_o22_o06 : mmul o22 o06 = o05.
Proof. exact (product_by_z zo22 zo06 zo05 eq_refl). Qed.
Lemma product_o22_o07 : mmul o22 o07 = o08.
Proof. exact (product_by_z zo22 zo07 zo08 eq_refl). Qed.
Lemma product_o22_o08 : mmul o22 o08 = o06.
Proof. exact (product_by_z zo22 zo08 zo06 eq_refl). Qed.
Lemma product_o22_o09 : mmul o22 o09 = o10.
Proof. exact (product_by_z zo22 zo09 zo10 eq_refl). Qed.
Lemma product_o22_o10 : mmul o22 o10 = o12.
Proof. exact (product_by_z zo22 zo10 zo12 eq_refl). Qed.
Lemma product_o22_o11 : mmul o22 o11 = o09.
Proof. exact (product_by_z zo22 zo11 zo09 eq_refl). Qed.
Lemma product_o22_o12 : mmul o22 o12 = o11.
Proof. exact (product_by_z zo22 zo12 zo11 eq_refl). Qed.
Lemma product_o22_o13 : mmul o22 o13 = o15.
Proof. exact (product_by_z zo22 zo13 zo15 eq_refl). Qed.
Lemma product_o22_o14 : mmul o22 o14 = o13.
Proof. exact (product_by_z zo22 zo14 zo13 eq_refl). Qed.
Lemma product_o22_o15 : mmul o22 o15 = o16.
Proof. exact (product_by_z zo22 zo15 zo16 eq_refl). Qed.
Lemma product_o22_o16 : mmul o22 o16 = o14.
Proof. exact (product_by_z zo22 zo16 zo14 eq_refl). Qed.
Lemma product_o22_o17 : mmul o22 o17 = o18.
Proof. exact (product_by_z zo22 zo17 zo18 eq_refl). Qed.
Lemma product_o22_o18 : mmul o22 o18 = o20.
Proof. exact (product_by_z zo22 zo18 zo20 eq_refl). Qed.
Lemma product_o22_o19 : mmul o22 o19 = o17.
Proof. exact (product_by_z zo22 zo19 zo17 eq_refl). Qed.
Lemma product_o22_o20 : mmul o22 o20 = o19.
Proof. exact (product_by_z zo22 zo20 zo19 eq_refl). Qed.
Lemma product_o22_o21 : mmul o22 o21 = o23.
Proof. exact (product_by_z zo22 zo21 zo23 eq_refl). Qed.
Lemma product_o22_o22 : mmul o22 o22 = o21.
Proof. exact (product_by_z zo22 zo22 zo21 eq_refl). Qed.
Lemma product_o22_o23 : mmul o22 o23 = o24.
Proof. exact (product_by_z zo22 zo23 zo24 eq_refl). Qed.
Lemma product_o22_o24 : mmul o22 o24 = o22.
Proof. exact (product_by_z zo22 zo24 zo22 eq_refl). Qed.
Lemma product_o23_o01 : mmul o23 o01 = o03.
Proof. exact (product_by_z zo23 zo01 zo03 eq_refl). Qed.
Lemma product_o23_o02 : mmul o23 o02 = o01.
Proof. exact (product_by_z zo23 zo02 zo01 eq_refl). Qed.
Lemma product_o23_o03 : mmul o23 o03 = o04.
Proof. exact (product_by_z zo23 zo03 zo04 eq_refl). Qed.
Lemma product_o23_o04 : mmul o23 o04 = o02.
Proof. exact (product_by_z zo23 zo04 zo02 eq_refl). Qed.
Lemma product_o23_o05 : mmul o23 o05 = o06.
Proof. exact (product_by_z zo23 zo05 zo06 eq_refl). Qed.
Lemma product_o23_o06 : mmul o23 o06 = o08.
Proof. exact (product_by_z zo23 zo06 zo08 eq_refl). Qed.
Lemma product_o23_o07 : mmul o23 o07 = o05.
Proof. exact (product_by_z zo23 zo07 zo05 eq_refl). Qed.
Lemma product_o23_o08 : mmul o23 o08 = o07.
Proof. exact (product_by_z zo23 zo08 zo07 eq_refl). Qed.
Lemma product_o23_o09 : mmul o23 o09 = o11.
Proof. exact (product_by_z zo23 zo09 zo11 eq_refl). Qed.
Lemma product_o23_o10 : mmul o23 o10 = o09.
Proof. exact (product_by_z zo23 zo10 zo09 eq_refl). Qed.
Lemma product_o23_o11 : mmul o23 o11 = o12.
Proof. exact (product_by_z zo23 zo11 zo12 eq_refl). Qed.
Lemma product_o23_o12 : mmul o23 o12 = o10.
Proof. exact (product_by_z zo23 zo12 zo10 eq_refl). Qed.
Lemma product_o23_o13 : mmul o23 o13 = o14.
Proof. exact (product_by_z zo23 zo13 zo14 eq_refl). Qed.
Lemma product_o23_o14 : mmul o23 o14 = o16.
Proof. exact (product_by_z zo23 zo14 zo16 eq_refl). Qed.
Lemma product_o23_o15 : mmul o23 o15 = o13.
Proof. exact (product_by_z zo23 zo15 zo13 eq_refl). Qed.
Lemma product_o23_o16 : mmul o23 o16 = o15.
Proof. exact (product_by_z zo23 zo16 zo15 eq_refl). Qed.
Lemma product_o23_o17 : mmul o23 o17 = o19.
Proof. exact (product_by_z zo23 zo17 zo19 eq_refl). Qed.
Lemma product_o23_o18 : mmul o23 o18 = o17.
Proof. exact (product_by_z zo23 zo18 zo17 eq_refl). Qed.
Lemma product_o23_o19 : mmul o23 o19 = o20.
Proof. exact (product_by_z zo23 zo19 zo20 eq_refl). Qed.
Lemma product_o23_o20 : mmul o23 o20 = o18.
Proof. exact (product_by_z zo23 zo20 zo18 eq_refl). Qed.
Lemma product_o23_o21 : mmul o23 o21 = o22.
Proof. exact (product_by_z zo23 zo21 zo22 eq_refl). Qed.
Lemma product_o23_o22 : mmul o23 o22 = o24.
Proof. exact (product_by_z zo23 zo22 zo24 eq_refl). Qed.
Lemma product_o23_o23 : mmul o23 o23 = o21.
Proof. exact (product_by_z zo23 zo23 zo21 eq_refl). Qed.
Lemma product_o23_o24 : mmul o23 o24 = o23.
Proof. exact (product_by_z zo23 zo24 zo23 eq_refl). Qed.
Lemma product_o24_o01 : mmul o24 o01 = o01.
Proof. exact (product_by_z zo24 zo01 zo01 eq_refl). Qed.
Lemma product_o24_o02 : mmul o24 o02 = o02.
Proof. exact (product_by_z zo24 zo02 zo02 eq_refl). Qed.
Lemma product_o24_o03 : mmul o24 o03 = o03.
Proof. exact (product_by_z zo24 zo03 zo03 eq_refl). Qed.
Lemma product_o24_o04 : mmul o24 o04 = o04.
Proof. exact (product_by_z zo24 zo04 zo04 eq_refl). Qed.
Lemma product_o24_o05 : mmul o24 o05 = o05.
Proof. exact (product_by_z zo24 zo05 zo05 eq_refl). Qed.
Lemma product_o24_o06 : mmul o24 o06 = o06.
Proof. exact (product_by_z zo24 zo06 zo06 eq_refl). Qed.
Lemma product_o24_o07 : mmul o24 o07 = o07.
Proof. exact (product_by_z zo24 zo07 zo07 eq_refl). Qed.
Lemma product_o24_o08 : mmul o24 o08 = o08.
Proof. exact (product_by_z zo24 zo08 zo08 eq_refl). Qed.
Lemma product_o24_o09 : mmul o24 o09 = o09.
Proof. exact (product_by_z zo24 zo09 zo09 eq_refl). Qed.
Lemma product_o24_o10 : mmul o24 o10 = o10.
Proof. exact (product_by_z zo24 zo10 zo10 eq_refl). Qed.
Lemma product_o24_o11 : mmul o24 o11 = o11.
Proof. exact (product_by_z zo24 zo11 zo11 eq_refl). Qed.
Lemma product_o24_o12 : mmul o24 o12 = o12.
Proof. exact (product_by_z zo24 zo12 zo12 eq_refl). Qed.
Lemma product_o24_o13 : mmul o24 o13 = o13.
Proof. exact (product_by_z zo24 zo13 zo13 eq_refl). Qed.
Lemma product_o24_o14 : mmul o24 o14 = o14.
Proof. exact (product_by_z zo24 zo14 zo14 eq_refl). Qed.
Lemma product_o24_o15 : mmul o24 o15 = o15.
Proof. exact (product_by_z zo24 zo15 zo15 eq_refl). Qed.
Lemma product_o24_o16 : mmul o24 o16 = o16.
Proof. exact (product_by_z zo24 zo16 zo16 eq_refl). Qed.
Lemma product_o24_o17 : mmul o24 o17 = o17.
Proof. exact (product_by_z zo24 zo17 zo17 eq_refl). Qed.
Lemma product_o24_o18 : mmul o24 o18 = o18.
Proof. exact (product_by_z zo24 zo18 zo18 eq_refl). Qed.
Lemma product_o24_o19 : mmul o24 o19 = o19.
Proof. exact (product_by_z zo24 zo19 zo19 eq_refl). Qed.
Lemma product_o24_o20 : mmul o24 o20 = o20.
Proof. exact (product_by_z zo24 zo20 zo20 eq_refl). Qed.
Lemma product_o24_o21 : mmul o24 o21 = o21.
Proof. exact (product_by_z zo24 zo21 zo21 eq_refl). Qed.
Lemma product_o24_o22 : mmul o24 o22 = o22.
Proof. exact (product_by_z zo24 zo22 zo22 eq_refl). Qed.
Lemma product_o24_o23 : mmul o24 o23 = o23.
Proof. exact (product_by_z zo24 zo23 zo23 eq_refl). Qed.
Lemma product_o24_o24 : mmul o24 o24 = o24.
Proof. exact (product_by_z zo24 zo24 zo24 eq_refl). Qed.
Lemma inverse_o01 : mmul o01 o01 = ident /\ mmul o01 o01 = ident.
Proof. exact (conj (product_by_z zo01 zo01 zid eq_refl) (product_by_z zo01 zo01 zid eq_refl)). Qed.
Lemma inverse_o02 : mmul o02 o02 = ident /\ mmul o02 o02 = ident.
Proof. exact (conj (product_by_z zo02 zo02 zid eq_refl) (product_by_z zo02 zo02 zid eq_refl)). Qed.
Lemma inverse_o03 : mmul o03 o03 = ident /\ mmul o03 o03 = ident.
Proof. exact (conj (product_by_z zo03 zo03 zid eq_refl) (product_by_z zo03 zo03 zid eq_refl)). Qed.
Lemma inverse_o04 : mmul o04 o04 = ident /\ mmul o04 o04 = ident.
Proof. exact (conj (product_by_z zo04 zo04 zid eq_refl) (product_by_z zo04 zo04 zid eq_refl)). Qed.
Lemma inverse_o05 : mmul o05 o05 = ident /\ mmul o05 o05 = ident.
Proof. exact (conj (product_by_z zo05 zo05 zid eq_refl) (product_by_z zo05 zo05 zid eq_refl)). Qed.
Lemma inverse_o06 : mmul o06 o13 = ident /\ mmul o13 o06 = ident.
Proof. exact (conj (product_by_z zo06 zo13 zid eq_refl) (product_by_z zo13 zo06 zid eq_refl)). Qed.
Lemma inverse_o07 : mmul o07 o09 = ident /\ mmul o09 o07 = ident.
Proof. exact (conj (product_by_z zo07 zo09 zid eq_refl) (product_by_z zo09 zo07 zid eq_refl)). Qed.
Lemma inverse_o08 : mmul o08 o17 = ident /\ mmul o17 o08 = ident.
Proof. exact (conj (product_by_z zo08 zo17 zid eq_refl) (product_by_z zo17 zo08 zid eq_refl)). Qed.
Lemma inverse_o09 : mmul o09 o07 = ident /\ mmul o07 o09 = ident.
Proof. exact (conj (product_by_z zo09 zo07 zid eq_refl) (product_by_z zo07 zo09 zid eq_refl)). Qed.
Lemma inverse_o10 : mmul o10 o10 = ident /\ mmul o10 o10 = ident.
Proof. exact (conj (product_by_z zo10 zo10 zid eq_refl) (product_by_z zo10 zo10 zid eq_refl)). Qed.
Lemma inverse_o11 : mmul o11 o15 = ident /\ mmul o15 o11 = ident.
Proof. exact (conj (product_by_z zo11 zo15 zid eq_refl) (product_by_z zo15 zo11 zid eq_refl)). Qed.
Lemma inverse_o12 : mmul o12 o18 = ident /\ mmul o18 o12 = ident.
Proof. exact (conj (product_by_z zo12 zo18 zid eq_refl) (product_by_z zo18 zo12 zid eq_refl)). Qed.
Lemma inverse_o13 : mmul o13 o06 = ident /\ mmul o06 o13 = ident.
Proof. exact (conj (product_by_z zo13 zo06 zid eq_refl) (product_by_z zo06 zo13 zid eq_refl)). Qed.
Lemma inverse_o14 : mmul o14 o14 = ident /\ mmul o14 o14 = ident.
Proof. exact (conj (product_by_z zo14 zo14 zid eq_refl) (product_by_z zo14 zo14 zid eq_refl)). Qed.
Lemma inverse_o15 : mmul o15 o11 = ident /\ mmul o11 o15 = ident.
Proof. exact (conj (product_by_z zo15 zo11 zid eq_refl) (product_by_z zo11 zo15 zid eq_refl)). Qed.
Lemma inverse_o16 : mmul o16 o19 = ident /\ mmul o19 o16 = ident.
Proof. exact (conj (product_by_z zo16 zo19 zid eq_refl) (product_by_z zo19 zo16 zid eq_refl)). Qed.
Lemma inverse_o17 : mmul o17 o08 = ident /\ mmul o08 o17 = ident.
Proof. exact (conj (product_by_z zo17 zo08 zid eq_refl) (product_by_z zo08 zo17 zid eq_refl)). Qed.
Lemma inverse_o18 : mmul o18 o12 = ident /\ mmul o12 o18 = ident.
Proof. exact (conj (product_by_z zo18 zo12 zid eq_refl) (product_by_z zo12 zo18 zid eq_refl)). Qed.
Lemma inverse_o19 : mmul o19 o16 = ident /\ mmul o16 o19 = ident.
Proof. exact (conj (product_by_z zo19 zo16 zid eq_refl) (product_by_z zo16 zo19 zid eq_refl)). Qed.
Lemma inverse_o20 : mmul o20 o20 = ident /\ mmul o20 o20 = ident.
Proof. exact (conj (product_by_z zo20 zo20 zid eq_refl) (product_by_z zo20 zo20 zid eq_refl)). Qed.
Lemma inverse_o21 : mmul o21 o21 = ident /\ mmul o21 o21 = ident.
Proof. exact (conj (product_by_z zo21 zo21 zid eq_refl) (product_by_z zo21 zo21 zid eq_refl)). Qed.
Lemma inverse_o22 : mmul o22 o23 = ident /\ mmul o23 o22 = ident.
Proof. exact (conj (product_by_z zo22 zo23 zid eq_refl) (product_by_z zo23 zo22 zid eq_refl)). Qed.
Lemma inverse_o23 : mmul o23 o22 = ident /\ mmul o22 o23 = ident.
Proof. exact (conj (product_by_z zo23 zo22 zid eq_refl) (product_by_z zo22 zo23 zid eq_refl)). Qed.
Lemma inverse_o24 : mmul o24 o24 = ident /\ mmul o24 o24 = ident.
Proof. exact (conj (product_by_z zo24 zo24 zid eq_refl) (product_by_z zo24 zo24 zid eq_refl)). Qed.
Definition zeqb (a b : zmat) : bool :=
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
Definition zorientations : list zmat := [zo01; zo02; zo03; zo04; zo05; zo06; zo07; zo08; zo09; zo10; zo11; zo12; zo13; zo14; zo15; zo16; zo17; zo18; zo19; zo20; zo21; zo22; zo23; zo24].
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
Theorem group_inverses : forall a : mat, In a orientations -> exists b : mat, In b orientations /\ mmul a b = ident /\ mmul b a = ident.
Proof.
  intros a Ha. cbv [orientations In] in Ha.
  destruct Ha as [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | []]]]]]]]]]]]]]]]]]]]]]]]].
  - exact (ex_intro _ o01 (conj in_o01 inverse_o01)).
  - exact (ex_intro _ o02 (conj in_o02 inverse_o02)).
  - exact (ex_intro _ o03 (conj in_o03 inverse_o03)).
  - exact (ex_intro _ o04 (conj in_o04 inverse_o04)).
  - exact (ex_intro _ o05 (conj in_o05 inverse_o05)).
  - exact (ex_intro _ o13 (conj in_o13 inverse_o06)).
  - exact (ex_intro _ o09 (conj in_o09 inverse_o07)).
  - exact (ex_intro _ o17 (conj in_o17 inverse_o08)).
  - exact (ex_intro _ o07 (conj in_o07 inverse_o09)).
  - exact (ex_intro _ o10 (conj in_o10 inverse_o10)).
  - exact (ex_intro _ o15 (conj in_o15 inverse_o11)).
  - exact (ex_intro _ o18 (conj in_o18 inverse_o12)).
  - exact (ex_intro _ o06 (conj in_o06 inverse_o13)).
  - exact (ex_intro _ o14 (conj in_o14 inverse_o14)).
  - exact (ex_intro _ o11 (conj in_o11 inverse_o15)).
  - exact (ex_intro _ o19 (conj in_o19 inverse_o16)).
  - exact (ex_intro _ o08 (conj in_o08 inverse_o17)).
  - exact (ex_intro _ o12 (conj in_o12 inverse_o18)).
  - exact (ex_intro _ o16 (conj in_o16 inverse_o19)).
  - exact (ex_intro _ o20 (conj in_o20 inverse_o20)).
  - exact (ex_intro _ o21 (conj in_o21 inverse_o21)).
  - exact (ex_intro _ o23 (conj in_o23 inverse_o22)).
  - exact (ex_intro _ o22 (conj in_o22 inverse_o23)).
  - exact (ex_intro _ o24 (conj in_o24 inverse_o24)).
Qed.

End Cube.
Import ListNotations.
Open Scope R_scope.
(* The convention: intrinsic YZX, R = Ry(heading) Rz(attitude) Rx(bank); angles t1, t2, t3 in application order (heading, attitude, bank). *)
Definition product (c1 s1 c2 s2 c3 s3 : R) : mat := mmul (mmul (ey c1 s1) (ez c2 s2)) (ex c3 s3).
Definition rot (t1 t2 t3 : R) : mat := product (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3).
(* The closed form rotproof states. *)
Definition closed (c1 s1 c2 s2 c3 s3 : R) : mat := Mat
  (c1*c2)
  (-c1*s2*c3 + s1*s3)
  (c1*s2*s3 + s1*c3)
  (s2)
  (c2*c3)
  (-c2*s3)
  (-s1*c2)
  (s1*s2*c3 + c1*s3)
  (-s1*s2*s3 + c1*c3).

(* closed-form: the product of the elementary rotations is the closed form, entry by entry. *)
Lemma closed_form_11 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m11 (product c1 s1 c2 s2 c3 s3) = m11 (closed c1 s1 c2 s2 c3 s3).
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (0)
    (0)
    (0)
    H1 H2 H3).
  cbv [product closed mmul mtr ex ey ez m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma closed_form_12 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m12 (product c1 s1 c2 s2 c3 s3) = m12 (closed c1 s1 c2 s2 c3 s3).
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (0)
    (0)
    (0)
    H1 H2 H3).
  cbv [product closed mmul mtr ex ey ez m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma closed_form_13 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m13 (product c1 s1 c2 s2 c3 s3) = m13 (closed c1 s1 c2 s2 c3 s3).
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (0)
    (0)
    (0)
    H1 H2 H3).
  cbv [product closed mmul mtr ex ey ez m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma closed_form_21 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m21 (product c1 s1 c2 s2 c3 s3) = m21 (closed c1 s1 c2 s2 c3 s3).
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (0)
    (0)
    (0)
    H1 H2 H3).
  cbv [product closed mmul mtr ex ey ez m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma closed_form_22 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m22 (product c1 s1 c2 s2 c3 s3) = m22 (closed c1 s1 c2 s2 c3 s3).
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (0)
    (0)
    (0)
    H1 H2 H3).
  cbv [product closed mmul mtr ex ey ez m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma closed_form_23 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m23 (product c1 s1 c2 s2 c3 s3) = m23 (closed c1 s1 c2 s2 c3 s3).
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (0)
    (0)
    (0)
    H1 H2 H3).
  cbv [product closed mmul mtr ex ey ez m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma closed_form_31 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m31 (product c1 s1 c2 s2 c3 s3) = m31 (closed c1 s1 c2 s2 c3 s3).
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (0)
    (0)
    (0)
    H1 H2 H3).
  cbv [product closed mmul mtr ex ey ez m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma closed_form_32 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m32 (product c1 s1 c2 s2 c3 s3) = m32 (closed c1 s1 c2 s2 c3 s3).
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (0)
    (0)
    (0)
    H1 H2 H3).
  cbv [product closed mmul mtr ex ey ez m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma closed_form_33 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m33 (product c1 s1 c2 s2 c3 s3) = m33 (closed c1 s1 c2 s2 c3 s3).
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (0)
    (0)
    (0)
    H1 H2 H3).
  cbv [product closed mmul mtr ex ey ez m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Theorem closed_form : forall t1 t2 t3 : R,
  rot t1 t2 t3 = closed (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3).
Proof.
  intros t1 t2 t3. unfold rot.
  apply mat_eq.
  - exact (closed_form_11 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
  - exact (closed_form_12 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
  - exact (closed_form_13 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
  - exact (closed_form_21 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
  - exact (closed_form_22 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
  - exact (closed_form_23 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
  - exact (closed_form_31 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
  - exact (closed_form_32 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
  - exact (closed_form_33 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
Qed.

(* orthogonality: R^T R = I for all real angles. *)
Lemma orthogonality_11 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m11 (mmul (mtr (closed c1 s1 c2 s2 c3 s3)) (closed c1 s1 c2 s2 c3 s3)) = m11 ident.
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (c2^2)
    (1)
    (0)
    H1 H2 H3).
  cbv [closed mmul mtr ident m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma orthogonality_12 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m12 (mmul (mtr (closed c1 s1 c2 s2 c3 s3)) (closed c1 s1 c2 s2 c3 s3)) = m12 ident.
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (-c2*s2*c3)
    (0)
    (0)
    H1 H2 H3).
  cbv [closed mmul mtr ident m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma orthogonality_13 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m13 (mmul (mtr (closed c1 s1 c2 s2 c3 s3)) (closed c1 s1 c2 s2 c3 s3)) = m13 ident.
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (c2*s2*s3)
    (0)
    (0)
    H1 H2 H3).
  cbv [closed mmul mtr ident m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma orthogonality_21 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m21 (mmul (mtr (closed c1 s1 c2 s2 c3 s3)) (closed c1 s1 c2 s2 c3 s3)) = m21 ident.
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (-c2*s2*c3)
    (0)
    (0)
    H1 H2 H3).
  cbv [closed mmul mtr ident m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma orthogonality_22 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m22 (mmul (mtr (closed c1 s1 c2 s2 c3 s3)) (closed c1 s1 c2 s2 c3 s3)) = m22 ident.
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (s2^2*c3^2 + s3^2)
    (c3^2)
    (1)
    H1 H2 H3).
  cbv [closed mmul mtr ident m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma orthogonality_23 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m23 (mmul (mtr (closed c1 s1 c2 s2 c3 s3)) (closed c1 s1 c2 s2 c3 s3)) = m23 ident.
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (-s2^2*c3*s3 + c3*s3)
    (-c3*s3)
    (0)
    H1 H2 H3).
  cbv [closed mmul mtr ident m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma orthogonality_31 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m31 (mmul (mtr (closed c1 s1 c2 s2 c3 s3)) (closed c1 s1 c2 s2 c3 s3)) = m31 ident.
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (c2*s2*s3)
    (0)
    (0)
    H1 H2 H3).
  cbv [closed mmul mtr ident m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma orthogonality_32 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m32 (mmul (mtr (closed c1 s1 c2 s2 c3 s3)) (closed c1 s1 c2 s2 c3 s3)) = m32 ident.
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (-s2^2*c3*s3 + c3*s3)
    (-c3*s3)
    (0)
    H1 H2 H3).
  cbv [closed mmul mtr ident m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma orthogonality_33 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m33 (mmul (mtr (closed c1 s1 c2 s2 c3 s3)) (closed c1 s1 c2 s2 c3 s3)) = m33 ident.
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (s2^2*s3^2 + c3^2)
    (s3^2)
    (1)
    H1 H2 H3).
  cbv [closed mmul mtr ident m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Theorem orthogonality : forall t1 t2 t3 : R, mmul (mtr (rot t1 t2 t3)) (rot t1 t2 t3) = ident.
Proof.
  intros t1 t2 t3. rewrite closed_form.
  apply mat_eq.
  - exact (orthogonality_11 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
  - exact (orthogonality_12 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
  - exact (orthogonality_13 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
  - exact (orthogonality_21 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
  - exact (orthogonality_22 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
  - exact (orthogonality_23 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
  - exact (orthogonality_31 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
  - exact (orthogonality_32 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
  - exact (orthogonality_33 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
Qed.

(* unit-determinant: det R = 1 for all real angles. *)
Lemma determinant_1 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  mdet (closed c1 s1 c2 s2 c3 s3) = 1.
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (c2^2*c3^2 + c2^2*s3^2 + s2^2*c3^2 + s2^2*s3^2)
    (c3^2 + s3^2)
    (1)
    H1 H2 H3).
  cbv [closed mdet m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Theorem unit_determinant : forall t1 t2 t3 : R, mdet (rot t1 t2 t3) = 1.
Proof.
  intros t1 t2 t3. rewrite closed_form.
  exact (determinant_1 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
Qed.

Definition zproduct (c1 s1 c2 s2 c3 s3 : Z) : zmat := zmul (zmul (zey c1 s1) (zez c2 s2)) (zex c3 s3).
Lemma product_z : forall c1 s1 c2 s2 c3 s3 : Z,
  product (IZR c1) (IZR s1) (IZR c2) (IZR s2) (IZR c3) (IZR s3) = to_r (zproduct c1 s1 c2 s2 c3 s3).
Proof.
  intros c1 s1 c2 s2 c3 s3. unfold product, zproduct.
  rewrite ?to_r_tr, ?to_r_mul, ?ex_z, ?ey_z, ?ez_z. reflexivity.
Qed.
Lemma grid_by_z : forall (c1 s1 c2 s2 c3 s3 : Z) (m : zmat), zproduct c1 s1 c2 s2 c3 s3 = m ->
  product (IZR c1) (IZR s1) (IZR c2) (IZR s2) (IZR c3) (IZR s3) = to_r m.
Proof. intros c1 s1 c2 s2 c3 s3 m H. rewrite product_z, H. reflexivity. Qed.

(* grid: each combination of multiples of 90 degrees gives the exact matrix of the table, from Coq's values of cos and sin. *)
Lemma grid_0_0_0 : rot (deg 0) (deg 0) (deg 0) = Mat (1) (0) (0) (0) (1) (0) (0) (0) (1).
Proof. unfold rot. rewrite cos_deg_0, sin_deg_0. exact (grid_by_z (1) (0) (1) (0) (1) (0) (ZMat (1) (0) (0) (0) (1) (0) (0) (0) (1)) eq_refl). Qed.
Lemma grid_0_0_90 : rot (deg 0) (deg 0) (deg 90) = Mat (1) (0) (0) (0) (0) (-1) (0) (1) (0).
Proof. unfold rot. rewrite cos_deg_0, sin_deg_0, cos_deg_90, sin_deg_90. exact (grid_by_z (1) (0) (1) (0) (0) (1) (ZMat (1) (0) (0) (0) (0) (-1) (0) (1) (0)) eq_refl). Qed.
Lemma grid_0_0_180 : rot (deg 0) (deg 0) (deg 180) = Mat (1) (0) (0) (0) (-1) (0) (0) (0) (-1).
Proof. unfold rot. rewrite cos_deg_0, sin_deg_0, cos_deg_180, sin_deg_180. exact (grid_by_z (1) (0) (1) (0) (-1) (0) (ZMat (1) (0) (0) (0) (-1) (0) (0) (0) (-1)) eq_refl). Qed.
Lemma grid_0_0_270 : rot (deg 0) (deg 0) (deg 270) = Mat (1) (0) (0) (0) (0) (1) (0) (-1) (0).
Proof. unfold rot. rewrite cos_deg_0, sin_deg_0, cos_deg_270, sin_deg_270. exact (grid_by_z (1) (0) (1) (0) (0) (-1) (ZMat (1) (0) (0) (0) (0) (1) (0) (-1) (0)) eq_refl). Qed.
Lemma grid_0_90_0 : rot (deg 0) (deg 90) (deg 0) = Mat (0) (-1) (0) (1) (0) (0) (0) (0) (1).
Proof. unfold rot. rewrite cos_deg_0, sin_deg_0, cos_deg_90, sin_deg_90. exact (grid_by_z (1) (0) (0) (1) (1) (0) (ZMat (0) (-1) (0) (1) (0) (0) (0) (0) (1)) eq_refl). Qed.
Lemma grid_0_90_90 : rot (deg 0) (deg 90) (deg 90) = Mat (0) (0) (1) (1) (0) (0) (0) (1) (0).
Proof. unfold rot. rewrite cos_deg_0, sin_deg_0, cos_deg_90, sin_deg_90. exact (grid_by_z (1) (0) (0) (1) (0) (1) (ZMat (0) (0) (1) (1) (0) (0) (0) (1) (0)) eq_refl). Qed.
Lemma grid_0_90_180 : rot (deg 0) (deg 90) (deg 180) = Mat (0) (1) (0) (1) (0) (0) (0) (0) (-1).
Proof. unfold rot. rewrite cos_deg_0, sin_deg_0, cos_deg_90, sin_deg_90, cos_deg_180, sin_deg_180. exact (grid_by_z (1) (0) (0) (1) (-1) (0) (ZMat (0) (1) (0) (1) (0) (0) (0) (0) (-1)) eq_refl). Qed.
Lemma grid_0_90_270 : rot (deg 0) (deg 90) (deg 270) = Mat (0) (0) (-1) (1) (0) (0) (0) (-1) (0).
Proof. unfold rot. rewrite cos_deg_0, sin_deg_0, cos_deg_90, sin_deg_90, cos_deg_270, sin_deg_270. exact (grid_by_z (1) (0) (0) (1) (0) (-1) (ZMat (0) (0) (-1) (1) (0) (0) (0) (-1) (0)) eq_refl). Qed.
Lemma grid_0_180_0 : rot (deg 0) (deg 180) (deg 0) = Mat (-1) (0) (0) (0) (-1) (0) (0) (0) (1).
Proof. unfold rot. rewrite cos_deg_0, sin_deg_0, cos_deg_180, sin_deg_180. exact (grid_by_z (1) (0) (-1) (0) (1) (0) (ZMat (-1) (0) (0) (0) (-1) (0) (0) (0) (1)) eq_refl). Qed.
Lemma grid_0_180_90 : rot (deg 0) (deg 180) (deg 90) = Mat (-1) (0) (0) (0) (0) (1) (0) (1) (0).
Proof. unfold rot. rewrite cos_deg_0, sin_deg_0, cos_deg_180, sin_deg_180, cos_deg_90, sin_deg_90. exact (grid_by_z (1) (0) (-1) (0) (0) (1) (ZMat (-1) (0) (0) (0) (0) (1) (0) (1) (0)) eq_refl). Qed.
Lemma grid_0_180_180 : rot (deg 0) (deg 180) (deg 180) = Mat (-1) (0) (0) (0) (1) (0) (0) (0) (-1).
Proof. unfold rot. rewrite cos_deg_0, sin_deg_0, cos_deg_180, sin_deg_180. exact (grid_by_z (1) (0) (-1) (0) (-1) (0) (ZMat (-1) (0) (0) (0) (1) (0) (0) (0) (-1)) eq_refl). Qed.
Lemma grid_0_180_270 : rot (deg 0) (deg 180) (deg 270) = Mat (-1) (0) (0) (0) (0) (-1) (0) (-1) (0).
Proof. unfold rot. rewrite cos_deg_0, sin_deg_0, cos_deg_180, sin_deg_180, cos_deg_270, sin_deg_270. exact (grid_by_z (1) (0) (-1) (0) (0) (-1) (ZMat (-1) (0) (0) (0) (0) (-1) (0) (-1) (0)) eq_refl). Qed.
Lemma grid_0_270_0 : rot (deg 0) (deg 270) (deg 0) = Mat (0) (1) (0) (-1) (0) (0) (0) (0) (1).
Proof. unfold rot. rewrite cos_deg_0, sin_deg_0, cos_deg_270, sin_deg_270. exact (grid_by_z (1) (0) (0) (-1) (1) (0) (ZMat (0) (1) (0) (-1) (0) (0) (0) (0) (1)) eq_refl). Qed.
Lemma grid_0_270_90 : rot (deg 0) (deg 270) (deg 90) = Mat (0) (0) (-1) (-1) (0) (0) (0) (1) (0).
Proof. unfold rot. rewrite cos_deg_0, sin_deg_0, cos_deg_270, sin_deg_270, cos_deg_90, sin_deg_90. exact (grid_by_z (1) (0) (0) (-1) (0) (1) (ZMat (0) (0) (-1) (-1) (0) (0) (0) (1) (0)) eq_refl). Qed.
Lemma grid_0_270_180 : rot (deg 0) (deg 270) (deg 180) = Mat (0) (-1) (0) (-1) (0) (0) (0) (0) (-1).
Proof. unfold rot. rewrite cos_deg_0, sin_deg_0, cos_deg_270, sin_deg_270, cos_deg_180, sin_deg_180. exact (grid_by_z (1) (0) (0) (-1) (-1) (0) (ZMat (0) (-1) (0) (-1) (0) (0) (0) (0) (-1)) eq_refl). Qed.
Lemma grid_0_270_270 : rot (deg 0) (deg 270) (deg 270) = Mat (0) (0) (1) (-1) (0) (0) (0) (-1) (0).
Proof. unfold rot. rewrite cos_deg_0, sin_deg_0, cos_deg_270, sin_deg_270. exact (grid_by_z (1) (0) (0) (-1) (0) (-1) (ZMat (0) (0) (1) (-1) (0) (0) (0) (-1) (0)) eq_refl). Qed.
Lemma grid_90_0_0 : rot (deg 90) (deg 0) (deg 0) = Mat (0) (0) (1) (0) (1) (0) (-1) (0) (0).
Proof. unfold rot. rewrite cos_deg_90, sin_deg_90, cos_deg_0, sin_deg_0. exact (grid_by_z (0) (1) (1) (0) (1) (0) (ZMat (0) (0) (1) (0) (1) (0) (-1) (0) (0)) eq_refl). Qed.
Lemma grid_90_0_90 : rot (deg 90) (deg 0) (deg 90) = Mat (0) (1) (0) (0) (0) (-1) (-1) (0) (0).
Proof. unfold rot. rewrite cos_deg_90, sin_deg_90, cos_deg_0, sin_deg_0. exact (grid_by_z (0) (1) (1) (0) (0) (1) (ZMat (0) (1) (0) (0) (0) (-1) (-1) (0) (0)) eq_refl). Qed.
Lemma grid_90_0_180 : rot (deg 90) (deg 0) (deg 180) = Mat (0) (0) (-1) (0) (-1) (0) (-1) (0) (0).
Proof. unfold rot. rewrite cos_deg_90, sin_deg_90, cos_deg_0, sin_deg_0, cos_deg_180, sin_deg_180. exact (grid_by_z (0) (1) (1) (0) (-1) (0) (ZMat (0) (0) (-1) (0) (-1) (0) (-1) (0) (0)) eq_refl). Qed.
Lemma grid_90_0_270 : rot (deg 90) (deg 0) (deg 270) = Mat (0) (-1) (0) (0) (0) (1) (-1) (0) (0).
Proof. unfold rot. rewrite cos_deg_90, sin_deg_90, cos_deg_0, sin_deg_0, cos_deg_270, sin_deg_270. exact (grid_by_z (0) (1) (1) (0) (0) (-1) (ZMat (0) (-1) (0) (0) (0) (1) (-1) (0) (0)) eq_refl). Qed.
Lemma grid_90_90_0 : rot (deg 90) (deg 90) (deg 0) = Mat (0) (0) (1) (1) (0) (0) (0) (1) (0).
Proof. unfold rot. rewrite cos_deg_90, sin_deg_90, cos_deg_0, sin_deg_0. exact (grid_by_z (0) (1) (0) (1) (1) (0) (ZMat (0) (0) (1) (1) (0) (0) (0) (1) (0)) eq_refl). Qed.
Lemma grid_90_90_90 : rot (deg 90) (deg 90) (deg 90) = Mat (0) (1) (0) (1) (0) (0) (0) (0) (-1).
Proof. unfold rot. rewrite cos_deg_90, sin_deg_90. exact (grid_by_z (0) (1) (0) (1) (0) (1) (ZMat (0) (1) (0) (1) (0) (0) (0) (0) (-1)) eq_refl). Qed.
Lemma grid_90_90_180 : rot (deg 90) (deg 90) (deg 180) = Mat (0) (0) (-1) (1) (0) (0) (0) (-1) (0).
Proof. unfold rot. rewrite cos_deg_90, sin_deg_90, cos_deg_180, sin_deg_180. exact (grid_by_z (0) (1) (0) (1) (-1) (0) (ZMat (0) (0) (-1) (1) (0) (0) (0) (-1) (0)) eq_refl). Qed.
Lemma grid_90_90_270 : rot (deg 90) (deg 90) (deg 270) = Mat (0) (-1) (0) (1) (0) (0) (0) (0) (1).
Proof. unfold rot. rewrite cos_deg_90, sin_deg_90, cos_deg_270, sin_deg_270. exact (grid_by_z (0) (1) (0) (1) (0) (-1) (ZMat (0) (-1) (0) (1) (0) (0) (0) (0) (1)) eq_refl). Qed.
Lemma grid_90_180_0 : rot (deg 90) (deg 180) (deg 0) = Mat (0) (0) (1) (0) (-1) (0) (1) (0) (0).
Proof. unfold rot. rewrite cos_deg_90, sin_deg_90, cos_deg_180, sin_deg_180, cos_deg_0, sin_deg_0. exact (grid_by_z (0) (1) (-1) (0) (1) (0) (ZMat (0) (0) (1) (0) (-1) (0) (1) (0) (0)) eq_refl). Qed.
Lemma grid_90_180_90 : rot (deg 90) (deg 180) (deg 90) = Mat (0) (1) (0) (0) (0) (1) (1) (0) (0).
Proof. unfold rot. rewrite cos_deg_90, sin_deg_90, cos_deg_180, sin_deg_180. exact (grid_by_z (0) (1) (-1) (0) (0) (1) (ZMat (0) (1) (0) (0) (0) (1) (1) (0) (0)) eq_refl). Qed.
Lemma grid_90_180_180 : rot (deg 90) (deg 180) (deg 180) = Mat (0) (0) (-1) (0) (1) (0) (1) (0) (0).
Proof. unfold rot. rewrite cos_deg_90, sin_deg_90, cos_deg_180, sin_deg_180. exact (grid_by_z (0) (1) (-1) (0) (-1) (0) (ZMat (0) (0) (-1) (0) (1) (0) (1) (0) (0)) eq_refl). Qed.
Lemma grid_90_180_270 : rot (deg 90) (deg 180) (deg 270) = Mat (0) (-1) (0) (0) (0) (-1) (1) (0) (0).
Proof. unfold rot. rewrite cos_deg_90, sin_deg_90, cos_deg_180, sin_deg_180, cos_deg_270, sin_deg_270. exact (grid_by_z (0) (1) (-1) (0) (0) (-1) (ZMat (0) (-1) (0) (0) (0) (-1) (1) (0) (0)) eq_refl). Qed.
Lemma grid_90_270_0 : rot (deg 90) (deg 270) (deg 0) = Mat (0) (0) (1) (-1) (0) (0) (0) (-1) (0).
Proof. unfold rot. rewrite cos_deg_90, sin_deg_90, cos_deg_270, sin_deg_270, cos_deg_0, sin_deg_0. exact (grid_by_z (0) (1) (0) (-1) (1) (0) (ZMat (0) (0) (1) (-1) (0) (0) (0) (-1) (0)) eq_refl). Qed.
Lemma grid_90_270_90 : rot (deg 90) (deg 270) (deg 90) = Mat (0) (1) (0) (-1) (0) (0) (0) (0) (1).
Proof. unfold rot. rewrite cos_deg_90, sin_deg_90, cos_deg_270, sin_deg_270. exact (grid_by_z (0) (1) (0) (-1) (0) (1) (ZMat (0) (1) (0) (-1) (0) (0) (0) (0) (1)) eq_refl). Qed.
Lemma grid_90_270_180 : rot (deg 90) (deg 270) (deg 180) = Mat (0) (0) (-1) (-1) (0) (0) (0) (1) (0).
Proof. unfold rot. rewrite cos_deg_90, sin_deg_90, cos_deg_270, sin_deg_270, cos_deg_180, sin_deg_180. exact (grid_by_z (0) (1) (0) (-1) (-1) (0) (ZMat (0) (0) (-1) (-1) (0) (0) (0) (1) (0)) eq_refl). Qed.
Lemma grid_90_270_270 : rot (deg 90) (deg 270) (deg 270) = Mat (0) (-1) (0) (-1) (0) (0) (0) (0) (-1).
Proof. unfold rot. rewrite cos_deg_90, sin_deg_90, cos_deg_270, sin_deg_270. exact (grid_by_z (0) (1) (0) (-1) (0) (-1) (ZMat (0) (-1) (0) (-1) (0) (0) (0) (0) (-1)) eq_refl). Qed.
Lemma grid_180_0_0 : rot (deg 180) (deg 0) (deg 0) = Mat (-1) (0) (0) (0) (1) (0) (0) (0) (-1).
Proof. unfold rot. rewrite cos_deg_180, sin_deg_180, cos_deg_0, sin_deg_0. exact (grid_by_z (-1) (0) (1) (0) (1) (0) (ZMat (-1) (0) (0) (0) (1) (0) (0) (0) (-1)) eq_refl). Qed.
Lemma grid_180_0_90 : rot (deg 180) (deg 0) (deg 90) = Mat (-1) (0) (0) (0) (0) (-1) (0) (-1) (0).
Proof. unfold rot. rewrite cos_deg_180, sin_deg_180, cos_deg_0, sin_deg_0, cos_deg_90, sin_deg_90. exact (grid_by_z (-1) (0) (1) (0) (0) (1) (ZMat (-1) (0) (0) (0) (0) (-1) (0) (-1) (0)) eq_refl). Qed.
Lemma grid_180_0_180 : rot (deg 180) (deg 0) (deg 180) = Mat (-1) (0) (0) (0) (-1) (0) (0) (0) (1).
Proof. unfold rot. rewrite cos_deg_180, sin_deg_180, cos_deg_0, sin_deg_0. exact (grid_by_z (-1) (0) (1) (0) (-1) (0) (ZMat (-1) (0) (0) (0) (-1) (0) (0) (0) (1)) eq_refl). Qed.
Lemma grid_180_0_270 : rot (deg 180) (deg 0) (deg 270) = Mat (-1) (0) (0) (0) (0) (1) (0) (1) (0).
Proof. unfold rot. rewrite cos_deg_180, sin_deg_180, cos_deg_0, sin_deg_0, cos_deg_270, sin_deg_270. exact (grid_by_z (-1) (0) (1) (0) (0) (-1) (ZMat (-1) (0) (0) (0) (0) (1) (0) (1) (0)) eq_refl). Qed.
Lemma grid_180_90_0 : rot (deg 180) (deg 90) (deg 0) = Mat (0) (1) (0) (1) (0) (0) (0) (0) (-1).
Proof. unfold rot. rewrite cos_deg_180, sin_deg_180, cos_deg_90, sin_deg_90, cos_deg_0, sin_deg_0. exact (grid_by_z (-1) (0) (0) (1) (1) (0) (ZMat (0) (1) (0) (1) (0) (0) (0) (0) (-1)) eq_refl). Qed.
Lemma grid_180_90_90 : rot (deg 180) (deg 90) (deg 90) = Mat (0) (0) (-1) (1) (0) (0) (0) (-1) (0).
Proof. unfold rot. rewrite cos_deg_180, sin_deg_180, cos_deg_90, sin_deg_90. exact (grid_by_z (-1) (0) (0) (1) (0) (1) (ZMat (0) (0) (-1) (1) (0) (0) (0) (-1) (0)) eq_refl). Qed.
Lemma grid_180_90_180 : rot (deg 180) (deg 90) (deg 180) = Mat (0) (-1) (0) (1) (0) (0) (0) (0) (1).
Proof. unfold rot. rewrite cos_deg_180, sin_deg_180, cos_deg_90, sin_deg_90. exact (grid_by_z (-1) (0) (0) (1) (-1) (0) (ZMat (0) (-1) (0) (1) (0) (0) (0) (0) (1)) eq_refl). Qed.
Lemma grid_180_90_270 : rot (deg 180) (deg 90) (deg 270) = Mat (0) (0) (1) (1) (0) (0) (0) (1) (0).
Proof. unfold rot. rewrite cos_deg_180, sin_deg_180, cos_deg_90, sin_deg_90, cos_deg_270, sin_deg_270. exact (grid_by_z (-1) (0) (0) (1) (0) (-1) (ZMat (0) (0) (1) (1) (0) (0) (0) (1) (0)) eq_refl). Qed.
Lemma grid_180_180_0 : rot (deg 180) (deg 180) (deg 0) = Mat (1) (0) (0) (0) (-1) (0) (0) (0) (-1).
Proof. unfold rot. rewrite cos_deg_180, sin_deg_180, cos_deg_0, sin_deg_0. exact (grid_by_z (-1) (0) (-1) (0) (1) (0) (ZMat (1) (0) (0) (0) (-1) (0) (0) (0) (-1)) eq_refl). Qed.
Lemma grid_180_180_90 : rot (deg 180) (deg 180) (deg 90) = Mat (1) (0) (0) (0) (0) (1) (0) (-1) (0).
Proof. unfold rot. rewrite cos_deg_180, sin_deg_180, cos_deg_90, sin_deg_90. exact (grid_by_z (-1) (0) (-1) (0) (0) (1) (ZMat (1) (0) (0) (0) (0) (1) (0) (-1) (0)) eq_refl). Qed.
Lemma grid_180_180_180 : rot (deg 180) (deg 180) (deg 180) = Mat (1) (0) (0) (0) (1) (0) (0) (0) (1).
Proof. unfold rot. rewrite cos_deg_180, sin_deg_180. exact (grid_by_z (-1) (0) (-1) (0) (-1) (0) (ZMat (1) (0) (0) (0) (1) (0) (0) (0) (1)) eq_refl). Qed.
Lemma grid_180_180_270 : rot (deg 180) (deg 180) (deg 270) = Mat (1) (0) (0) (0) (0) (-1) (0) (1) (0).
Proof. unfold rot. rewrite cos_deg_180, sin_deg_180, cos_deg_270, sin_deg_270. exact (grid_by_z (-1) (0) (-1) (0) (0) (-1) (ZMat (1) (0) (0) (0) (0) (-1) (0) (1) (0)) eq_refl). Qed.
Lemma grid_180_270_0 : rot (deg 180) (deg 270) (deg 0) = Mat (0) (-1) (0) (-1) (0) (0) (0) (0) (-1).
Proof. unfold rot. rewrite cos_deg_180, sin_deg_180, cos_deg_270, sin_deg_270, cos_deg_0, sin_deg_0. exact (grid_by_z (-1) (0) (0) (-1) (1) (0) (ZMat (0) (-1) (0) (-1) (0) (0) (0) (0) (-1)) eq_refl). Qed.
Lemma grid_180_270_90 : rot (deg 180) (deg 270) (deg 90) = Mat (0) (0) (1) (-1) (0) (0) (0) (-1) (0).
Proof. unfold rot. rewrite cos_deg_180, sin_deg_180, cos_deg_270, sin_deg_270, cos_deg_90, sin_deg_90. exact (grid_by_z (-1) (0) (0) (-1) (0) (1) (ZMat (0) (0) (1) (-1) (0) (0) (0) (-1) (0)) eq_refl). Qed.
Lemma grid_180_270_180 : rot (deg 180) (deg 270) (deg 180) = Mat (0) (1) (0) (-1) (0) (0) (0) (0) (1).
Proof. unfold rot. rewrite cos_deg_180, sin_deg_180, cos_deg_270, sin_deg_270. exact (grid_by_z (-1) (0) (0) (-1) (-1) (0) (ZMat (0) (1) (0) (-1) (0) (0) (0) (0) (1)) eq_refl). Qed.
Lemma grid_180_270_270 : rot (deg 180) (deg 270) (deg 270) = Mat (0) (0) (-1) (-1) (0) (0) (0) (1) (0).
Proof. unfold rot. rewrite cos_deg_180, sin_deg_180, cos_deg_270, sin_deg_270. exact (grid_by_z (-1) (0) (0) (-1) (0) (-1) (ZMat (0) (0) (-1) (-1) (0) (0) (0) (1) (0)) eq_refl). Qed.
Lemma grid_270_0_0 : rot (deg 270) (deg 0) (deg 0) = Mat (0) (0) (-1) (0) (1) (0) (1) (0) (0).
Proof. unfold rot. rewrite cos_deg_270, sin_deg_270, cos_deg_0, sin_deg_0. exact (grid_by_z (0) (-1) (1) (0) (1) (0) (ZMat (0) (0) (-1) (0) (1) (0) (1) (0) (0)) eq_refl). Qed.
Lemma grid_270_0_90 : rot (deg 270) (deg 0) (deg 90) = Mat (0) (-1) (0) (0) (0) (-1) (1) (0) (0).
Proof. unfold rot. rewrite cos_deg_270, sin_deg_270, cos_deg_0, sin_deg_0, cos_deg_90, sin_deg_90. exact (grid_by_z (0) (-1) (1) (0) (0) (1) (ZMat (0) (-1) (0) (0) (0) (-1) (1) (0) (0)) eq_refl). Qed.
Lemma grid_270_0_180 : rot (deg 270) (deg 0) (deg 180) = Mat (0) (0) (1) (0) (-1) (0) (1) (0) (0).
Proof. unfold rot. rewrite cos_deg_270, sin_deg_270, cos_deg_0, sin_deg_0, cos_deg_180, sin_deg_180. exact (grid_by_z (0) (-1) (1) (0) (-1) (0) (ZMat (0) (0) (1) (0) (-1) (0) (1) (0) (0)) eq_refl). Qed.
Lemma grid_270_0_270 : rot (deg 270) (deg 0) (deg 270) = Mat (0) (1) (0) (0) (0) (1) (1) (0) (0).
Proof. unfold rot. rewrite cos_deg_270, sin_deg_270, cos_deg_0, sin_deg_0. exact (grid_by_z (0) (-1) (1) (0) (0) (-1) (ZMat (0) (1) (0) (0) (0) (1) (1) (0) (0)) eq_refl). Qed.
Lemma grid_270_90_0 : rot (deg 270) (deg 90) (deg 0) = Mat (0) (0) (-1) (1) (0) (0) (0) (-1) (0).
Proof. unfold rot. rewrite cos_deg_270, sin_deg_270, cos_deg_90, sin_deg_90, cos_deg_0, sin_deg_0. exact (grid_by_z (0) (-1) (0) (1) (1) (0) (ZMat (0) (0) (-1) (1) (0) (0) (0) (-1) (0)) eq_refl). Qed.
Lemma grid_270_90_90 : rot (deg 270) (deg 90) (deg 90) = Mat (0) (-1) (0) (1) (0) (0) (0) (0) (1).
Proof. unfold rot. rewrite cos_deg_270, sin_deg_270, cos_deg_90, sin_deg_90. exact (grid_by_z (0) (-1) (0) (1) (0) (1) (ZMat (0) (-1) (0) (1) (0) (0) (0) (0) (1)) eq_refl). Qed.
Lemma grid_270_90_180 : rot (deg 270) (deg 90) (deg 180) = Mat (0) (0) (1) (1) (0) (0) (0) (1) (0).
Proof. unfold rot. rewrite cos_deg_270, sin_deg_270, cos_deg_90, sin_deg_90, cos_deg_180, sin_deg_180. exact (grid_by_z (0) (-1) (0) (1) (-1) (0) (ZMat (0) (0) (1) (1) (0) (0) (0) (1) (0)) eq_refl). Qed.
Lemma grid_270_90_270 : rot (deg 270) (deg 90) (deg 270) = Mat (0) (1) (0) (1) (0) (0) (0) (0) (-1).
Proof. unfold rot. rewrite cos_deg_270, sin_deg_270, cos_deg_90, sin_deg_90. exact (grid_by_z (0) (-1) (0) (1) (0) (-1) (ZMat (0) (1) (0) (1) (0) (0) (0) (0) (-1)) eq_refl). Qed.
Lemma grid_270_180_0 : rot (deg 270) (deg 180) (deg 0) = Mat (0) (0) (-1) (0) (-1) (0) (-1) (0) (0).
Proof. unfold rot. rewrite cos_deg_270, sin_deg_270, cos_deg_180, sin_deg_180, cos_deg_0, sin_deg_0. exact (grid_by_z (0) (-1) (-1) (0) (1) (0) (ZMat (0) (0) (-1) (0) (-1) (0) (-1) (0) (0)) eq_refl). Qed.
Lemma grid_270_180_90 : rot (deg 270) (deg 180) (deg 90) = Mat (0) (-1) (0) (0) (0) (1) (-1) (0) (0).
Proof. unfold rot. rewrite cos_deg_270, sin_deg_270, cos_deg_180, sin_deg_180, cos_deg_90, sin_deg_90. exact (grid_by_z (0) (-1) (-1) (0) (0) (1) (ZMat (0) (-1) (0) (0) (0) (1) (-1) (0) (0)) eq_refl). Qed.
Lemma grid_270_180_180 : rot (deg 270) (deg 180) (deg 180) = Mat (0) (0) (1) (0) (1) (0) (-1) (0) (0).
Proof. unfold rot. rewrite cos_deg_270, sin_deg_270, cos_deg_180, sin_deg_180. exact (grid_by_z (0) (-1) (-1) (0) (-1) (0) (ZMat (0) (0) (1) (0) (1) (0) (-1) (0) (0)) eq_refl). Qed.
Lemma grid_270_180_270 : rot (deg 270) (deg 180) (deg 270) = Mat (0) (1) (0) (0) (0) (-1) (-1) (0) (0).
Proof. unfold rot. rewrite cos_deg_270, sin_deg_270, cos_deg_180, sin_deg_180. exact (grid_by_z (0) (-1) (-1) (0) (0) (-1) (ZMat (0) (1) (0) (0) (0) (-1) (-1) (0) (0)) eq_refl). Qed.
Lemma grid_270_270_0 : rot (deg 270) (deg 270) (deg 0) = Mat (0) (0) (-1) (-1) (0) (0) (0) (1) (0).
Proof. unfold rot. rewrite cos_deg_270, sin_deg_270, cos_deg_0, sin_deg_0. exact (grid_by_z (0) (-1) (0) (-1) (1) (0) (ZMat (0) (0) (-1) (-1) (0) (0) (0) (1) (0)) eq_refl). Qed.
Lemma grid_270_270_90 : rot (deg 270) (deg 270) (deg 90) = Mat (0) (-1) (0) (-1) (0) (0) (0) (0) (-1).
Proof. unfold rot. rewrite cos_deg_270, sin_deg_270, cos_deg_90, sin_deg_90. exact (grid_by_z (0) (-1) (0) (-1) (0) (1) (ZMat (0) (-1) (0) (-1) (0) (0) (0) (0) (-1)) eq_refl). Qed.
Lemma grid_270_270_180 : rot (deg 270) (deg 270) (deg 180) = Mat (0) (0) (1) (-1) (0) (0) (0) (-1) (0).
Proof. unfold rot. rewrite cos_deg_270, sin_deg_270, cos_deg_180, sin_deg_180. exact (grid_by_z (0) (-1) (0) (-1) (-1) (0) (ZMat (0) (0) (1) (-1) (0) (0) (0) (-1) (0)) eq_refl). Qed.
Lemma grid_270_270_270 : rot (deg 270) (deg 270) (deg 270) = Mat (0) (1) (0) (-1) (0) (0) (0) (0) (1).
Proof. unfold rot. rewrite cos_deg_270, sin_deg_270. exact (grid_by_z (0) (-1) (0) (-1) (0) (-1) (ZMat (0) (1) (0) (-1) (0) (0) (0) (0) (1)) eq_refl). Qed.

(* twenty-four: the distinct orientations of the table. *)
Definition o01 : mat := Mat (1) (0) (0) (0) (1) (0) (0) (0) (1).
Definition o02 : mat := Mat (0) (0) (1) (0) (1) (0) (-1) (0) (0).
Definition o03 : mat := Mat (-1) (0) (0) (0) (1) (0) (0) (0) (-1).
Definition o04 : mat := Mat (0) (0) (-1) (0) (1) (0) (1) (0) (0).
Definition o05 : mat := Mat (0) (-1) (0) (1) (0) (0) (0) (0) (1).
Definition o06 : mat := Mat (0) (0) (1) (1) (0) (0) (0) (1) (0).
Definition o07 : mat := Mat (0) (1) (0) (1) (0) (0) (0) (0) (-1).
Definition o08 : mat := Mat (0) (0) (-1) (1) (0) (0) (0) (-1) (0).
Definition o09 : mat := Mat (0) (1) (0) (-1) (0) (0) (0) (0) (1).
Definition o10 : mat := Mat (0) (0) (1) (-1) (0) (0) (0) (-1) (0).
Definition o11 : mat := Mat (0) (-1) (0) (-1) (0) (0) (0) (0) (-1).
Definition o12 : mat := Mat (0) (0) (-1) (-1) (0) (0) (0) (1) (0).
Definition o13 : mat := Mat (1) (0) (0) (0) (0) (-1) (0) (1) (0).
Definition o14 : mat := Mat (0) (1) (0) (0) (0) (-1) (-1) (0) (0).
Definition o15 : mat := Mat (-1) (0) (0) (0) (0) (-1) (0) (-1) (0).
Definition o16 : mat := Mat (0) (-1) (0) (0) (0) (-1) (1) (0) (0).
Definition o17 : mat := Mat (1) (0) (0) (0) (-1) (0) (0) (0) (-1).
Definition o18 : mat := Mat (0) (0) (-1) (0) (-1) (0) (-1) (0) (0).
Definition o19 : mat := Mat (-1) (0) (0) (0) (-1) (0) (0) (0) (1).
Definition o20 : mat := Mat (0) (0) (1) (0) (-1) (0) (1) (0) (0).
Definition o21 : mat := Mat (1) (0) (0) (0) (0) (1) (0) (-1) (0).
Definition o22 : mat := Mat (0) (-1) (0) (0) (0) (1) (-1) (0) (0).
Definition o23 : mat := Mat (-1) (0) (0) (0) (0) (1) (0) (1) (0).
Definition o24 : mat := Mat (0) (1) (0) (0) (0) (1) (1) (0) (0).
Definition orientations : list mat := [o01; o02; o03; o04; o05; o06; o07; o08; o09; o10; o11; o12; o13; o14; o15; o16; o17; o18; o19; o20; o21; o22; o23; o24].
Definition grid_angles : list R := [0; 90; 180; 270].
Lemma in_at : forall k : nat, Nat.ltb k (length orientations) = true -> In (nth k orientations ident) orientations.
Proof. intros k H. apply nth_In. apply Nat.ltb_lt. exact H. Qed.
Lemma in_o01 : In o01 orientations.
Proof. exact (in_at 0 eq_refl). Qed.
Lemma in_o02 : In o02 orientations.
Proof. exact (in_at 1 eq_refl). Qed.
Lemma in_o03 : In o03 orientations.
Proof. exact (in_at 2 eq_refl). Qed.
Lemma in_o04 : In o04 orientations.
Proof. exact (in_at 3 eq_refl). Qed.
Lemma in_o05 : In o05 orientations.
Proof. exact (in_at 4 eq_refl). Qed.
Lemma in_o06 : In o06 orientations.
Proof. exact (in_at 5 eq_refl). Qed.
Lemma in_o07 : In o07 orientations.
Proof. exact (in_at 6 eq_refl). Qed.
Lemma in_o08 : In o08 orientations.
Proof. exact (in_at 7 eq_refl). Qed.
Lemma in_o09 : In o09 orientations.
Proof. exact (in_at 8 eq_refl). Qed.
Lemma in_o10 : In o10 orientations.
Proof. exact (in_at 9 eq_refl). Qed.
Lemma in_o11 : In o11 orientations.
Proof. exact (in_at 10 eq_refl). Qed.
Lemma in_o12 : In o12 orientations.
Proof. exact (in_at 11 eq_refl). Qed.
Lemma in_o13 : In o13 orientations.
Proof. exact (in_at 12 eq_refl). Qed.
Lemma in_o14 : In o14 orientations.
Proof. exact (in_at 13 eq_refl). Qed.
Lemma in_o15 : In o15 orientations.
Proof. exact (in_at 14 eq_refl). Qed.
Lemma in_o16 : In o16 orientations.
Proof. exact (in_at 15 eq_refl). Qed.
Lemma in_o17 : In o17 orientations.
Proof. exact (in_at 16 eq_refl). Qed.
Lemma in_o18 : In o18 orientations.
Proof. exact (in_at 17 eq_refl). Qed.
Lemma in_o19 : In o19 orientations.
Proof. exact (in_at 18 eq_refl). Qed.
Lemma in_o20 : In o20 orientations.
Proof. exact (in_at 19 eq_refl). Qed.
Lemma in_o21 : In o21 orientations.
Proof. exact (in_at 20 eq_refl). Qed.
Lemma in_o22 : In o22 orientations.
Proof. exact (in_at 21 eq_refl). Qed.
Lemma in_o23 : In o23 orientations.
Proof. exact (in_at 22 eq_refl). Qed.
Lemma in_o24 : In o24 orientations.
Proof. exact (in_at 23 eq_refl). Qed.
Theorem orientations_count : length orientations = 24%nat.
Proof. reflexivity. Qed.
Lemma grid_in_0_0 : forall c : R, In c grid_angles -> In (rot (deg 0) (deg 0) (deg c)) orientations.
Proof.
  intros c Hc. cbv [grid_angles In] in Hc. destruct Hc as [<- | [<- | [<- | [<- | []]]]].
  - exact (eq_ind_r (fun m => In m orientations) in_o01 grid_0_0_0).
  - exact (eq_ind_r (fun m => In m orientations) in_o13 grid_0_0_90).
  - exact (eq_ind_r (fun m => In m orientations) in_o17 grid_0_0_180).
  - exact (eq_ind_r (fun m => In m orientations) in_o21 grid_0_0_270).
Qed.
Lemma grid_in_0_90 : forall c : R, In c grid_angles -> In (rot (deg 0) (deg 90) (deg c)) orientations.
Proof.
  intros c Hc. cbv [grid_angles In] in Hc. destruct Hc as [<- | [<- | [<- | [<- | []]]]].
  - exact (eq_ind_r (fun m => In m orientations) in_o05 grid_0_90_0).
  - exact (eq_ind_r (fun m => In m orientations) in_o06 grid_0_90_90).
  - exact (eq_ind_r (fun m => In m orientations) in_o07 grid_0_90_180).
  - exact (eq_ind_r (fun m => In m orientations) in_o08 grid_0_90_270).
Qed.
Lemma grid_in_0_180 : forall c : R, In c grid_angles -> In (rot (deg 0) (deg 180) (deg c)) orientations.
Proof.
  intros c Hc. cbv [grid_angles In] in Hc. destruct Hc as [<- | [<- | [<- | [<- | []]]]].
  - exact (eq_ind_r (fun m => In m orientations) in_o19 grid_0_180_0).
  - exact (eq_ind_r (fun m => In m orientations) in_o23 grid_0_180_90).
  - exact (eq_ind_r (fun m => In m orientations) in_o03 grid_0_180_180).
  - exact (eq_ind_r (fun m => In m orientations) in_o15 grid_0_180_270).
Qed.
Lemma grid_in_0_270 : forall c : R, In c grid_angles -> In (rot (deg 0) (deg 270) (deg c)) orientations.
Proof.
  intros c Hc. cbv [grid_angles In] in Hc. destruct Hc as [<- | [<- | [<- | [<- | []]]]].
  - exact (eq_ind_r (fun m => In m orientations) in_o09 grid_0_270_0).
  - exact (eq_ind_r (fun m => In m orientations) in_o12 grid_0_270_90).
  - exact (eq_ind_r (fun m => In m orientations) in_o11 grid_0_270_180).
  - exact (eq_ind_r (fun m => In m orientations) in_o10 grid_0_270_270).
Qed.
Lemma grid_in_90_0 : forall c : R, In c grid_angles -> In (rot (deg 90) (deg 0) (deg c)) orientations.
Proof.
  intros c Hc. cbv [grid_angles In] in Hc. destruct Hc as [<- | [<- | [<- | [<- | []]]]].
  - exact (eq_ind_r (fun m => In m orientations) in_o02 grid_90_0_0).
  - exact (eq_ind_r (fun m => In m orientations) in_o14 grid_90_0_90).
  - exact (eq_ind_r (fun m => In m orientations) in_o18 grid_90_0_180).
  - exact (eq_ind_r (fun m => In m orientations) in_o22 grid_90_0_270).
Qed.
Lemma grid_in_90_90 : forall c : R, In c grid_angles -> In (rot (deg 90) (deg 90) (deg c)) orientations.
Proof.
  intros c Hc. cbv [grid_angles In] in Hc. destruct Hc as [<- | [<- | [<- | [<- | []]]]].
  - exact (eq_ind_r (fun m => In m orientations) in_o06 grid_90_90_0).
  - exact (eq_ind_r (fun m => In m orientations) in_o07 grid_90_90_90).
  - exact (eq_ind_r (fun m => In m orientations) in_o08 grid_90_90_180).
  - exact (eq_ind_r (fun m => In m orientations) in_o05 grid_90_90_270).
Qed.
Lemma grid_in_90_180 : forall c : R, In c grid_angles -> In (rot (deg 90) (deg 180) (deg c)) orientations.
Proof.
  intros c Hc. cbv [grid_angles In] in Hc. destruct Hc as [<- | [<- | [<- | [<- | []]]]].
  - exact (eq_ind_r (fun m => In m orientations) in_o20 grid_90_180_0).
  - exact (eq_ind_r (fun m => In m orientations) in_o24 grid_90_180_90).
  - exact (eq_ind_r (fun m => In m orientations) in_o04 grid_90_180_180).
  - exact (eq_ind_r (fun m => In m orientations) in_o16 grid_90_180_270).
Qed.
Lemma grid_in_90_270 : forall c : R, In c grid_angles -> In (rot (deg 90) (deg 270) (deg c)) orientations.
Proof.
  intros c Hc. cbv [grid_angles In] in Hc. destruct Hc as [<- | [<- | [<- | [<- | []]]]].
  - exact (eq_ind_r (fun m => In m orientations) in_o10 grid_90_270_0).
  - exact (eq_ind_r (fun m => In m orientations) in_o09 grid_90_270_90).
  - exact (eq_ind_r (fun m => In m orientations) in_o12 grid_90_270_180).
  - exact (eq_ind_r (fun m => In m orientations) in_o11 grid_90_270_270).
Qed.
Lemma grid_in_180_0 : forall c : R, In c grid_angles -> In (rot (deg 180) (deg 0) (deg c)) orientations.
Proof.
  intros c Hc. cbv [grid_angles In] in Hc. destruct Hc as [<- | [<- | [<- | [<- | []]]]].
  - exact (eq_ind_r (fun m => In m orientations) in_o03 grid_180_0_0).
  - exact (eq_ind_r (fun m => In m orientations) in_o15 grid_180_0_90).
  - exact (eq_ind_r (fun m => In m orientations) in_o19 grid_180_0_180).
  - exact (eq_ind_r (fun m => In m orientations) in_o23 grid_180_0_270).
Qed.
Lemma grid_in_180_90 : forall c : R, In c grid_angles -> In (rot (deg 180) (deg 90) (deg c)) orientations.
Proof.
  intros c Hc. cbv [grid_angles In] in Hc. destruct Hc as [<- | [<- | [<- | [<- | []]]]].
  - exact (eq_ind_r (fun m => In m orientations) in_o07 grid_180_90_0).
  - exact (eq_ind_r (fun m => In m orientations) in_o08 grid_180_90_90).
  - exact (eq_ind_r (fun m => In m orientations) in_o05 grid_180_90_180).
  - exact (eq_ind_r (fun m => In m orientations) in_o06 grid_180_90_270).
Qed.
Lemma grid_in_180_180 : forall c : R, In c grid_angles -> In (rot (deg 180) (deg 180) (deg c)) orientations.
Proof.
  intros c Hc. cbv [grid_angles In] in Hc. destruct Hc as [<- | [<- | [<- | [<- | []]]]].
  - exact (eq_ind_r (fun m => In m orientations) in_o17 grid_180_180_0).
  - exact (eq_ind_r (fun m => In m orientations) in_o21 grid_180_180_90).
  - exact (eq_ind_r (fun m => In m orientations) in_o01 grid_180_180_180).
  - exact (eq_ind_r (fun m => In m orientations) in_o13 grid_180_180_270).
Qed.
Lemma grid_in_180_270 : forall c : R, In c grid_angles -> In (rot (deg 180) (deg 270) (deg c)) orientations.
Proof.
  intros c Hc. cbv [grid_angles In] in Hc. destruct Hc as [<- | [<- | [<- | [<- | []]]]].
  - exact (eq_ind_r (fun m => In m orientations) in_o11 grid_180_270_0).
  - exact (eq_ind_r (fun m => In m orientations) in_o10 grid_180_270_90).
  - exact (eq_ind_r (fun m => In m orientations) in_o09 grid_180_270_180).
  - exact (eq_ind_r (fun m => In m orientations) in_o12 grid_180_270_270).
Qed.
Lemma grid_in_270_0 : forall c : R, In c grid_angles -> In (rot (deg 270) (deg 0) (deg c)) orientations.
Proof.
  intros c Hc. cbv [grid_angles In] in Hc. destruct Hc as [<- | [<- | [<- | [<- | []]]]].
  - exact (eq_ind_r (fun m => In m orientations) in_o04 grid_270_0_0).
  - exact (eq_ind_r (fun m => In m orientations) in_o16 grid_270_0_90).
  - exact (eq_ind_r (fun m => In m orientations) in_o20 grid_270_0_180).
  - exact (eq_ind_r (fun m => In m orientations) in_o24 grid_270_0_270).
Qed.
Lemma grid_in_270_90 : forall c : R, In c grid_angles -> In (rot (deg 270) (deg 90) (deg c)) orientations.
Proof.
  intros c Hc. cbv [grid_angles In] in Hc. destruct Hc as [<- | [<- | [<- | [<- | []]]]].
  - exact (eq_ind_r (fun m => In m orientations) in_o08 grid_270_90_0).
  - exact (eq_ind_r (fun m => In m orientations) in_o05 grid_270_90_90).
  - exact (eq_ind_r (fun m => In m orientations) in_o06 grid_270_90_180).
  - exact (eq_ind_r (fun m => In m orientations) in_o07 grid_270_90_270).
Qed.
Lemma grid_in_270_180 : forall c : R, In c grid_angles -> In (rot (deg 270) (deg 180) (deg c)) orientations.
Proof.
  intros c Hc. cbv [grid_angles In] in Hc. destruct Hc as [<- | [<- | [<- | [<- | []]]]].
  - exact (eq_ind_r (fun m => In m orientations) in_o18 grid_270_180_0).
  - exact (eq_ind_r (fun m => In m orientations) in_o22 grid_270_180_90).
  - exact (eq_ind_r (fun m => In m orientations) in_o02 grid_270_180_180).
  - exact (eq_ind_r (fun m => In m orientations) in_o14 grid_270_180_270).
Qed.
Lemma grid_in_270_270 : forall c : R, In c grid_angles -> In (rot (deg 270) (deg 270) (deg c)) orientations.
Proof.
  intros c Hc. cbv [grid_angles In] in Hc. destruct Hc as [<- | [<- | [<- | [<- | []]]]].
  - exact (eq_ind_r (fun m => In m orientations) in_o12 grid_270_270_0).
  - exact (eq_ind_r (fun m => In m orientations) in_o11 grid_270_270_90).
  - exact (eq_ind_r (fun m => In m orientations) in_o10 grid_270_270_180).
  - exact (eq_ind_r (fun m => In m orientations) in_o09 grid_270_270_270).
Qed.
Theorem grid_orientations : forall a b c : R, In a grid_angles -> In b grid_angles -> In c grid_angles ->
  In (rot (deg a) (deg b) (deg c)) orientations.
Proof.
  intros a b c Ha Hb Hc. cbv [grid_angles In] in Ha, Hb.
  destruct Ha as [<- | [<- | [<- | [<- | []]]]]; destruct Hb as [<- | [<- | [<- | [<- | []]]]].
  - exact (grid_in_0_0 c Hc).
  - exact (grid_in_0_90 c Hc).
  - exact (grid_in_0_180 c Hc).
  - exact (grid_in_0_270 c Hc).
  - exact (grid_in_90_0 c Hc).
  - exact (grid_in_90_90 c Hc).
  - exact (grid_in_90_180 c Hc).
  - exact (grid_in_90_270 c Hc).
  - exact (grid_in_180_0 c Hc).
  - exact (grid_in_180_90 c Hc).
  - exact (grid_in_180_180 c Hc).
  - exact (grid_in_180_270 c Hc).
  - exact (grid_in_270_0 c Hc).
  - exact (grid_in_270_90 c Hc).
  - exact (grid_in_270_180 c Hc).
  - exact (grid_in_270_270 c Hc).
Qed.
Definition reached (m : mat) : Prop := exists a b c : R,
  In a grid_angles /\ In b grid_angles /\ In c grid_angles /\ rot (deg a) (deg b) (deg c) = m.
Lemma reached_o01 : reached o01.
Proof. exists 0, 0, 0. split; [cbv [grid_angles In]; left; reflexivity | split; [cbv [grid_angles In]; left; reflexivity | split; [cbv [grid_angles In]; left; reflexivity | exact grid_0_0_0]]]. Qed.
Lemma reached_o02 : reached o02.
Proof. exists 90, 0, 0. split; [cbv [grid_angles In]; right; left; reflexivity | split; [cbv [grid_angles In]; left; reflexivity | split; [cbv [grid_angles In]; left; reflexivity | exact grid_90_0_0]]]. Qed.
Lemma reached_o03 : reached o03.
Proof. exists 0, 180, 180. split; [cbv [grid_angles In]; left; reflexivity | split; [cbv [grid_angles In]; right; right; left; reflexivity | split; [cbv [grid_angles In]; right; right; left; reflexivity | exact grid_0_180_180]]]. Qed.
Lemma reached_o04 : reached o04.
Proof. exists 90, 180, 180. split; [cbv [grid_angles In]; right; left; reflexivity | split; [cbv [grid_angles In]; right; right; left; reflexivity | split; [cbv [grid_angles In]; right; right; left; reflexivity | exact grid_90_180_180]]]. Qed.
Lemma reached_o05 : reached o05.
Proof. exists 0, 90, 0. split; [cbv [grid_angles In]; left; reflexivity | split; [cbv [grid_angles In]; right; left; reflexivity | split; [cbv [grid_angles In]; left; reflexivity | exact grid_0_90_0]]]. Qed.
Lemma reached_o06 : reached o06.
Proof. exists 0, 90, 90. split; [cbv [grid_angles In]; left; reflexivity | split; [cbv [grid_angles In]; right; left; reflexivity | split; [cbv [grid_angles In]; right; left; reflexivity | exact grid_0_90_90]]]. Qed.
Lemma reached_o07 : reached o07.
Proof. exists 0, 90, 180. split; [cbv [grid_angles In]; left; reflexivity | split; [cbv [grid_angles In]; right; left; reflexivity | split; [cbv [grid_angles In]; right; right; left; reflexivity | exact grid_0_90_180]]]. Qed.
Lemma reached_o08 : reached o08.
Proof. exists 0, 90, 270. split; [cbv [grid_angles In]; left; reflexivity | split; [cbv [grid_angles In]; right; left; reflexivity | split; [cbv [grid_angles In]; right; right; right; left; reflexivity | exact grid_0_90_270]]]. Qed.
Lemma reached_o09 : reached o09.
Proof. exists 0, 270, 0. split; [cbv [grid_angles In]; left; reflexivity | split; [cbv [grid_angles In]; right; right; right; left; reflexivity | split; [cbv [grid_angles In]; left; reflexivity | exact grid_0_270_0]]]. Qed.
Lemma reached_o10 : reached o10.
Proof. exists 0, 270, 270. split; [cbv [grid_angles In]; left; reflexivity | split; [cbv [grid_angles In]; right; right; right; left; reflexivity | split; [cbv [grid_angles In]; right; right; right; left; reflexivity | exact grid_0_270_270]]]. Qed.
Lemma reached_o11 : reached o11.
Proof. exists 0, 270, 180. split; [cbv [grid_angles In]; left; reflexivity | split; [cbv [grid_angles In]; right; right; right; left; reflexivity | split; [cbv [grid_angles In]; right; right; left; reflexivity | exact grid_0_270_180]]]. Qed.
Lemma reached_o12 : reached o12.
Proof. exists 0, 270, 90. split; [cbv [grid_angles In]; left; reflexivity | split; [cbv [grid_angles In]; right; right; right; left; reflexivity | split; [cbv [grid_angles In]; right; left; reflexivity | exact grid_0_270_90]]]. Qed.
Lemma reached_o13 : reached o13.
Proof. exists 0, 0, 90. split; [cbv [grid_angles In]; left; reflexivity | split; [cbv [grid_angles In]; left; reflexivity | split; [cbv [grid_angles In]; right; left; reflexivity | exact grid_0_0_90]]]. Qed.
Lemma reached_o14 : reached o14.
Proof. exists 90, 0, 90. split; [cbv [grid_angles In]; right; left; reflexivity | split; [cbv [grid_angles In]; left; reflexivity | split; [cbv [grid_angles In]; right; left; reflexivity | exact grid_90_0_90]]]. Qed.
Lemma reached_o15 : reached o15.
Proof. exists 0, 180, 270. split; [cbv [grid_angles In]; left; reflexivity | split; [cbv [grid_angles In]; right; right; left; reflexivity | split; [cbv [grid_angles In]; right; right; right; left; reflexivity | exact grid_0_180_270]]]. Qed.
Lemma reached_o16 : reached o16.
Proof. exists 90, 180, 270. split; [cbv [grid_angles In]; right; left; reflexivity | split; [cbv [grid_angles In]; right; right; left; reflexivity | split; [cbv [grid_angles In]; right; right; right; left; reflexivity | exact grid_90_180_270]]]. Qed.
Lemma reached_o17 : reached o17.
Proof. exists 0, 0, 180. split; [cbv [grid_angles In]; left; reflexivity | split; [cbv [grid_angles In]; left; reflexivity | split; [cbv [grid_angles In]; right; right; left; reflexivity | exact grid_0_0_180]]]. Qed.
Lemma reached_o18 : reached o18.
Proof. exists 90, 0, 180. split; [cbv [grid_angles In]; right; left; reflexivity | split; [cbv [grid_angles In]; left; reflexivity | split; [cbv [grid_angles In]; right; right; left; reflexivity | exact grid_90_0_180]]]. Qed.
Lemma reached_o19 : reached o19.
Proof. exists 0, 180, 0. split; [cbv [grid_angles In]; left; reflexivity | split; [cbv [grid_angles In]; right; right; left; reflexivity | split; [cbv [grid_angles In]; left; reflexivity | exact grid_0_180_0]]]. Qed.
Lemma reached_o20 : reached o20.
Proof. exists 90, 180, 0. split; [cbv [grid_angles In]; right; left; reflexivity | split; [cbv [grid_angles In]; right; right; left; reflexivity | split; [cbv [grid_angles In]; left; reflexivity | exact grid_90_180_0]]]. Qed.
Lemma reached_o21 : reached o21.
Proof. exists 0, 0, 270. split; [cbv [grid_angles In]; left; reflexivity | split; [cbv [grid_angles In]; left; reflexivity | split; [cbv [grid_angles In]; right; right; right; left; reflexivity | exact grid_0_0_270]]]. Qed.
Lemma reached_o22 : reached o22.
Proof. exists 90, 0, 270. split; [cbv [grid_angles In]; right; left; reflexivity | split; [cbv [grid_angles In]; left; reflexivity | split; [cbv [grid_angles In]; right; right; right; left; reflexivity | exact grid_90_0_270]]]. Qed.
Lemma reached_o23 : reached o23.
Proof. exists 0, 180, 90. split; [cbv [grid_angles In]; left; reflexivity | split; [cbv [grid_angles In]; right; right; left; reflexivity | split; [cbv [grid_angles In]; right; left; reflexivity | exact grid_0_180_90]]]. Qed.
Lemma reached_o24 : reached o24.
Proof. exists 90, 180, 90. split; [cbv [grid_angles In]; right; left; reflexivity | split; [cbv [grid_angles In]; right; right; left; reflexivity | split; [cbv [grid_angles In]; right; left; reflexivity | exact grid_90_180_90]]]. Qed.
Theorem orientations_reached : forall m : mat, In m orientations -> reached m.
Proof.
  apply (proj1 (Forall_forall reached orientations)). unfold orientations.
  apply Forall_cons; [exact reached_o01 |].
  apply Forall_cons; [exact reached_o02 |].
  apply Forall_cons; [exact reached_o03 |].
  apply Forall_cons; [exact reached_o04 |].
  apply Forall_cons; [exact reached_o05 |].
  apply Forall_cons; [exact reached_o06 |].
  apply Forall_cons; [exact reached_o07 |].
  apply Forall_cons; [exact reached_o08 |].
  apply Forall_cons; [exact reached_o09 |].
  apply Forall_cons; [exact reached_o10 |].
  apply Forall_cons; [exact reached_o11 |].
  apply Forall_cons; [exact reached_o12 |].
  apply Forall_cons; [exact reached_o13 |].
  apply Forall_cons; [exact reached_o14 |].
  apply Forall_cons; [exact reached_o15 |].
  apply Forall_cons; [exact reached_o16 |].
  apply Forall_cons; [exact reached_o17 |].
  apply Forall_cons; [exact reached_o18 |].
  apply Forall_cons; [exact reached_o19 |].
  apply Forall_cons; [exact reached_o20 |].
  apply Forall_cons; [exact reached_o21 |].
  apply Forall_cons; [exact reached_o22 |].
  apply Forall_cons; [exact reached_o23 |].
  apply Forall_cons; [exact reached_o24 |].
  apply Forall_nil.
Qed.
Lemma distinct_o01_o02 : o01 <> o02.
Proof. exact (fun H => Cube.distinct_o15_o24 (eq_sym H)). Qed.
Lemma distinct_o01_o03 : o01 <> o03.
Proof. exact (fun H => Cube.distinct_o04_o24 (eq_sym H)). Qed.
Lemma distinct_o01_o04 : o01 <> o04.
Proof. exact (fun H => Cube.distinct_o11_o24 (eq_sym H)). Qed.
Lemma distinct_o01_o05 : o01 <> o05.
Proof. exact (fun H => Cube.distinct_o08_o24 (eq_sym H)). Qed.
Lemma distinct_o01_o06 : o01 <> o06.
Proof. exact (fun H => Cube.distinct_o16_o24 (eq_sym H)). Qed.
Lemma distinct_o01_o07 : o01 <> o07.
Proof. exact (fun H => Cube.distinct_o20_o24 (eq_sym H)). Qed.
Lemma distinct_o01_o08 : o01 <> o08.
Proof. exact (fun H => Cube.distinct_o12_o24 (eq_sym H)). Qed.
Lemma distinct_o01_o09 : o01 <> o09.
Proof. exact (fun H => Cube.distinct_o17_o24 (eq_sym H)). Qed.
Lemma distinct_o01_o10 : o01 <> o10.
Proof. exact (fun H => Cube.distinct_o13_o24 (eq_sym H)). Qed.
Lemma distinct_o01_o11 : o01 <> o11.
Proof. exact (fun H => Cube.distinct_o05_o24 (eq_sym H)). Qed.
Lemma distinct_o01_o12 : o01 <> o12.
Proof. exact (fun H => Cube.distinct_o09_o24 (eq_sym H)). Qed.
Lemma distinct_o01_o13 : o01 <> o13.
Proof. exact (fun H => Cube.distinct_o22_o24 (eq_sym H)). Qed.
Lemma distinct_o01_o14 : o01 <> o14.
Proof. exact (fun H => Cube.distinct_o18_o24 (eq_sym H)). Qed.
Lemma distinct_o01_o15 : o01 <> o15.
Proof. exact (fun H => Cube.distinct_o02_o24 (eq_sym H)). Qed.
Lemma distinct_o01_o16 : o01 <> o16.
Proof. exact (fun H => Cube.distinct_o06_o24 (eq_sym H)). Qed.
Lemma distinct_o01_o17 : o01 <> o17.
Proof. exact (fun H => Cube.distinct_o21_o24 (eq_sym H)). Qed.
Lemma distinct_o01_o18 : o01 <> o18.
Proof. exact (fun H => Cube.distinct_o10_o24 (eq_sym H)). Qed.
Lemma distinct_o01_o19 : o01 <> o19.
Proof. exact (fun H => Cube.distinct_o01_o24 (eq_sym H)). Qed.
Lemma distinct_o01_o20 : o01 <> o20.
Proof. exact (fun H => Cube.distinct_o14_o24 (eq_sym H)). Qed.
Lemma distinct_o01_o21 : o01 <> o21.
Proof. exact (fun H => Cube.distinct_o23_o24 (eq_sym H)). Qed.
Lemma distinct_o01_o22 : o01 <> o22.
Proof. exact (fun H => Cube.distinct_o07_o24 (eq_sym H)). Qed.
Lemma distinct_o01_o23 : o01 <> o23.
Proof. exact (fun H => Cube.distinct_o03_o24 (eq_sym H)). Qed.
Lemma distinct_o01_o24 : o01 <> o24.
Proof. exact (fun H => Cube.distinct_o19_o24 (eq_sym H)). Qed.
Lemma distinct_o02_o03 : o02 <> o03.
Proof. exact (fun H => Cube.distinct_o04_o15 (eq_sym H)). Qed.
Lemma distinct_o02_o04 : o02 <> o04.
Proof. exact (fun H => Cube.distinct_o11_o15 (eq_sym H)). Qed.
Lemma distinct_o02_o05 : o02 <> o05.
Proof. exact (fun H => Cube.distinct_o08_o15 (eq_sym H)). Qed.
Lemma distinct_o02_o06 : o02 <> o06.
Proof. exact Cube.distinct_o15_o16. Qed.
Lemma distinct_o02_o07 : o02 <> o07.
Proof. exact Cube.distinct_o15_o20. Qed.
Lemma distinct_o02_o08 : o02 <> o08.
Proof. exact (fun H => Cube.distinct_o12_o15 (eq_sym H)). Qed.
Lemma distinct_o02_o09 : o02 <> o09.
Proof. exact Cube.distinct_o15_o17. Qed.
Lemma distinct_o02_o10 : o02 <> o10.
Proof. exact (fun H => Cube.distinct_o13_o15 (eq_sym H)). Qed.
Lemma distinct_o02_o11 : o02 <> o11.
Proof. exact (fun H => Cube.distinct_o05_o15 (eq_sym H)). Qed.
Lemma distinct_o02_o12 : o02 <> o12.
Proof. exact (fun H => Cube.distinct_o09_o15 (eq_sym H)). Qed.
Lemma distinct_o02_o13 : o02 <> o13.
Proof. exact Cube.distinct_o15_o22. Qed.
Lemma distinct_o02_o14 : o02 <> o14.
Proof. exact Cube.distinct_o15_o18. Qed.
Lemma distinct_o02_o15 : o02 <> o15.
Proof. exact (fun H => Cube.distinct_o02_o15 (eq_sym H)). Qed.
Lemma distinct_o02_o16 : o02 <> o16.
Proof. exact (fun H => Cube.distinct_o06_o15 (eq_sym H)). Qed.
Lemma distinct_o02_o17 : o02 <> o17.
Proof. exact Cube.distinct_o15_o21. Qed.
Lemma distinct_o02_o18 : o02 <> o18.
Proof. exact (fun H => Cube.distinct_o10_o15 (eq_sym H)). Qed.
Lemma distinct_o02_o19 : o02 <> o19.
Proof. exact (fun H => Cube.distinct_o01_o15 (eq_sym H)). Qed.
Lemma distinct_o02_o20 : o02 <> o20.
Proof. exact (fun H => Cube.distinct_o14_o15 (eq_sym H)). Qed.
Lemma distinct_o02_o21 : o02 <> o21.
Proof. exact Cube.distinct_o15_o23. Qed.
Lemma distinct_o02_o22 : o02 <> o22.
Proof. exact (fun H => Cube.distinct_o07_o15 (eq_sym H)). Qed.
Lemma distinct_o02_o23 : o02 <> o23.
Proof. exact (fun H => Cube.distinct_o03_o15 (eq_sym H)). Qed.
Lemma distinct_o02_o24 : o02 <> o24.
Proof. exact Cube.distinct_o15_o19. Qed.
Lemma distinct_o03_o04 : o03 <> o04.
Proof. exact Cube.distinct_o04_o11. Qed.
Lemma distinct_o03_o05 : o03 <> o05.
Proof. exact Cube.distinct_o04_o08. Qed.
Lemma distinct_o03_o06 : o03 <> o06.
Proof. exact Cube.distinct_o04_o16. Qed.
Lemma distinct_o03_o07 : o03 <> o07.
Proof. exact Cube.distinct_o04_o20. Qed.
Lemma distinct_o03_o08 : o03 <> o08.
Proof. exact Cube.distinct_o04_o12. Qed.
Lemma distinct_o03_o09 : o03 <> o09.
Proof. exact Cube.distinct_o04_o17. Qed.
Lemma distinct_o03_o10 : o03 <> o10.
Proof. exact Cube.distinct_o04_o13. Qed.
Lemma distinct_o03_o11 : o03 <> o11.
Proof. exact Cube.distinct_o04_o05. Qed.
Lemma distinct_o03_o12 : o03 <> o12.
Proof. exact Cube.distinct_o04_o09. Qed.
Lemma distinct_o03_o13 : o03 <> o13.
Proof. exact Cube.distinct_o04_o22. Qed.
Lemma distinct_o03_o14 : o03 <> o14.
Proof. exact Cube.distinct_o04_o18. Qed.
Lemma distinct_o03_o15 : o03 <> o15.
Proof. exact (fun H => Cube.distinct_o02_o04 (eq_sym H)). Qed.
Lemma distinct_o03_o16 : o03 <> o16.
Proof. exact Cube.distinct_o04_o06. Qed.
Lemma distinct_o03_o17 : o03 <> o17.
Proof. exact Cube.distinct_o04_o21. Qed.
Lemma distinct_o03_o18 : o03 <> o18.
Proof. exact Cube.distinct_o04_o10. Qed.
Lemma distinct_o03_o19 : o03 <> o19.
Proof. exact (fun H => Cube.distinct_o01_o04 (eq_sym H)). Qed.
Lemma distinct_o03_o20 : o03 <> o20.
Proof. exact Cube.distinct_o04_o14. Qed.
Lemma distinct_o03_o21 : o03 <> o21.
Proof. exact Cube.distinct_o04_o23. Qed.
Lemma distinct_o03_o22 : o03 <> o22.
Proof. exact Cube.distinct_o04_o07. Qed.
Lemma distinct_o03_o23 : o03 <> o23.
Proof. exact (fun H => Cube.distinct_o03_o04 (eq_sym H)). Qed.
Lemma distinct_o03_o24 : o03 <> o24.
Proof. exact Cube.distinct_o04_o19. Qed.
Lemma distinct_o04_o05 : o04 <> o05.
Proof. exact (fun H => Cube.distinct_o08_o11 (eq_sym H)). Qed.
Lemma distinct_o04_o06 : o04 <> o06.
Proof. exact Cube.distinct_o11_o16. Qed.
Lemma distinct_o04_o07 : o04 <> o07.
Proof. exact Cube.distinct_o11_o20. Qed.
Lemma distinct_o04_o08 : o04 <> o08.
Proof. exact Cube.distinct_o11_o12. Qed.
Lemma distinct_o04_o09 : o04 <> o09.
Proof. exact Cube.distinct_o11_o17. Qed.
Lemma distinct_o04_o10 : o04 <> o10.
Proof. exact Cube.distinct_o11_o13. Qed.
Lemma distinct_o04_o11 : o04 <> o11.
Proof. exact (fun H => Cube.distinct_o05_o11 (eq_sym H)). Qed.
Lemma distinct_o04_o12 : o04 <> o12.
Proof. exact (fun H => Cube.distinct_o09_o11 (eq_sym H)). Qed.
Lemma distinct_o04_o13 : o04 <> o13.
Proof. exact Cube.distinct_o11_o22. Qed.
Lemma distinct_o04_o14 : o04 <> o14.
Proof. exact Cube.distinct_o11_o18. Qed.
Lemma distinct_o04_o15 : o04 <> o15.
Proof. exact (fun H => Cube.distinct_o02_o11 (eq_sym H)). Qed.
Lemma distinct_o04_o16 : o04 <> o16.
Proof. exact (fun H => Cube.distinct_o06_o11 (eq_sym H)). Qed.
Lemma distinct_o04_o17 : o04 <> o17.
Proof. exact Cube.distinct_o11_o21. Qed.
Lemma distinct_o04_o18 : o04 <> o18.
Proof. exact (fun H => Cube.distinct_o10_o11 (eq_sym H)). Qed.
Lemma distinct_o04_o19 : o04 <> o19.
Proof. exact (fun H => Cube.distinct_o01_o11 (eq_sym H)). Qed.
Lemma distinct_o04_o20 : o04 <> o20.
Proof. exact Cube.distinct_o11_o14. Qed.
Lemma distinct_o04_o21 : o04 <> o21.
Proof. exact Cube.distinct_o11_o23. Qed.
Lemma distinct_o04_o22 : o04 <> o22.
Proof. exact (fun H => Cube.distinct_o07_o11 (eq_sym H)). Qed.
Lemma distinct_o04_o23 : o04 <> o23.
Proof. exact (fun H => Cube.distinct_o03_o11 (eq_sym H)). Qed.
Lemma distinct_o04_o24 : o04 <> o24.
Proof. exact Cube.distinct_o11_o19. Qed.
Lemma distinct_o05_o06 : o05 <> o06.
Proof. exact Cube.distinct_o08_o16. Qed.
Lemma distinct_o05_o07 : o05 <> o07.
Proof. exact Cube.distinct_o08_o20. Qed.
Lemma distinct_o05_o08 : o05 <> o08.
Proof. exact Cube.distinct_o08_o12. Qed.
Lemma distinct_o05_o09 : o05 <> o09.
Proof. exact Cube.distinct_o08_o17. Qed.
Lemma distinct_o05_o10 : o05 <> o10.
Proof. exact Cube.distinct_o08_o13. Qed.
Lemma distinct_o05_o11 : o05 <> o11.
Proof. exact (fun H => Cube.distinct_o05_o08 (eq_sym H)). Qed.
Lemma distinct_o05_o12 : o05 <> o12.
Proof. exact Cube.distinct_o08_o09. Qed.
Lemma distinct_o05_o13 : o05 <> o13.
Proof. exact Cube.distinct_o08_o22. Qed.
Lemma distinct_o05_o14 : o05 <> o14.
Proof. exact Cube.distinct_o08_o18. Qed.
Lemma distinct_o05_o15 : o05 <> o15.
Proof. exact (fun H => Cube.distinct_o02_o08 (eq_sym H)). Qed.
Lemma distinct_o05_o16 : o05 <> o16.
Proof. exact (fun H => Cube.distinct_o06_o08 (eq_sym H)). Qed.
Lemma distinct_o05_o17 : o05 <> o17.
Proof. exact Cube.distinct_o08_o21. Qed.
Lemma distinct_o05_o18 : o05 <> o18.
Proof. exact Cube.distinct_o08_o10. Qed.
Lemma distinct_o05_o19 : o05 <> o19.
Proof. exact (fun H => Cube.distinct_o01_o08 (eq_sym H)). Qed.
Lemma distinct_o05_o20 : o05 <> o20.
Proof. exact Cube.distinct_o08_o14. Qed.
Lemma distinct_o05_o21 : o05 <> o21.
Proof. exact Cube.distinct_o08_o23. Qed.
Lemma distinct_o05_o22 : o05 <> o22.
Proof. exact (fun H => Cube.distinct_o07_o08 (eq_sym H)). Qed.
Lemma distinct_o05_o23 : o05 <> o23.
Proof. exact (fun H => Cube.distinct_o03_o08 (eq_sym H)). Qed.
Lemma distinct_o05_o24 : o05 <> o24.
Proof. exact Cube.distinct_o08_o19. Qed.
Lemma distinct_o06_o07 : o06 <> o07.
Proof. exact Cube.distinct_o16_o20. Qed.
Lemma distinct_o06_o08 : o06 <> o08.
Proof. exact (fun H => Cube.distinct_o12_o16 (eq_sym H)). Qed.
Lemma distinct_o06_o09 : o06 <> o09.
Proof. exact Cube.distinct_o16_o17. Qed.
Lemma distinct_o06_o10 : o06 <> o10.
Proof. exact (fun H => Cube.distinct_o13_o16 (eq_sym H)). Qed.
Lemma distinct_o06_o11 : o06 <> o11.
Proof. exact (fun H => Cube.distinct_o05_o16 (eq_sym H)). Qed.
Lemma distinct_o06_o12 : o06 <> o12.
Proof. exact (fun H => Cube.distinct_o09_o16 (eq_sym H)). Qed.
Lemma distinct_o06_o13 : o06 <> o13.
Proof. exact Cube.distinct_o16_o22. Qed.
Lemma distinct_o06_o14 : o06 <> o14.
Proof. exact Cube.distinct_o16_o18. Qed.
Lemma distinct_o06_o15 : o06 <> o15.
Proof. exact (fun H => Cube.distinct_o02_o16 (eq_sym H)). Qed.
Lemma distinct_o06_o16 : o06 <> o16.
Proof. exact (fun H => Cube.distinct_o06_o16 (eq_sym H)). Qed.
Lemma distinct_o06_o17 : o06 <> o17.
Proof. exact Cube.distinct_o16_o21. Qed.
Lemma distinct_o06_o18 : o06 <> o18.
Proof. exact (fun H => Cube.distinct_o10_o16 (eq_sym H)). Qed.
Lemma distinct_o06_o19 : o06 <> o19.
Proof. exact (fun H => Cube.distinct_o01_o16 (eq_sym H)). Qed.
Lemma distinct_o06_o20 : o06 <> o20.
Proof. exact (fun H => Cube.distinct_o14_o16 (eq_sym H)). Qed.
Lemma distinct_o06_o21 : o06 <> o21.
Proof. exact Cube.distinct_o16_o23. Qed.
Lemma distinct_o06_o22 : o06 <> o22.
Proof. exact (fun H => Cube.distinct_o07_o16 (eq_sym H)). Qed.
Lemma distinct_o06_o23 : o06 <> o23.
Proof. exact (fun H => Cube.distinct_o03_o16 (eq_sym H)). Qed.
Lemma distinct_o06_o24 : o06 <> o24.
Proof. exact Cube.distinct_o16_o19. Qed.
Lemma distinct_o07_o08 : o07 <> o08.
Proof. exact (fun H => Cube.distinct_o12_o20 (eq_sym H)). Qed.
Lemma distinct_o07_o09 : o07 <> o09.
Proof. exact (fun H => Cube.distinct_o17_o20 (eq_sym H)). Qed.
Lemma distinct_o07_o10 : o07 <> o10.
Proof. exact (fun H => Cube.distinct_o13_o20 (eq_sym H)). Qed.
Lemma distinct_o07_o11 : o07 <> o11.
Proof. exact (fun H => Cube.distinct_o05_o20 (eq_sym H)). Qed.
Lemma distinct_o07_o12 : o07 <> o12.
Proof. exact (fun H => Cube.distinct_o09_o20 (eq_sym H)). Qed.
Lemma distinct_o07_o13 : o07 <> o13.
Proof. exact Cube.distinct_o20_o22. Qed.
Lemma distinct_o07_o14 : o07 <> o14.
Proof. exact (fun H => Cube.distinct_o18_o20 (eq_sym H)). Qed.
Lemma distinct_o07_o15 : o07 <> o15.
Proof. exact (fun H => Cube.distinct_o02_o20 (eq_sym H)). Qed.
Lemma distinct_o07_o16 : o07 <> o16.
Proof. exact (fun H => Cube.distinct_o06_o20 (eq_sym H)). Qed.
Lemma distinct_o07_o17 : o07 <> o17.
Proof. exact Cube.distinct_o20_o21. Qed.
Lemma distinct_o07_o18 : o07 <> o18.
Proof. exact (fun H => Cube.distinct_o10_o20 (eq_sym H)). Qed.
Lemma distinct_o07_o19 : o07 <> o19.
Proof. exact (fun H => Cube.distinct_o01_o20 (eq_sym H)). Qed.
Lemma distinct_o07_o20 : o07 <> o20.
Proof. exact (fun H => Cube.distinct_o14_o20 (eq_sym H)). Qed.
Lemma distinct_o07_o21 : o07 <> o21.
Proof. exact Cube.distinct_o20_o23. Qed.
Lemma distinct_o07_o22 : o07 <> o22.
Proof. exact (fun H => Cube.distinct_o07_o20 (eq_sym H)). Qed.
Lemma distinct_o07_o23 : o07 <> o23.
Proof. exact (fun H => Cube.distinct_o03_o20 (eq_sym H)). Qed.
Lemma distinct_o07_o24 : o07 <> o24.
Proof. exact (fun H => Cube.distinct_o19_o20 (eq_sym H)). Qed.
Lemma distinct_o08_o09 : o08 <> o09.
Proof. exact Cube.distinct_o12_o17. Qed.
Lemma distinct_o08_o10 : o08 <> o10.
Proof. exact Cube.distinct_o12_o13. Qed.
Lemma distinct_o08_o11 : o08 <> o11.
Proof. exact (fun H => Cube.distinct_o05_o12 (eq_sym H)). Qed.
Lemma distinct_o08_o12 : o08 <> o12.
Proof. exact (fun H => Cube.distinct_o09_o12 (eq_sym H)). Qed.
Lemma distinct_o08_o13 : o08 <> o13.
Proof. exact Cube.distinct_o12_o22. Qed.
Lemma distinct_o08_o14 : o08 <> o14.
Proof. exact Cube.distinct_o12_o18. Qed.
Lemma distinct_o08_o15 : o08 <> o15.
Proof. exact (fun H => Cube.distinct_o02_o12 (eq_sym H)). Qed.
Lemma distinct_o08_o16 : o08 <> o16.
Proof. exact (fun H => Cube.distinct_o06_o12 (eq_sym H)). Qed.
Lemma distinct_o08_o17 : o08 <> o17.
Proof. exact Cube.distinct_o12_o21. Qed.
Lemma distinct_o08_o18 : o08 <> o18.
Proof. exact (fun H => Cube.distinct_o10_o12 (eq_sym H)). Qed.
Lemma distinct_o08_o19 : o08 <> o19.
Proof. exact (fun H => Cube.distinct_o01_o12 (eq_sym H)). Qed.
Lemma distinct_o08_o20 : o08 <> o20.
Proof. exact Cube.distinct_o12_o14. Qed.
Lemma distinct_o08_o21 : o08 <> o21.
Proof. exact Cube.distinct_o12_o23. Qed.
Lemma distinct_o08_o22 : o08 <> o22.
Proof. exact (fun H => Cube.distinct_o07_o12 (eq_sym H)). Qed.
Lemma distinct_o08_o23 : o08 <> o23.
Proof. exact (fun H => Cube.distinct_o03_o12 (eq_sym H)). Qed.
Lemma distinct_o08_o24 : o08 <> o24.
Proof. exact Cube.distinct_o12_o19. Qed.
Lemma distinct_o09_o10 : o09 <> o10.
Proof. exact (fun H => Cube.distinct_o13_o17 (eq_sym H)). Qed.
Lemma distinct_o09_o11 : o09 <> o11.
Proof. exact (fun H => Cube.distinct_o05_o17 (eq_sym H)). Qed.
Lemma distinct_o09_o12 : o09 <> o12.
Proof. exact (fun H => Cube.distinct_o09_o17 (eq_sym H)). Qed.
Lemma distinct_o09_o13 : o09 <> o13.
Proof. exact Cube.distinct_o17_o22. Qed.
Lemma distinct_o09_o14 : o09 <> o14.
Proof. exact Cube.distinct_o17_o18. Qed.
Lemma distinct_o09_o15 : o09 <> o15.
Proof. exact (fun H => Cube.distinct_o02_o17 (eq_sym H)). Qed.
Lemma distinct_o09_o16 : o09 <> o16.
Proof. exact (fun H => Cube.distinct_o06_o17 (eq_sym H)). Qed.
Lemma distinct_o09_o17 : o09 <> o17.
Proof. exact Cube.distinct_o17_o21. Qed.
Lemma distinct_o09_o18 : o09 <> o18.
Proof. exact (fun H => Cube.distinct_o10_o17 (eq_sym H)). Qed.
Lemma distinct_o09_o19 : o09 <> o19.
Proof. exact (fun H => Cube.distinct_o01_o17 (eq_sym H)). Qed.
Lemma distinct_o09_o20 : o09 <> o20.
Proof. exact (fun H => Cube.distinct_o14_o17 (eq_sym H)). Qed.
Lemma distinct_o09_o21 : o09 <> o21.
Proof. exact Cube.distinct_o17_o23. Qed.
Lemma distinct_o09_o22 : o09 <> o22.
Proof. exact (fun H => Cube.distinct_o07_o17 (eq_sym H)). Qed.
Lemma distinct_o09_o23 : o09 <> o23.
Proof. exact (fun H => Cube.distinct_o03_o17 (eq_sym H)). Qed.
Lemma distinct_o09_o24 : o09 <> o24.
Proof. exact Cube.distinct_o17_o19. Qed.
Lemma distinct_o10_o11 : o10 <> o11.
Proof. exact (fun H => Cube.distinct_o05_o13 (eq_sym H)). Qed.
Lemma distinct_o10_o12 : o10 <> o12.
Proof. exact (fun H => Cube.distinct_o09_o13 (eq_sym H)). Qed.
Lemma distinct_o10_o13 : o10 <> o13.
Proof. exact Cube.distinct_o13_o22. Qed.
Lemma distinct_o10_o14 : o10 <> o14.
Proof. exact Cube.distinct_o13_o18. Qed.
Lemma distinct_o10_o15 : o10 <> o15.
Proof. exact (fun H => Cube.distinct_o02_o13 (eq_sym H)). Qed.
Lemma distinct_o10_o16 : o10 <> o16.
Proof. exact (fun H => Cube.distinct_o06_o13 (eq_sym H)). Qed.
Lemma distinct_o10_o17 : o10 <> o17.
Proof. exact Cube.distinct_o13_o21. Qed.
Lemma distinct_o10_o18 : o10 <> o18.
Proof. exact (fun H => Cube.distinct_o10_o13 (eq_sym H)). Qed.
Lemma distinct_o10_o19 : o10 <> o19.
Proof. exact (fun H => Cube.distinct_o01_o13 (eq_sym H)). Qed.
Lemma distinct_o10_o20 : o10 <> o20.
Proof. exact Cube.distinct_o13_o14. Qed.
Lemma distinct_o10_o21 : o10 <> o21.
Proof. exact Cube.distinct_o13_o23. Qed.
Lemma distinct_o10_o22 : o10 <> o22.
Proof. exact (fun H => Cube.distinct_o07_o13 (eq_sym H)). Qed.
Lemma distinct_o10_o23 : o10 <> o23.
Proof. exact (fun H => Cube.distinct_o03_o13 (eq_sym H)). Qed.
Lemma distinct_o10_o24 : o10 <> o24.
Proof. exact Cube.distinct_o13_o19. Qed.
Lemma distinct_o11_o12 : o11 <> o12.
Proof. exact Cube.distinct_o05_o09. Qed.
Lemma distinct_o11_o13 : o11 <> o13.
Proof. exact Cube.distinct_o05_o22. Qed.
Lemma distinct_o11_o14 : o11 <> o14.
Proof. exact Cube.distinct_o05_o18. Qed.
Lemma distinct_o11_o15 : o11 <> o15.
Proof. exact (fun H => Cube.distinct_o02_o05 (eq_sym H)). Qed.
Lemma distinct_o11_o16 : o11 <> o16.
Proof. exact Cube.distinct_o05_o06. Qed.
Lemma distinct_o11_o17 : o11 <> o17.
Proof. exact Cube.distinct_o05_o21. Qed.
Lemma distinct_o11_o18 : o11 <> o18.
Proof. exact Cube.distinct_o05_o10. Qed.
Lemma distinct_o11_o19 : o11 <> o19.
Proof. exact (fun H => Cube.distinct_o01_o05 (eq_sym H)). Qed.
Lemma distinct_o11_o20 : o11 <> o20.
Proof. exact Cube.distinct_o05_o14. Qed.
Lemma distinct_o11_o21 : o11 <> o21.
Proof. exact Cube.distinct_o05_o23. Qed.
Lemma distinct_o11_o22 : o11 <> o22.
Proof. exact Cube.distinct_o05_o07. Qed.
Lemma distinct_o11_o23 : o11 <> o23.
Proof. exact (fun H => Cube.distinct_o03_o05 (eq_sym H)). Qed.
Lemma distinct_o11_o24 : o11 <> o24.
Proof. exact Cube.distinct_o05_o19. Qed.
Lemma distinct_o12_o13 : o12 <> o13.
Proof. exact Cube.distinct_o09_o22. Qed.
Lemma distinct_o12_o14 : o12 <> o14.
Proof. exact Cube.distinct_o09_o18. Qed.
Lemma distinct_o12_o15 : o12 <> o15.
Proof. exact (fun H => Cube.distinct_o02_o09 (eq_sym H)). Qed.
Lemma distinct_o12_o16 : o12 <> o16.
Proof. exact (fun H => Cube.distinct_o06_o09 (eq_sym H)). Qed.
Lemma distinct_o12_o17 : o12 <> o17.
Proof. exact Cube.distinct_o09_o21. Qed.
Lemma distinct_o12_o18 : o12 <> o18.
Proof. exact Cube.distinct_o09_o10. Qed.
Lemma distinct_o12_o19 : o12 <> o19.
Proof. exact (fun H => Cube.distinct_o01_o09 (eq_sym H)). Qed.
Lemma distinct_o12_o20 : o12 <> o20.
Proof. exact Cube.distinct_o09_o14. Qed.
Lemma distinct_o12_o21 : o12 <> o21.
Proof. exact Cube.distinct_o09_o23. Qed.
Lemma distinct_o12_o22 : o12 <> o22.
Proof. exact (fun H => Cube.distinct_o07_o09 (eq_sym H)). Qed.
Lemma distinct_o12_o23 : o12 <> o23.
Proof. exact (fun H => Cube.distinct_o03_o09 (eq_sym H)). Qed.
Lemma distinct_o12_o24 : o12 <> o24.
Proof. exact Cube.distinct_o09_o19. Qed.
Lemma distinct_o13_o14 : o13 <> o14.
Proof. exact (fun H => Cube.distinct_o18_o22 (eq_sym H)). Qed.
Lemma distinct_o13_o15 : o13 <> o15.
Proof. exact (fun H => Cube.distinct_o02_o22 (eq_sym H)). Qed.
Lemma distinct_o13_o16 : o13 <> o16.
Proof. exact (fun H => Cube.distinct_o06_o22 (eq_sym H)). Qed.
Lemma distinct_o13_o17 : o13 <> o17.
Proof. exact (fun H => Cube.distinct_o21_o22 (eq_sym H)). Qed.
Lemma distinct_o13_o18 : o13 <> o18.
Proof. exact (fun H => Cube.distinct_o10_o22 (eq_sym H)). Qed.
Lemma distinct_o13_o19 : o13 <> o19.
Proof. exact (fun H => Cube.distinct_o01_o22 (eq_sym H)). Qed.
Lemma distinct_o13_o20 : o13 <> o20.
Proof. exact (fun H => Cube.distinct_o14_o22 (eq_sym H)). Qed.
Lemma distinct_o13_o21 : o13 <> o21.
Proof. exact Cube.distinct_o22_o23. Qed.
Lemma distinct_o13_o22 : o13 <> o22.
Proof. exact (fun H => Cube.distinct_o07_o22 (eq_sym H)). Qed.
Lemma distinct_o13_o23 : o13 <> o23.
Proof. exact (fun H => Cube.distinct_o03_o22 (eq_sym H)). Qed.
Lemma distinct_o13_o24 : o13 <> o24.
Proof. exact (fun H => Cube.distinct_o19_o22 (eq_sym H)). Qed.
Lemma distinct_o14_o15 : o14 <> o15.
Proof. exact (fun H => Cube.distinct_o02_o18 (eq_sym H)). Qed.
Lemma distinct_o14_o16 : o14 <> o16.
Proof. exact (fun H => Cube.distinct_o06_o18 (eq_sym H)). Qed.
Lemma distinct_o14_o17 : o14 <> o17.
Proof. exact Cube.distinct_o18_o21. Qed.
Lemma distinct_o14_o18 : o14 <> o18.
Proof. exact (fun H => Cube.distinct_o10_o18 (eq_sym H)). Qed.
Lemma distinct_o14_o19 : o14 <> o19.
Proof. exact (fun H => Cube.distinct_o01_o18 (eq_sym H)). Qed.
Lemma distinct_o14_o20 : o14 <> o20.
Proof. exact (fun H => Cube.distinct_o14_o18 (eq_sym H)). Qed.
Lemma distinct_o14_o21 : o14 <> o21.
Proof. exact Cube.distinct_o18_o23. Qed.
Lemma distinct_o14_o22 : o14 <> o22.
Proof. exact (fun H => Cube.distinct_o07_o18 (eq_sym H)). Qed.
Lemma distinct_o14_o23 : o14 <> o23.
Proof. exact (fun H => Cube.distinct_o03_o18 (eq_sym H)). Qed.
Lemma distinct_o14_o24 : o14 <> o24.
Proof. exact Cube.distinct_o18_o19. Qed.
Lemma distinct_o15_o16 : o15 <> o16.
Proof. exact Cube.distinct_o02_o06. Qed.
Lemma distinct_o15_o17 : o15 <> o17.
Proof. exact Cube.distinct_o02_o21. Qed.
Lemma distinct_o15_o18 : o15 <> o18.
Proof. exact Cube.distinct_o02_o10. Qed.
Lemma distinct_o15_o19 : o15 <> o19.
Proof. exact (fun H => Cube.distinct_o01_o02 (eq_sym H)). Qed.
Lemma distinct_o15_o20 : o15 <> o20.
Proof. exact Cube.distinct_o02_o14. Qed.
Lemma distinct_o15_o21 : o15 <> o21.
Proof. exact Cube.distinct_o02_o23. Qed.
Lemma distinct_o15_o22 : o15 <> o22.
Proof. exact Cube.distinct_o02_o07. Qed.
Lemma distinct_o15_o23 : o15 <> o23.
Proof. exact Cube.distinct_o02_o03. Qed.
Lemma distinct_o15_o24 : o15 <> o24.
Proof. exact Cube.distinct_o02_o19. Qed.
Lemma distinct_o16_o17 : o16 <> o17.
Proof. exact Cube.distinct_o06_o21. Qed.
Lemma distinct_o16_o18 : o16 <> o18.
Proof. exact Cube.distinct_o06_o10. Qed.
Lemma distinct_o16_o19 : o16 <> o19.
Proof. exact (fun H => Cube.distinct_o01_o06 (eq_sym H)). Qed.
Lemma distinct_o16_o20 : o16 <> o20.
Proof. exact Cube.distinct_o06_o14. Qed.
Lemma distinct_o16_o21 : o16 <> o21.
Proof. exact Cube.distinct_o06_o23. Qed.
Lemma distinct_o16_o22 : o16 <> o22.
Proof. exact Cube.distinct_o06_o07. Qed.
Lemma distinct_o16_o23 : o16 <> o23.
Proof. exact (fun H => Cube.distinct_o03_o06 (eq_sym H)). Qed.
Lemma distinct_o16_o24 : o16 <> o24.
Proof. exact Cube.distinct_o06_o19. Qed.
Lemma distinct_o17_o18 : o17 <> o18.
Proof. exact (fun H => Cube.distinct_o10_o21 (eq_sym H)). Qed.
Lemma distinct_o17_o19 : o17 <> o19.
Proof. exact (fun H => Cube.distinct_o01_o21 (eq_sym H)). Qed.
Lemma distinct_o17_o20 : o17 <> o20.
Proof. exact (fun H => Cube.distinct_o14_o21 (eq_sym H)). Qed.
Lemma distinct_o17_o21 : o17 <> o21.
Proof. exact Cube.distinct_o21_o23. Qed.
Lemma distinct_o17_o22 : o17 <> o22.
Proof. exact (fun H => Cube.distinct_o07_o21 (eq_sym H)). Qed.
Lemma distinct_o17_o23 : o17 <> o23.
Proof. exact (fun H => Cube.distinct_o03_o21 (eq_sym H)). Qed.
Lemma distinct_o17_o24 : o17 <> o24.
Proof. exact (fun H => Cube.distinct_o19_o21 (eq_sym H)). Qed.
Lemma distinct_o18_o19 : o18 <> o19.
Proof. exact (fun H => Cube.distinct_o01_o10 (eq_sym H)). Qed.
Lemma distinct_o18_o20 : o18 <> o20.
Proof. exact Cube.distinct_o10_o14. Qed.
Lemma distinct_o18_o21 : o18 <> o21.
Proof. exact Cube.distinct_o10_o23. Qed.
Lemma distinct_o18_o22 : o18 <> o22.
Proof. exact (fun H => Cube.distinct_o07_o10 (eq_sym H)). Qed.
Lemma distinct_o18_o23 : o18 <> o23.
Proof. exact (fun H => Cube.distinct_o03_o10 (eq_sym H)). Qed.
Lemma distinct_o18_o24 : o18 <> o24.
Proof. exact Cube.distinct_o10_o19. Qed.
Lemma distinct_o19_o20 : o19 <> o20.
Proof. exact Cube.distinct_o01_o14. Qed.
Lemma distinct_o19_o21 : o19 <> o21.
Proof. exact Cube.distinct_o01_o23. Qed.
Lemma distinct_o19_o22 : o19 <> o22.
Proof. exact Cube.distinct_o01_o07. Qed.
Lemma distinct_o19_o23 : o19 <> o23.
Proof. exact Cube.distinct_o01_o03. Qed.
Lemma distinct_o19_o24 : o19 <> o24.
Proof. exact Cube.distinct_o01_o19. Qed.
Lemma distinct_o20_o21 : o20 <> o21.
Proof. exact Cube.distinct_o14_o23. Qed.
Lemma distinct_o20_o22 : o20 <> o22.
Proof. exact (fun H => Cube.distinct_o07_o14 (eq_sym H)). Qed.
Lemma distinct_o20_o23 : o20 <> o23.
Proof. exact (fun H => Cube.distinct_o03_o14 (eq_sym H)). Qed.
Lemma distinct_o20_o24 : o20 <> o24.
Proof. exact Cube.distinct_o14_o19. Qed.
Lemma distinct_o21_o22 : o21 <> o22.
Proof. exact (fun H => Cube.distinct_o07_o23 (eq_sym H)). Qed.
Lemma distinct_o21_o23 : o21 <> o23.
Proof. exact (fun H => Cube.distinct_o03_o23 (eq_sym H)). Qed.
Lemma distinct_o21_o24 : o21 <> o24.
Proof. exact (fun H => Cube.distinct_o19_o23 (eq_sym H)). Qed.
Lemma distinct_o22_o23 : o22 <> o23.
Proof. exact (fun H => Cube.distinct_o03_o07 (eq_sym H)). Qed.
Lemma distinct_o22_o24 : o22 <> o24.
Proof. exact Cube.distinct_o07_o19. Qed.
Lemma distinct_o23_o24 : o23 <> o24.
Proof. exact Cube.distinct_o03_o19. Qed.
Theorem orientations_distinct : NoDup orientations.
Proof.
  unfold orientations.
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o01_o02 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o03 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o04 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o05 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o06 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o07 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o08 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o09 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o10 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o11 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o12 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o13 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o01_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o02_o03 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o04 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o05 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o06 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o07 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o08 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o09 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o10 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o11 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o12 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o13 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o02_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o03_o04 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o05 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o06 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o07 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o08 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o09 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o10 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o11 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o12 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o13 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o03_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o04_o05 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o06 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o07 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o08 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o09 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o10 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o11 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o12 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o13 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o04_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o05_o06 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o07 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o08 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o09 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o10 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o11 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o12 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o13 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o05_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o06_o07 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o08 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o09 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o10 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o11 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o12 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o13 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o06_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o07_o08 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o09 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o10 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o11 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o12 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o13 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o07_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o08_o09 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o10 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o11 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o12 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o13 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o08_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o09_o10 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o11 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o12 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o13 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o09_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o10_o11 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o12 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o13 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o10_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o11_o12 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o11_o13 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o11_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o11_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o11_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o11_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o11_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o11_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o11_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o11_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o11_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o11_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o11_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o12_o13 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o12_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o12_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o12_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o12_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o12_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o12_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o12_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o12_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o12_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o12_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o12_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o13_o14 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o13_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o13_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o13_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o13_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o13_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o13_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o13_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o13_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o13_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o13_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o14_o15 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o14_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o14_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o14_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o14_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o14_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o14_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o14_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o14_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o14_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o15_o16 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o15_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o15_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o15_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o15_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o15_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o15_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o15_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o15_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o16_o17 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o16_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o16_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o16_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o16_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o16_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o16_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o16_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o17_o18 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o17_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o17_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o17_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o17_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o17_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o17_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o18_o19 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o18_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o18_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o18_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o18_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o18_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o19_o20 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o19_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o19_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o19_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o19_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o20_o21 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o20_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o20_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o20_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o21_o22 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o21_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o21_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o22_o23 (eq_sym H)) |].
    destruct H as [H | H]; [exact (distinct_o22_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H as [H | H]; [exact (distinct_o23_o24 (eq_sym H)) |].
    destruct H. }
  apply NoDup_cons.
  { intro H. cbv [In] in H.
    destruct H. }
  apply NoDup_nil.
Qed.

(* singularities: column k of the Jacobian J of (t1, t2, t3) -> R is the derivative of R in t_k
   (proven with derivable_pt_lim from the derivatives of cos and sin); det(J^T J) = 8 cos(t2)^2,
   so J loses rank exactly where cos t2 = 0. *)
Lemma deriv_trig : forall A B E t : R,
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
Definition jac1 (c1 s1 c2 s2 c3 s3 : R) : mat := Mat
  (-s1*c2)
  (s1*s2*c3 + c1*s3)
  (-s1*s2*s3 + c1*c3)
  (0)
  (0)
  (0)
  (-c1*c2)
  (c1*s2*c3 - s1*s3)
  (-c1*s2*s3 - s1*c3).
Definition jac2 (c1 s1 c2 s2 c3 s3 : R) : mat := Mat
  (-c1*s2)
  (-c1*c2*c3)
  (c1*c2*s3)
  (c2)
  (-s2*c3)
  (s2*s3)
  (s1*s2)
  (s1*c2*c3)
  (-s1*c2*s3).
Definition jac3 (c1 s1 c2 s2 c3 s3 : R) : mat := Mat
  (0)
  (c1*s2*s3 + s1*c3)
  (c1*s2*c3 - s1*s3)
  (0)
  (-c2*s3)
  (-c2*c3)
  (0)
  (-s1*s2*s3 + c1*c3)
  (-s1*s2*c3 - c1*s3).
Lemma jacobian_1_11 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m11 (closed (cos x) (sin x) c2 s2 c3 s3)) t (m11 (jac1 (cos t) (sin t) c2 s2 c3 s3)).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (c2) * cos x + (0) * sin x + (0))).
  - intro z. cbv [closed m11]. ring.
  - replace (m11 (jac1 (cos t) (sin t) c2 s2 c3 s3)) with ((0) * cos t - (c2) * sin t) by (cbv [jac1 m11]; ring).
    apply deriv_trig.
Qed.
Lemma jacobian_1_12 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m12 (closed (cos x) (sin x) c2 s2 c3 s3)) t (m12 (jac1 (cos t) (sin t) c2 s2 c3 s3)).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (-s2*c3) * cos x + (s3) * sin x + (0))).
  - intro z. cbv [closed m12]. ring.
  - replace (m12 (jac1 (cos t) (sin t) c2 s2 c3 s3)) with ((s3) * cos t - (-s2*c3) * sin t) by (cbv [jac1 m12]; ring).
    apply deriv_trig.
Qed.
Lemma jacobian_1_13 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m13 (closed (cos x) (sin x) c2 s2 c3 s3)) t (m13 (jac1 (cos t) (sin t) c2 s2 c3 s3)).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (s2*s3) * cos x + (c3) * sin x + (0))).
  - intro z. cbv [closed m13]. ring.
  - replace (m13 (jac1 (cos t) (sin t) c2 s2 c3 s3)) with ((c3) * cos t - (s2*s3) * sin t) by (cbv [jac1 m13]; ring).
    apply deriv_trig.
Qed.
Lemma jacobian_1_21 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m21 (closed (cos x) (sin x) c2 s2 c3 s3)) t (m21 (jac1 (cos t) (sin t) c2 s2 c3 s3)).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (0) * cos x + (0) * sin x + (s2))).
  - intro z. cbv [closed m21]. ring.
  - replace (m21 (jac1 (cos t) (sin t) c2 s2 c3 s3)) with ((0) * cos t - (0) * sin t) by (cbv [jac1 m21]; ring).
    apply deriv_trig.
Qed.
Lemma jacobian_1_22 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m22 (closed (cos x) (sin x) c2 s2 c3 s3)) t (m22 (jac1 (cos t) (sin t) c2 s2 c3 s3)).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (0) * cos x + (0) * sin x + (c2*c3))).
  - intro z. cbv [closed m22]. ring.
  - replace (m22 (jac1 (cos t) (sin t) c2 s2 c3 s3)) with ((0) * cos t - (0) * sin t) by (cbv [jac1 m22]; ring).
    apply deriv_trig.
Qed.
Lemma jacobian_1_23 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m23 (closed (cos x) (sin x) c2 s2 c3 s3)) t (m23 (jac1 (cos t) (sin t) c2 s2 c3 s3)).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (0) * cos x + (0) * sin x + (-c2*s3))).
  - intro z. cbv [closed m23]. ring.
  - replace (m23 (jac1 (cos t) (sin t) c2 s2 c3 s3)) with ((0) * cos t - (0) * sin t) by (cbv [jac1 m23]; ring).
    apply deriv_trig.
Qed.
Lemma jacobian_1_31 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m31 (closed (cos x) (sin x) c2 s2 c3 s3)) t (m31 (jac1 (cos t) (sin t) c2 s2 c3 s3)).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (0) * cos x + (-c2) * sin x + (0))).
  - intro z. cbv [closed m31]. ring.
  - replace (m31 (jac1 (cos t) (sin t) c2 s2 c3 s3)) with ((-c2) * cos t - (0) * sin t) by (cbv [jac1 m31]; ring).
    apply deriv_trig.
Qed.
Lemma jacobian_1_32 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m32 (closed (cos x) (sin x) c2 s2 c3 s3)) t (m32 (jac1 (cos t) (sin t) c2 s2 c3 s3)).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (s3) * cos x + (s2*c3) * sin x + (0))).
  - intro z. cbv [closed m32]. ring.
  - replace (m32 (jac1 (cos t) (sin t) c2 s2 c3 s3)) with ((s2*c3) * cos t - (s3) * sin t) by (cbv [jac1 m32]; ring).
    apply deriv_trig.
Qed.
Lemma jacobian_1_33 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m33 (closed (cos x) (sin x) c2 s2 c3 s3)) t (m33 (jac1 (cos t) (sin t) c2 s2 c3 s3)).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (c3) * cos x + (-s2*s3) * sin x + (0))).
  - intro z. cbv [closed m33]. ring.
  - replace (m33 (jac1 (cos t) (sin t) c2 s2 c3 s3)) with ((-s2*s3) * cos t - (c3) * sin t) by (cbv [jac1 m33]; ring).
    apply deriv_trig.
Qed.
Theorem jacobian_1 : forall t1 t2 t3 : R,
  derivable_pt_lim (fun x => m11 (rot x t2 t3)) t1 (m11 (jac1 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))) /\
  derivable_pt_lim (fun x => m12 (rot x t2 t3)) t1 (m12 (jac1 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))) /\
  derivable_pt_lim (fun x => m13 (rot x t2 t3)) t1 (m13 (jac1 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))) /\
  derivable_pt_lim (fun x => m21 (rot x t2 t3)) t1 (m21 (jac1 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))) /\
  derivable_pt_lim (fun x => m22 (rot x t2 t3)) t1 (m22 (jac1 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))) /\
  derivable_pt_lim (fun x => m23 (rot x t2 t3)) t1 (m23 (jac1 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))) /\
  derivable_pt_lim (fun x => m31 (rot x t2 t3)) t1 (m31 (jac1 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))) /\
  derivable_pt_lim (fun x => m32 (rot x t2 t3)) t1 (m32 (jac1 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))) /\
  derivable_pt_lim (fun x => m33 (rot x t2 t3)) t1 (m33 (jac1 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))).
Proof.
  intros t1 t2 t3. repeat split.
  - apply (derivable_pt_lim_ext (fun x => m11 (closed (cos x) (sin x) (cos t2) (sin t2) (cos t3) (sin t3)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_1_11 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t1).
  - apply (derivable_pt_lim_ext (fun x => m12 (closed (cos x) (sin x) (cos t2) (sin t2) (cos t3) (sin t3)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_1_12 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t1).
  - apply (derivable_pt_lim_ext (fun x => m13 (closed (cos x) (sin x) (cos t2) (sin t2) (cos t3) (sin t3)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_1_13 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t1).
  - apply (derivable_pt_lim_ext (fun x => m21 (closed (cos x) (sin x) (cos t2) (sin t2) (cos t3) (sin t3)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_1_21 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t1).
  - apply (derivable_pt_lim_ext (fun x => m22 (closed (cos x) (sin x) (cos t2) (sin t2) (cos t3) (sin t3)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_1_22 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t1).
  - apply (derivable_pt_lim_ext (fun x => m23 (closed (cos x) (sin x) (cos t2) (sin t2) (cos t3) (sin t3)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_1_23 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t1).
  - apply (derivable_pt_lim_ext (fun x => m31 (closed (cos x) (sin x) (cos t2) (sin t2) (cos t3) (sin t3)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_1_31 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t1).
  - apply (derivable_pt_lim_ext (fun x => m32 (closed (cos x) (sin x) (cos t2) (sin t2) (cos t3) (sin t3)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_1_32 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t1).
  - apply (derivable_pt_lim_ext (fun x => m33 (closed (cos x) (sin x) (cos t2) (sin t2) (cos t3) (sin t3)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_1_33 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t1).
Qed.
Lemma jacobian_2_11 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m11 (closed c1 s1 (cos x) (sin x) c3 s3)) t (m11 (jac2 c1 s1 (cos t) (sin t) c3 s3)).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (c1) * cos x + (0) * sin x + (0))).
  - intro z. cbv [closed m11]. ring.
  - replace (m11 (jac2 c1 s1 (cos t) (sin t) c3 s3)) with ((0) * cos t - (c1) * sin t) by (cbv [jac2 m11]; ring).
    apply deriv_trig.
Qed.
Lemma jacobian_2_12 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m12 (closed c1 s1 (cos x) (sin x) c3 s3)) t (m12 (jac2 c1 s1 (cos t) (sin t) c3 s3)).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (0) * cos x + (-c1*c3) * sin x + (s1*s3))).
  - intro z. cbv [closed m12]. ring.
  - replace (m12 (jac2 c1 s1 (cos t) (sin t) c3 s3)) with ((-c1*c3) * cos t - (0) * sin t) by (cbv [jac2 m12]; ring).
    apply deriv_trig.
Qed.
Lemma jacobian_2_13 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m13 (closed c1 s1 (cos x) (sin x) c3 s3)) t (m13 (jac2 c1 s1 (cos t) (sin t) c3 s3)).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (0) * cos x + (c1*s3) * sin x + (s1*c3))).
  - intro z. cbv [closed m13]. ring.
  - replace (m13 (jac2 c1 s1 (cos t) (sin t) c3 s3)) with ((c1*s3) * cos t - (0) * sin t) by (cbv [jac2 m13]; ring).
    apply deriv_trig.
Qed.
Lemma jacobian_2_21 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m21 (closed c1 s1 (cos x) (sin x) c3 s3)) t (m21 (jac2 c1 s1 (cos t) (sin t) c3 s3)).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (0) * cos x + (1) * sin x + (0))).
  - intro z. cbv [closed m21]. ring.
  - replace (m21 (jac2 c1 s1 (cos t) (sin t) c3 s3)) with ((1) * cos t - (0) * sin t) by (cbv [jac2 m21]; ring).
    apply deriv_trig.
Qed.
Lemma jacobian_2_22 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m22 (closed c1 s1 (cos x) (sin x) c3 s3)) t (m22 (jac2 c1 s1 (cos t) (sin t) c3 s3)).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (c3) * cos x + (0) * sin x + (0))).
  - intro z. cbv [closed m22]. ring.
  - replace (m22 (jac2 c1 s1 (cos t) (sin t) c3 s3)) with ((0) * cos t - (c3) * sin t) by (cbv [jac2 m22]; ring).
    apply deriv_trig.
Qed.
Lemma jacobian_2_23 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m23 (closed c1 s1 (cos x) (sin x) c3 s3)) t (m23 (jac2 c1 s1 (cos t) (sin t) c3 s3)).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (-s3) * cos x + (0) * sin x + (0))).
  - intro z. cbv [closed m23]. ring.
  - replace (m23 (jac2 c1 s1 (cos t) (sin t) c3 s3)) with ((0) * cos t - (-s3) * sin t) by (cbv [jac2 m23]; ring).
    apply deriv_trig.
Qed.
Lemma jacobian_2_31 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m31 (closed c1 s1 (cos x) (sin x) c3 s3)) t (m31 (jac2 c1 s1 (cos t) (sin t) c3 s3)).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (-s1) * cos x + (0) * sin x + (0))).
  - intro z. cbv [closed m31]. ring.
  - replace (m31 (jac2 c1 s1 (cos t) (sin t) c3 s3)) with ((0) * cos t - (-s1) * sin t) by (cbv [jac2 m31]; ring).
    apply deriv_trig.
Qed.
Lemma jacobian_2_32 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m32 (closed c1 s1 (cos x) (sin x) c3 s3)) t (m32 (jac2 c1 s1 (cos t) (sin t) c3 s3)).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (0) * cos x + (s1*c3) * sin x + (c1*s3))).
  - intro z. cbv [closed m32]. ring.
  - replace (m32 (jac2 c1 s1 (cos t) (sin t) c3 s3)) with ((s1*c3) * cos t - (0) * sin t) by (cbv [jac2 m32]; ring).
    apply deriv_trig.
Qed.
Lemma jacobian_2_33 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m33 (closed c1 s1 (cos x) (sin x) c3 s3)) t (m33 (jac2 c1 s1 (cos t) (sin t) c3 s3)).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (0) * cos x + (-s1*s3) * sin x + (c1*c3))).
  - intro z. cbv [closed m33]. ring.
  - replace (m33 (jac2 c1 s1 (cos t) (sin t) c3 s3)) with ((-s1*s3) * cos t - (0) * sin t) by (cbv [jac2 m33]; ring).
    apply deriv_trig.
Qed.
Theorem jacobian_2 : forall t1 t2 t3 : R,
  derivable_pt_lim (fun x => m11 (rot t1 x t3)) t2 (m11 (jac2 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))) /\
  derivable_pt_lim (fun x => m12 (rot t1 x t3)) t2 (m12 (jac2 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))) /\
  derivable_pt_lim (fun x => m13 (rot t1 x t3)) t2 (m13 (jac2 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))) /\
  derivable_pt_lim (fun x => m21 (rot t1 x t3)) t2 (m21 (jac2 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))) /\
  derivable_pt_lim (fun x => m22 (rot t1 x t3)) t2 (m22 (jac2 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))) /\
  derivable_pt_lim (fun x => m23 (rot t1 x t3)) t2 (m23 (jac2 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))) /\
  derivable_pt_lim (fun x => m31 (rot t1 x t3)) t2 (m31 (jac2 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))) /\
  derivable_pt_lim (fun x => m32 (rot t1 x t3)) t2 (m32 (jac2 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))) /\
  derivable_pt_lim (fun x => m33 (rot t1 x t3)) t2 (m33 (jac2 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))).
Proof.
  intros t1 t2 t3. repeat split.
  - apply (derivable_pt_lim_ext (fun x => m11 (closed (cos t1) (sin t1) (cos x) (sin x) (cos t3) (sin t3)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_2_11 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t2).
  - apply (derivable_pt_lim_ext (fun x => m12 (closed (cos t1) (sin t1) (cos x) (sin x) (cos t3) (sin t3)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_2_12 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t2).
  - apply (derivable_pt_lim_ext (fun x => m13 (closed (cos t1) (sin t1) (cos x) (sin x) (cos t3) (sin t3)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_2_13 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t2).
  - apply (derivable_pt_lim_ext (fun x => m21 (closed (cos t1) (sin t1) (cos x) (sin x) (cos t3) (sin t3)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_2_21 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t2).
  - apply (derivable_pt_lim_ext (fun x => m22 (closed (cos t1) (sin t1) (cos x) (sin x) (cos t3) (sin t3)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_2_22 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t2).
  - apply (derivable_pt_lim_ext (fun x => m23 (closed (cos t1) (sin t1) (cos x) (sin x) (cos t3) (sin t3)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_2_23 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t2).
  - apply (derivable_pt_lim_ext (fun x => m31 (closed (cos t1) (sin t1) (cos x) (sin x) (cos t3) (sin t3)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_2_31 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t2).
  - apply (derivable_pt_lim_ext (fun x => m32 (closed (cos t1) (sin t1) (cos x) (sin x) (cos t3) (sin t3)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_2_32 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t2).
  - apply (derivable_pt_lim_ext (fun x => m33 (closed (cos t1) (sin t1) (cos x) (sin x) (cos t3) (sin t3)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_2_33 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t2).
Qed.
Lemma jacobian_3_11 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m11 (closed c1 s1 c2 s2 (cos x) (sin x))) t (m11 (jac3 c1 s1 c2 s2 (cos t) (sin t))).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (0) * cos x + (0) * sin x + (c1*c2))).
  - intro z. cbv [closed m11]. ring.
  - replace (m11 (jac3 c1 s1 c2 s2 (cos t) (sin t))) with ((0) * cos t - (0) * sin t) by (cbv [jac3 m11]; ring).
    apply deriv_trig.
Qed.
Lemma jacobian_3_12 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m12 (closed c1 s1 c2 s2 (cos x) (sin x))) t (m12 (jac3 c1 s1 c2 s2 (cos t) (sin t))).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (-c1*s2) * cos x + (s1) * sin x + (0))).
  - intro z. cbv [closed m12]. ring.
  - replace (m12 (jac3 c1 s1 c2 s2 (cos t) (sin t))) with ((s1) * cos t - (-c1*s2) * sin t) by (cbv [jac3 m12]; ring).
    apply deriv_trig.
Qed.
Lemma jacobian_3_13 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m13 (closed c1 s1 c2 s2 (cos x) (sin x))) t (m13 (jac3 c1 s1 c2 s2 (cos t) (sin t))).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (s1) * cos x + (c1*s2) * sin x + (0))).
  - intro z. cbv [closed m13]. ring.
  - replace (m13 (jac3 c1 s1 c2 s2 (cos t) (sin t))) with ((c1*s2) * cos t - (s1) * sin t) by (cbv [jac3 m13]; ring).
    apply deriv_trig.
Qed.
Lemma jacobian_3_21 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m21 (closed c1 s1 c2 s2 (cos x) (sin x))) t (m21 (jac3 c1 s1 c2 s2 (cos t) (sin t))).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (0) * cos x + (0) * sin x + (s2))).
  - intro z. cbv [closed m21]. ring.
  - replace (m21 (jac3 c1 s1 c2 s2 (cos t) (sin t))) with ((0) * cos t - (0) * sin t) by (cbv [jac3 m21]; ring).
    apply deriv_trig.
Qed.
Lemma jacobian_3_22 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m22 (closed c1 s1 c2 s2 (cos x) (sin x))) t (m22 (jac3 c1 s1 c2 s2 (cos t) (sin t))).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (c2) * cos x + (0) * sin x + (0))).
  - intro z. cbv [closed m22]. ring.
  - replace (m22 (jac3 c1 s1 c2 s2 (cos t) (sin t))) with ((0) * cos t - (c2) * sin t) by (cbv [jac3 m22]; ring).
    apply deriv_trig.
Qed.
Lemma jacobian_3_23 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m23 (closed c1 s1 c2 s2 (cos x) (sin x))) t (m23 (jac3 c1 s1 c2 s2 (cos t) (sin t))).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (0) * cos x + (-c2) * sin x + (0))).
  - intro z. cbv [closed m23]. ring.
  - replace (m23 (jac3 c1 s1 c2 s2 (cos t) (sin t))) with ((-c2) * cos t - (0) * sin t) by (cbv [jac3 m23]; ring).
    apply deriv_trig.
Qed.
Lemma jacobian_3_31 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m31 (closed c1 s1 c2 s2 (cos x) (sin x))) t (m31 (jac3 c1 s1 c2 s2 (cos t) (sin t))).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (0) * cos x + (0) * sin x + (-s1*c2))).
  - intro z. cbv [closed m31]. ring.
  - replace (m31 (jac3 c1 s1 c2 s2 (cos t) (sin t))) with ((0) * cos t - (0) * sin t) by (cbv [jac3 m31]; ring).
    apply deriv_trig.
Qed.
Lemma jacobian_3_32 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m32 (closed c1 s1 c2 s2 (cos x) (sin x))) t (m32 (jac3 c1 s1 c2 s2 (cos t) (sin t))).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (s1*s2) * cos x + (c1) * sin x + (0))).
  - intro z. cbv [closed m32]. ring.
  - replace (m32 (jac3 c1 s1 c2 s2 (cos t) (sin t))) with ((c1) * cos t - (s1*s2) * sin t) by (cbv [jac3 m32]; ring).
    apply deriv_trig.
Qed.
Lemma jacobian_3_33 : forall c1 s1 c2 s2 c3 s3 t : R,
  derivable_pt_lim (fun x => m33 (closed c1 s1 c2 s2 (cos x) (sin x))) t (m33 (jac3 c1 s1 c2 s2 (cos t) (sin t))).
Proof.
  intros c1 s1 c2 s2 c3 s3 t.
  apply (derivable_pt_lim_ext (fun x => (c1) * cos x + (-s1*s2) * sin x + (0))).
  - intro z. cbv [closed m33]. ring.
  - replace (m33 (jac3 c1 s1 c2 s2 (cos t) (sin t))) with ((-s1*s2) * cos t - (c1) * sin t) by (cbv [jac3 m33]; ring).
    apply deriv_trig.
Qed.
Theorem jacobian_3 : forall t1 t2 t3 : R,
  derivable_pt_lim (fun x => m11 (rot t1 t2 x)) t3 (m11 (jac3 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))) /\
  derivable_pt_lim (fun x => m12 (rot t1 t2 x)) t3 (m12 (jac3 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))) /\
  derivable_pt_lim (fun x => m13 (rot t1 t2 x)) t3 (m13 (jac3 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))) /\
  derivable_pt_lim (fun x => m21 (rot t1 t2 x)) t3 (m21 (jac3 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))) /\
  derivable_pt_lim (fun x => m22 (rot t1 t2 x)) t3 (m22 (jac3 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))) /\
  derivable_pt_lim (fun x => m23 (rot t1 t2 x)) t3 (m23 (jac3 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))) /\
  derivable_pt_lim (fun x => m31 (rot t1 t2 x)) t3 (m31 (jac3 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))) /\
  derivable_pt_lim (fun x => m32 (rot t1 t2 x)) t3 (m32 (jac3 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))) /\
  derivable_pt_lim (fun x => m33 (rot t1 t2 x)) t3 (m33 (jac3 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3))).
Proof.
  intros t1 t2 t3. repeat split.
  - apply (derivable_pt_lim_ext (fun x => m11 (closed (cos t1) (sin t1) (cos t2) (sin t2) (cos x) (sin x)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_3_11 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t3).
  - apply (derivable_pt_lim_ext (fun x => m12 (closed (cos t1) (sin t1) (cos t2) (sin t2) (cos x) (sin x)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_3_12 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t3).
  - apply (derivable_pt_lim_ext (fun x => m13 (closed (cos t1) (sin t1) (cos t2) (sin t2) (cos x) (sin x)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_3_13 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t3).
  - apply (derivable_pt_lim_ext (fun x => m21 (closed (cos t1) (sin t1) (cos t2) (sin t2) (cos x) (sin x)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_3_21 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t3).
  - apply (derivable_pt_lim_ext (fun x => m22 (closed (cos t1) (sin t1) (cos t2) (sin t2) (cos x) (sin x)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_3_22 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t3).
  - apply (derivable_pt_lim_ext (fun x => m23 (closed (cos t1) (sin t1) (cos t2) (sin t2) (cos x) (sin x)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_3_23 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t3).
  - apply (derivable_pt_lim_ext (fun x => m31 (closed (cos t1) (sin t1) (cos t2) (sin t2) (cos x) (sin x)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_3_31 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t3).
  - apply (derivable_pt_lim_ext (fun x => m32 (closed (cos t1) (sin t1) (cos t2) (sin t2) (cos x) (sin x)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_3_32 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t3).
  - apply (derivable_pt_lim_ext (fun x => m33 (closed (cos t1) (sin t1) (cos t2) (sin t2) (cos x) (sin x)))).
    + intro z. cbv beta. rewrite closed_form. reflexivity.
    + exact (jacobian_3_33 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) t3).
Qed.
(* The Gram matrix J^T J of the three columns, and its normal form modulo s^2 + c^2 = 1. *)
Definition dot (a b : mat) : R :=
  m11 a * m11 b + m12 a * m12 b + m13 a * m13 b + m21 a * m21 b + m22 a * m22 b + m23 a * m23 b
  + m31 a * m31 b + m32 a * m32 b + m33 a * m33 b.
Definition gram (c1 s1 c2 s2 c3 s3 : R) : mat := Mat
  (dot (jac1 c1 s1 c2 s2 c3 s3) (jac1 c1 s1 c2 s2 c3 s3))
  (dot (jac1 c1 s1 c2 s2 c3 s3) (jac2 c1 s1 c2 s2 c3 s3))
  (dot (jac1 c1 s1 c2 s2 c3 s3) (jac3 c1 s1 c2 s2 c3 s3))
  (dot (jac2 c1 s1 c2 s2 c3 s3) (jac1 c1 s1 c2 s2 c3 s3))
  (dot (jac2 c1 s1 c2 s2 c3 s3) (jac2 c1 s1 c2 s2 c3 s3))
  (dot (jac2 c1 s1 c2 s2 c3 s3) (jac3 c1 s1 c2 s2 c3 s3))
  (dot (jac3 c1 s1 c2 s2 c3 s3) (jac1 c1 s1 c2 s2 c3 s3))
  (dot (jac3 c1 s1 c2 s2 c3 s3) (jac2 c1 s1 c2 s2 c3 s3))
  (dot (jac3 c1 s1 c2 s2 c3 s3) (jac3 c1 s1 c2 s2 c3 s3)).
Definition gram_normal (c1 s1 c2 s2 c3 s3 : R) : mat := Mat
  (2)
  (0)
  (2*s2)
  (0)
  (2)
  (0)
  (2*s2)
  (0)
  (2).
Lemma gram_11 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m11 (gram c1 s1 c2 s2 c3 s3) = m11 (gram_normal c1 s1 c2 s2 c3 s3).
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (s2^2*c3^2 + s2^2*s3^2 + c2^2 + c3^2 + s3^2)
    (c3^2 + s3^2)
    (-c2^2 + 2)
    H1 H2 H3).
  cbv [gram gram_normal dot jac1 jac2 jac3 m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma gram_12 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m12 (gram c1 s1 c2 s2 c3 s3) = m12 (gram_normal c1 s1 c2 s2 c3 s3).
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (0)
    (0)
    (0)
    H1 H2 H3).
  cbv [gram gram_normal dot jac1 jac2 jac3 m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma gram_13 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m13 (gram c1 s1 c2 s2 c3 s3) = m13 (gram_normal c1 s1 c2 s2 c3 s3).
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (2*s2*c3^2 + 2*s2*s3^2)
    (0)
    (2*s2)
    H1 H2 H3).
  cbv [gram gram_normal dot jac1 jac2 jac3 m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma gram_21 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m21 (gram c1 s1 c2 s2 c3 s3) = m21 (gram_normal c1 s1 c2 s2 c3 s3).
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (0)
    (0)
    (0)
    H1 H2 H3).
  cbv [gram gram_normal dot jac1 jac2 jac3 m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma gram_22 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m22 (gram c1 s1 c2 s2 c3 s3) = m22 (gram_normal c1 s1 c2 s2 c3 s3).
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (c2^2*c3^2 + c2^2*s3^2 + s2^2)
    (c3^2 + s3^2 + 1)
    (1)
    H1 H2 H3).
  cbv [gram gram_normal dot jac1 jac2 jac3 m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma gram_23 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m23 (gram c1 s1 c2 s2 c3 s3) = m23 (gram_normal c1 s1 c2 s2 c3 s3).
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (0)
    (0)
    (0)
    H1 H2 H3).
  cbv [gram gram_normal dot jac1 jac2 jac3 m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma gram_31 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m31 (gram c1 s1 c2 s2 c3 s3) = m31 (gram_normal c1 s1 c2 s2 c3 s3).
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (2*s2*c3^2 + 2*s2*s3^2)
    (0)
    (2*s2)
    H1 H2 H3).
  cbv [gram gram_normal dot jac1 jac2 jac3 m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma gram_32 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m32 (gram c1 s1 c2 s2 c3 s3) = m32 (gram_normal c1 s1 c2 s2 c3 s3).
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (0)
    (0)
    (0)
    H1 H2 H3).
  cbv [gram gram_normal dot jac1 jac2 jac3 m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma gram_33 : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  m33 (gram c1 s1 c2 s2 c3 s3) = m33 (gram_normal c1 s1 c2 s2 c3 s3).
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (s2^2*c3^2 + s2^2*s3^2 + c3^2 + s3^2)
    (c3^2 + s3^2)
    (2)
    H1 H2 H3).
  cbv [gram gram_normal dot jac1 jac2 jac3 m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Lemma gram_det : forall c1 s1 c2 s2 c3 s3 : R,
  s1 ^ 2 + c1 ^ 2 = 1 -> s2 ^ 2 + c2 ^ 2 = 1 -> s3 ^ 2 + c3 ^ 2 = 1 ->
  mdet (gram_normal c1 s1 c2 s2 c3 s3) = 8 * c2 ^ 2.
Proof.
  intros c1 s1 c2 s2 c3 s3 H1 H2 H3.
  apply (by_certificate c1 s1 c2 s2 c3 s3 _ _
    (0)
    (-8)
    (0)
    H1 H2 H3).
  cbv [gram_normal mdet m11 m12 m13 m21 m22 m23 m31 m32 m33]. ring.
Qed.
Theorem gram_determinant : forall t1 t2 t3 : R,
  mdet (gram (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3)) = 8 * cos t2 ^ 2.
Proof.
  intros t1 t2 t3.
  replace (gram (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3)) with (gram_normal (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3)).
  - exact (gram_det (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
  - symmetry. apply mat_eq.
    + exact (gram_11 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
    + exact (gram_12 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
    + exact (gram_13 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
    + exact (gram_21 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
    + exact (gram_22 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
    + exact (gram_23 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
    + exact (gram_31 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
    + exact (gram_32 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
    + exact (gram_33 (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3) (unit_circle t1) (unit_circle t2) (unit_circle t3)).
Qed.
Theorem singular_exactly : forall t1 t2 t3 : R,
  mdet (gram (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3)) = 0 <-> cos t2 = 0.
Proof.
  intros t1 t2 t3. rewrite gram_determinant. split; intro H.
  - apply Rsqr_0_uniq. unfold Rsqr. simpl in H. lra.
  - rewrite H. ring.
Qed.
Theorem singular_angles : forall t1 t2 t3 : R,
  mdet (gram (cos t1) (sin t1) (cos t2) (sin t2) (cos t3) (sin t3)) = 0 <-> exists k : Z, t2 = IZR k * PI + PI / 2.
Proof.
  intros t1 t2 t3. rewrite (singular_exactly t1 t2 t3). split.
  - apply cos_eq_0_0.
  - apply cos_eq_0_1.
Qed.

(* gimbal-lock: at each pole of the middle angle only t1 + t3 or t1 - t3 matters. *)
Theorem gimbal_lock_at_90 : forall t1 t3 : R,
  rot t1 (deg 90) t3 = rot (t1 + t3) (deg 90) 0.
Proof.
  intros t1 t3. rewrite !closed_form, cos_deg_90, sin_deg_90, cos_plus, sin_plus, cos_0, sin_0.
  apply mat_eq; cbv [closed m11 m12 m13 m21 m22 m23 m31 m32 m33]; ring.
Qed.
Theorem gimbal_lock_at_m90 : forall t1 t3 : R,
  rot t1 (deg (-90)) t3 = rot (t1 - t3) (deg (-90)) 0.
Proof.
  intros t1 t3. rewrite !closed_form, cos_deg_m90, sin_deg_m90, cos_minus, sin_minus, cos_0, sin_0.
  apply mat_eq; cbv [closed m11 m12 m13 m21 m22 m23 m31 m32 m33]; ring.
Qed.

(* encodings: each orientation's quaternion and axis-angle pair. *)
Lemma quaternion_o01 : qmat (1) (0) (0) (0) = o01.
Proof. exact Cube.quaternion_o24. Qed.
Lemma axis_angle_o01 : rodrigues (1) (0) (0) (cos (deg 0)) (sin (deg 0)) = o01.
Proof. exact Cube.axis_angle_o24. Qed.
Lemma quaternion_o02 : qmat (sqrt(2)/2) (0) (sqrt(2)/2) (0) = o02.
Proof. exact Cube.quaternion_o15. Qed.
Lemma axis_angle_o02 : rodrigues (0) (1) (0) (cos (deg 90)) (sin (deg 90)) = o02.
Proof. exact Cube.axis_angle_o15. Qed.
Lemma quaternion_o03 : qmat (0) (0) (1) (0) = o03.
Proof. exact Cube.quaternion_o04. Qed.
Lemma axis_angle_o03 : rodrigues (0) (1) (0) (cos (deg 180)) (sin (deg 180)) = o03.
Proof. exact Cube.axis_angle_o04. Qed.
Lemma quaternion_o04 : qmat (sqrt(2)/2) (0) (-sqrt(2)/2) (0) = o04.
Proof. exact Cube.quaternion_o11. Qed.
Lemma axis_angle_o04 : rodrigues (0) (-1) (0) (cos (deg 90)) (sin (deg 90)) = o04.
Proof. exact Cube.axis_angle_o11. Qed.
Lemma quaternion_o05 : qmat (sqrt(2)/2) (0) (0) (sqrt(2)/2) = o05.
Proof. exact Cube.quaternion_o08. Qed.
Lemma axis_angle_o05 : rodrigues (0) (0) (1) (cos (deg 90)) (sin (deg 90)) = o05.
Proof. exact Cube.axis_angle_o08. Qed.
Lemma quaternion_o06 : qmat (1/2) (1/2) (1/2) (1/2) = o06.
Proof. exact Cube.quaternion_o16. Qed.
Lemma axis_angle_o06 : rodrigues (sqrt(3)/3) (sqrt(3)/3) (sqrt(3)/3) (cos (deg 120)) (sin (deg 120)) = o06.
Proof. exact Cube.axis_angle_o16. Qed.
Lemma quaternion_o07 : qmat (0) (sqrt(2)/2) (sqrt(2)/2) (0) = o07.
Proof. exact Cube.quaternion_o20. Qed.
Lemma axis_angle_o07 : rodrigues (sqrt(2)/2) (sqrt(2)/2) (0) (cos (deg 180)) (sin (deg 180)) = o07.
Proof. exact Cube.axis_angle_o20. Qed.
Lemma quaternion_o08 : qmat (1/2) (-1/2) (-1/2) (1/2) = o08.
Proof. exact Cube.quaternion_o12. Qed.
Lemma axis_angle_o08 : rodrigues (-sqrt(3)/3) (-sqrt(3)/3) (sqrt(3)/3) (cos (deg 120)) (sin (deg 120)) = o08.
Proof. exact Cube.axis_angle_o12. Qed.
Lemma quaternion_o09 : qmat (sqrt(2)/2) (0) (0) (-sqrt(2)/2) = o09.
Proof. exact Cube.quaternion_o17. Qed.
Lemma axis_angle_o09 : rodrigues (0) (0) (-1) (cos (deg 90)) (sin (deg 90)) = o09.
Proof. exact Cube.axis_angle_o17. Qed.
Lemma quaternion_o10 : qmat (1/2) (-1/2) (1/2) (-1/2) = o10.
Proof. exact Cube.quaternion_o13. Qed.
Lemma axis_angle_o10 : rodrigues (-sqrt(3)/3) (sqrt(3)/3) (-sqrt(3)/3) (cos (deg 120)) (sin (deg 120)) = o10.
Proof. exact Cube.axis_angle_o13. Qed.
Lemma quaternion_o11 : qmat (0) (sqrt(2)/2) (-sqrt(2)/2) (0) = o11.
Proof. exact Cube.quaternion_o05. Qed.
Lemma axis_angle_o11 : rodrigues (sqrt(2)/2) (-sqrt(2)/2) (0) (cos (deg 180)) (sin (deg 180)) = o11.
Proof. exact Cube.axis_angle_o05. Qed.
Lemma quaternion_o12 : qmat (1/2) (1/2) (-1/2) (-1/2) = o12.
Proof. exact Cube.quaternion_o09. Qed.
Lemma axis_angle_o12 : rodrigues (sqrt(3)/3) (-sqrt(3)/3) (-sqrt(3)/3) (cos (deg 120)) (sin (deg 120)) = o12.
Proof. exact Cube.axis_angle_o09. Qed.
Lemma quaternion_o13 : qmat (sqrt(2)/2) (sqrt(2)/2) (0) (0) = o13.
Proof. exact Cube.quaternion_o22. Qed.
Lemma axis_angle_o13 : rodrigues (1) (0) (0) (cos (deg 90)) (sin (deg 90)) = o13.
Proof. exact Cube.axis_angle_o22. Qed.
Lemma quaternion_o14 : qmat (1/2) (1/2) (1/2) (-1/2) = o14.
Proof. exact Cube.quaternion_o18. Qed.
Lemma axis_angle_o14 : rodrigues (sqrt(3)/3) (sqrt(3)/3) (-sqrt(3)/3) (cos (deg 120)) (sin (deg 120)) = o14.
Proof. exact Cube.axis_angle_o18. Qed.
Lemma quaternion_o15 : qmat (0) (0) (sqrt(2)/2) (-sqrt(2)/2) = o15.
Proof. exact Cube.quaternion_o02. Qed.
Lemma axis_angle_o15 : rodrigues (0) (sqrt(2)/2) (-sqrt(2)/2) (cos (deg 180)) (sin (deg 180)) = o15.
Proof. exact Cube.axis_angle_o02. Qed.
Lemma quaternion_o16 : qmat (1/2) (1/2) (-1/2) (1/2) = o16.
Proof. exact Cube.quaternion_o06. Qed.
Lemma axis_angle_o16 : rodrigues (sqrt(3)/3) (-sqrt(3)/3) (sqrt(3)/3) (cos (deg 120)) (sin (deg 120)) = o16.
Proof. exact Cube.axis_angle_o06. Qed.
Lemma quaternion_o17 : qmat (0) (1) (0) (0) = o17.
Proof. exact Cube.quaternion_o21. Qed.
Lemma axis_angle_o17 : rodrigues (1) (0) (0) (cos (deg 180)) (sin (deg 180)) = o17.
Proof. exact Cube.axis_angle_o21. Qed.
Lemma quaternion_o18 : qmat (0) (sqrt(2)/2) (0) (-sqrt(2)/2) = o18.
Proof. exact Cube.quaternion_o10. Qed.
Lemma axis_angle_o18 : rodrigues (sqrt(2)/2) (0) (-sqrt(2)/2) (cos (deg 180)) (sin (deg 180)) = o18.
Proof. exact Cube.axis_angle_o10. Qed.
Lemma quaternion_o19 : qmat (0) (0) (0) (1) = o19.
Proof. exact Cube.quaternion_o01. Qed.
Lemma axis_angle_o19 : rodrigues (0) (0) (1) (cos (deg 180)) (sin (deg 180)) = o19.
Proof. exact Cube.axis_angle_o01. Qed.
Lemma quaternion_o20 : qmat (0) (sqrt(2)/2) (0) (sqrt(2)/2) = o20.
Proof. exact Cube.quaternion_o14. Qed.
Lemma axis_angle_o20 : rodrigues (sqrt(2)/2) (0) (sqrt(2)/2) (cos (deg 180)) (sin (deg 180)) = o20.
Proof. exact Cube.axis_angle_o14. Qed.
Lemma quaternion_o21 : qmat (sqrt(2)/2) (-sqrt(2)/2) (0) (0) = o21.
Proof. exact Cube.quaternion_o23. Qed.
Lemma axis_angle_o21 : rodrigues (-1) (0) (0) (cos (deg 90)) (sin (deg 90)) = o21.
Proof. exact Cube.axis_angle_o23. Qed.
Lemma quaternion_o22 : qmat (1/2) (-1/2) (1/2) (1/2) = o22.
Proof. exact Cube.quaternion_o07. Qed.
Lemma axis_angle_o22 : rodrigues (-sqrt(3)/3) (sqrt(3)/3) (sqrt(3)/3) (cos (deg 120)) (sin (deg 120)) = o22.
Proof. exact Cube.axis_angle_o07. Qed.
Lemma quaternion_o23 : qmat (0) (0) (sqrt(2)/2) (sqrt(2)/2) = o23.
Proof. exact Cube.quaternion_o03. Qed.
Lemma axis_angle_o23 : rodrigues (0) (sqrt(2)/2) (sqrt(2)/2) (cos (deg 180)) (sin (deg 180)) = o23.
Proof. exact Cube.axis_angle_o03. Qed.
Lemma quaternion_o24 : qmat (1/2) (-1/2) (-1/2) (-1/2) = o24.
Proof. exact Cube.quaternion_o19. Qed.
Lemma axis_angle_o24 : rodrigues (-sqrt(3)/3) (-sqrt(3)/3) (-sqrt(3)/3) (cos (deg 120)) (sin (deg 120)) = o24.
Proof. exact Cube.axis_angle_o19. Qed.

(* group: the composition table (each product of two orientations is the tabulated one),
   and every inverse (the transpose, by orthogonality) is among them; from the library. *)
Lemma product_o01_o01 : mmul o01 o01 = o01.
Proof. exact Cube.product_o24_o24. Qed.
Lemma product_o01_o02 : mmul o01 o02 = o02.
Proof. exact Cube.product_o24_o15. Qed.
Lemma product_o01_o03 : mmul o01 o03 = o03.
Proof. exact Cube.product_o24_o04. Qed.
Lemma product_o01_o04 : mmul o01 o04 = o04.
Proof. exact Cube.product_o24_o11. Qed.
Lemma product_o01_o05 : mmul o01 o05 = o05.
Proof. exact Cube.product_o24_o08. Qed.
Lemma product_o01_o06 : mmul o01 o06 = o06.
Proof. exact Cube.product_o24_o16. Qed.
Lemma product_o01_o07 : mmul o01 o07 = o07.
Proof. exact Cube.product_o24_o20. Qed.
Lemma product_o01_o08 : mmul o01 o08 = o08.
Proof. exact Cube.product_o24_o12. Qed.
Lemma product_o01_o09 : mmul o01 o09 = o09.
Proof. exact Cube.product_o24_o17. Qed.
Lemma product_o01_o10 : mmul o01 o10 = o10.
Proof. exact Cube.product_o24_o13. Qed.
Lemma product_o01_o11 : mmul o01 o11 = o11.
Proof. exact Cube.product_o24_o05. Qed.
Lemma product_o01_o12 : mmul o01 o12 = o12.
Proof. exact Cube.product_o24_o09. Qed.
Lemma product_o01_o13 : mmul o01 o13 = o13.
Proof. exact Cube.product_o24_o22. Qed.
Lemma product_o01_o14 : mmul o01 o14 = o14.
Proof. exact Cube.product_o24_o18. Qed.
Lemma product_o01_o15 : mmul o01 o15 = o15.
Proof. exact Cube.product_o24_o02. Qed.
Lemma product_o01_o16 : mmul o01 o16 = o16.
Proof. exact Cube.product_o24_o06. Qed.
Lemma product_o01_o17 : mmul o01 o17 = o17.
Proof. exact Cube.product_o24_o21. Qed.
Lemma product_o01_o18 : mmul o01 o18 = o18.
Proof. exact Cube.product_o24_o10. Qed.
Lemma product_o01_o19 : mmul o01 o19 = o19.
Proof. exact Cube.product_o24_o01. Qed.
Lemma product_o01_o20 : mmul o01 o20 = o20.
Proof. exact Cube.product_o24_o14. Qed.
Lemma product_o01_o21 : mmul o01 o21 = o21.
Proof. exact Cube.product_o24_o23. Qed.
Lemma product_o01_o22 : mmul o01 o22 = o22.
Proof. exact Cube.product_o24_o07. Qed.
Lemma product_o01_o23 : mmul o01 o23 = o23.
Proof. exact Cube.product_o24_o03. Qed.
Lemma product_o01_o24 : mmul o01 o24 = o24.
Proof. exact Cube.product_o24_o19. Qed.
Lemma product_o02_o01 : mmul o02 o01 = o02.
Proof. exact Cube.product_o15_o24. Qed.
Lemma product_o02_o02 : mmul o02 o02 = o03.
Proof. exact Cube.product_o15_o15. Qed.
Lemma product_o02_o03 : mmul o02 o03 = o04.
Proof. exact Cube.product_o15_o04. Qed.
Lemma product_o02_o04 : mmul o02 o04 = o01.
Proof. exact Cube.product_o15_o11. Qed.
Lemma product_o02_o05 : mmul o02 o05 = o06.
Proof. exact Cube.product_o15_o08. Qed.
Lemma product_o02_o06 : mmul o02 o06 = o07.
Proof. exact Cube.product_o15_o16. Qed.
Lemma product_o02_o07 : mmul o02 o07 = o08.
Proof. exact Cube.product_o15_o20. Qed.
Lemma product_o02_o08 : mmul o02 o08 = o05.
Proof. exact Cube.product_o15_o12. Qed.
Lemma product_o02_o09 : mmul o02 o09 = o10.
Proof. exact Cube.product_o15_o17. Qed.
Lemma product_o02_o10 : mmul o02 o10 = o11.
Proof. exact Cube.product_o15_o13. Qed.
Lemma product_o02_o11 : mmul o02 o11 = o12.
Proof. exact Cube.product_o15_o05. Qed.
Lemma product_o02_o12 : mmul o02 o12 = o09.
Proof. exact Cube.product_o15_o09. Qed.
Lemma product_o02_o13 : mmul o02 o13 = o14.
Proof. exact Cube.product_o15_o22. Qed.
Lemma product_o02_o14 : mmul o02 o14 = o15.
Proof. exact Cube.product_o15_o18. Qed.
Lemma product_o02_o15 : mmul o02 o15 = o16.
Proof. exact Cube.product_o15_o02. Qed.
Lemma product_o02_o16 : mmul o02 o16 = o13.
Proof. exact Cube.product_o15_o06. Qed.
Lemma product_o02_o17 : mmul o02 o17 = o18.
Proof. exact Cube.product_o15_o21. Qed.
Lemma product_o02_o18 : mmul o02 o18 = o19.
Proof. exact Cube.product_o15_o10. Qed.
Lemma product_o02_o19 : mmul o02 o19 = o20.
Proof. exact Cube.product_o15_o01. Qed.
Lemma product_o02_o20 : mmul o02 o20 = o17.
Proof. exact Cube.product_o15_o14. Qed.
Lemma product_o02_o21 : mmul o02 o21 = o22.
Proof. exact Cube.product_o15_o23. Qed.
Lemma product_o02_o22 : mmul o02 o22 = o23.
Proof. exact Cube.product_o15_o07. Qed.
Lemma product_o02_o23 : mmul o02 o23 = o24.
Proof. exact Cube.product_o15_o03. Qed.
Lemma product_o02_o24 : mmul o02 o24 = o21.
Proof. exact Cube.product_o15_o19. Qed.
Lemma product_o03_o01 : mmul o03 o01 = o03.
Proof. exact Cube.product_o04_o24. Qed.
Lemma product_o03_o02 : mmul o03 o02 = o04.
Proof. exact Cube.product_o04_o15. Qed.
Lemma product_o03_o03 : mmul o03 o03 = o01.
Proof. exact Cube.product_o04_o04. Qed.
Lemma product_o03_o04 : mmul o03 o04 = o02.
Proof. exact Cube.product_o04_o11. Qed.
Lemma product_o03_o05 : mmul o03 o05 = o07.
Proof. exact Cube.product_o04_o08. Qed.
Lemma product_o03_o06 : mmul o03 o06 = o08.
Proof. exact Cube.product_o04_o16. Qed.
Lemma product_o03_o07 : mmul o03 o07 = o05.
Proof. exact Cube.product_o04_o20. Qed.
Lemma product_o03_o08 : mmul o03 o08 = o06.
Proof. exact Cube.product_o04_o12. Qed.
Lemma product_o03_o09 : mmul o03 o09 = o11.
Proof. exact Cube.product_o04_o17. Qed.
Lemma product_o03_o10 : mmul o03 o10 = o12.
Proof. exact Cube.product_o04_o13. Qed.
Lemma product_o03_o11 : mmul o03 o11 = o09.
Proof. exact Cube.product_o04_o05. Qed.
Lemma product_o03_o12 : mmul o03 o12 = o10.
Proof. exact Cube.product_o04_o09. Qed.
Lemma product_o03_o13 : mmul o03 o13 = o15.
Proof. exact Cube.product_o04_o22. Qed.
Lemma product_o03_o14 : mmul o03 o14 = o16.
Proof. exact Cube.product_o04_o18. Qed.
Lemma product_o03_o15 : mmul o03 o15 = o13.
Proof. exact Cube.product_o04_o02. Qed.
Lemma product_o03_o16 : mmul o03 o16 = o14.
Proof. exact Cube.product_o04_o06. Qed.
Lemma product_o03_o17 : mmul o03 o17 = o19.
Proof. exact Cube.product_o04_o21. Qed.
Lemma product_o03_o18 : mmul o03 o18 = o20.
Proof. exact Cube.product_o04_o10. Qed.
Lemma product_o03_o19 : mmul o03 o19 = o17.
Proof. exact Cube.product_o04_o01. Qed.
Lemma product_o03_o20 : mmul o03 o20 = o18.
Proof. exact Cube.product_o04_o14. Qed.
Lemma product_o03_o21 : mmul o03 o21 = o23.
Proof. exact Cube.product_o04_o23. Qed.
Lemma product_o03_o22 : mmul o03 o22 = o24.
Proof. exact Cube.product_o04_o07. Qed.
Lemma product_o03_o23 : mmul o03 o23 = o21.
Proof. exact Cube.product_o04_o03. Qed.
Lemma product_o03_o24 : mmul o03 o24 = o22.
Proof. exact Cube.product_o04_o19. Qed.
Lemma product_o04_o01 : mmul o04 o01 = o04.
Proof. exact Cube.product_o11_o24. Qed.
Lemma product_o04_o02 : mmul o04 o02 = o01.
Proof. exact Cube.product_o11_o15. Qed.
Lemma product_o04_o03 : mmul o04 o03 = o02.
Proof. exact Cube.product_o11_o04. Qed.
Lemma product_o04_o04 : mmul o04 o04 = o03.
Proof. exact Cube.product_o11_o11. Qed.
Lemma product_o04_o05 : mmul o04 o05 = o08.
Proof. exact Cube.product_o11_o08. Qed.
Lemma product_o04_o06 : mmul o04 o06 = o05.
Proof. exact Cube.product_o11_o16. Qed.
Lemma product_o04_o07 : mmul o04 o07 = o06.
Proof. exact Cube.product_o11_o20. Qed.
Lemma product_o04_o08 : mmul o04 o08 = o07.
Proof. exact Cube.product_o11_o12. Qed.
Lemma product_o04_o09 : mmul o04 o09 = o12.
Proof. exact Cube.product_o11_o17. Qed.
Lemma product_o04_o10 : mmul o04 o10 = o09.
Proof. exact Cube.product_o11_o13. Qed.
Lemma product_o04_o11 : mmul o04 o11 = o10.
Proof. exact Cube.product_o11_o05. Qed.
Lemma product_o04_o12 : mmul o04 o12 = o11.
Proof. exact Cube.product_o11_o09. Qed.
Lemma product_o04_o13 : mmul o04 o13 = o16.
Proof. exact Cube.product_o11_o22. Qed.
Lemma product_o04_o14 : mmul o04 o14 = o13.
Proof. exact Cube.product_o11_o18. Qed.
Lemma product_o04_o15 : mmul o04 o15 = o14.
Proof. exact Cube.product_o11_o02. Qed.
Lemma product_o04_o16 : mmul o04 o16 = o15.
Proof. exact Cube.product_o11_o06. Qed.
Lemma product_o04_o17 : mmul o04 o17 = o20.
Proof. exact Cube.product_o11_o21. Qed.
Lemma product_o04_o18 : mmul o04 o18 = o17.
Proof. exact Cube.product_o11_o10. Qed.
Lemma product_o04_o19 : mmul o04 o19 = o18.
Proof. exact Cube.product_o11_o01. Qed.
Lemma product_o04_o20 : mmul o04 o20 = o19.
Proof. exact Cube.product_o11_o14. Qed.
Lemma product_o04_o21 : mmul o04 o21 = o24.
Proof. exact Cube.product_o11_o23. Qed.
Lemma product_o04_o22 : mmul o04 o22 = o21.
Proof. exact Cube.product_o11_o07. Qed.
Lemma product_o04_o23 : mmul o04 o23 = o22.
Proof. exact Cube.product_o11_o03. Qed.
Lemma product_o04_o24 : mmul o04 o24 = o23.
Proof. exact Cube.product_o11_o19. Qed.
Lemma product_o05_o01 : mmul o05 o01 = o05.
Proof. exact Cube.product_o08_o24. Qed.
Lemma product_o05_o02 : mmul o05 o02 = o22.
Proof. exact Cube.product_o08_o15. Qed.
Lemma product_o05_o03 : mmul o05 o03 = o11.
Proof. exact Cube.product_o08_o04. Qed.
Lemma product_o05_o04 : mmul o05 o04 = o16.
Proof. exact Cube.product_o08_o11. Qed.
Lemma product_o05_o05 : mmul o05 o05 = o19.
Proof. exact Cube.product_o08_o08. Qed.
Lemma product_o05_o06 : mmul o05 o06 = o23.
Proof. exact Cube.product_o08_o16. Qed.
Lemma product_o05_o07 : mmul o05 o07 = o03.
Proof. exact Cube.product_o08_o20. Qed.
Lemma product_o05_o08 : mmul o05 o08 = o15.
Proof. exact Cube.product_o08_o12. Qed.
Lemma product_o05_o09 : mmul o05 o09 = o01.
Proof. exact Cube.product_o08_o17. Qed.
Lemma product_o05_o10 : mmul o05 o10 = o21.
Proof. exact Cube.product_o08_o13. Qed.
Lemma product_o05_o11 : mmul o05 o11 = o17.
Proof. exact Cube.product_o08_o05. Qed.
Lemma product_o05_o12 : mmul o05 o12 = o13.
Proof. exact Cube.product_o08_o09. Qed.
Lemma product_o05_o13 : mmul o05 o13 = o06.
Proof. exact Cube.product_o08_o22. Qed.
Lemma product_o05_o14 : mmul o05 o14 = o02.
Proof. exact Cube.product_o08_o18. Qed.
Lemma product_o05_o15 : mmul o05 o15 = o10.
Proof. exact Cube.product_o08_o02. Qed.
Lemma product_o05_o16 : mmul o05 o16 = o20.
Proof. exact Cube.product_o08_o06. Qed.
Lemma product_o05_o17 : mmul o05 o17 = o07.
Proof. exact Cube.product_o08_o21. Qed.
Lemma product_o05_o18 : mmul o05 o18 = o14.
Proof. exact Cube.product_o08_o10. Qed.
Lemma product_o05_o19 : mmul o05 o19 = o09.
Proof. exact Cube.product_o08_o01. Qed.
Lemma product_o05_o20 : mmul o05 o20 = o24.
Proof. exact Cube.product_o08_o14. Qed.
Lemma product_o05_o21 : mmul o05 o21 = o08.
Proof. exact Cube.product_o08_o23. Qed.
Lemma product_o05_o22 : mmul o05 o22 = o18.
Proof. exact Cube.product_o08_o07. Qed.
Lemma product_o05_o23 : mmul o05 o23 = o12.
Proof. exact Cube.product_o08_o03. Qed.
Lemma product_o05_o24 : mmul o05 o24 = o04.
Proof. exact Cube.product_o08_o19. Qed.
Lemma product_o06_o01 : mmul o06 o01 = o06.
Proof. exact Cube.product_o16_o24. Qed.
Lemma product_o06_o02 : mmul o06 o02 = o23.
Proof. exact Cube.product_o16_o15. Qed.
Lemma product_o06_o03 : mmul o06 o03 = o12.
Proof. exact Cube.product_o16_o04. Qed.
Lemma product_o06_o04 : mmul o06 o04 = o13.
Proof. exact Cube.product_o16_o11. Qed.
Lemma product_o06_o05 : mmul o06 o05 = o20.
Proof. exact Cube.product_o16_o08. Qed.
Lemma product_o06_o06 : mmul o06 o06 = o24.
Proof. exact Cube.product_o16_o16. Qed.
Lemma product_o06_o07 : mmul o06 o07 = o04.
Proof. exact Cube.product_o16_o20. Qed.
Lemma product_o06_o08 : mmul o06 o08 = o16.
Proof. exact Cube.product_o16_o12. Qed.
Lemma product_o06_o09 : mmul o06 o09 = o02.
Proof. exact Cube.product_o16_o17. Qed.
Lemma product_o06_o10 : mmul o06 o10 = o22.
Proof. exact Cube.product_o16_o13. Qed.
Lemma product_o06_o11 : mmul o06 o11 = o18.
Proof. exact Cube.product_o16_o05. Qed.
Lemma product_o06_o12 : mmul o06 o12 = o14.
Proof. exact Cube.product_o16_o09. Qed.
Lemma product_o06_o13 : mmul o06 o13 = o07.
Proof. exact Cube.product_o16_o22. Qed.
Lemma product_o06_o14 : mmul o06 o14 = o03.
Proof. exact Cube.product_o16_o18. Qed.
Lemma product_o06_o15 : mmul o06 o15 = o11.
Proof. exact Cube.product_o16_o02. Qed.
Lemma product_o06_o16 : mmul o06 o16 = o17.
Proof. exact Cube.product_o16_o06. Qed.
Lemma product_o06_o17 : mmul o06 o17 = o08.
Proof. exact Cube.product_o16_o21. Qed.
Lemma product_o06_o18 : mmul o06 o18 = o15.
Proof. exact Cube.product_o16_o10. Qed.
Lemma product_o06_o19 : mmul o06 o19 = o10.
Proof. exact Cube.product_o16_o01. Qed.
Lemma product_o06_o20 : mmul o06 o20 = o21.
Proof. exact Cube.product_o16_o14. Qed.
Lemma product_o06_o21 : mmul o06 o21 = o05.
Proof. exact Cube.product_o16_o23. Qed.
Lemma product_o06_o22 : mmul o06 o22 = o19.
Proof. exact Cube.product_o16_o07. Qed.
Lemma product_o06_o23 : mmul o06 o23 = o09.
Proof. exact Cube.product_o16_o03. Qed.
Lemma product_o06_o24 : mmul o06 o24 = o01.
Proof. exact Cube.product_o16_o19. Qed.
Lemma product_o07_o01 : mmul o07 o01 = o07.
Proof. exact Cube.product_o20_o24. Qed.
Lemma product_o07_o02 : mmul o07 o02 = o24.
Proof. exact Cube.product_o20_o15. Qed.
Lemma product_o07_o03 : mmul o07 o03 = o09.
Proof. exact Cube.product_o20_o04. Qed.
Lemma product_o07_o04 : mmul o07 o04 = o14.
Proof. exact Cube.product_o20_o11. Qed.
Lemma product_o07_o05 : mmul o07 o05 = o17.
Proof. exact Cube.product_o20_o08. Qed.
Lemma product_o07_o06 : mmul o07 o06 = o21.
Proof. exact Cube.product_o20_o16. Qed.
Lemma product_o07_o07 : mmul o07 o07 = o01.
Proof. exact Cube.product_o20_o20. Qed.
Lemma product_o07_o08 : mmul o07 o08 = o13.
Proof. exact Cube.product_o20_o12. Qed.
Lemma product_o07_o09 : mmul o07 o09 = o03.
Proof. exact Cube.product_o20_o17. Qed.
Lemma product_o07_o10 : mmul o07 o10 = o23.
Proof. exact Cube.product_o20_o13. Qed.
Lemma product_o07_o11 : mmul o07 o11 = o19.
Proof. exact Cube.product_o20_o05. Qed.
Lemma product_o07_o12 : mmul o07 o12 = o15.
Proof. exact Cube.product_o20_o09. Qed.
Lemma product_o07_o13 : mmul o07 o13 = o08.
Proof. exact Cube.product_o20_o22. Qed.
Lemma product_o07_o14 : mmul o07 o14 = o04.
Proof. exact Cube.product_o20_o18. Qed.
Lemma product_o07_o15 : mmul o07 o15 = o12.
Proof. exact Cube.product_o20_o02. Qed.
Lemma product_o07_o16 : mmul o07 o16 = o18.
Proof. exact Cube.product_o20_o06. Qed.
Lemma product_o07_o17 : mmul o07 o17 = o05.
Proof. exact Cube.product_o20_o21. Qed.
Lemma product_o07_o18 : mmul o07 o18 = o16.
Proof. exact Cube.product_o20_o10. Qed.
Lemma product_o07_o19 : mmul o07 o19 = o11.
Proof. exact Cube.product_o20_o01. Qed.
Lemma product_o07_o20 : mmul o07 o20 = o22.
Proof. exact Cube.product_o20_o14. Qed.
Lemma product_o07_o21 : mmul o07 o21 = o06.
Proof. exact Cube.product_o20_o23. Qed.
Lemma product_o07_o22 : mmul o07 o22 = o20.
Proof. exact Cube.product_o20_o07. Qed.
Lemma product_o07_o23 : mmul o07 o23 = o10.
Proof. exact Cube.product_o20_o03. Qed.
Lemma product_o07_o24 : mmul o07 o24 = o02.
Proof. exact Cube.product_o20_o19. Qed.
Lemma product_o08_o01 : mmul o08 o01 = o08.
Proof. exact Cube.product_o12_o24. Qed.
Lemma product_o08_o02 : mmul o08 o02 = o21.
Proof. exact Cube.product_o12_o15. Qed.
Lemma product_o08_o03 : mmul o08 o03 = o10.
Proof. exact Cube.product_o12_o04. Qed.
Lemma product_o08_o04 : mmul o08 o04 = o15.
Proof. exact Cube.product_o12_o11. Qed.
Lemma product_o08_o05 : mmul o08 o05 = o18.
Proof. exact Cube.product_o12_o08. Qed.
Lemma product_o08_o06 : mmul o08 o06 = o22.
Proof. exact Cube.product_o12_o16. Qed.
Lemma product_o08_o07 : mmul o08 o07 = o02.
Proof. exact Cube.product_o12_o20. Qed.
Lemma product_o08_o08 : mmul o08 o08 = o14.
Proof. exact Cube.product_o12_o12. Qed.
Lemma product_o08_o09 : mmul o08 o09 = o04.
Proof. exact Cube.product_o12_o17. Qed.
Lemma product_o08_o10 : mmul o08 o10 = o24.
Proof. exact Cube.product_o12_o13. Qed.
Lemma product_o08_o11 : mmul o08 o11 = o20.
Proof. exact Cube.product_o12_o05. Qed.
Lemma product_o08_o12 : mmul o08 o12 = o16.
Proof. exact Cube.product_o12_o09. Qed.
Lemma product_o08_o13 : mmul o08 o13 = o05.
Proof. exact Cube.product_o12_o22. Qed.
Lemma product_o08_o14 : mmul o08 o14 = o01.
Proof. exact Cube.product_o12_o18. Qed.
Lemma product_o08_o15 : mmul o08 o15 = o09.
Proof. exact Cube.product_o12_o02. Qed.
Lemma product_o08_o16 : mmul o08 o16 = o19.
Proof. exact Cube.product_o12_o06. Qed.
Lemma product_o08_o17 : mmul o08 o17 = o06.
Proof. exact Cube.product_o12_o21. Qed.
Lemma product_o08_o18 : mmul o08 o18 = o13.
Proof. exact Cube.product_o12_o10. Qed.
Lemma product_o08_o19 : mmul o08 o19 = o12.
Proof. exact Cube.product_o12_o01. Qed.
Lemma product_o08_o20 : mmul o08 o20 = o23.
Proof. exact Cube.product_o12_o14. Qed.
Lemma product_o08_o21 : mmul o08 o21 = o07.
Proof. exact Cube.product_o12_o23. Qed.
Lemma product_o08_o22 : mmul o08 o22 = o17.
Proof. exact Cube.product_o12_o07. Qed.
Lemma product_o08_o23 : mmul o08 o23 = o11.
Proof. exact Cube.product_o12_o03. Qed.
Lemma product_o08_o24 : mmul o08 o24 = o03.
Proof. exact Cube.product_o12_o19. Qed.
Lemma product_o09_o01 : mmul o09 o01 = o09.
Proof. exact Cube.product_o17_o24. Qed.
Lemma product_o09_o02 : mmul o09 o02 = o14.
Proof. exact Cube.product_o17_o15. Qed.
Lemma product_o09_o03 : mmul o09 o03 = o07.
Proof. exact Cube.product_o17_o04. Qed.
Lemma product_o09_o04 : mmul o09 o04 = o24.
Proof. exact Cube.product_o17_o11. Qed.
Lemma product_o09_o05 : mmul o09 o05 = o01.
Proof. exact Cube.product_o17_o08. Qed.
Lemma product_o09_o06 : mmul o09 o06 = o13.
Proof. exact Cube.product_o17_o16. Qed.
Lemma product_o09_o07 : mmul o09 o07 = o17.
Proof. exact Cube.product_o17_o20. Qed.
Lemma product_o09_o08 : mmul o09 o08 = o21.
Proof. exact Cube.product_o17_o12. Qed.
Lemma product_o09_o09 : mmul o09 o09 = o19.
Proof. exact Cube.product_o17_o17. Qed.
Lemma product_o09_o10 : mmul o09 o10 = o15.
Proof. exact Cube.product_o17_o13. Qed.
Lemma product_o09_o11 : mmul o09 o11 = o03.
Proof. exact Cube.product_o17_o05. Qed.
Lemma product_o09_o12 : mmul o09 o12 = o23.
Proof. exact Cube.product_o17_o09. Qed.
Lemma product_o09_o13 : mmul o09 o13 = o12.
Proof. exact Cube.product_o17_o22. Qed.
Lemma product_o09_o14 : mmul o09 o14 = o18.
Proof. exact Cube.product_o17_o18. Qed.
Lemma product_o09_o15 : mmul o09 o15 = o08.
Proof. exact Cube.product_o17_o02. Qed.
Lemma product_o09_o16 : mmul o09 o16 = o04.
Proof. exact Cube.product_o17_o06. Qed.
Lemma product_o09_o17 : mmul o09 o17 = o11.
Proof. exact Cube.product_o17_o21. Qed.
Lemma product_o09_o18 : mmul o09 o18 = o22.
Proof. exact Cube.product_o17_o10. Qed.
Lemma product_o09_o19 : mmul o09 o19 = o05.
Proof. exact Cube.product_o17_o01. Qed.
Lemma product_o09_o20 : mmul o09 o20 = o16.
Proof. exact Cube.product_o17_o14. Qed.
Lemma product_o09_o21 : mmul o09 o21 = o10.
Proof. exact Cube.product_o17_o23. Qed.
Lemma product_o09_o22 : mmul o09 o22 = o02.
Proof. exact Cube.product_o17_o07. Qed.
Lemma product_o09_o23 : mmul o09 o23 = o06.
Proof. exact Cube.product_o17_o03. Qed.
Lemma product_o09_o24 : mmul o09 o24 = o20.
Proof. exact Cube.product_o17_o19. Qed.
Lemma product_o10_o01 : mmul o10 o01 = o10.
Proof. exact Cube.product_o13_o24. Qed.
Lemma product_o10_o02 : mmul o10 o02 = o15.
Proof. exact Cube.product_o13_o15. Qed.
Lemma product_o10_o03 : mmul o10 o03 = o08.
Proof. exact Cube.product_o13_o04. Qed.
Lemma product_o10_o04 : mmul o10 o04 = o21.
Proof. exact Cube.product_o13_o11. Qed.
Lemma product_o10_o05 : mmul o10 o05 = o02.
Proof. exact Cube.product_o13_o08. Qed.
Lemma product_o10_o06 : mmul o10 o06 = o14.
Proof. exact Cube.product_o13_o16. Qed.
Lemma product_o10_o07 : mmul o10 o07 = o18.
Proof. exact Cube.product_o13_o20. Qed.
Lemma product_o10_o08 : mmul o10 o08 = o22.
Proof. exact Cube.product_o13_o12. Qed.
Lemma product_o10_o09 : mmul o10 o09 = o20.
Proof. exact Cube.product_o13_o17. Qed.
Lemma product_o10_o10 : mmul o10 o10 = o16.
Proof. exact Cube.product_o13_o13. Qed.
Lemma product_o10_o11 : mmul o10 o11 = o04.
Proof. exact Cube.product_o13_o05. Qed.
Lemma product_o10_o12 : mmul o10 o12 = o24.
Proof. exact Cube.product_o13_o09. Qed.
Lemma product_o10_o13 : mmul o10 o13 = o09.
Proof. exact Cube.product_o13_o22. Qed.
Lemma product_o10_o14 : mmul o10 o14 = o19.
Proof. exact Cube.product_o13_o18. Qed.
Lemma product_o10_o15 : mmul o10 o15 = o05.
Proof. exact Cube.product_o13_o02. Qed.
Lemma product_o10_o16 : mmul o10 o16 = o01.
Proof. exact Cube.product_o13_o06. Qed.
Lemma product_o10_o17 : mmul o10 o17 = o12.
Proof. exact Cube.product_o13_o21. Qed.
Lemma product_o10_o18 : mmul o10 o18 = o23.
Proof. exact Cube.product_o13_o10. Qed.
Lemma product_o10_o19 : mmul o10 o19 = o06.
Proof. exact Cube.product_o13_o01. Qed.
Lemma product_o10_o20 : mmul o10 o20 = o13.
Proof. exact Cube.product_o13_o14. Qed.
Lemma product_o10_o21 : mmul o10 o21 = o11.
Proof. exact Cube.product_o13_o23. Qed.
Lemma product_o10_o22 : mmul o10 o22 = o03.
Proof. exact Cube.product_o13_o07. Qed.
Lemma product_o10_o23 : mmul o10 o23 = o07.
Proof. exact Cube.product_o13_o03. Qed.
Lemma product_o10_o24 : mmul o10 o24 = o17.
Proof. exact Cube.product_o13_o19. Qed.
Lemma product_o11_o01 : mmul o11 o01 = o11.
Proof. exact Cube.product_o05_o24. Qed.
Lemma product_o11_o02 : mmul o11 o02 = o16.
Proof. exact Cube.product_o05_o15. Qed.
Lemma product_o11_o03 : mmul o11 o03 = o05.
Proof. exact Cube.product_o05_o04. Qed.
Lemma product_o11_o04 : mmul o11 o04 = o22.
Proof. exact Cube.product_o05_o11. Qed.
Lemma product_o11_o05 : mmul o11 o05 = o03.
Proof. exact Cube.product_o05_o08. Qed.
Lemma product_o11_o06 : mmul o11 o06 = o15.
Proof. exact Cube.product_o05_o16. Qed.
Lemma product_o11_o07 : mmul o11 o07 = o19.
Proof. exact Cube.product_o05_o20. Qed.
Lemma product_o11_o08 : mmul o11 o08 = o23.
Proof. exact Cube.product_o05_o12. Qed.
Lemma product_o11_o09 : mmul o11 o09 = o17.
Proof. exact Cube.product_o05_o17. Qed.
Lemma product_o11_o10 : mmul o11 o10 = o13.
Proof. exact Cube.product_o05_o13. Qed.
Lemma product_o11_o11 : mmul o11 o11 = o01.
Proof. exact Cube.product_o05_o05. Qed.
Lemma product_o11_o12 : mmul o11 o12 = o21.
Proof. exact Cube.product_o05_o09. Qed.
Lemma product_o11_o13 : mmul o11 o13 = o10.
Proof. exact Cube.product_o05_o22. Qed.
Lemma product_o11_o14 : mmul o11 o14 = o20.
Proof. exact Cube.product_o05_o18. Qed.
Lemma product_o11_o15 : mmul o11 o15 = o06.
Proof. exact Cube.product_o05_o02. Qed.
Lemma product_o11_o16 : mmul o11 o16 = o02.
Proof. exact Cube.product_o05_o06. Qed.
Lemma product_o11_o17 : mmul o11 o17 = o09.
Proof. exact Cube.product_o05_o21. Qed.
Lemma product_o11_o18 : mmul o11 o18 = o24.
Proof. exact Cube.product_o05_o10. Qed.
Lemma product_o11_o19 : mmul o11 o19 = o07.
Proof. exact Cube.product_o05_o01. Qed.
Lemma product_o11_o20 : mmul o11 o20 = o14.
Proof. exact Cube.product_o05_o14. Qed.
Lemma product_o11_o21 : mmul o11 o21 = o12.
Proof. exact Cube.product_o05_o23. Qed.
Lemma product_o11_o22 : mmul o11 o22 = o04.
Proof. exact Cube.product_o05_o07. Qed.
Lemma product_o11_o23 : mmul o11 o23 = o08.
Proof. exact Cube.product_o05_o03. Qed.
Lemma product_o11_o24 : mmul o11 o24 = o18.
Proof. exact Cube.product_o05_o19. Qed.
Lemma product_o12_o01 : mmul o12 o01 = o12.
Proof. exact Cube.product_o09_o24. Qed.
Lemma product_o12_o02 : mmul o12 o02 = o13.
Proof. exact Cube.product_o09_o15. Qed.
Lemma product_o12_o03 : mmul o12 o03 = o06.
Proof. exact Cube.product_o09_o04. Qed.
Lemma product_o12_o04 : mmul o12 o04 = o23.
Proof. exact Cube.product_o09_o11. Qed.
Lemma product_o12_o05 : mmul o12 o05 = o04.
Proof. exact Cube.product_o09_o08. Qed.
Lemma product_o12_o06 : mmul o12 o06 = o16.
Proof. exact Cube.product_o09_o16. Qed.
Lemma product_o12_o07 : mmul o12 o07 = o20.
Proof. exact Cube.product_o09_o20. Qed.
Lemma product_o12_o08 : mmul o12 o08 = o24.
Proof. exact Cube.product_o09_o12. Qed.
Lemma product_o12_o09 : mmul o12 o09 = o18.
Proof. exact Cube.product_o09_o17. Qed.
Lemma product_o12_o10 : mmul o12 o10 = o14.
Proof. exact Cube.product_o09_o13. Qed.
Lemma product_o12_o11 : mmul o12 o11 = o02.
Proof. exact Cube.product_o09_o05. Qed.
Lemma product_o12_o12 : mmul o12 o12 = o22.
Proof. exact Cube.product_o09_o09. Qed.
Lemma product_o12_o13 : mmul o12 o13 = o11.
Proof. exact Cube.product_o09_o22. Qed.
Lemma product_o12_o14 : mmul o12 o14 = o17.
Proof. exact Cube.product_o09_o18. Qed.
Lemma product_o12_o15 : mmul o12 o15 = o07.
Proof. exact Cube.product_o09_o02. Qed.
Lemma product_o12_o16 : mmul o12 o16 = o03.
Proof. exact Cube.product_o09_o06. Qed.
Lemma product_o12_o17 : mmul o12 o17 = o10.
Proof. exact Cube.product_o09_o21. Qed.
Lemma product_o12_o18 : mmul o12 o18 = o21.
Proof. exact Cube.product_o09_o10. Qed.
Lemma product_o12_o19 : mmul o12 o19 = o08.
Proof. exact Cube.product_o09_o01. Qed.
Lemma product_o12_o20 : mmul o12 o20 = o15.
Proof. exact Cube.product_o09_o14. Qed.
Lemma product_o12_o21 : mmul o12 o21 = o09.
Proof. exact Cube.product_o09_o23. Qed.
Lemma product_o12_o22 : mmul o12 o22 = o01.
Proof. exact Cube.product_o09_o07. Qed.
Lemma product_o12_o23 : mmul o12 o23 = o05.
Proof. exact Cube.product_o09_o03. Qed.
Lemma product_o12_o24 : mmul o12 o24 = o19.
Proof. exact Cube.product_o09_o19. Qed.
Lemma product_o13_o01 : mmul o13 o01 = o13.
Proof. exact Cube.product_o22_o24. Qed.
Lemma product_o13_o02 : mmul o13 o02 = o06.
Proof. exact Cube.product_o22_o15. Qed.
Lemma product_o13_o03 : mmul o13 o03 = o23.
Proof. exact Cube.product_o22_o04. Qed.
Lemma product_o13_o04 : mmul o13 o04 = o12.
Proof. exact Cube.product_o22_o11. Qed.
Lemma product_o13_o05 : mmul o13 o05 = o16.
Proof. exact Cube.product_o22_o08. Qed.
Lemma product_o13_o06 : mmul o13 o06 = o20.
Proof. exact Cube.product_o22_o16. Qed.
Lemma product_o13_o07 : mmul o13 o07 = o24.
Proof. exact Cube.product_o22_o20. Qed.
Lemma product_o13_o08 : mmul o13 o08 = o04.
Proof. exact Cube.product_o22_o12. Qed.
Lemma product_o13_o09 : mmul o13 o09 = o14.
Proof. exact Cube.product_o22_o17. Qed.
Lemma product_o13_o10 : mmul o13 o10 = o02.
Proof. exact Cube.product_o22_o13. Qed.
Lemma product_o13_o11 : mmul o13 o11 = o22.
Proof. exact Cube.product_o22_o05. Qed.
Lemma product_o13_o12 : mmul o13 o12 = o18.
Proof. exact Cube.product_o22_o09. Qed.
Lemma product_o13_o13 : mmul o13 o13 = o17.
Proof. exact Cube.product_o22_o22. Qed.
Lemma product_o13_o14 : mmul o13 o14 = o07.
Proof. exact Cube.product_o22_o18. Qed.
Lemma product_o13_o15 : mmul o13 o15 = o03.
Proof. exact Cube.product_o22_o02. Qed.
Lemma product_o13_o16 : mmul o13 o16 = o11.
Proof. exact Cube.product_o22_o06. Qed.
Lemma product_o13_o17 : mmul o13 o17 = o21.
Proof. exact Cube.product_o22_o21. Qed.
Lemma product_o13_o18 : mmul o13 o18 = o08.
Proof. exact Cube.product_o22_o10. Qed.
Lemma product_o13_o19 : mmul o13 o19 = o15.
Proof. exact Cube.product_o22_o01. Qed.
Lemma product_o13_o20 : mmul o13 o20 = o10.
Proof. exact Cube.product_o22_o14. Qed.
Lemma product_o13_o21 : mmul o13 o21 = o01.
Proof. exact Cube.product_o22_o23. Qed.
Lemma product_o13_o22 : mmul o13 o22 = o05.
Proof. exact Cube.product_o22_o07. Qed.
Lemma product_o13_o23 : mmul o13 o23 = o19.
Proof. exact Cube.product_o22_o03. Qed.
Lemma product_o13_o24 : mmul o13 o24 = o09.
Proof. exact Cube.product_o22_o19. Qed.
Lemma product_o14_o01 : mmul o14 o01 = o14.
Proof. exact Cube.product_o18_o24. Qed.
Lemma product_o14_o02 : mmul o14 o02 = o07.
Proof. exact Cube.product_o18_o15. Qed.
Lemma product_o14_o03 : mmul o14 o03 = o24.
Proof. exact Cube.product_o18_o04. Qed.
Lemma product_o14_o04 : mmul o14 o04 = o09.
Proof. exact Cube.product_o18_o11. Qed.
Lemma product_o14_o05 : mmul o14 o05 = o13.
Proof. exact Cube.product_o18_o08. Qed.
Lemma product_o14_o06 : mmul o14 o06 = o17.
Proof. exact Cube.product_o18_o16. Qed.
Lemma product_o14_o07 : mmul o14 o07 = o21.
Proof. exact Cube.product_o18_o20. Qed.
Lemma product_o14_o08 : mmul o14 o08 = o01.
Proof. exact Cube.product_o18_o12. Qed.
Lemma product_o14_o09 : mmul o14 o09 = o15.
Proof. exact Cube.product_o18_o17. Qed.
Lemma product_o14_o10 : mmul o14 o10 = o03.
Proof. exact Cube.product_o18_o13. Qed.
Lemma product_o14_o11 : mmul o14 o11 = o23.
Proof. exact Cube.product_o18_o05. Qed.
Lemma product_o14_o12 : mmul o14 o12 = o19.
Proof. exact Cube.product_o18_o09. Qed.
Lemma product_o14_o13 : mmul o14 o13 = o18.
Proof. exact Cube.product_o18_o22. Qed.
Lemma product_o14_o14 : mmul o14 o14 = o08.
Proof. exact Cube.product_o18_o18. Qed.
Lemma product_o14_o15 : mmul o14 o15 = o04.
Proof. exact Cube.product_o18_o02. Qed.
Lemma product_o14_o16 : mmul o14 o16 = o12.
Proof. exact Cube.product_o18_o06. Qed.
Lemma product_o14_o17 : mmul o14 o17 = o22.
Proof. exact Cube.product_o18_o21. Qed.
Lemma product_o14_o18 : mmul o14 o18 = o05.
Proof. exact Cube.product_o18_o10. Qed.
Lemma product_o14_o19 : mmul o14 o19 = o16.
Proof. exact Cube.product_o18_o01. Qed.
Lemma product_o14_o20 : mmul o14 o20 = o11.
Proof. exact Cube.product_o18_o14. Qed.
Lemma product_o14_o21 : mmul o14 o21 = o02.
Proof. exact Cube.product_o18_o23. Qed.
Lemma product_o14_o22 : mmul o14 o22 = o06.
Proof. exact Cube.product_o18_o07. Qed.
Lemma product_o14_o23 : mmul o14 o23 = o20.
Proof. exact Cube.product_o18_o03. Qed.
Lemma product_o14_o24 : mmul o14 o24 = o10.
Proof. exact Cube.product_o18_o19. Qed.
Lemma product_o15_o01 : mmul o15 o01 = o15.
Proof. exact Cube.product_o02_o24. Qed.
Lemma product_o15_o02 : mmul o15 o02 = o08.
Proof. exact Cube.product_o02_o15. Qed.
Lemma product_o15_o03 : mmul o15 o03 = o21.
Proof. exact Cube.product_o02_o04. Qed.
Lemma product_o15_o04 : mmul o15 o04 = o10.
Proof. exact Cube.product_o02_o11. Qed.
Lemma product_o15_o05 : mmul o15 o05 = o14.
Proof. exact Cube.product_o02_o08. Qed.
Lemma product_o15_o06 : mmul o15 o06 = o18.
Proof. exact Cube.product_o02_o16. Qed.
Lemma product_o15_o07 : mmul o15 o07 = o22.
Proof. exact Cube.product_o02_o20. Qed.
Lemma product_o15_o08 : mmul o15 o08 = o02.
Proof. exact Cube.product_o02_o12. Qed.
Lemma product_o15_o09 : mmul o15 o09 = o16.
Proof. exact Cube.product_o02_o17. Qed.
Lemma product_o15_o10 : mmul o15 o10 = o04.
Proof. exact Cube.product_o02_o13. Qed.
Lemma product_o15_o11 : mmul o15 o11 = o24.
Proof. exact Cube.product_o02_o05. Qed.
Lemma product_o15_o12 : mmul o15 o12 = o20.
Proof. exact Cube.product_o02_o09. Qed.
Lemma product_o15_o13 : mmul o15 o13 = o19.
Proof. exact Cube.product_o02_o22. Qed.
Lemma product_o15_o14 : mmul o15 o14 = o05.
Proof. exact Cube.product_o02_o18. Qed.
Lemma product_o15_o15 : mmul o15 o15 = o01.
Proof. exact Cube.product_o02_o02. Qed.
Lemma product_o15_o16 : mmul o15 o16 = o09.
Proof. exact Cube.product_o02_o06. Qed.
Lemma product_o15_o17 : mmul o15 o17 = o23.
Proof. exact Cube.product_o02_o21. Qed.
Lemma product_o15_o18 : mmul o15 o18 = o06.
Proof. exact Cube.product_o02_o10. Qed.
Lemma product_o15_o19 : mmul o15 o19 = o13.
Proof. exact Cube.product_o02_o01. Qed.
Lemma product_o15_o20 : mmul o15 o20 = o12.
Proof. exact Cube.product_o02_o14. Qed.
Lemma product_o15_o21 : mmul o15 o21 = o03.
Proof. exact Cube.product_o02_o23. Qed.
Lemma product_o15_o22 : mmul o15 o22 = o07.
Proof. exact Cube.product_o02_o07. Qed.
Lemma product_o15_o23 : mmul o15 o23 = o17.
Proof. exact Cube.product_o02_o03. Qed.
Lemma product_o15_o24 : mmul o15 o24 = o11.
Proof. exact Cube.product_o02_o19. Qed.
Lemma product_o16_o01 : mmul o16 o01 = o16.
Proof. exact Cube.product_o06_o24. Qed.
Lemma product_o16_o02 : mmul o16 o02 = o05.
Proof. exact Cube.product_o06_o15. Qed.
Lemma product_o16_o03 : mmul o16 o03 = o22.
Proof. exact Cube.product_o06_o04. Qed.
Lemma product_o16_o04 : mmul o16 o04 = o11.
Proof. exact Cube.product_o06_o11. Qed.
Lemma product_o16_o05 : mmul o16 o05 = o15.
Proof. exact Cube.product_o06_o08. Qed.
Lemma product_o16_o06 : mmul o16 o06 = o19.
Proof. exact Cube.product_o06_o16. Qed.
Lemma product_o16_o07 : mmul o16 o07 = o23.
Proof. exact Cube.product_o06_o20. Qed.
Lemma product_o16_o08 : mmul o16 o08 = o03.
Proof. exact Cube.product_o06_o12. Qed.
Lemma product_o16_o09 : mmul o16 o09 = o13.
Proof. exact Cube.product_o06_o17. Qed.
Lemma product_o16_o10 : mmul o16 o10 = o01.
Proof. exact Cube.product_o06_o13. Qed.
Lemma product_o16_o11 : mmul o16 o11 = o21.
Proof. exact Cube.product_o06_o05. Qed.
Lemma product_o16_o12 : mmul o16 o12 = o17.
Proof. exact Cube.product_o06_o09. Qed.
Lemma product_o16_o13 : mmul o16 o13 = o20.
Proof. exact Cube.product_o06_o22. Qed.
Lemma product_o16_o14 : mmul o16 o14 = o06.
Proof. exact Cube.product_o06_o18. Qed.
Lemma product_o16_o15 : mmul o16 o15 = o02.
Proof. exact Cube.product_o06_o02. Qed.
Lemma product_o16_o16 : mmul o16 o16 = o10.
Proof. exact Cube.product_o06_o06. Qed.
Lemma product_o16_o17 : mmul o16 o17 = o24.
Proof. exact Cube.product_o06_o21. Qed.
Lemma product_o16_o18 : mmul o16 o18 = o07.
Proof. exact Cube.product_o06_o10. Qed.
Lemma product_o16_o19 : mmul o16 o19 = o14.
Proof. exact Cube.product_o06_o01. Qed.
Lemma product_o16_o20 : mmul o16 o20 = o09.
Proof. exact Cube.product_o06_o14. Qed.
Lemma product_o16_o21 : mmul o16 o21 = o04.
Proof. exact Cube.product_o06_o23. Qed.
Lemma product_o16_o22 : mmul o16 o22 = o08.
Proof. exact Cube.product_o06_o07. Qed.
Lemma product_o16_o23 : mmul o16 o23 = o18.
Proof. exact Cube.product_o06_o03. Qed.
Lemma product_o16_o24 : mmul o16 o24 = o12.
Proof. exact Cube.product_o06_o19. Qed.
Lemma product_o17_o01 : mmul o17 o01 = o17.
Proof. exact Cube.product_o21_o24. Qed.
Lemma product_o17_o02 : mmul o17 o02 = o20.
Proof. exact Cube.product_o21_o15. Qed.
Lemma product_o17_o03 : mmul o17 o03 = o19.
Proof. exact Cube.product_o21_o04. Qed.
Lemma product_o17_o04 : mmul o17 o04 = o18.
Proof. exact Cube.product_o21_o11. Qed.
Lemma product_o17_o05 : mmul o17 o05 = o11.
Proof. exact Cube.product_o21_o08. Qed.
Lemma product_o17_o06 : mmul o17 o06 = o10.
Proof. exact Cube.product_o21_o16. Qed.
Lemma product_o17_o07 : mmul o17 o07 = o09.
Proof. exact Cube.product_o21_o20. Qed.
Lemma product_o17_o08 : mmul o17 o08 = o12.
Proof. exact Cube.product_o21_o12. Qed.
Lemma product_o17_o09 : mmul o17 o09 = o07.
Proof. exact Cube.product_o21_o17. Qed.
Lemma product_o17_o10 : mmul o17 o10 = o06.
Proof. exact Cube.product_o21_o13. Qed.
Lemma product_o17_o11 : mmul o17 o11 = o05.
Proof. exact Cube.product_o21_o05. Qed.
Lemma product_o17_o12 : mmul o17 o12 = o08.
Proof. exact Cube.product_o21_o09. Qed.
Lemma product_o17_o13 : mmul o17 o13 = o21.
Proof. exact Cube.product_o21_o22. Qed.
Lemma product_o17_o14 : mmul o17 o14 = o24.
Proof. exact Cube.product_o21_o18. Qed.
Lemma product_o17_o15 : mmul o17 o15 = o23.
Proof. exact Cube.product_o21_o02. Qed.
Lemma product_o17_o16 : mmul o17 o16 = o22.
Proof. exact Cube.product_o21_o06. Qed.
Lemma product_o17_o17 : mmul o17 o17 = o01.
Proof. exact Cube.product_o21_o21. Qed.
Lemma product_o17_o18 : mmul o17 o18 = o04.
Proof. exact Cube.product_o21_o10. Qed.
Lemma product_o17_o19 : mmul o17 o19 = o03.
Proof. exact Cube.product_o21_o01. Qed.
Lemma product_o17_o20 : mmul o17 o20 = o02.
Proof. exact Cube.product_o21_o14. Qed.
Lemma product_o17_o21 : mmul o17 o21 = o13.
Proof. exact Cube.product_o21_o23. Qed.
Lemma product_o17_o22 : mmul o17 o22 = o16.
Proof. exact Cube.product_o21_o07. Qed.
Lemma product_o17_o23 : mmul o17 o23 = o15.
Proof. exact Cube.product_o21_o03. Qed.
Lemma product_o17_o24 : mmul o17 o24 = o14.
Proof. exact Cube.product_o21_o19. Qed.
Lemma product_o18_o01 : mmul o18 o01 = o18.
Proof. exact Cube.product_o10_o24. Qed.
Lemma product_o18_o02 : mmul o18 o02 = o17.
Proof. exact Cube.product_o10_o15. Qed.
Lemma product_o18_o03 : mmul o18 o03 = o20.
Proof. exact Cube.product_o10_o04. Qed.
Lemma product_o18_o04 : mmul o18 o04 = o19.
Proof. exact Cube.product_o10_o11. Qed.
Lemma product_o18_o05 : mmul o18 o05 = o12.
Proof. exact Cube.product_o10_o08. Qed.
Lemma product_o18_o06 : mmul o18 o06 = o11.
Proof. exact Cube.product_o10_o16. Qed.
Lemma product_o18_o07 : mmul o18 o07 = o10.
Proof. exact Cube.product_o10_o20. Qed.
Lemma product_o18_o08 : mmul o18 o08 = o09.
Proof. exact Cube.product_o10_o12. Qed.
Lemma product_o18_o09 : mmul o18 o09 = o08.
Proof. exact Cube.product_o10_o17. Qed.
Lemma product_o18_o10 : mmul o18 o10 = o07.
Proof. exact Cube.product_o10_o13. Qed.
Lemma product_o18_o11 : mmul o18 o11 = o06.
Proof. exact Cube.product_o10_o05. Qed.
Lemma product_o18_o12 : mmul o18 o12 = o05.
Proof. exact Cube.product_o10_o09. Qed.
Lemma product_o18_o13 : mmul o18 o13 = o22.
Proof. exact Cube.product_o10_o22. Qed.
Lemma product_o18_o14 : mmul o18 o14 = o21.
Proof. exact Cube.product_o10_o18. Qed.
Lemma product_o18_o15 : mmul o18 o15 = o24.
Proof. exact Cube.product_o10_o02. Qed.
Lemma product_o18_o16 : mmul o18 o16 = o23.
Proof. exact Cube.product_o10_o06. Qed.
Lemma product_o18_o17 : mmul o18 o17 = o02.
Proof. exact Cube.product_o10_o21. Qed.
Lemma product_o18_o18 : mmul o18 o18 = o01.
Proof. exact Cube.product_o10_o10. Qed.
Lemma product_o18_o19 : mmul o18 o19 = o04.
Proof. exact Cube.product_o10_o01. Qed.
Lemma product_o18_o20 : mmul o18 o20 = o03.
Proof. exact Cube.product_o10_o14. Qed.
Lemma product_o18_o21 : mmul o18 o21 = o14.
Proof. exact Cube.product_o10_o23. Qed.
Lemma product_o18_o22 : mmul o18 o22 = o13.
Proof. exact Cube.product_o10_o07. Qed.
Lemma product_o18_o23 : mmul o18 o23 = o16.
Proof. exact Cube.product_o10_o03. Qed.
Lemma product_o18_o24 : mmul o18 o24 = o15.
Proof. exact Cube.product_o10_o19. Qed.
Lemma product_o19_o01 : mmul o19 o01 = o19.
Proof. exact Cube.product_o01_o24. Qed.
Lemma product_o19_o02 : mmul o19 o02 = o18.
Proof. exact Cube.product_o01_o15. Qed.
Lemma product_o19_o03 : mmul o19 o03 = o17.
Proof. exact Cube.product_o01_o04. Qed.
Lemma product_o19_o04 : mmul o19 o04 = o20.
Proof. exact Cube.product_o01_o11. Qed.
Lemma product_o19_o05 : mmul o19 o05 = o09.
Proof. exact Cube.product_o01_o08. Qed.
Lemma product_o19_o06 : mmul o19 o06 = o12.
Proof. exact Cube.product_o01_o16. Qed.
Lemma product_o19_o07 : mmul o19 o07 = o11.
Proof. exact Cube.product_o01_o20. Qed.
Lemma product_o19_o08 : mmul o19 o08 = o10.
Proof. exact Cube.product_o01_o12. Qed.
Lemma product_o19_o09 : mmul o19 o09 = o05.
Proof. exact Cube.product_o01_o17. Qed.
Lemma product_o19_o10 : mmul o19 o10 = o08.
Proof. exact Cube.product_o01_o13. Qed.
Lemma product_o19_o11 : mmul o19 o11 = o07.
Proof. exact Cube.product_o01_o05. Qed.
Lemma product_o19_o12 : mmul o19 o12 = o06.
Proof. exact Cube.product_o01_o09. Qed.
Lemma product_o19_o13 : mmul o19 o13 = o23.
Proof. exact Cube.product_o01_o22. Qed.
Lemma product_o19_o14 : mmul o19 o14 = o22.
Proof. exact Cube.product_o01_o18. Qed.
Lemma product_o19_o15 : mmul o19 o15 = o21.
Proof. exact Cube.product_o01_o02. Qed.
Lemma product_o19_o16 : mmul o19 o16 = o24.
Proof. exact Cube.product_o01_o06. Qed.
Lemma product_o19_o17 : mmul o19 o17 = o03.
Proof. exact Cube.product_o01_o21. Qed.
Lemma product_o19_o18 : mmul o19 o18 = o02.
Proof. exact Cube.product_o01_o10. Qed.
Lemma product_o19_o19 : mmul o19 o19 = o01.
Proof. exact Cube.product_o01_o01. Qed.
Lemma product_o19_o20 : mmul o19 o20 = o04.
Proof. exact Cube.product_o01_o14. Qed.
Lemma product_o19_o21 : mmul o19 o21 = o15.
Proof. exact Cube.product_o01_o23. Qed.
Lemma product_o19_o22 : mmul o19 o22 = o14.
Proof. exact Cube.product_o01_o07. Qed.
Lemma product_o19_o23 : mmul o19 o23 = o13.
Proof. exact Cube.product_o01_o03. Qed.
Lemma product_o19_o24 : mmul o19 o24 = o16.
Proof. exact Cube.product_o01_o19. Qed.
Lemma product_o20_o01 : mmul o20 o01 = o20.
Proof. exact Cube.product_o14_o24. Qed.
Lemma product_o20_o02 : mmul o20 o02 = o19.
Proof. exact Cube.product_o14_o15. Qed.
Lemma product_o20_o03 : mmul o20 o03 = o18.
Proof. exact Cube.product_o14_o04. Qed.
Lemma product_o20_o04 : mmul o20 o04 = o17.
Proof. exact Cube.product_o14_o11. Qed.
Lemma product_o20_o05 : mmul o20 o05 = o10.
Proof. exact Cube.product_o14_o08. Qed.
Lemma product_o20_o06 : mmul o20 o06 = o09.
Proof. exact Cube.product_o14_o16. Qed.
Lemma product_o20_o07 : mmul o20 o07 = o12.
Proof. exact Cube.product_o14_o20. Qed.
Lemma product_o20_o08 : mmul o20 o08 = o11.
Proof. exact Cube.product_o14_o12. Qed.
Lemma product_o20_o09 : mmul o20 o09 = o06.
Proof. exact Cube.product_o14_o17. Qed.
Lemma product_o20_o10 : mmul o20 o10 = o05.
Proof. exact Cube.product_o14_o13. Qed.
Lemma product_o20_o11 : mmul o20 o11 = o08.
Proof. exact Cube.product_o14_o05. Qed.
Lemma product_o20_o12 : mmul o20 o12 = o07.
Proof. exact Cube.product_o14_o09. Qed.
Lemma product_o20_o13 : mmul o20 o13 = o24.
Proof. exact Cube.product_o14_o22. Qed.
Lemma product_o20_o14 : mmul o20 o14 = o23.
Proof. exact Cube.product_o14_o18. Qed.
Lemma product_o20_o15 : mmul o20 o15 = o22.
Proof. exact Cube.product_o14_o02. Qed.
Lemma product_o20_o16 : mmul o20 o16 = o21.
Proof. exact Cube.product_o14_o06. Qed.
Lemma product_o20_o17 : mmul o20 o17 = o04.
Proof. exact Cube.product_o14_o21. Qed.
Lemma product_o20_o18 : mmul o20 o18 = o03.
Proof. exact Cube.product_o14_o10. Qed.
Lemma product_o20_o19 : mmul o20 o19 = o02.
Proof. exact Cube.product_o14_o01. Qed.
Lemma product_o20_o20 : mmul o20 o20 = o01.
Proof. exact Cube.product_o14_o14. Qed.
Lemma product_o20_o21 : mmul o20 o21 = o16.
Proof. exact Cube.product_o14_o23. Qed.
Lemma product_o20_o22 : mmul o20 o22 = o15.
Proof. exact Cube.product_o14_o07. Qed.
Lemma product_o20_o23 : mmul o20 o23 = o14.
Proof. exact Cube.product_o14_o03. Qed.
Lemma product_o20_o24 : mmul o20 o24 = o13.
Proof. exact Cube.product_o14_o19. Qed.
Lemma product_o21_o01 : mmul o21 o01 = o21.
Proof. exact Cube.product_o23_o24. Qed.
Lemma product_o21_o02 : mmul o21 o02 = o10.
Proof. exact Cube.product_o23_o15. Qed.
Lemma product_o21_o03 : mmul o21 o03 = o15.
Proof. exact Cube.product_o23_o04. Qed.
Lemma product_o21_o04 : mmul o21 o04 = o08.
Proof. exact Cube.product_o23_o11. Qed.
Lemma product_o21_o05 : mmul o21 o05 = o22.
Proof. exact Cube.product_o23_o08. Qed.
Lemma product_o21_o06 : mmul o21 o06 = o02.
Proof. exact Cube.product_o23_o16. Qed.
Lemma product_o21_o07 : mmul o21 o07 = o14.
Proof. exact Cube.product_o23_o20. Qed.
Lemma product_o21_o08 : mmul o21 o08 = o18.
Proof. exact Cube.product_o23_o12. Qed.
Lemma product_o21_o09 : mmul o21 o09 = o24.
Proof. exact Cube.product_o23_o17. Qed.
Lemma product_o21_o10 : mmul o21 o10 = o20.
Proof. exact Cube.product_o23_o13. Qed.
Lemma product_o21_o11 : mmul o21 o11 = o16.
Proof. exact Cube.product_o23_o05. Qed.
Lemma product_o21_o12 : mmul o21 o12 = o04.
Proof. exact Cube.product_o23_o09. Qed.
Lemma product_o21_o13 : mmul o21 o13 = o01.
Proof. exact Cube.product_o23_o22. Qed.
Lemma product_o21_o14 : mmul o21 o14 = o09.
Proof. exact Cube.product_o23_o18. Qed.
Lemma product_o21_o15 : mmul o21 o15 = o19.
Proof. exact Cube.product_o23_o02. Qed.
Lemma product_o21_o16 : mmul o21 o16 = o05.
Proof. exact Cube.product_o23_o06. Qed.
Lemma product_o21_o17 : mmul o21 o17 = o13.
Proof. exact Cube.product_o23_o21. Qed.
Lemma product_o21_o18 : mmul o21 o18 = o12.
Proof. exact Cube.product_o23_o10. Qed.
Lemma product_o21_o19 : mmul o21 o19 = o23.
Proof. exact Cube.product_o23_o01. Qed.
Lemma product_o21_o20 : mmul o21 o20 = o06.
Proof. exact Cube.product_o23_o14. Qed.
Lemma product_o21_o21 : mmul o21 o21 = o17.
Proof. exact Cube.product_o23_o23. Qed.
Lemma product_o21_o22 : mmul o21 o22 = o11.
Proof. exact Cube.product_o23_o07. Qed.
Lemma product_o21_o23 : mmul o21 o23 = o03.
Proof. exact Cube.product_o23_o03. Qed.
Lemma product_o21_o24 : mmul o21 o24 = o07.
Proof. exact Cube.product_o23_o19. Qed.
Lemma product_o22_o01 : mmul o22 o01 = o22.
Proof. exact Cube.product_o07_o24. Qed.
Lemma product_o22_o02 : mmul o22 o02 = o11.
Proof. exact Cube.product_o07_o15. Qed.
Lemma product_o22_o03 : mmul o22 o03 = o16.
Proof. exact Cube.product_o07_o04. Qed.
Lemma product_o22_o04 : mmul o22 o04 = o05.
Proof. exact Cube.product_o07_o11. Qed.
Lemma product_o22_o05 : mmul o22 o05 = o23.
Proof. exact Cube.product_o07_o08. Qed.
Lemma product_o22_o06 : mmul o22 o06 = o03.
Proof. exact Cube.product_o07_o16. Qed.
Lemma product_o22_o07 : mmul o22 o07 = o15.
Proof. exact Cube.product_o07_o20. Qed.
Lemma product_o22_o08 : mmul o22 o08 = o19.
Proof. exact Cube.product_o07_o12. Qed.
Lemma product_o22_o09 : mmul o22 o09 = o21.
Proof. exact Cube.product_o07_o17. Qed.
Lemma product_o22_o10 : mmul o22 o10 = o17.
Proof. exact Cube.product_o07_o13. Qed.
Lemma product_o22_o11 : mmul o22 o11 = o13.
Proof. exact Cube.product_o07_o05. Qed.
Lemma product_o22_o12 : mmul o22 o12 = o01.
Proof. exact Cube.product_o07_o09. Qed.
Lemma product_o22_o13 : mmul o22 o13 = o02.
Proof. exact Cube.product_o07_o22. Qed.
Lemma product_o22_o14 : mmul o22 o14 = o10.
Proof. exact Cube.product_o07_o18. Qed.
Lemma product_o22_o15 : mmul o22 o15 = o20.
Proof. exact Cube.product_o07_o02. Qed.
Lemma product_o22_o16 : mmul o22 o16 = o06.
Proof. exact Cube.product_o07_o06. Qed.
Lemma product_o22_o17 : mmul o22 o17 = o14.
Proof. exact Cube.product_o07_o21. Qed.
Lemma product_o22_o18 : mmul o22 o18 = o09.
Proof. exact Cube.product_o07_o10. Qed.
Lemma product_o22_o19 : mmul o22 o19 = o24.
Proof. exact Cube.product_o07_o01. Qed.
Lemma product_o22_o20 : mmul o22 o20 = o07.
Proof. exact Cube.product_o07_o14. Qed.
Lemma product_o22_o21 : mmul o22 o21 = o18.
Proof. exact Cube.product_o07_o23. Qed.
Lemma product_o22_o22 : mmul o22 o22 = o12.
Proof. exact Cube.product_o07_o07. Qed.
Lemma product_o22_o23 : mmul o22 o23 = o04.
Proof. exact Cube.product_o07_o03. Qed.
Lemma product_o22_o24 : mmul o22 o24 = o08.
Proof. exact Cube.product_o07_o19. Qed.
Lemma product_o23_o01 : mmul o23 o01 = o23.
Proof. exact Cube.product_o03_o24. Qed.
Lemma product_o23_o02 : mmul o23 o02 = o12.
Proof. exact Cube.product_o03_o15. Qed.
Lemma product_o23_o03 : mmul o23 o03 = o13.
Proof. exact Cube.product_o03_o04. Qed.
Lemma product_o23_o04 : mmul o23 o04 = o06.
Proof. exact Cube.product_o03_o11. Qed.
Lemma product_o23_o05 : mmul o23 o05 = o24.
Proof. exact Cube.product_o03_o08. Qed.
Lemma product_o23_o06 : mmul o23 o06 = o04.
Proof. exact Cube.product_o03_o16. Qed.
Lemma product_o23_o07 : mmul o23 o07 = o16.
Proof. exact Cube.product_o03_o20. Qed.
Lemma product_o23_o08 : mmul o23 o08 = o20.
Proof. exact Cube.product_o03_o12. Qed.
Lemma product_o23_o09 : mmul o23 o09 = o22.
Proof. exact Cube.product_o03_o17. Qed.
Lemma product_o23_o10 : mmul o23 o10 = o18.
Proof. exact Cube.product_o03_o13. Qed.
Lemma product_o23_o11 : mmul o23 o11 = o14.
Proof. exact Cube.product_o03_o05. Qed.
Lemma product_o23_o12 : mmul o23 o12 = o02.
Proof. exact Cube.product_o03_o09. Qed.
Lemma product_o23_o13 : mmul o23 o13 = o03.
Proof. exact Cube.product_o03_o22. Qed.
Lemma product_o23_o14 : mmul o23 o14 = o11.
Proof. exact Cube.product_o03_o18. Qed.
Lemma product_o23_o15 : mmul o23 o15 = o17.
Proof. exact Cube.product_o03_o02. Qed.
Lemma product_o23_o16 : mmul o23 o16 = o07.
Proof. exact Cube.product_o03_o06. Qed.
Lemma product_o23_o17 : mmul o23 o17 = o15.
Proof. exact Cube.product_o03_o21. Qed.
Lemma product_o23_o18 : mmul o23 o18 = o10.
Proof. exact Cube.product_o03_o10. Qed.
Lemma product_o23_o19 : mmul o23 o19 = o21.
Proof. exact Cube.product_o03_o01. Qed.
Lemma product_o23_o20 : mmul o23 o20 = o08.
Proof. exact Cube.product_o03_o14. Qed.
Lemma product_o23_o21 : mmul o23 o21 = o19.
Proof. exact Cube.product_o03_o23. Qed.
Lemma product_o23_o22 : mmul o23 o22 = o09.
Proof. exact Cube.product_o03_o07. Qed.
Lemma product_o23_o23 : mmul o23 o23 = o01.
Proof. exact Cube.product_o03_o03. Qed.
Lemma product_o23_o24 : mmul o23 o24 = o05.
Proof. exact Cube.product_o03_o19. Qed.
Lemma product_o24_o01 : mmul o24 o01 = o24.
Proof. exact Cube.product_o19_o24. Qed.
Lemma product_o24_o02 : mmul o24 o02 = o09.
Proof. exact Cube.product_o19_o15. Qed.
Lemma product_o24_o03 : mmul o24 o03 = o14.
Proof. exact Cube.product_o19_o04. Qed.
Lemma product_o24_o04 : mmul o24 o04 = o07.
Proof. exact Cube.product_o19_o11. Qed.
Lemma product_o24_o05 : mmul o24 o05 = o21.
Proof. exact Cube.product_o19_o08. Qed.
Lemma product_o24_o06 : mmul o24 o06 = o01.
Proof. exact Cube.product_o19_o16. Qed.
Lemma product_o24_o07 : mmul o24 o07 = o13.
Proof. exact Cube.product_o19_o20. Qed.
Lemma product_o24_o08 : mmul o24 o08 = o17.
Proof. exact Cube.product_o19_o12. Qed.
Lemma product_o24_o09 : mmul o24 o09 = o23.
Proof. exact Cube.product_o19_o17. Qed.
Lemma product_o24_o10 : mmul o24 o10 = o19.
Proof. exact Cube.product_o19_o13. Qed.
Lemma product_o24_o11 : mmul o24 o11 = o15.
Proof. exact Cube.product_o19_o05. Qed.
Lemma product_o24_o12 : mmul o24 o12 = o03.
Proof. exact Cube.product_o19_o09. Qed.
Lemma product_o24_o13 : mmul o24 o13 = o04.
Proof. exact Cube.product_o19_o22. Qed.
Lemma product_o24_o14 : mmul o24 o14 = o12.
Proof. exact Cube.product_o19_o18. Qed.
Lemma product_o24_o15 : mmul o24 o15 = o18.
Proof. exact Cube.product_o19_o02. Qed.
Lemma product_o24_o16 : mmul o24 o16 = o08.
Proof. exact Cube.product_o19_o06. Qed.
Lemma product_o24_o17 : mmul o24 o17 = o16.
Proof. exact Cube.product_o19_o21. Qed.
Lemma product_o24_o18 : mmul o24 o18 = o11.
Proof. exact Cube.product_o19_o10. Qed.
Lemma product_o24_o19 : mmul o24 o19 = o22.
Proof. exact Cube.product_o19_o01. Qed.
Lemma product_o24_o20 : mmul o24 o20 = o05.
Proof. exact Cube.product_o19_o14. Qed.
Lemma product_o24_o21 : mmul o24 o21 = o20.
Proof. exact Cube.product_o19_o23. Qed.
Lemma product_o24_o22 : mmul o24 o22 = o10.
Proof. exact Cube.product_o19_o07. Qed.
Lemma product_o24_o23 : mmul o24 o23 = o02.
Proof. exact Cube.product_o19_o03. Qed.
Lemma product_o24_o24 : mmul o24 o24 = o06.
Proof. exact Cube.product_o19_o19. Qed.
Lemma inverse_o01 : mmul o01 o01 = ident /\ mmul o01 o01 = ident.
Proof. exact Cube.inverse_o24. Qed.
Lemma inverse_o02 : mmul o02 o04 = ident /\ mmul o04 o02 = ident.
Proof. exact Cube.inverse_o15. Qed.
Lemma inverse_o03 : mmul o03 o03 = ident /\ mmul o03 o03 = ident.
Proof. exact Cube.inverse_o04. Qed.
Lemma inverse_o04 : mmul o04 o02 = ident /\ mmul o02 o04 = ident.
Proof. exact Cube.inverse_o11. Qed.
Lemma inverse_o05 : mmul o05 o09 = ident /\ mmul o09 o05 = ident.
Proof. exact Cube.inverse_o08. Qed.
Lemma inverse_o06 : mmul o06 o24 = ident /\ mmul o24 o06 = ident.
Proof. exact Cube.inverse_o16. Qed.
Lemma inverse_o07 : mmul o07 o07 = ident /\ mmul o07 o07 = ident.
Proof. exact Cube.inverse_o20. Qed.
Lemma inverse_o08 : mmul o08 o14 = ident /\ mmul o14 o08 = ident.
Proof. exact Cube.inverse_o12. Qed.
Lemma inverse_o09 : mmul o09 o05 = ident /\ mmul o05 o09 = ident.
Proof. exact Cube.inverse_o17. Qed.
Lemma inverse_o10 : mmul o10 o16 = ident /\ mmul o16 o10 = ident.
Proof. exact Cube.inverse_o13. Qed.
Lemma inverse_o11 : mmul o11 o11 = ident /\ mmul o11 o11 = ident.
Proof. exact Cube.inverse_o05. Qed.
Lemma inverse_o12 : mmul o12 o22 = ident /\ mmul o22 o12 = ident.
Proof. exact Cube.inverse_o09. Qed.
Lemma inverse_o13 : mmul o13 o21 = ident /\ mmul o21 o13 = ident.
Proof. exact Cube.inverse_o22. Qed.
Lemma inverse_o14 : mmul o14 o08 = ident /\ mmul o08 o14 = ident.
Proof. exact Cube.inverse_o18. Qed.
Lemma inverse_o15 : mmul o15 o15 = ident /\ mmul o15 o15 = ident.
Proof. exact Cube.inverse_o02. Qed.
Lemma inverse_o16 : mmul o16 o10 = ident /\ mmul o10 o16 = ident.
Proof. exact Cube.inverse_o06. Qed.
Lemma inverse_o17 : mmul o17 o17 = ident /\ mmul o17 o17 = ident.
Proof. exact Cube.inverse_o21. Qed.
Lemma inverse_o18 : mmul o18 o18 = ident /\ mmul o18 o18 = ident.
Proof. exact Cube.inverse_o10. Qed.
Lemma inverse_o19 : mmul o19 o19 = ident /\ mmul o19 o19 = ident.
Proof. exact Cube.inverse_o01. Qed.
Lemma inverse_o20 : mmul o20 o20 = ident /\ mmul o20 o20 = ident.
Proof. exact Cube.inverse_o14. Qed.
Lemma inverse_o21 : mmul o21 o13 = ident /\ mmul o13 o21 = ident.
Proof. exact Cube.inverse_o23. Qed.
Lemma inverse_o22 : mmul o22 o12 = ident /\ mmul o12 o22 = ident.
Proof. exact Cube.inverse_o07. Qed.
Lemma inverse_o23 : mmul o23 o23 = ident /\ mmul o23 o23 = ident.
Proof. exact Cube.inverse_o03. Qed.
Lemma inverse_o24 : mmul o24 o06 = ident /\ mmul o06 o24 = ident.
Proof. exact Cube.inverse_o19. Qed.
Lemma in_cube : forall m : mat, In m orientations -> In m Cube.orientations.
Proof.
  intros m H. cbv [orientations In] in H.
  destruct H as [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | []]]]]]]]]]]]]]]]]]]]]]]]].
  - exact Cube.in_o24.
  - exact Cube.in_o15.
  - exact Cube.in_o04.
  - exact Cube.in_o11.
  - exact Cube.in_o08.
  - exact Cube.in_o16.
  - exact Cube.in_o20.
  - exact Cube.in_o12.
  - exact Cube.in_o17.
  - exact Cube.in_o13.
  - exact Cube.in_o05.
  - exact Cube.in_o09.
  - exact Cube.in_o22.
  - exact Cube.in_o18.
  - exact Cube.in_o02.
  - exact Cube.in_o06.
  - exact Cube.in_o21.
  - exact Cube.in_o10.
  - exact Cube.in_o01.
  - exact Cube.in_o14.
  - exact Cube.in_o23.
  - exact Cube.in_o07.
  - exact Cube.in_o03.
  - exact Cube.in_o19.
Qed.
Lemma from_cube : forall m : mat, In m Cube.orientations -> In m orientations.
Proof.
  intros m H. cbv [Cube.orientations In] in H.
  destruct H as [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | [<- | []]]]]]]]]]]]]]]]]]]]]]]]].
  - exact in_o19.
  - exact in_o15.
  - exact in_o23.
  - exact in_o03.
  - exact in_o11.
  - exact in_o16.
  - exact in_o22.
  - exact in_o05.
  - exact in_o12.
  - exact in_o18.
  - exact in_o04.
  - exact in_o08.
  - exact in_o10.
  - exact in_o20.
  - exact in_o02.
  - exact in_o06.
  - exact in_o09.
  - exact in_o14.
  - exact in_o24.
  - exact in_o07.
  - exact in_o17.
  - exact in_o13.
  - exact in_o21.
  - exact in_o01.
Qed.
Theorem group_closed : forall a b : mat, In a orientations -> In b orientations -> In (mmul a b) orientations.
Proof. intros a b Ha Hb. apply from_cube. apply Cube.group_closed; apply in_cube; assumption. Qed.
Theorem group_inverses : forall a : mat, In a orientations -> exists b : mat, In b orientations /\ mmul a b = ident /\ mmul b a = ident.
Proof.
  intros a Ha. destruct (Cube.group_inverses a (in_cube a Ha)) as [b [Hb E]].
  exists b. split; [apply from_cube; exact Hb | exact E].
Qed.

(* The main theorems together: append Print Assumptions all_claims. to see their axioms. *)
Definition all_claims := (closed_form, orthogonality, unit_determinant, orientations_count, grid_orientations, orientations_reached, orientations_distinct, jacobian_1, jacobian_2, jacobian_3, gram_determinant, singular_exactly, singular_angles, gimbal_lock_at_90, gimbal_lock_at_m90, quaternion_o01, axis_angle_o01, quaternion_o02, axis_angle_o02, quaternion_o03, axis_angle_o03, quaternion_o04, axis_angle_o04, quaternion_o05, axis_angle_o05, quaternion_o06, axis_angle_o06, quaternion_o07, axis_angle_o07, quaternion_o08, axis_angle_o08, quaternion_o09, axis_angle_o09, quaternion_o10, axis_angle_o10, quaternion_o11, axis_angle_o11, quaternion_o12, axis_angle_o12, quaternion_o13, axis_angle_o13, quaternion_o14, axis_angle_o14, quaternion_o15, axis_angle_o15, quaternion_o16, axis_angle_o16, quaternion_o17, axis_angle_o17, quaternion_o18, axis_angle_o18, quaternion_o19, axis_angle_o19, quaternion_o20, axis_angle_o20, quaternion_o21, axis_angle_o21, quaternion_o22, axis_angle_o22, quaternion_o23, axis_angle_o23, quaternion_o24, axis_angle_o24, group_closed, group_inverses).
