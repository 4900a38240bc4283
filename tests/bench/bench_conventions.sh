#!/usr/bin/env bash
# Times rotproof prove + table for all 24 conventions at step 15 against SymPy doing one convention at step 30.
#
# Usage: bash tests/bench/bench_conventions.sh ROTPROOF_BINARY [ROUNDS]
# Target (issue 3): the 48 rotproof processes (prove and table --format json, --step 15, each of
# the 24 conventions `rotproof conventions --format json` lists, 13,824 combinations each) take
# less wall time than one run of sympy_peer_grid.py 30 (intrinsic YZX, 1,728 combinations: exact
# substitution, R^T R = I checked exactly, distinct matrices counted), timed in the same run.
# ROUNDS (default 5) alternates the two sides that many times and judges by the median of the
# rounds' ratios: this machine's speed drifts by 20 % and more within a minute, and each round
# times both sides within seconds of each other, so the drift mostly cancels in its ratio.
# Before timing, untimed checks: rotproof lists 24 conventions, its step-15 table says 13824
# combinations, and SymPy's distinct count at step 30 equals rotproof's. Every timed process's
# exit code is checked. Exit 0 whatever the ratio (it is a report); 1 if anything errored or
# disagreed; 2 on misuse.
set -euo pipefail

usage() { echo "usage: bash $0 ROTPROOF_BINARY [ROUNDS (a positive integer, default 5)]" >&2; exit 2; }
die() { echo "bench_conventions: $*" >&2; exit 1; }

[[ $# -eq 1 || $# -eq 2 ]] || usage
rotproof=$1
rounds=${2:-5}
[[ $rounds =~ ^[1-9][0-9]*$ ]] || usage
[[ -x $rotproof && ! -d $rotproof ]] || die "not an executable: $rotproof"
case $rotproof in /*) ;; *) rotproof=$PWD/$rotproof ;; esac

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
peer=$here/sympy_peer_grid.py
python=/usr/bin/python3   # Debian's interpreter with python3-sympy, not a pyenv build on PATH
[[ -x $python ]] || die "$python not found"
"$python" -c 'import sympy' 2>/dev/null || die "SymPy missing for $python: apt-get install -y python3-sympy"
sympy_version=$("$python" -c 'import sympy; print(sympy.__version__)')

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Wall clock in seconds; bash 5's $EPOCHREALTIME costs no fork, date +%s.%N is the fallback.
now() {
  if [[ -n ${EPOCHREALTIME:-} ]]; then echo "${EPOCHREALTIME/,/.}"; else date +%s.%N; fi
}
# CPU seconds (user + system) of all finished children of this shell, from the `times` builtin
# (run in this shell, not in a $(...) subshell, which has children of its own).
child_cpu() {
  times >"$tmp/times"
  awk 'NR == 2 { n = 0; for (i = 1; i <= 2; i++) { split($i, p, "m"); sub("s", "", p[2]); n += p[1] * 60 + p[2] }
                         printf "%.3f\n", n }' "$tmp/times" >"$tmp/cpu"
}
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", b - a }'; }
load() { cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown; }

# --- untimed checks: a broken or empty binary must not win ---
"$rotproof" conventions --format json >"$tmp/conventions.json" || die "'$rotproof conventions --format json' failed"
mapfile -t ids < <("$python" -c 'import json, sys; print("\n".join(c["id"] for c in json.load(open(sys.argv[1]))))' \
                     "$tmp/conventions.json")
[[ ${#ids[@]} -eq 24 ]] || die "rotproof lists ${#ids[@]} conventions, expected 24"
"$rotproof" table --convention "${ids[0]}" --step 15 --format json >"$tmp/table15.json" \
  || die "'$rotproof table --convention ${ids[0]} --step 15' failed"
grep -Eq '"combinations"[[:space:]]*:[[:space:]]*13824([^0-9]|$)' "$tmp/table15.json" \
  || die "the step-15 table of ${ids[0]} does not say \"combinations\": 13824"
"$rotproof" table --convention intrinsic-YZX --step 30 --format json >"$tmp/table30.json" \
  || die "'$rotproof table --convention intrinsic-YZX --step 30' failed"
rot_distinct=$("$python" -c 'import json, sys; print(json.load(open(sys.argv[1]))["distinct"])' "$tmp/table30.json")

# The median of the numbers given (the mean of the middle two for an even count).
median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { printf "%.3f", (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2) }'; }

load_before=$(load)
rot_walls=() rot_cpus=() sym_walls=() sym_cpus=() ratios=()
for ((round = 1; round <= rounds; round++)); do
  child_cpu; cpu0=$(<"$tmp/cpu")
  # --- (a) rotproof: 24 conventions x (prove, table), 48 whole processes ---
  t0=$(now)
  for id in "${ids[@]}"; do
    "$rotproof" prove --convention "$id" --step 15 >/dev/null || die "'rotproof prove --convention $id --step 15' exited $?"
    "$rotproof" table --convention "$id" --step 15 --format json >/dev/null \
      || die "'rotproof table --convention $id --step 15 --format json' exited $?"
  done
  t1=$(now)
  child_cpu; cpu1=$(<"$tmp/cpu")

  # --- (b) SymPy, one convention at step 30 ---
  t2=$(now)
  "$python" "$peer" 30 >"$tmp/peer.out" 2>&1 || die "SymPy peer failed: $(cat "$tmp/peer.out")"
  t3=$(now)
  child_cpu; cpu2=$(<"$tmp/cpu")
  grep -q " $rot_distinct distinct" "$tmp/peer.out" \
    || die "SymPy and rotproof disagree: rotproof says $rot_distinct distinct at step 30, SymPy: $(cat "$tmp/peer.out")"
  rot_walls+=("$(elapsed "$t0" "$t1")") rot_cpus+=("$(elapsed "$cpu0" "$cpu1")")
  sym_walls+=("$(elapsed "$t2" "$t3")") sym_cpus+=("$(elapsed "$cpu1" "$cpu2")")
  ratios+=("$(awk -v s="${sym_walls[-1]}" -v r="${rot_walls[-1]}" 'BEGIN { printf "%.3f", (r > 0 ? s / r : 1e9) }')")
  echo "round $round: rotproof ${rot_walls[-1]} s wall, sympy ${sym_walls[-1]} s wall, ratio ${ratios[-1]}x"
done
load_after=$(load)

rot_wall=$(median "${rot_walls[@]}")
sym_wall=$(median "${sym_walls[@]}")
rot_cpu=$(median "${rot_cpus[@]}")
sym_cpu=$(median "${sym_cpus[@]}")
ratio=$(median "${ratios[@]}")
cpu_ratio=$(awk -v s="$sym_cpu" -v r="$rot_cpu" 'BEGIN { printf "%.2f", (r > 0 ? s / r : 1e9) }')
verdict=$(awk -v q="$ratio" 'BEGIN { print (q > 1 ? "PASS" : "FAIL") }')

echo "rotproof: prove + table --format json, --step 15, ${#ids[@]} conventions (48 processes): ${rot_wall} s wall, ${rot_cpu} s cpu (median of $rounds)"
echo "sympy $sympy_version: $(cat "$tmp/peer.out")"
echo "sympy: sympy_peer_grid.py 30 (1 process): ${sym_wall} s wall, ${sym_cpu} s cpu (median of $rounds)"
echo "ratio sympy/rotproof: ${ratio}x wall (median of the rounds' ratios), ${cpu_ratio}x cpu (of the medians)"
echo "load average before: ${load_before}; after: ${load_after}; $(nproc) cores"
echo "target: rotproof (24 conventions, step 15) faster than sympy (1 convention, step 30): $verdict"
