#!/usr/bin/env bash
# CLI tests of convert: output, exit codes, refusals, parse errors with columns, JSON.
# convert_cli_test.sh ROTPROOF CASE; each CASE is one CTest test and fails with a message saying why.
source "$(dirname "$0")/../cli/case_lib.sh" "$@"
out_lacks() { ! grep -qF -- "$1" "$tmp/out" || fail "stdout has '$1'"; }
# json_is EXPRESSION EXPECTED: a Python expression on the JSON document d in $tmp/out.
json_is() {
  local got
  got=$($py -c 'import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))' "$tmp/out" "$1") || fail "bad JSON or expression $1"
  [ "$got" = "$2" ] || fail "$1 is '$got', expected '$2'"
}

case "$case_name" in
  help)
    run 0 --help
    out_has "convert"
    run 0 convert --help
    out_has "--euler"; out_has "--matrix"; out_has "--quaternion"; out_has "--axis-angle"; out_has "--rotvec"
    out_has "--column-major"; out_has "--scalar-last"; out_has "--tolerance"; out_has "--to"; out_has "{text,json,csv,jsonl}"
    out_has "--from euler:CONVENTION"; out_has "Batch mode (--from euler:CONVENTION|quaternion|matrix --to LIST FILE)"; out_has "input FILE"
    out_has "Exit status: 0 success, 2 bad command line or input"
    ;;
  exact-euler)
    run 0 convert --euler 0,45,0 --convention XYZ
    out_has "(sqrt(2)/2 (0.70710678118654752), 0, sqrt(2)/2 (0.70710678118654752))"
    out_has "quaternion (w, x, y, z): (sqrt(2 + sqrt(2))/2 (0.92387953251128676), 0, "
    out_has "axis-angle: axis (0, 1, 0), angle 45 degrees"
    out_has "rotation vector (degrees): (0, 45, 0)"
    out_has "  intrinsic-XYZ (XYZ, rxyz, 1-2-3; three.js Euler order 'XYZ', Eigen eulerAngles(0, 1, 2), glm eulerAngleXYZ): (0, 45, 0)"
    out_has "  intrinsic-XYZ, passive (XYZ, rxyz, 1-2-3; three.js Euler order 'XYZ', Eigen eulerAngles(0, 1, 2), glm eulerAngleXYZ): (0, -45, 0)"
    out_has "  intrinsic-YZX (heading-attitude-bank, baker, YZX, ryzx, 2-3-1; three.js Euler order 'YZX', Eigen eulerAngles(1, 2, 0), glm eulerAngleYZX): (45, 0, 0)"
    [ "$(grep -c '^  [a-z]*-[A-Z]*.*): (' "$tmp/out")" = 48 ] || fail "not 48 conventions: $(cat "$tmp/out")"
    out_lacks "note:"
    ;;
  singular)
    run 0 convert --euler 30,90,0
    out_has "  intrinsic-YZX (heading-attitude-bank, baker, YZX, ryzx, 2-3-1; three.js Euler order 'YZX', Eigen eulerAngles(1, 2, 0), glm eulerAngleYZX): (30, 90, 0)  SINGULAR: any (heading, 90, bank) with heading + bank = 30"
    out_lacks "  intrinsic-XYZ (XYZ, rxyz, 1-2-3): (0, 30, 90)  SINGULAR"
    # Off the lattice, the same rotation: singular too, the family's value a decimal that is exactly 30.
    run 0 convert --euler 12.5,90,17.5 --to euler:YZX
    out_has "(30, 90, 0)  SINGULAR: any (heading, 90, bank) with heading + bank = 30"
    ;;
  json)
    run 0 convert --euler 30,90,0 --format json
    json_is 'd["matrix"][0][1]' "-sqrt(3)/2"
    json_is 'd["matrix_decimal"][0][1]' "-0.86602540378443865"
    json_is 'd["quaternion"]["w"]' "(1 + sqrt(3))/4"
    json_is 'd["quaternion_scalar_last"][3]' "(1 + sqrt(3))/4"
    json_is 'd["singular"]' "True"
    json_is 'len(d["conventions"])' "48"
    json_is '[c for c in d["conventions"] if c["id"] == "intrinsic-YZX" and not c["passive"]][0]["family"]' "any (heading, 90, bank) with heading + bank = 30"
    json_is '[c for c in d["conventions"] if c["id"] == "intrinsic-YZX" and not c["passive"]][0]["aliases"]' "['heading-attitude-bank', 'baker', 'YZX', 'ryzx', '2-3-1']"
    json_is '[c for c in d["conventions"] if c["id"] == "intrinsic-XYZ" and not c["passive"]][0]["family"]' "None"
    json_is 'sorted(d["conventions"][0].keys())' "['aliases', 'angles', 'angles_decimal', 'family', 'id', 'libraries', 'passive', 'singular']"
    ;;
  to)
    run 0 convert --euler 30,90,0 --to quaternion,euler:ZYX
    out_has "quaternion (w, x, y, z)"; out_has "intrinsic-ZYX (yaw-pitch-roll"; out_has "intrinsic-ZYX, passive"
    out_lacks "matrix"; out_lacks "axis-angle"; out_lacks "intrinsic-XYZ"
    run 2 convert --euler 1,2,3 --to matrix,banana
    err_has "unknown part 'banana'"
    run 2 convert --euler 1,2,3 --to euler:QQQ
    err_has "unknown convention 'QQQ'"
    ;;
  radians)
    run 0 convert --euler pi/6,-pi/2,0 --angles rad --convention ZYX --to euler:ZYX,axis-angle
    out_has "intrinsic-ZYX (yaw-pitch-roll, aerospace, ZYX, rzyx, 3-2-1; three.js Euler order 'ZYX', Eigen eulerAngles(2, 1, 0), glm eulerAngleZYX): (pi/6 (0.52359877559829887), -pi/2 (-1.5707963267948966), 0)  SINGULAR: any (yaw, -pi/2, roll) with yaw"
    run 2 convert --euler pi/6,0,0
    err_has "pi is allowed in radians only"
    ;;
  refuse-det)
    run 2 convert --matrix 1,0,0,0,1,0,0,0,-1
    err_has "the matrix is not a rotation within the tolerance 1e-09"
    err_has "det"; err_has "likely cause: a reflection"
    [ ! -s "$tmp/out" ] || fail "a refusal printed output: $(cat "$tmp/out")"
    ;;
  refuse-scale)
    run 2 convert --matrix 2,0,0,0,2,0,0,0,2
    err_has "not a rotation"; err_has "scale"
    # Within a raised tolerance a rounded print is accepted, with a note.
    run 0 convert --matrix 1.0000001,0,0,0,1,0,0,0,1 --tolerance 1e-6 --to matrix
    out_has "note: the matrix is not exactly a rotation"
    ;;
  refuse-quaternion)
    run 2 convert --quaternion 1,1,0,0
    err_has "the quaternion is not a rotation"; err_has "not normalised"
    run 2 convert --quaternion 0,0,0,0
    err_has "the quaternion is not a rotation"
    ;;
  parse-error)
    run 2 convert --euler 30,4x,0
    err_has "--euler '30,4x,0': value 2, column 5: unexpected 'x'"
    grep -qF -- "              ^" "$tmp/err" || fail "no caret under column 5: $(cat "$tmp/err")"
    run 2 convert --matrix 1,0,0,0,1,0,0,0
    err_has "expected 9 comma-separated values, got 8"
    run 2 convert --quaternion "sqrt(-1),0,0,0"
    err_has "sqrt of a negative number"
    run 2 convert --axis-angle 0,0,0,30
    err_has "needs a non-zero axis"
    ;;
  one-input)
    run 2 convert
    run 2 convert --euler 1,2,3 --quaternion 1,0,0,0
    run 2 convert --euler 1,2,3 --convention nope
    # Options of another input kind are refused, not ignored.
    run 2 convert --quaternion 1,0,0,0 --passive
    run 2 convert --matrix 1,0,0,0,1,0,0,0,1 --scalar-last
    run 2 convert --quaternion 1,0,0,0 --column-major
    run 0 convert --quaternion 1,0,0,0 --scalar-last --to axis-angle
    ;;
  rounded-threejs)
    # three.js Quaternion (x, y, z, w) of 45 degrees about y, as JavaScript prints its doubles.
    run 0 convert --quaternion 0,0.3826834323650898,0,0.9238795325112867 --scalar-last
    out_has "note: this is 45 degrees about y, rounded"
    out_has "exact values of 45 degrees about y, the lattice rotation the input rounds:"
    out_has "  axis-angle: axis (0, 1, 0), angle 45 degrees"
    # The input itself is converted as written: its decimals, not the lattice's.
    out_has "axis-angle: axis (0, 1, 0), angle 45.000000000000005 degrees"
    # Beyond 1e-12 from the lattice: no such claim.
    run 0 convert --quaternion 0,0.38268,0,0.92388 --scalar-last --tolerance 1e-4
    out_lacks "rounded"
    ;;
  flight-log)
    run 0 convert --euler 30,10,5 --convention 3-2-1 --to euler:ZYX,euler:YXZ,quaternion
    out_has "intrinsic-ZYX (yaw-pitch-roll, aerospace, ZYX, rzyx, 3-2-1; three.js Euler order 'ZYX', Eigen eulerAngles(2, 1, 0), glm eulerAngleZYX): (30, 10, 5)"
    out_has "quaternion (w, x, y, z): (0.96231828515262302, 0.01943666733615946, 0.095352424550506408, 0.25391661851111356)"
    ;;
  output-file)
    run 0 convert --euler 0,0,0 --format json -o "$tmp/c.json"
    [ ! -s "$tmp/out" ] || fail "-o also wrote stdout"
    cp "$tmp/c.json" "$tmp/out"
    json_is 'd["angle"]' "0"
    json_is 'd["axis"]' "['1', '0', '0']"
    run 3 convert --euler 0,0,0 -o /nonexistent-dir/x.json
    ;;
  closed-form)
    # Off the lattice, an exact matrix's angles are atan2/asin/acos of exact entries: each must
    # evaluate to its correctly rounded decimal (and a wrong form would not).
    for input in "--matrix 1,0,0,0,3/5,-4/5,0,4/5,3/5" "--euler 30,-45,150 --convention ZYX" "--euler 15,75,-105 --convention zxz --passive"; do
      # shellcheck disable=SC2086
      run 0 convert $input --format json
      $py - "$tmp/out" <<'PY' || fail "a closed form disagrees with its decimal for $input"
