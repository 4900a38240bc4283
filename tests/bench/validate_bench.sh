#!/usr/bin/env bash
# validate against the numpy + scipy pipeline on a 1,000,000-row CSV: both as whole processes, medians, ratio, MB/s;
# then the same file with every row failing (read as another convention), against the clean run.
# validate_bench.sh ROTPROOF [REPEATS [PEER_REPEATS [ROWS]]]; not part of ./run test.
set -uo pipefail
bin=${1:?usage: validate_bench.sh ROTPROOF [REPEATS [PEER_REPEATS [ROWS]]]}
repeats=${2:-5} peer_repeats=${3:-3} rows=${4:-1000000}
here=$(cd "$(dirname "$0")" && pwd)
py=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
input=$tmp/bench.csv

source "$here/timing.sh"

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
# The same file read as another convention: every row fails and is diagnosed. Target: no worse
# than 5x the clean run (diagnosis runs only on failing rows, and must stay cheap there too).
"$bin" validate --convention ZYX "$input" >"$tmp/wrong" 2>&1
[ $? -eq 1 ] && grep -q "rows: $rows, passed: 0, failed: $rows" "$tmp/wrong" ||
  { echo "bench: the all-failing run is not what it should be: $(tail -n 3 "$tmp/wrong")"; exit 1; }
grep -q "^  $rows rows: another convention: the row fits intrinsic-YZX" "$tmp/wrong" ||
  { echo "bench: the all-failing run's causes: $(grep -A3 '^causes:' "$tmp/wrong")"; exit 1; }
wrong=$(for ((i = 0; i < repeats; i++)); do
  t0=$(now); "$bin" validate --convention ZYX "$input" >/dev/null 2>&1; t1=$(now); echo "$t1 - $t0" | bc -l
done)
wrong_median=$(echo "$wrong" | median)
slowdown=$(echo "$wrong_median / $ours_median" | bc -l)
echo "every row failing (--convention ZYX): median $(printf '%.3f' "$wrong_median") s ($(echo "$wrong" | xargs printf '%.3f ')s)"
printf 'all-failing / clean: %.2fx (target <= 5x): %s\n' "$slowdown" \
       "$(echo "$slowdown <= 5" | bc -l | sed 's/1/PASS/; s/0/FAIL/')"
echo "load average: $(cut -d ' ' -f 1-3 /proc/loadavg)"
