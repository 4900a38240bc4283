#!/usr/bin/env bash
# glm's single-precision matrices against rotproof's vectors: failing rows are float32 output, and all pass at 1e-6.
# Usage: bash float32_test.sh ROTPROOF GLM_FLOAT_ENCODE
set -uo pipefail
rotproof=${1:?usage: float32_test.sh ROTPROOF GLM_FLOAT_ENCODE}
encode=${2:?usage: float32_test.sh ROTPROOF GLM_FLOAT_ENCODE}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL [glm float32]: $*"; exit 1; }
"$rotproof" vectors --step 30 --random 500 -o "$tmp/v.csv" || fail "rotproof vectors failed"
"$encode" <"$tmp/v.csv" >"$tmp/f.csv" || fail "glm_float_encode failed"
"$rotproof" validate --format json "$tmp/f.csv" >"$tmp/json"
[ $? -eq 1 ] || fail "validate of float matrices at 1e-9 did not exit 1"
/usr/bin/python3 - "$tmp/json" <<'PY' || fail "the failing rows are not all float32 output"
import json, sys
d = json.load(open(sys.argv[1]))
rows = {}
for f in d["failures"]:
    rows.setdefault(f["line"], f["causes"])
assert len(rows) > 100, f"only {len(rows)} failing rows"
wrong = {line: c for line, c in rows.items() if c != ["float32-output"]}
assert not wrong, f"{len(wrong)} rows with other causes, e.g. {sorted(wrong.items())[:3]}"
assert d["unexplained"]["rows"] == 0, d["unexplained"]
print(f"{len(rows)} of {d['summary']['rows']} rows fail at 1e-9, each float32-output")
PY
"$rotproof" validate --tolerance 1e-6 "$tmp/f.csv" >"$tmp/out" || fail "float matrices fail at 1e-6: $(tail -n 3 "$tmp/out")"
echo "PASS [glm float32]"
