#!/usr/bin/env bash
# One Coq proof checked: check_coq.sh ROTPROOF COQC CONVENTION active|passive.
# Emits `rotproof prove --emit coq`, refuses a file that admits anything or declares its own
# axioms, runs coqc on it, and checks that Print Assumptions of every main theorem names only
# the standard library's real-number axioms. Prints the coqc time.
set -euo pipefail
rotproof=$1 coqc=$2 convention=$3 mode=$4
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passive=()
[ "$mode" = passive ] && passive=(--passive)
"$rotproof" prove --emit coq --convention "$convention" "${passive[@]}" -o "$tmp/proofs.v"
# Nothing assumed in the file itself.
if grep -nE '\b(Admitted|admit|Axiom|Axioms|Parameter|Parameters|Hypothesis|Hypotheses|Variable|Variables|Conjecture)\b' "$tmp/proofs.v"; then
  echo "FAIL: the emitted file assumes something (lines above)"; exit 1
fi
start=$(date +%s%N)
if ! (cd "$tmp" && "$coqc" -q proofs.v >coqc.out 2>&1); then
  cat "$tmp/coqc.out"; echo "FAIL: coqc rejected the proof of $convention ($mode)"; exit 1
fi
end=$(date +%s%N)
bash "$here/check_assumptions.sh" "$tmp/coqc.out"
ms=$(( (end - start) / 1000000 ))
echo "coqc accepted $convention ($mode) in $((ms / 1000)).$(printf %03d $((ms % 1000))) s"
