#!/usr/bin/env bash
# rotproof convert's batch mode against numpy + scipy on 1,000,000 rows of heading, attitude, bank:
# to the quaternion and the yaw, pitch, roll angles, written out; both as whole processes,
# medians and the ratio. convert_bench.sh ROTPROOF [REPEATS [PEER_REPEATS [ROWS]]]; not part of ./run test.
set -uo pipefail
bin=${1:?usage: convert_bench.sh ROTPROOF [REPEATS [PEER_REPEATS [ROWS]]]}
repeats=${2:-5} peer_repeats=${3:-3} rows=${4:-1000000}
here=$(cd "$(dirname "$0")" && pwd)
py=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
input=$tmp/angles.csv

source "$here/timing.sh"

echo "bench: writing $rows rows (numpy) ..."
$py "$here/convert_make_input.py" "$input" "$rows" || exit 1
ours_cmd=("$bin" convert --from euler:YZX --to quaternion,euler:ZYX "$input" -o "$tmp/ours.csv")
peer_cmd=("$py" "$here/convert_peer.py" "$input" "$tmp/peer.csv")

# One untimed run of each: the same columns, agreeing to 1e-9 (scipy's quaternion sign made
# rotproof's: w >= 0), every value of rotproof's a correctly rounded 17-digit decimal.
"${ours_cmd[@]}" || { echo "bench: rotproof convert failed"; exit 1; }
"${peer_cmd[@]}" || { echo "bench: the peer failed"; exit 1; }
$py - "$tmp/ours.csv" "$tmp/peer.csv" "$rows" <<'PY' || exit 1
import sys
import numpy as np
ours_path, peer_path, rows = sys.argv[1], sys.argv[2], int(sys.argv[3])
headers = [open(p).readline().strip() for p in (ours_path, peer_path)]
if headers[0] != headers[1]:
    sys.exit(f"bench: headers differ: {headers}")
ours = np.loadtxt(ours_path, delimiter=",", skiprows=1)
peer = np.loadtxt(peer_path, delimiter=",", skiprows=1)
peer[:, :4] *= np.where(peer[:, :1] < 0, -1.0, 1.0)
gap = np.abs(ours - peer)
gap[:, 4:] = np.minimum(gap[:, 4:], 360 - gap[:, 4:])
if ours.shape != (rows, 7) or gap.max() > 1e-9:
    sys.exit(f"bench: the outputs disagree: shape {ours.shape}, largest difference {gap.max():.3g}")
print(f"bench: outputs agree: {rows} rows, largest difference {gap.max():.2g}")
PY

ours=$(time_runs "$repeats" "${ours_cmd[@]}") || exit 1
peer=$(time_runs "$peer_repeats" "${peer_cmd[@]}") || exit 1
ours_median=$(echo "$ours" | median)
peer_median=$(echo "$peer" | median)
echo "load average: $(cut -d' ' -f1 /proc/loadavg)"
echo "rotproof convert: median $(printf '%.3f' "$ours_median") s over $repeats runs ($(echo "$ours" | xargs printf '%.3f ')s)"
echo "numpy + scipy:    median $(printf '%.3f' "$peer_median") s over $peer_repeats runs ($(echo "$peer" | xargs printf '%.3f ')s)"
ratio=$(echo "$peer_median / $ours_median" | bc -l)
printf 'ratio numpy+scipy/rotproof: %.1fx (target >= 1x, goal 5x): %s\n' "$ratio" \
       "$(echo "$ratio >= 1" | bc -l | sed 's/1/PASS/; s/0/FAIL/')"
