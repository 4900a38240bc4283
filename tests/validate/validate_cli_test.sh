#!/usr/bin/env bash
# CLI tests of vectors, validate and detect: exit codes, messages with line and column, JSON.
# validate_cli_test.sh ROTPROOF CASE; each CASE is one CTest test and fails with a message saying why.
source "$(dirname "$0")/../cli/case_lib.sh" "$@"
err_is() { [ "$(cat "$tmp/err")" = "$1" ] || fail "stderr is '$(cat "$tmp/err")', expected '$1'"; }
last_line_is() { [ "$(tail -n 1 "$tmp/out")" = "$1" ] || fail "last line is '$(tail -n 1 "$tmp/out")', expected '$1'"; }
# failing_lines FILE ARGS...: the sorted distinct "line" values of validate --format json.
failing_lines() {
  "$bin" validate --format json "$@" >"$tmp/json" 2>"$tmp/err"
  $py -c 'import json,sys; d=json.load(open(sys.argv[1])); print(" ".join(map(str, sorted({f["line"] for f in d["failures"]}))))' "$tmp/json"
}
header="heading,attitude,bank,m00,m01,m02,m10,m11,m12,m20,m21,m22"
identity="0,0,0,1,0,0,0,1,0,0,0,1"

case "$case_name" in
  help)
    run 0 --help
    out_has "vectors"; out_has "validate"; out_has "detect"
    run 0 validate --help
    out_has "--tolerance"; out_has "--canonical"; out_has "{deg,rad}"; out_has "Exit status: 0 every row passed"
    run 0 vectors --help
    out_has "--random"; out_has "--seed"; out_has "{csv,jsonl}"
    run 0 detect --help
    out_has "neither m00 ... m22 nor qw qx qy qz"
    ;;
  vectors-roundtrip)
    run 0 vectors -o "$tmp/v.csv"
    [ "$(wc -l <"$tmp/v.csv")" -eq 65 ] || fail "64 grid rows and a header expected"
    run 0 validate "$tmp/v.csv"
    last_line_is "notes: 88 (angles outside the canonical ranges or another free angle at a singularity; not failures, --canonical makes them failures)"
    out_has "rows: 64, passed: 64, failed: 0, largest error: 0 at line 2"
    run 0 vectors --step 30 --random 500 --seed 9 --format jsonl -o "$tmp/v.jsonl"
    "$bin" vectors --step 30 --random 500 --seed 9 --format jsonl | cmp -s - "$tmp/v.jsonl" || fail "same seed, different vectors"
    "$bin" vectors --step 30 --random 500 --seed 10 --format jsonl | cmp -s - "$tmp/v.jsonl" && fail "another seed, same vectors"
    run 0 validate - <"$tmp/v.jsonl"
    out_has "rows: 2228, passed: 2228, failed: 0"
    for conv in extrinsic-xyz ZXZ 3-2-1; do
      "$bin" vectors --convention "$conv" --passive --random 50 >"$tmp/c.csv" || fail "vectors --convention $conv"
      run 0 validate --convention "$conv" --passive "$tmp/c.csv"
      out_has "rows: 114, passed: 114, failed: 0"
      run 1 validate --convention "$conv" "$tmp/c.csv"  # active: the transposed matrices
      out_has "likely cause: the transposed matrix: active and passive mixed up"
    done
    run 2 vectors --step 7; run 2 vectors --format xml
    ;;
  failures)
    { echo "$header,qw,qx,qy,qz"
      echo "0,0,90,1,0,0,0,0,-1,0,1,0,0.70710678118654757,0.70710678118654757,0,0"      # line 2: good
      echo "0,0,90,1,0,0,0,0,1,0,-1,0,0.70710678118654757,0.70710678118654757,0,0"      # line 3: transposed
      echo "30,0,0,0.86602540378443865,0,0.5,0,1,0,-0.5,0,0.86602540378443865,0.96592582628906831,0,0.25881904510252076,0" # line 4: good
      echo "30,0,0,0.86602540378443865,0,0.5,0,1,0,-0.5,0,0.86602540378443865,0,0.25881904510252076,0,0.96592582628906831" # line 5: xyzw
    } >"$tmp/f.csv"
    run 1 validate "$tmp/f.csv"
    out_has "line 3: FAIL matrix-vs-angles m12: expected -1, found 1, error 2"
    # Only the matrix is transposed; the quaternion agrees with the angles.
    grep -qx "line 3: likely cause: the transposed matrix: active and passive mixed up" "$tmp/out" || fail "line 3's cause: $(cat "$tmp/out")"
    [ "$(grep -c "likely cause" "$tmp/out")" -eq 2 ] || fail "one cause line per failing row expected"
    out_has "line 5: FAIL quaternion-vs-angles qw: expected (sqrt(2) + sqrt(6))/4 = 0.96592582628906831, found 0, error 0.966"
    out_has "line 5: likely cause: a quaternion in (x, y, z, w) order"
    last_line_is "rows: 4, passed: 2, failed: 2, largest error: 2 at line 3"
    grep -q "^line [24]:" "$tmp/out" && fail "a good row was reported"
    [ "$(failing_lines "$tmp/f.csv")" = "3 5" ] || fail "failing lines: $(failing_lines "$tmp/f.csv")"
    $py - "$tmp/json" <<'PY' || fail "JSON verdicts are not what they should be"
