#!/usr/bin/env bash
# One Coq proof checked: check_coq.sh ROTPROOF COQC LIBDIR CONVENTION active|passive STEP [assumptions]
# (LIBDIR holds the compiled shared library RotproofCube.vo, see build_library.sh; a step-90 file
# is then written with --require-library. LIBDIR "-": the file as a user gets it, standing alone).
# Emits `rotproof prove --emit coq`, refuses a file that admits anything or declares its own
# axioms, and runs coqc on it. With "assumptions", Print Assumptions of the orthogonality
# theorem and of all_claims (every main theorem) is appended first, and must name only the
# standard library's real-number axioms (about 1.5 s each, so asked for in a few runs only).
# Prints the coqc time.
set -euo pipefail
rotproof=$1 coqc=$2 libdir=$3 convention=$4 mode=$5 step=$6 assumptions=${7:-}
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passive=()
[ "$mode" = passive ] && passive=(--passive)
library=()
[ "$libdir" != - ] && [ "$step" = 90 ] && library=(--require-library)
"$rotproof" prove --emit coq --convention "$convention" "${passive[@]}" --step "$step" "${library[@]}" -o "$tmp/proofs.v"
# Nothing assumed in the file itself.
if grep -nE '\b(Admitted|admit|Axiom|Axioms|Parameter|Parameters|Hypothesis|Hypotheses|Variable|Variables|Conjecture|Context|Section|Let)\b' "$tmp/proofs.v"; then
  echo "FAIL: the emitted file assumes something (lines above)"; exit 1
fi
if [ "$assumptions" = assumptions ]; then
  printf 'Print Assumptions orthogonality.\nPrint Assumptions all_claims.\n' >>"$tmp/proofs.v"
fi
[ "$libdir" = - ] || cp "$libdir/RotproofCube.vo" "$tmp/"
start=$(date +%s%N)
if ! (cd "$tmp" && "$coqc" -q proofs.v >coqc.out 2>&1); then
  cat "$tmp/coqc.out"; echo "FAIL: coqc rejected the proof of $convention ($mode, step $step)"; exit 1
fi
end=$(date +%s%N)
if [ "$assumptions" = assumptions ]; then
  bash "$here/check_assumptions.sh" "$tmp/coqc.out" 2  # orthogonality and all_claims
  cat "$tmp/coqc.out"
fi
ms=$(( (end - start) / 1000000 ))
echo "coqc accepted $convention ($mode, step $step) in $((ms / 1000)).$(printf %03d $((ms % 1000))) s"
