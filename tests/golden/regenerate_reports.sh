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