import json, sys
d = json.load(open(sys.argv[1]))
assert list(d) == ["input", "convention", "angles", "tolerance", "failures", "notes", "causes", "unexplained", "families",
                   "summary"], list(d)
f = d["failures"][0]
assert list(f) == ["line", "check", "entry", "expected", "expected_exact", "found", "error", "allowed", "cause", "causes"], list(f)
assert f["causes"] == ["transposed-matrix"] and f["allowed"] == 1e-9, f
assert [(c["id"], c["rows"], c["lines"]) for c in d["causes"]] == [("transposed-matrix", 1, [3]), ("quaternion-xyzw", 1, [5])], d["causes"]
assert d["unexplained"] == {"rows": 0, "lines": []}, d["unexplained"]
assert (f["line"], f["check"], f["entry"], f["expected"], f["found"], f["error"]) == (3, "matrix-vs-angles", "m12", -1, 1, 2), f
assert d["summary"] == {"rows": 4, "passed": 2, "failed": 2, "largest_error": 2, "largest_error_line": 3, "notes": 0, "precise_rows": 0}, d["summary"]
q = [x for x in d["failures"] if x["line"] == 5 and x["entry"] == "qw"][0]
assert q["expected_exact"] == "(sqrt(2) + sqrt(6))/4", q
PY
    ;;
  bad-input)
    check_bad() {  # check_bad MESSAGE: validate $tmp/bad.csv exits 2 with that message
      run 2 validate "$tmp/bad.csv"; err_is "rotproof validate: $tmp/bad.csv: $1"
    }
    : >"$tmp/bad.csv"; check_bad "line 1: empty file (expected a header line or JSON objects)"
    echo "$header" >"$tmp/bad.csv"; check_bad "line 2: no data rows (the file has only a header)"
    printf '%s\n%s\n' "${header/m01/m0l}" "$identity" >"$tmp/bad.csv"
    check_bad "line 1, column 5: unknown column 'm0l' (expected heading, attitude, bank, m00 ... m22 or m00 ... m33, qw qx qy qz, axis_x axis_y axis_z angle, family)"
    printf '%s\n%s\n' "${header%,m22}" "0,0,0,1,0,0,0,1,0,0,0" >"$tmp/bad.csv"
    check_bad "line 1: missing column 'm22' (the matrix needs all of its columns)"
    printf '%s\n%s\n%s\n' "$header" "$identity" "0,0,0,1,0,0,0,x1,0,0,0,1" >"$tmp/bad.csv"
    check_bad "line 3, column 8: not a number (m11): 'x1'"
    # In JSON the document is closed all the same: an "error" in place of the summary.
    run 2 validate "$tmp/bad.csv" --format json
    $py -c 'import json, sys
