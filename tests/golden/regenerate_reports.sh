#!/usr/bin/env bash
# Writes every committed report into a folder: regenerate_reports.sh ROTPROOF OUTDIR.
# Used by `./run report` (OUTDIR = reports) and by the golden test (a temporary folder).
set -euo pipefail
rotproof=$1
out=$2
mkdir -p "$out"
for format in md json csv tex; do
  "$rotproof" table --format "$format" -o "$out/orientations.$format"
done
"$rotproof" prove -o "$out/proofs.txt"
# The Coq proof of the same theorems (heading-attitude-bank, step 90, standing alone); coqc
# checks it in tests/coq (coq:standalone).
"$rotproof" prove --emit coq -o "$out/proofs.v"
# Finer grids of the default convention: the tables people read (md) and load (csv).
for step in 45 30 15; do
  "$rotproof" table --step "$step" --format md -o "$out/orientations-step$step.md"
  "$rotproof" table --step "$step" --format csv -o "$out/orientations-step$step.csv"
done
for format in pdf svg; do
  "$rotproof" handout --format "$format" -o "$out/handout.$format"
done
# The interactive page of the default convention at step 15 (about 0.9 MB, nearly all of it the
# exact values of the 6,384 orientations and the orientation of each of the 13,824 combinations).
"$rotproof" handout --format page --step 15 -o "$out/handout-page.html"
