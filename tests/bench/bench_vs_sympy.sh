#!/usr/bin/env bash
# Times `rotproof prove && rotproof table --format json` against the SymPy peer and prints the ratio.
#
# Usage: bash tests/bench/bench_vs_sympy.sh ROTPROOF_BINARY [REPEATS] [SYMPY_REPEATS]
#   REPEATS        rotproof repetitions, default 10 (median taken)
#   SYMPY_REPEATS  SymPy repetitions,    default 3  (median taken)
# Both are timed as whole processes (wall clock), in this one run, after one untimed warm-up
# each. Exit 0 whatever the ratio (it is a report); exit 1 if a run errors or gives a wrong
# answer (rotproof exit code != 0, JSON without "distinct": 24, SymPy peer failing); 2 on misuse.
set -euo pipefail

usage() { echo "usage: bash $0 ROTPROOF_BINARY [REPEATS] [SYMPY_REPEATS]" >&2; exit 2; }
die() { echo "bench_vs_sympy: $*" >&2; exit 1; }

[[ $# -ge 1 && $# -le 3 ]] || usage
rotproof=$1
repeats=${2:-10}
sympy_repeats=${3:-3}
[[ $repeats =~ ^[1-9][0-9]*$ && $sympy_repeats =~ ^[1-9][0-9]*$ ]] || usage
[[ -x $rotproof && ! -d $rotproof ]] || die "not an executable: $rotproof"
case $rotproof in /*) ;; *) rotproof=$PWD/$rotproof ;; esac

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
peer=$here/sympy_peer.py
python=/usr/bin/python3   # Debian's interpreter with python3-sympy, not a pyenv build on PATH
[[ -x $python ]] || die "$python not found"
"$python" -c 'import sympy' 2>/dev/null \
  || die "SymPy missing for $python: apt-get install -y python3-sympy"
sympy_version=$("$python" -c 'import sympy; print(sympy.__version__)')

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Wall clock in seconds; bash 5's $EPOCHREALTIME costs no fork, date +%s.%N is the fallback.
now() {
  if [[ -n ${EPOCHREALTIME:-} ]]; then echo "${EPOCHREALTIME/,/.}"; else date +%s.%N; fi
}
median() { sort -g | awk '{v[NR] = $1} END {
  if (NR % 2) printf "%.6f\n", v[(NR + 1) / 2]; else printf "%.6f\n", (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
ms() { awk -v s="$1" 'BEGIN { printf "%.1f ms", s * 1000 }'; }

# --- correctness gate (untimed, doubles as warm-up): a broken binary must not win ---
"$rotproof" prove >"$tmp/prove.out" 2>"$tmp/prove.err" \
  || die "'$rotproof prove' exited $? : $(head -c 2000 "$tmp/prove.err")"
"$rotproof" table --format json >"$tmp/table.json" 2>"$tmp/table.err" \
  || die "'$rotproof table --format json' exited $? : $(head -c 2000 "$tmp/table.err")"
grep -Eq '"distinct"[[:space:]]*:[[:space:]]*24([^0-9]|$)' "$tmp/table.json" \
  || die "'$rotproof table --format json' does not say \"distinct\": 24"
peer_ok() { grep -q '24 distinct' "$1"; }
"$python" "$peer" >"$tmp/peer.out" 2>&1 || die "SymPy peer failed: $(cat "$tmp/peer.out")"
peer_ok "$tmp/peer.out" || die "SymPy peer printed no '24 distinct': $(cat "$tmp/peer.out")"

# --- (a) rotproof: prove + table as two whole processes, per repetition ---
: >"$tmp/rotproof.times"
for ((i = 0; i < repeats; i++)); do
  t0=$(now)
  "$rotproof" prove >/dev/null && "$rotproof" table --format json >/dev/null \
    || die "rotproof failed in timed repetition $((i + 1))"
  t1=$(now)
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.6f\n", b - a }' >>"$tmp/rotproof.times"
done

# --- (b) the SymPy peer, per repetition ---
: >"$tmp/sympy.times"
for ((i = 0; i < sympy_repeats; i++)); do
  t0=$(now)
  "$python" "$peer" >"$tmp/peer.out" 2>&1 || die "SymPy peer failed: $(cat "$tmp/peer.out")"
  t1=$(now)
  peer_ok "$tmp/peer.out" || die "SymPy peer printed no '24 distinct': $(cat "$tmp/peer.out")"
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.6f\n", b - a }' >>"$tmp/sympy.times"
done

rot_med=$(median <"$tmp/rotproof.times")
sym_med=$(median <"$tmp/sympy.times")
ratio=$(awk -v s="$sym_med" -v r="$rot_med" 'BEGIN { printf "%.1f", (r > 0 ? s / r : 1e9) }')
verdict=$(awk -v x="$ratio" 'BEGIN { print (x >= 50 ? "PASS" : "FAIL") }')

echo "rotproof: $rotproof prove && table --format json, median of $repeats: $(ms "$rot_med")"
echo "  runs (s): $(tr '\n' ' ' <"$tmp/rotproof.times")"
echo "sympy $sympy_version: $python $peer, median of $sympy_repeats: $(ms "$sym_med")"
echo "  runs (s): $(tr '\n' ' ' <"$tmp/sympy.times")"
echo "ratio sympy/rotproof: ${ratio}x"
echo "target: >= 50x"
echo "$verdict"