d = json.load(open(sys.argv[1]))
assert d["error"] == {"line": 3, "column": 8, "message": "not a number (m11): '"'"'x1'"'"'"}, d
assert "summary" not in d and d["failures"] == [], d' "$tmp/out" || fail "validate --format json on bad input: $(cat "$tmp/out")"
    printf '%s\n%s\n' "$header" "0,0,0,1,0,0,0,1,0,0,0,NaN" >"$tmp/bad.csv"
    check_bad "line 2, column 12: NaN or infinity is not a value (m22)"
    printf '%s\n%s\n' "$header" "0,0,inf,1,0,0,0,1,0,0,0,1" >"$tmp/bad.csv"
    check_bad "line 2, column 3: NaN or infinity is not a value (bank)"
    printf '%s\n%s\n%s\n' "$header" "$identity" "0,0,0,1,0,0,0,1,0,0,0,1,0" >"$tmp/bad.csv"
    check_bad "line 3: wrong number of fields: 13 fields, expected 12"
    printf '%s\n%s\n%s' "$header" "$identity" "0,0,0,1,0,0,0,1" >"$tmp/bad.csv"
    check_bad "line 3: truncated last line: 8 fields, expected 12 (the file ends without a newline)"
    printf '%s\n%s\n\n%s\n' "$header" "$identity" "$identity" >"$tmp/bad.csv"
    check_bad "line 3: empty line (expected 12 fields)"
    printf '{"heading": 0, "attitude": 0, "bank": 0, "qw": 1, "qx": 0, "qy": 0, "qz": 0}\n{"heading": 0, "attitude": 0, "bank": 0, "qw": 1, "qx": 0, "qy": 0, "qz": 0' >"$tmp/bad.csv"
    check_bad "line 2, column 76: truncated last line: expected ',' or '}' (the file ends without a newline)"
    run 2 validate "$tmp/missing.csv"; err_is "rotproof validate: $tmp/missing.csv: cannot open '$tmp/missing.csv': No such file or directory"
    run 2 validate; run 2 validate "$tmp/bad.csv" --tolerance -1; run 2 validate "$tmp/bad.csv" --angles grad
    [ ! -s "$tmp/out" ] || fail "a usage error wrote to stdout"
    ;;
  accepted-input)
    # CRLF, a byte-order mark, -0, exponents, quoted fields, spaces around fields; no final newline.
    printf '\xEF\xBB\xBF"heading", attitude ,bank,m00,m01,m02,m10,m11,m12,m20,m21,m22\r\n' >"$tmp/ok.csv"
    printf -- '-0,0,90, 1 ,"0",0,0,6.1232339957367660e-17,-1,0,1,"6.1232339957367660e-17"\r\n' >>"$tmp/ok.csv"
    printf -- '+0,-0.0,0e0,1E0,0,0,0,1,0,0,0,1' >>"$tmp/ok.csv"
    run 0 validate "$tmp/ok.csv"
    out_has "rows: 2, passed: 2, failed: 0"
    ;;
  tolerance)
    # One tolerance: entries rounded to D significant digits are within 5 10^-D of the truth,
    # so they pass at any tolerance above that (orthogonality and determinant included) and
    # fail below it, each failing row explained as rounded output.
    "$bin" vectors --step 15 --random 200 >"$tmp/v.csv"
    for digits in 9 8 7; do
      $py - "$tmp/v.csv" "$tmp/r$digits.csv" "$digits" <<'PY'
import sys
rows = open(sys.argv[1]).read().splitlines()
fmt = "%." + sys.argv[3] + "g"
with open(sys.argv[2], "w") as out:
    out.write(rows[0] + "\n")
    for r in rows[1:]:
        f = r.split(",")
        out.write(",".join(f[:3] + [fmt % float(x) for x in f[3:]]) + "\n")
PY
    done
    run 0 validate "$tmp/r9.csv"  # within 5e-10 of the truth: passes at 1e-9
    out_has "rows: 14024, passed: 14024, failed: 0"
    run 0 validate "$tmp/r7.csv" --tolerance 1e-7
    out_has "rows: 14024, passed: 14024, failed: 0"
    run 1 validate "$tmp/r7.csv" --tolerance 2e-8 --format json
    $py - "$tmp/out" <<'PY' || fail "rounded rows are not all explained as rounded output"
