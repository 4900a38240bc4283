#!/usr/bin/env bash
# The shared Coq library of the step-90 proofs, compiled once for the coq: tests (a CTest
# fixture): build_library.sh ROTPROOF COQC OUTDIR writes OUTDIR/RotproofCube.vo. The library
# must be the same text whichever convention emits it, and assume nothing.
set -euo pipefail
rotproof=$1 coqc=$2 outdir=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$rotproof" prove --emit coq-library -o "$tmp/RotproofCube.v"
# Convention-free: the same bytes from a proper Euler, passive convention.
if ! "$rotproof" prove --emit coq-library --convention intrinsic-ZXZ --passive | cmp -s - "$tmp/RotproofCube.v"; then
  echo "FAIL: the library differs between heading-attitude-bank and intrinsic-ZXZ passive"; exit 1
fi
if grep -nE '\b(Admitted|admit|Axiom|Axioms|Parameter|Parameters|Hypothesis|Hypotheses|Variable|Variables|Conjecture|Context|Section|Let)\b' "$tmp/RotproofCube.v"; then
  echo "FAIL: the library assumes something (lines above)"; exit 1
fi
start=$(date +%s%N)
if ! (cd "$tmp" && "$coqc" -q RotproofCube.v >coqc.out 2>&1); then
  cat "$tmp/coqc.out"; echo "FAIL: coqc rejected RotproofCube.v"; exit 1
fi
end=$(date +%s%N)
mkdir -p "$outdir"
# Renamed into place, so that a test never reads a half-written file.
cp "$tmp/RotproofCube.vo" "$outdir/.RotproofCube.vo.tmp"
mv "$outdir/.RotproofCube.vo.tmp" "$outdir/RotproofCube.vo"
ms=$(( (end - start) / 1000000 ))
echo "coqc accepted RotproofCube.v in $((ms / 1000)).$(printf %03d $((ms % 1000))) s"
