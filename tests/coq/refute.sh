#!/usr/bin/env bash
# Refutation: refute.sh ROTPROOF COQC LIBDIR KIND (LIBDIR: the compiled RotproofCube.vo). Emits the heading-attitude-bank proof (step 45 for the
# step45- kinds, else 90), corrupts one claim of the kind given (sed on the emitted text), and
# expects coqc to reject the file at the lemma that claim lives in (coqc stops at the first
# error; its line is inside that lemma).
set -euo pipefail
rotproof=$1 coqc=$2 libdir=$3 kind=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
step=90 emit=(--emit coq --require-library) file=proofs.v
case $kind in
  step45-*) step=45 emit=(--emit coq) ;;
  library-*) emit=(--emit coq-library) file=RotproofCube.v ;;
esac
"$rotproof" prove "${emit[@]}" --step $step -o "$tmp/$file"
cp "$libdir/RotproofCube.vo" "$tmp/"
f=$tmp/$file
case $kind in
  closed-form-sign)  # a sign in the stated closed form: entry (2, 2) is cos(t2) cos(t3), not its negative
    lemma=closed_form_22
    perl -0pi -e 's/(Definition closed \(c1 s1 c2 s2 c3 s3 : R\) : mat := Mat\n  \([^\n]*\)\n  \([^\n]*\)\n  \([^\n]*\)\n  \([^\n]*\)\n  \()/$1-/' "$f" ;;
  grid-entry)  # one entry of one grid matrix: (1, 1) of heading = 90, attitude = 0, bank = 270
    lemma=grid_90_0_270
    perl -pi -e 's/^(Lemma grid_90_0_270 : .* = Mat) \(([^)]*)\)/$1 (1 + $2)/' "$f" ;;
  cofactor)  # one cofactor of the orthogonality certificate of entry (1, 1)
    lemma=orthogonality_11
    perl -0pi -e 's/(Lemma orthogonality_11 .*?apply \(by_certificate c1 s1 c2 s2 c3 s3 _ _\n    \()/$1 1 + /s' "$f" ;;
  gimbal-lock)  # the surviving combination at the first pole: t1 - t3 instead of t1 + t3
    lemma=gimbal_lock_at_90
    perl -0pi -e 's/(Theorem gimbal_lock_at_90 : forall t1 t3 : R,\n  rot t1 \(deg 90\) t3 = rot \(t1) \+ t3/$1 - t3/; s/(Proof.\n  intros t1 t3. rewrite !closed_form, cos_deg_90, sin_deg_90, )cos_plus, sin_plus/$1cos_minus, sin_minus/' "$f" ;;
  quaternion)  # one quaternion component: w of orientation 2 negated
    lemma=quaternion_o02
    perl -pi -e 's/^(Lemma quaternion_o02 : qmat )\(([^)]*\)?[^)]*)\)/$1(-($2))/' "$f" ;;
  composition)  # one entry of the composition table: o02 o03 said to be o02 o03's neighbour
    lemma=product_o02_o03
    perl -pi -e 'if (/^Lemma product_o02_o03 : mmul o02 o03 = o(\d\d)\./) { my $k = sprintf("%02d", $1 % 24 + 1); s/= o\d\d\./= o$k./; s/(cbv \[mmul o02 o03 )o\d\d/$1o$k/ }' "$f" ;;
  singularities-derivative)  # one Jacobian entry: the derivative of entry (1, 1) in the first angle, plus 1
    lemma=jacobian_1_11
    perl -0pi -e 's/(Definition jac1 \(c1 s1 c2 s2 c3 s3 : R\) : mat := Mat\n  \()/$1 1 + /' "$f" ;;
  singularities-determinant)  # the Gram determinant said to be 4 t^2 instead of 8 t^2
    lemma=gram_det
    perl -0pi -e 's/(Lemma gram_det : .*?\n.*?\n  mdet \(gram_normal c1 s1 c2 s2 c3 s3\) = )8/${1}4/' "$f" ;;
  library-quaternion)  # in the shared library: one quaternion component, z of its orientation 2 (not 0) negated
    lemma=quaternion_o02
    perl -pi -e 's/^(Lemma quaternion_o02 : qmat .*)\(((?:[^()]|\([^()]*\))*)\) = o02\./$1(-($2)) = o02./' "$f" ;;
  extra-orientation)  # a 25th orientation listed (2 I, which no combination reaches) and counted
    lemma=orientations_reached
    perl -pi -e 's/^(Definition orientations : list mat := \[o01; .*)\]\./Definition o25 : mat := Mat (2) (0) (0) (0) (2) (0) (0) (0) (2).\n$1; o25]./;
                 s/^(Theorem orientations_count : length orientations = )24%nat/${1}25%nat/' "$f" ;;
  step45-grid)  # step 45: one grid combination said to reach the next orientation of the table
    lemma=grid_45_0_90
    perl -pi -e 'if (/^Lemma grid_45_0_90 : .* = o(\d+)\./) { $k = sprintf("%03d", $1 + 1); s/= o\d+\./= o$k./ }
                 if ($k && /^Proof\. unfold rot\./) { s/<- o\d+_q/<- o${k}_q/; s/ zo\d+\)/ zo$k)/; $k = "" }' "$f" ;;
  step45-distinct)  # step 45: the first orientation listed twice (the count, the member-by-member
    # proof that the two lists agree and the proof that each is reached raised to match)
    lemma=orientations_distinct
    perl -pi -e 's/^(Definition orientations : list mat := \[o001; .*)\]\./$1; o001]./;
                 s/^(Definition zorientations : list q2mat := \[zo001; .*)\]\./$1; zo001]./;
                 s/^(  apply Forall2_nil\.)$/  apply Forall2_cons; [exact o001_q |].\n$1/;
                 s/^(  apply Forall_nil\.)$/  apply Forall_cons; [exact reached_o001 |].\n$1/;
                 s/^(Theorem orientations_count : length orientations = )(\d+)%nat/$1 . ($2 + 1) . "%nat"/e' "$f" ;;
  step45-quaternion)  # step 45: one quaternion component, w of orientation 2 (sqrt(2 + sqrt(2))/2) negated
    lemma=quaternion_o002
    perl -pi -e 's/^(Lemma quaternion_o002 : qmat )(\((?:[^()]++|(?2))*\))/$1(-$2)/' "$f" ;;
  *) echo "refute.sh: unknown kind $kind"; exit 2 ;;
esac
if cmp -s "$f" <("$rotproof" prove "${emit[@]}" --step $step); then
  echo "FAIL: the corruption $kind changed nothing"; exit 1
fi
if (cd "$tmp" && "$coqc" -q "$file" >coqc.out 2>&1); then
  echo "FAIL: coqc accepted the file with the $kind corruption"; exit 1
fi
line=$(grep -o -m1 'line [0-9]*' "$tmp/coqc.out" | grep -o '[0-9]*' || true)
[ -n "$line" ] || { cat "$tmp/coqc.out"; echo "FAIL: coqc's error names no line"; exit 1; }
# The lemma whose statement or proof holds that line: the last Lemma/Theorem at or before it.
failed=$(head -n "$line" "$f" | grep -E '^(Lemma|Theorem) ' | tail -n 1 | awk '{print $2}')
if [ "$failed" = "$lemma" ]; then
  echo "coqc rejected the $kind corruption in $failed: $(grep -m1 '^Error' -A1 "$tmp/coqc.out" | tr '\n' ' ')"
else
  cat "$tmp/coqc.out"; echo "FAIL: coqc failed in $failed, not in $lemma"; exit 1
fi