import json, sys
d = json.load(open(sys.argv[1]))
failing = {f["line"] for f in d["failures"]}
assert len(failing) > 1000, len(failing)
unexplained = {f["line"] for f in d["failures"] if f["causes"] != ["rounded-output"]}
assert not unexplained, sorted(unexplained)[:10]
assert "7 significant digits" in d["failures"][0]["cause"], d["failures"][0]["cause"]
assert [c["id"] for c in d["causes"]] == ["rounded-output"], d["causes"]
assert d["unexplained"]["rows"] == 0, d["unexplained"]
PY
    run 1 validate "$tmp/r8.csv"
    out_has "rounded output: every value is the true one rounded to 8 significant digits"
    out_has "more failing rows not shown"
    [ "$(grep -c ': FAIL ' "$tmp/out")" -le 40 ] || fail "more than 10 rows listed: $(grep -c ': FAIL ' "$tmp/out") lines"
    ;;
  canonical)
    printf '%s\n%s\n%s\n' "$header" "270,0,0,0,0,-1,0,1,0,1,0,0" "0,90,30,0,-0.86602540378443865,0.5,1,0,0,0,0.5,0.86602540378443865" >"$tmp/c.csv"
    run 0 validate "$tmp/c.csv"
    out_has "line 2: note: heading 270 is outside the canonical range (-180, 180]"
    out_has "line 3: note: bank 30 at a singularity (attitude 90): another choice of the free angle (canonical: bank 0)"
    ;;
  canonical-strict)
    printf '%s\n%s\n%s\n' "$header" "270,0,0,0,0,-1,0,1,0,1,0,0" "0,90,30,0,-0.86602540378443865,0.5,1,0,0,0,0.5,0.86602540378443865" >"$tmp/c.csv"
    [ "$(failing_lines "$tmp/c.csv" --canonical)" = "2 3" ] || fail "--canonical: failing lines $(failing_lines "$tmp/c.csv" --canonical)"
    run 1 validate --canonical "$tmp/c.csv"
    out_has "line 2: FAIL canonical-range heading"
    out_has "line 3: FAIL free-angle bank"
    grep -q "likely cause" "$tmp/out" && fail "a cause line for rows failing only --canonical: $(cat "$tmp/out")"
    grep -q "no known cause" "$tmp/out" && fail "rows failing only --canonical counted as unexplained"
    ;;
  homogeneous)
    # A three.js / glm style 4x4 with a translation: the rotation block is checked.
    h4="heading,attitude,bank,m00,m01,m02,m03,m10,m11,m12,m13,m20,m21,m22,m23,m30,m31,m32,m33"
    printf '%s\n%s\n%s\n' "$h4" "90,0,0,0,0,1,5,0,1,0,6,-1,0,0,7,0,0,0,1" "90,0,0,0,0,1,5,0,1,0,6,-1,0,0,7,0,0,1,1" >"$tmp/h.csv"
    run 1 validate "$tmp/h.csv"
    out_has "line 3: FAIL matrix-bottom-row m32: expected 0, found 1, error 1"
    out_has "translation column (m03 m13 m23) non-zero in 2 rows (reported, not judged)"
    [ "$(failing_lines "$tmp/h.csv")" = "3" ] || fail "failing lines $(failing_lines "$tmp/h.csv")"
    ;;
  radians)
    printf '%s\n%s\n' "$header" "0,0,1.5707963267948966,1,0,0,0,6.123233995736766e-17,-1,0,1,6.123233995736766e-17" >"$tmp/r.csv"
    run 0 validate --angles rad "$tmp/r.csv"
    run 1 validate "$tmp/r.csv"
    out_has "likely cause: degrees read as radians: the matrix is that of the angles taken in radians (if the file's angles are radians, pass --angles rad)"
    ;;
  detect)
    "$bin" vectors --convention extrinsic-xyz --random 100 | sed '1s/^roll,pitch,yaw/a1,a2,a3/' >"$tmp/d.csv"
    run 0 detect "$tmp/d.csv"
    out_has "extrinsic-XYZ, degrees: R = Rz(yaw) Ry(pitch) Rx(roll) with (a1, a2, a3) as (roll, pitch, yaw)"
    out_has "also called: roll-pitch-yaw, rpy, xyz, sxyz"
    last_line_is "1 of 96 candidates (24 conventions, active or passive, degrees or radians) fit all 164 rows"
    "$bin" vectors --convention YZX --passive --random 100 >"$tmp/p.csv"
    $py - "$tmp/p.csv" "$tmp/rad.csv" <<'PY'
import math, sys
rows = open(sys.argv[1]).read().splitlines()
with open(sys.argv[2], "w") as out:
    out.write("yaw,pitch,roll" + rows[0][len("heading,attitude,bank"):] + "\n")
    for r in rows[1:]:
        f = r.split(",")
        out.write(",".join([repr(math.radians(float(x))) for x in f[:3]] + f[3:]) + "\n")
