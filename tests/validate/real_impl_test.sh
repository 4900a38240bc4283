#!/usr/bin/env bash
# Real implementations (Eigen, glm): their output validates clean; corrupted copies fail on exactly the corrupted rows.
# real_impl_test.sh ROTPROOF WRITER deg|rad; one CTest test per writer.
set -uo pipefail
bin=$1 writer=$2 unit=$3
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
name=$(basename "$writer")
fail() { echo "FAIL [$name]: $*"; exit 1; }

"$writer" "$tmp/out.csv" || fail "the writer failed"
[ "$(wc -l <"$tmp/out.csv")" -eq 23825 ] || fail "expected a header, 13824 grid rows and 10000 random rows"
"$bin" validate --angles "$unit" "$tmp/out.csv" >"$tmp/clean" 2>&1 || fail "the writer's output does not validate: $(tail -n 20 "$tmp/clean")"
grep -q "rows: 23824, passed: 23824, failed: 0" "$tmp/clean" || fail "summary: $(cat "$tmp/clean")"

/usr/bin/python3 "$here/corrupt_rows.py" "$tmp/out.csv" "$tmp/bad.csv" "$unit" >"$tmp/expected" || fail "corrupt_rows.py failed"
"$bin" validate --angles "$unit" --format json "$tmp/bad.csv" >"$tmp/json" 2>"$tmp/err"
status=$?
[ "$status" -eq 1 ] || fail "validate of the corrupted copy exited $status, expected 1: $(cat "$tmp/err")"
/usr/bin/python3 - "$tmp/json" "$tmp/expected" <<'PY' || fail "the failing rows are not exactly the corrupted ones"
import json, sys
doc = json.load(open(sys.argv[1]))
expected = dict(line.split() for line in open(sys.argv[2]))
expected = {int(k): v for k, v in expected.items()}
failing = sorted({f["line"] for f in doc["failures"]})
assert failing == sorted(expected), f"failing {failing}, corrupted {sorted(expected)}"
assert doc["summary"]["failed"] == len(expected), doc["summary"]
causes = {f["line"]: f.get("cause", "") for f in doc["failures"]}
for line, kind in expected.items():
    want = {"transposed": "the transposed matrix", "conjugate": "the conjugate quaternion", "snapped": "angles snapped at a pole",
            "sign": "", "swap": ""}[kind]
    assert causes[line].startswith(want) if want else True, f"line {line} ({kind}): cause '{causes[line]}'"
print(f"{len(expected)} corrupted rows, each failing with its cause: {sorted(expected)}")
PY
echo "PASS [$name]"
