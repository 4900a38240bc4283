#!/usr/bin/env bash
# Times rotproof prove + table for all 24 conventions at step 15 against SymPy doing one convention at step 30.
#
# Usage: bash tests/bench/bench_conventions.sh ROTPROOF_BINARY [ROUNDS]
# Target (issue 3): rotproof's prove and table --format json, --step 15, for all 24 conventions
# (13,824 combinations each) take less wall time than one run of sympy_peer_grid.py 30
# (intrinsic YZX, 1,728 combinations: exact substitution, R^T R = I checked exactly, distinct
# matrices counted), timed in the same run. rotproof is timed two ways, and judged by the first:
#   all     the two commands a user runs for every convention: `prove --convention all` and
#           `table --convention all --format json` (2 processes, each with a worker per core);
#   single  the 48 processes `prove/table --convention ID` for each ID, one after another
#           (reported, not judged: it pays for 48 process starts and runs one convention at a
#           time).
# ROUNDS (default 5) alternates the sides that many times and judges by the median of the
# rounds' ratios: this machine's speed drifts by 20 % and more within a minute, and each round
# times the sides within seconds of each other, so the drift mostly cancels in its ratio.
# Before timing, untimed checks: rotproof lists 24 conventions; its step-15 tables, single and
# all, say 13824 combinations; prove --convention all says all 24 are proven; and SymPy's
# distinct count at step 30 equals rotproof's. Every timed process's exit code is checked.
# Exit 0 whatever the ratio (it is a report); 1 if anything errored or disagreed; 2 on misuse.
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
"$rotproof" table --convention all --step 15 --format json >"$tmp/tables15.json" \
  || die "'$rotproof table --convention all --step 15 --format json' failed"
"$python" -c 'import json, sys; d = json.load(open(sys.argv[1])); sys.exit(0 if len(d) == 24 and all(t["combinations"] == 13824 for t in d) else 1)' \
  "$tmp/tables15.json" || die "table --convention all --step 15 is not 24 tables of 13824 combinations"
"$rotproof" prove --convention all --step 15 >"$tmp/prove15.txt" || die "'$rotproof prove --convention all --step 15' failed"
[[ $(tail -n 1 "$tmp/prove15.txt") == "24 conventions: 24 with every theorem proven, 0 with a theorem refuted or undecided" ]] \
  || die "prove --convention all --step 15 ends: $(tail -n 1 "$tmp/prove15.txt")"
rm -f "$tmp/tables15.json" "$tmp/prove15.txt"
"$rotproof" table --convention intrinsic-YZX --step 30 --format json >"$tmp/table30.json" \
  || die "'$rotproof table --convention intrinsic-YZX --step 30' failed"
rot_distinct=$("$python" -c 'import json, sys; print(json.load(open(sys.argv[1]))["distinct"])' "$tmp/table30.json")

# The median of the numbers given (the mean of the middle two for an even count).
median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { printf "%.3f", (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2) }'; }

load_before=$(load)
rot_walls=() rot_cpus=() one_walls=() sym_walls=() sym_cpus=() ratios=() one_ratios=()
for ((round = 1; round <= rounds; round++)); do
  child_cpu; cpu0=$(<"$tmp/cpu")
  # --- (a) rotproof, all: prove and table for every convention, 2 processes ---
  t0=$(now)
  "$rotproof" prove --convention all --step 15 >/dev/null || die "'rotproof prove --convention all --step 15' exited $?"
  "$rotproof" table --convention all --step 15 --format json >/dev/null \
    || die "'rotproof table --convention all --step 15 --format json' exited $?"
  t1=$(now)
  child_cpu; cpu1=$(<"$tmp/cpu")

  # --- (b) SymPy, one convention at step 30 ---
  t2=$(now)
  "$python" "$peer" 30 >"$tmp/peer.out" 2>&1 || die "SymPy peer failed: $(cat "$tmp/peer.out")"
  t3=$(now)
  child_cpu; cpu2=$(<"$tmp/cpu")
  grep -q " $rot_distinct distinct" "$tmp/peer.out" \
    || die "SymPy and rotproof disagree: rotproof says $rot_distinct distinct at step 30, SymPy: $(cat "$tmp/peer.out")"

  # --- (c) rotproof, single: 24 conventions x (prove, table), 48 whole processes ---
  t4=$(now)
  for id in "${ids[@]}"; do
    "$rotproof" prove --convention "$id" --step 15 >/dev/null || die "'rotproof prove --convention $id --step 15' exited $?"
    "$rotproof" table --convention "$id" --step 15 --format json >/dev/null \
      || die "'rotproof table --convention $id --step 15 --format json' exited $?"
  done
  t5=$(now)

  rot_walls+=("$(elapsed "$t0" "$t1")") rot_cpus+=("$(elapsed "$cpu0" "$cpu1")") one_walls+=("$(elapsed "$t4" "$t5")")
  sym_walls+=("$(elapsed "$t2" "$t3")") sym_cpus+=("$(elapsed "$cpu1" "$cpu2")")
  ratios+=("$(awk -v s="${sym_walls[-1]}" -v r="${rot_walls[-1]}" 'BEGIN { printf "%.3f", (r > 0 ? s / r : 1e9) }')")
  one_ratios+=("$(awk -v s="${sym_walls[-1]}" -v r="${one_walls[-1]}" 'BEGIN { printf "%.3f", (r > 0 ? s / r : 1e9) }')")
  echo "round $round: rotproof all ${rot_walls[-1]} s wall, sympy ${sym_walls[-1]} s wall, ratio ${ratios[-1]}x;" \
       "rotproof single ${one_walls[-1]} s wall, ratio ${one_ratios[-1]}x"
done
load_after=$(load)

rot_wall=$(median "${rot_walls[@]}")
one_wall=$(median "${one_walls[@]}")
sym_wall=$(median "${sym_walls[@]}")
rot_cpu=$(median "${rot_cpus[@]}")
sym_cpu=$(median "${sym_cpus[@]}")
ratio=$(median "${ratios[@]}")
one_ratio=$(median "${one_ratios[@]}")
cpu_ratio=$(awk -v s="$sym_cpu" -v r="$rot_cpu" 'BEGIN { printf "%.2f", (r > 0 ? s / r : 1e9) }')
verdict=$(awk -v q="$ratio" 'BEGIN { print (q > 1 ? "PASS" : "FAIL") }')

echo "rotproof all: prove + table --format json --convention all --step 15 (2 processes, ${#ids[@]} conventions): ${rot_wall} s wall, ${rot_cpu} s cpu (median of $rounds)"
echo "rotproof single: the same as 48 processes, one convention each: ${one_wall} s wall (median of $rounds)"
echo "sympy $sympy_version: $(cat "$tmp/peer.out")"
echo "sympy: sympy_peer_grid.py 30 (1 process): ${sym_wall} s wall, ${sym_cpu} s cpu (median of $rounds)"
echo "ratio sympy/rotproof all: ${ratio}x wall (median of the rounds' ratios), ${cpu_ratio}x cpu (of the medians)"
echo "ratio sympy/rotproof single: ${one_ratio}x wall (median of the rounds' ratios; reported, not judged)"
echo "load average before: ${load_before}; after: ${load_after}; $(nproc) cores"
echo "target: rotproof (24 conventions, step 15) faster than sympy (1 convention, step 30): $verdict"