PY
    run 0 detect "$tmp/rad.csv"
    out_has "intrinsic-YZX, passive, radians"
    last_line_is "1 of 96 candidates (24 conventions, active or passive, degrees or radians) fit all 164 rows"
    printf '%s\n%s\n' "$header" "10,20,30,0,0,1,0,1,0,-1,0,0" >"$tmp/none.csv"
    run 1 detect "$tmp/none.csv"
    last_line_is "0 of 96 candidates (24 conventions, active or passive, degrees or radians) fit all 1 rows"
    printf 'a,b,m00\n1,2,3\n' >"$tmp/bad.csv"
    run 2 detect "$tmp/bad.csv"
    ;;
  angle-columns)
    # Angle columns that do not carry the convention's names: by position (with a note), or named.
    "$bin" vectors --random 20 >"$tmp/v.csv"
    for names in a1,a2,a3 alpha,beta,gamma x,y,z; do
      sed "1s/^heading,attitude,bank/$names/" "$tmp/v.csv" >"$tmp/p.csv"
      run 0 validate "$tmp/p.csv"
      out_has "note: angle columns taken by position: ${names//,/, } as heading, attitude, bank"
      out_has "rows: 84, passed: 84, failed: 0"
      run 0 validate --format json "$tmp/p.csv"
      $py -c 'import json,sys; d=json.load(open(sys.argv[1])); n=d["notes"][0]; assert n["line"]==1 and "by position" in n["note"], n' "$tmp/out" ||
        fail "the JSON notes lack the by-position note"
    done
    # Named explicitly, in another order than the file's: bank,attitude,heading columns as z,y,x.
    $py - "$tmp/v.csv" "$tmp/named.csv" <<'PY'
import sys
rows = [r.split(",") for r in open(sys.argv[1]).read().splitlines()]
with open(sys.argv[2], "w") as out:
    for i, f in enumerate(rows):
        head = ["z", "y", "x"] if i == 0 else [f[2], f[1], f[0]]
        out.write(",".join(head + f[3:]) + "\n")
PY
    run 1 validate "$tmp/named.csv"  # by position: z, y, x read as heading, attitude, bank
    run 0 validate --angle-columns x,y,z "$tmp/named.csv"
    out_has "rows: 84, passed: 84, failed: 0"
    grep -q "by position" "$tmp/out" && fail "a by-position note for named columns"
    run 2 validate --angle-columns x,y "$tmp/named.csv"
    # Ambiguous: four columns of no known role.
    sed '1s/^heading,attitude,bank,m00/a,b,c,d/' "$tmp/v.csv" >"$tmp/amb.csv"
    run 2 validate "$tmp/amb.csv"
    grep -q "line 1, column 1: unknown column 'a' (.*4 columns have no known name, so the three angles cannot be taken by position; --angle-columns A,B,C names them)" "$tmp/err" || fail "ambiguous: $(cat "$tmp/err")"
    ;;
  stress)
    # The stress families validate clean as rotproof writes them, carry their family, and a
    # decoder that forces the third angle to 0 near the pole fails exactly there, family by family.
    run 0 vectors --stress --convention ZYX -o "$tmp/s.csv"
    [ "$(head -1 "$tmp/s.csv")" = "family,yaw,pitch,roll,m00,m01,m02,m10,m11,m12,m20,m21,m22,qw,qx,qy,qz,axis_x,axis_y,axis_z,angle" ] ||
      fail "header: $(head -1 "$tmp/s.csv")"
    run 0 validate --convention ZYX "$tmp/s.csv"
    out_has "rows: 175, passed: 175, failed: 0"
    # Half turns: quaternion w = 0 and the axis-angle at 180 with its first non-zero axis component positive.
    $py - "$tmp/s.csv" <<'PY' || fail "the half-turn rows are not what they should be"
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["family"] == "half-turn"]
assert len(rows) == 13, len(rows)
exact = 0
for r in rows:
    assert abs(float(r["qw"])) < 1e-15 and abs(float(r["angle"]) - 180) < 1e-12, r
    if float(r["qw"]) != 0:
        continue  # off the lattice: a half turn to within rounding, its sign set by w's residue
    exact += 1
    first = next(float(r[k]) for k in ("axis_x", "axis_y", "axis_z") if abs(float(r[k])) > 1e-12)
    assert first > 0, r
assert exact >= 9, exact
PY
    run 0 vectors --stress --format jsonl -o "$tmp/s.jsonl"
    head -1 "$tmp/s.jsonl" | grep -q '^{"family": "grid", "heading": 0' || fail "jsonl: $(head -1 "$tmp/s.jsonl")"
    run 0 validate "$tmp/s.jsonl"
    $py - "$tmp/s.csv" "$tmp/forced.csv" <<'PY'
