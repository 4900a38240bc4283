#!/usr/bin/env bash
# validate against the numpy + scipy pipeline on a 1,000,000-row CSV: both as whole processes, medians, ratio, MB/s.
# validate_bench.sh ROTPROOF [REPEATS [PEER_REPEATS [ROWS]]]; not part of ./run test.
set -uo pipefail
bin=${1:?usage: validate_bench.sh ROTPROOF [REPEATS [PEER_REPEATS [ROWS]]]}
repeats=${2:-5} peer_repeats=${3:-3} rows=${4:-1000000}
here=$(cd "$(dirname "$0")" && pwd)
py=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
input=$tmp/bench.csv

now() { if [ -n "${EPOCHREALTIME:-}" ]; then echo "$EPOCHREALTIME"; else date +%s.%N; fi; }
median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
# time_runs N CMD...: prints N wall times (s), one per line; exits 1 if a run fails.
time_runs() {
  local n=$1 i t0 t1; shift
  for ((i = 0; i < n; i++)); do
    t0=$(now)
    "$@" >/dev/null 2>&1 || { echo "bench: '$*' failed" >&2; return 1; }
    t1=$(now)
    echo "$t1 - $t0" | bc -l
  done
}

echo "bench: writing $rows rows (numpy, scipy) ..."
$py "$here/validate_make_input.py" "$input" "$rows" || exit 1
mb=$(echo "$(stat -c %s "$input") / 1000000" | bc -l)
printf 'bench: input %.0f MB\n' "$mb"

# One untimed run of each: the answers must agree (and the page cache is warm).
"$bin" validate "$input" >"$tmp/ours" 2>&1 || { echo "bench: rotproof validate failed: $(tail -n 3 "$tmp/ours")"; exit 1; }
grep -q "rows: $rows, passed: $rows, failed: 0" "$tmp/ours" || { echo "bench: unexpected summary: $(tail -n 2 "$tmp/ours")"; exit 1; }
$py "$here/validate_peer.py" "$input" >"$tmp/peer" 2>&1 || { echo "bench: the peer failed: $(cat "$tmp/peer")"; exit 1; }
grep -q "rows: $rows, passed: $rows, failed: 0" "$tmp/peer" || { echo "bench: peer summary: $(cat "$tmp/peer")"; exit 1; }

ours=$(time_runs "$repeats" "$bin" validate "$input") || exit 1
peer=$(time_runs "$peer_repeats" "$py" "$here/validate_peer.py" "$input") || exit 1
ours_median=$(echo "$ours" | median)
peer_median=$(echo "$peer" | median)
echo "rotproof validate: median $(printf '%.3f' "$ours_median") s over $repeats runs ($(echo "$ours" | xargs printf '%.3f ')s)"
echo "numpy + scipy:     median $(printf '%.3f' "$peer_median") s over $peer_repeats runs ($(echo "$peer" | xargs printf '%.3f ')s)"
printf 'throughput: %.0f MB/s (rotproof), %.0f MB/s (numpy + scipy)\n' "$(echo "$mb / $ours_median" | bc -l)" \
       "$(echo "$mb / $peer_median" | bc -l)"
ratio=$(echo "$peer_median / $ours_median" | bc -l)
printf 'ratio numpy+scipy/rotproof: %.1fx (target >= 10x, goal 20x): %s\n' "$ratio" \
       "$(echo "$ratio >= 10" | bc -l | sed 's/1/PASS/; s/0/FAIL/')"
echo "load average: $(cut -d ' ' -f 1-3 /proc/loadavg)"