import json, math, sys
from math import sqrt, atan2, asin, acos, pi
d = json.load(open(sys.argv[1]))
forms = 0
for c in d["conventions"]:
    for exact, decimal in zip(c["angles"], c["angles_decimal"]):
        value = eval(exact)
        if abs(value - float(decimal)) > 1e-12 * max(1.0, abs(value)):
            sys.exit(f"{c['id']} passive={c['passive']}: {exact} = {value!r}, decimal {decimal}")
        forms += "atan2" in exact or "asin" in exact or "acos" in exact
if forms == 0:
    sys.exit("no closed form at all")
PY
    done
    ;;
  batch-csv)
    # Lattice rows (the exact path) and off-lattice rows (double-double), each equal to what the
    # one-rotation mode prints for the same angles.
    printf 'heading,attitude,bank\n30,45,60\n0,90,0\n12.5,-33.25,170.125\n-180,0,180\n' >"$tmp/in.csv"
    run 0 convert --from euler:heading-attitude-bank --to quaternion,euler:ZYX,euler:XYZ:passive "$tmp/in.csv"
    [ "$(head -1 "$tmp/out")" = "qw,qx,qy,qz,yaw,pitch,roll,alpha,beta,gamma" ] || fail "header: $(head -1 "$tmp/out")"
    [ "$(wc -l <"$tmp/out")" -eq 5 ] || fail "expected 4 rows: $(cat "$tmp/out")"
    cp "$tmp/out" "$tmp/batch.csv"
    line=2
    for angles in 30,45,60 0,90,0 12.5,-33.25,170.125 -180,0,180; do
      run 0 convert "--euler=$angles" --format json --to quaternion,euler:ZYX,euler:XYZ
      want=$($py -c '
import json, sys
d = json.load(open(sys.argv[1]))
q = [d["quaternion_decimal"][k] for k in "wxyz"]
e = {(c["id"], c["passive"]): c["angles_decimal"] for c in d["conventions"]}
print(",".join(q + e[("intrinsic-ZYX", False)] + e[("intrinsic-XYZ", True)]))' "$tmp/out")
      got=$(sed -n "${line}p" "$tmp/batch.csv")
      [ "$got" = "$want" ] || fail "row $angles: batch '$got', one-rotation mode '$want'"
      line=$((line + 1))
    done
    ;;
  batch-jsonl)
    # JSON Lines in (the readers validate uses), JSON Lines out by default; radians; stdin.
    printf '{"yaw": 0.5, "pitch": -0.25, "roll": 3}\n{"yaw": 0, "pitch": 0, "roll": 0}\n' >"$tmp/in.jsonl"
    "$bin" convert --from euler:3-2-1 --angles rad --to rotvec,axis-angle - <"$tmp/in.jsonl" >"$tmp/out" 2>"$tmp/err" ||
      fail "stdin run failed: $(cat "$tmp/err")"
    $py - "$tmp/out" <<'PY' || fail "JSON Lines output wrong: $(cat "$tmp/out")"