import math, sys
# A three.js-style decoder for intrinsic Z-Y-X: |m20| > 1 - 1e-7 counts as the pole, where roll is 0.
rows = [r.split(",") for r in open(sys.argv[1]).read().splitlines()]
with open(sys.argv[2], "w") as out:
    out.write(",".join(rows[0][:13]) + "\n")
    for f in rows[1:]:
        m = [float(x) for x in f[4:13]]
        pitch = math.asin(max(-1.0, min(1.0, -m[6])))
        if abs(m[6]) < 1 - 1e-7:
            yaw, roll = math.atan2(m[3], m[0]), math.atan2(m[7], m[8])
        else:
            yaw, roll = math.atan2(-m[1], m[4]), 0.0
        out.write(",".join([f[0]] + [repr(math.degrees(a)) for a in (yaw, pitch, roll)] + f[4:13]) + "\n")
PY
    run 1 validate --convention ZYX --format json "$tmp/forced.csv"
    $py - "$tmp/out" <<'PY' || fail "the forced decoder's failures are not what they should be"
import json, sys
d = json.load(open(sys.argv[1]))
fams = {f["family"]: (f["rows"], f["failed"]) for f in d["families"]}
for k in range(2, 8):
    assert fams[f"near-pole-1e-{k}"] == (6, 6), (k, fams)
for name in ("near-pole-1e-1", "near-pole-1e-8", "near-pole-1e-9", "pole", "grid", "half-turn", "signed-permutation"):
    assert fams[name][1] == 0, (name, fams)
ids = {c["id"]: c["rows"] for c in d["causes"]}
# At 1e-7 degrees the pole entry rounds to 1: asin then gives the pole itself, which is lost
# precision where the zero third angle does no harm, and a snap where it does.
assert set(ids) <= {"free-angle-forced-to-zero", "pole-snapped", "precision-lost-at-pole"} and sum(ids.values()) == 36, ids
assert ids["free-angle-forced-to-zero"] == 30, ids
assert d["unexplained"]["rows"] == 0, d["unexplained"]
PY
    run 1 validate --convention ZYX "$tmp/forced.csv"
    out_has "failing rows by family: near-pole-1e-2 6 of 6, near-pole-1e-3 6 of 6"
    out_has "rows: the third angle forced to 0 near, not at, the pole;"
    out_has "... 26 more failing rows not shown"
    run 1 validate --convention ZYX --show all "$tmp/forced.csv"
    [ "$(grep -c 'likely cause' "$tmp/out")" -eq 36 ] || fail "--show all lists $(grep -c 'likely cause' "$tmp/out") rows"
    run 2 validate --show some "$tmp/forced.csv"
    ;;
  progress)
    # On a terminal (script gives one) the bar shows MB, rate and time left, and is cleared
    # before any line of output, so that no output line starts with the bar's text.
    command -v script >/dev/null || fail "script (util-linux) is needed for the terminal test"
    "$bin" vectors --step 15 >"$tmp/v.csv"
    { cat "$tmp/v.csv"; for _ in $(seq 40); do tail -n +2 "$tmp/v.csv"; done; } >"$tmp/big.csv"
    sed -n '2,200p' "$tmp/v.csv" | sed 's/^0,0,0,1/0,0,0,-1/' | head -3 >>"$tmp/big.csv"  # three failing rows at the end
    [ "$(stat -c %s "$tmp/big.csv")" -gt $((64 << 20)) ] || fail "the input is too small for a progress bar"
    script -qec "$bin validate --threads 2 $tmp/big.csv" /dev/null >"$tmp/tty" 2>&1
    grep -q 'MB/s' "$tmp/tty" || fail "no rate on the bar: $(tail -c 300 "$tmp/tty" | od -c | head)"
    grep -q ' s left' "$tmp/tty" || fail "no time left on the bar"
    tr '\r' '\n' <"$tmp/tty" | grep -a 'rotproof: \[' | grep -qa 'line \|rows: ' && fail "a line of output was written onto the bar"
    tr '\r' '\n' <"$tmp/tty" | grep -a '^line [0-9]*: FAIL' >/dev/null || fail "no failure line on the terminal"
    "$bin" validate "$tmp/big.csv" >"$tmp/plain" 2>&1
    grep -q 'rotproof: \[' "$tmp/plain" && fail "a bar without a terminal"
    ;;
  *)
    fail "unknown test case"
    ;;
esac
echo "PASS [$case_name]"