import json, sys
rows = [json.loads(line) for line in open(sys.argv[1])]
assert len(rows) == 2, rows
assert list(rows[0]) == ["rotvec_x", "rotvec_y", "rotvec_z", "axis_x", "axis_y", "axis_z", "angle"], list(rows[0])
assert rows[1] == {"rotvec_x": 0, "rotvec_y": 0, "rotvec_z": 0, "axis_x": 1, "axis_y": 0, "axis_z": 0, "angle": 0}, rows[1]
PY
    run 0 convert --from euler:ZYX --to quaternion --format csv "$tmp/in.jsonl"
    out_has "qw,qx,qy,qz"
    ;;
  batch-errors)
    printf 'heading,attitude,bank\n30,45,60\n30,4x,60\n' >"$tmp/bad.csv"
    run 2 convert --from euler:YZX --to quaternion "$tmp/bad.csv" -o "$tmp/out.csv"
    err_has "bad.csv: line 3, column 2"
    [ ! -e "$tmp/out.csv" ] || fail "a rejected input left an output file"
    run 2 convert --from euler:YZX --to quaternion "$tmp/bad.csv"
    [ ! -s "$tmp/out" ] || fail "a file rejected in its first block wrote to stdout: $(cat "$tmp/out")"
    printf 'w,x,y,z\n1,0,0,0\n' >"$tmp/quat.csv"
    run 2 convert --from euler:YZX --to quaternion "$tmp/quat.csv"
    err_has "line 1"
    run 2 convert --from euler:nope --to quaternion "$tmp/bad.csv"
    err_has "unknown convention"
    run 2 convert --from rotvec --to quaternion "$tmp/bad.csv"
    err_has "expected euler:CONVENTION, quaternion or matrix"
    run 2 convert --from quaternion --to quaternion "$tmp/bad.csv"
    err_has "no quaternion columns: expected qw, qx, qy, qz"
    run 2 convert --from euler:YZX --to euler "$tmp/bad.csv"
    err_has "unknown part 'euler' for batch mode"
    run 2 convert --from euler:YZX --to quaternion,quaternion-xyzw "$tmp/bad.csv"
    err_has "column 'qx'"
    run 2 convert --from euler:YZX "$tmp/bad.csv"
    err_has "needs the columns to write"
    run 2 convert --from euler:YZX --to quaternion
    run 2 convert --euler 1,2,3 --format csv
    run 2 convert --from euler:YZX --to quaternion --format text "$tmp/bad.csv"
    run 2 convert --from euler:YZX --to quaternion "$tmp/missing.csv"
    err_has "missing.csv"
    ;;
  batch-quaternion)
    # Quaternions in (as scipy or three.js write them, doubles), angles out; a matrix round trip;
    # a row that is no rotation stops the run with its line and convert's reason.
    printf 'qw,qx,qy,qz\n1,0,0,0\n0.5,0.5,0.5,0.5\n0.9238795325112867,0,0.3826834323650898,0\n' >"$tmp/q.csv"
    run 0 convert --from quaternion --to euler:ZYX,matrix "$tmp/q.csv"
    [ "$(sed -n 2p "$tmp/out")" = "0,0,0,1,0,0,0,1,0,0,0,1" ] || fail "identity row: $(sed -n 2p "$tmp/out")"
    [ "$(sed -n 3p "$tmp/out" | cut -d, -f1-3)" = "90,0,90" ] || fail "(1/2, 1/2, 1/2, 1/2) row: $(sed -n 3p "$tmp/out")"
    cp "$tmp/out" "$tmp/m.csv"
    run 0 convert --from matrix --to quaternion "$tmp/m.csv"
    [ "$(sed -n 3p "$tmp/out")" = "0.5,0.5,0.5,0.5" ] || fail "matrix back to the quaternion: $(sed -n 3p "$tmp/out")"
    printf 'qw,qx,qy,qz\n1,0,0,0\n0.9,0.1,0,0\n' >"$tmp/bad.csv"
    run 2 convert --from quaternion --to euler:ZYX "$tmp/bad.csv" -o "$tmp/o.csv"
    err_has "bad.csv: line 3: the quaternion is not a rotation within the tolerance 1e-09"
    err_has "likely cause: a quaternion scaled by"
    [ ! -e "$tmp/o.csv" ] || fail "a refused row left an output file"
    run 0 convert --from quaternion --to euler:ZYX --tolerance 0.1 "$tmp/bad.csv"
    run 2 convert --from quaternion --passive --to euler:ZYX "$tmp/q.csv"
    err_has "--passive goes with --from euler:CONVENTION"
    run 2 convert --from matrix --to quaternion "$tmp/q.csv"
    err_has "no matrix columns"
    ;;
  *) fail "unknown case $case_name" ;;
esac
echo "ok [$case_name]"
