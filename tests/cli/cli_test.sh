#!/usr/bin/env bash
# CLI tests: exit codes, help and version text, bad arguments, output files.
# cli_test.sh ROTPROOF CASE; each CASE is one CTest test and fails with a message saying why.
source "$(dirname "$0")/case_lib.sh" "$@"
# child_of PID: a child process of PID (from /proc, so that no procps is needed), or nothing.
child_of() {
  local stat pid comm state ppid
  for stat in /proc/[0-9]*/stat; do
    read -r pid comm state ppid _ <"$stat" 2>/dev/null || continue
    [ "$ppid" = "$1" ] && { echo "$pid"; return; }
  done
}
# The number of theorems, from prove's JSON (so that adding a theorem changes no test).
theorem_count() {
  "$bin" prove --format json | python3 -c 'import json, sys; print(len(json.load(sys.stdin)["theorems"]))'
}


case "$case_name" in
  help)
    run 0 --help
    out_has "prove"; out_has "table"; out_has "Exit status: 0 success"
    run 0 prove --help
    out_has "closed-form"; out_has "encodings"; out_has "--format"; out_has "Exit status"
    run 0 table --help
    out_has "{md,json,csv,tex}"; out_has "-o,--output FILE"
    ;;
  version)
    run 0 --version
    grep -qE '^rotproof [0-9]+\.[0-9]+\.[0-9]+$' "$tmp/out" || fail "version line: $(cat "$tmp/out")"
    ;;
  usage-errors)
    run 2; err_has "a subcommand is required"
    run 2 frobnicate; err_has "frobnicate"
    run 2 table --bogus; err_has "--bogus"
    run 2 table --format xml; err_has "xml"
    run 2 prove no-such-theorem; err_has "no-such-theorem"
    run 2 prove --format; err_has "format"
    [ ! -s "$tmp/out" ] || fail "a usage error wrote to stdout"
    ;;
  prove-all)
    n=$(theorem_count)
    run 0 prove
    [ "$(grep -c "^theorem: " "$tmp/out")" -eq "$n" ] || fail "expected $n certificates"
    [ "$(tail -n 1 "$tmp/out")" = "$n theorems: $n proven, 0 refuted, 0 undecided" ] || fail "summary: $(tail -n 1 "$tmp/out")"
    ! grep -q 'verdict: refuted' "$tmp/out" || fail "a theorem was refuted"
    ;;
  prove-one)
    run 0 prove gimbal-lock
    out_has "theorem: gimbal-lock"
    ! grep -q 'theorem: grid' "$tmp/out" || fail "prove NAME ran other theorems"
    [ "$(tail -n 1 "$tmp/out")" = "1 theorem: 1 proven, 0 refuted, 0 undecided" ] || fail "summary: $(tail -n 1 "$tmp/out")"
    ;;
  prove-json)
    run 0 prove --format json
    python3 - "$tmp/out" <<'PY' || fail "prove JSON is not what it should be"
import json, sys
doc = json.load(open(sys.argv[1]))
assert [t["verdict"] for t in doc["theorems"]] == ["proven"] * 9, doc["summary"]
assert doc["summary"] == {"theorems": 9, "proven": 9, "refuted": 0, "undecided": 0}, doc["summary"]
PY
    ;;
  table-json)
    run 0 table --format json
    python3 - "$tmp/out" <<'PY' || fail "table JSON is not what it should be"
import json, sys
doc = json.load(open(sys.argv[1]))
assert list(doc) == ["convention", "step", "combinations", "distinct", "orientations", "classes", "composition"], list(doc)
assert [c["size"] for c in doc["classes"]] == [1, 6, 3, 8, 6]
assert doc["distinct"] == 24 and doc["combinations"] == 64 and len(doc["orientations"]) == 24
o = doc["orientations"][0]
assert list(o) == ["index", "angles", "matrix", "quaternion", "axis", "angle", "singular", "combinations"], list(o)
assert o["combinations"] == [[0, 0, 0], [180, 180, 180]]
assert sum(len(x["combinations"]) for x in doc["orientations"]) == 64
assert sum(x["singular"] for x in doc["orientations"]) == 8
PY
    ;;
  output-file)
    run 0 table --format csv -o "$tmp/t.csv"
    [ ! -s "$tmp/out" ] || fail "-o also wrote to stdout"
    [ "$(wc -l <"$tmp/t.csv")" -eq 25 ] || fail "CSV should have a header and 24 rows"
    echo "old content" >"$tmp/keep.md"
    run 0 table -o "$tmp/keep.md"
    grep -q '^| 24 |' "$tmp/keep.md" || fail "-o did not replace the file"
    run 3 table -o "$tmp/missing-dir/t.md"; err_has "$tmp/missing-dir/t.md"
    [ -z "$(ls "$tmp" | grep -v -e '^out$' -e '^err$' -e '^t.csv$' -e '^keep.md$')" ] || fail "stray files: $(ls "$tmp")"
    ;;
  full-stdout)
    # prove and table end without tearing down (end_process): a write that failed must still
    # give exit 3 and say so, and a complete one exit 0 with every byte there.
    for cmd in "prove --step 90" "table --format json"; do
      "$bin" $cmd >/dev/full 2>"$tmp/err"
      status=$?
      [ "$status" -eq 3 ] || fail "rotproof $cmd >/dev/full exited $status, expected 3"
      err_has "standard output"
    done
    "$bin" prove --step 90 | tail -n 1 >"$tmp/out"
    n=$(theorem_count)
    [ "$(cat "$tmp/out")" = "$n theorems: $n proven, 0 refuted, 0 undecided" ] || fail "piped summary: $(cat "$tmp/out")"
    ;;
  conventions)
    run 0 conventions
    [ "$(grep -c '^intrinsic-\|^extrinsic-' "$tmp/out")" -eq 24 ] || fail "expected 24 conventions"
    out_has "intrinsic-YZX  (heading-attitude-bank)"; out_has "aliases: heading-attitude-bank, baker, YZX, ryzx, 2-3-1"
    run 0 conventions --format json
    python3 - "$tmp/out" <<'PY' || fail "conventions JSON is not what it should be"
import json, sys
doc = json.load(open(sys.argv[1]))
assert len(doc) == 24 and len({c["id"] for c in doc}) == 24
zxz = next(c for c in doc if c["id"] == "intrinsic-ZXZ")
assert zxz["singular"].startswith("beta = 0 or 180"), zxz
assert "3-1-3" in zxz["aliases"], zxz
PY
    ;;
  convention-options)
    run 0 prove --convention sxyz --passive --format json
    python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["summary"]["proven"] == 9' "$tmp/out" || fail "passive sxyz not proven"
    run 0 table --convention roll-pitch-yaw --format json
    python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["convention"]["angles"] == ["roll", "pitch", "yaw"]; assert d["convention"]["sequence"] == "XYZ"' "$tmp/out" || fail "roll-pitch-yaw table"
    run 2 table --convention Yzx; err_has "all uppercase (intrinsic) or all lowercase (extrinsic)"
    run 2 prove --convention nonsense; err_has "unknown convention 'nonsense'"
    ;;
  steps)
    run 0 table --step 45 --format json
    python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["combinations"] == 512 and d["distinct"] == 208 and "composition" not in d' "$tmp/out" || fail "step 45 table"
    run 0 prove --step 30
    n=$(theorem_count)
    [ "$(tail -n 1 "$tmp/out")" = "$n theorems: $n proven, 0 refuted, 0 undecided" ] || fail "step 30: $(tail -n 1 "$tmp/out")"
    run 2 table --step 7; err_has "multiple of 15 that divides 360"
    run 2 table --step 20; err_has "multiple of 15 that divides 360"
    run 2 prove --step abc; err_has "whole number of degrees"
    ;;
  threads)
    # The exact work is spread over the cores; one thread must give the same bytes.
    run 0 --help; out_has "ROTPROOF_THREADS=N"
    for cmd in "prove --step 30" "table --step 30 --format json" "handout --step 45 --format svg"; do
      # shellcheck disable=SC2086  # the command words split on purpose
      "$bin" $cmd >"$tmp/all" 2>&1 || fail "rotproof $cmd failed"
      # shellcheck disable=SC2086
      ROTPROOF_THREADS=1 "$bin" $cmd >"$tmp/one" 2>&1 || fail "ROTPROOF_THREADS=1 rotproof $cmd failed"
      cmp -s "$tmp/all" "$tmp/one" || fail "rotproof $cmd: one thread and all threads differ"
      [ -s "$tmp/one" ] || fail "rotproof $cmd wrote nothing"
      # shellcheck disable=SC2086
      "$bin" $cmd --threads 1 >"$tmp/flag" 2>&1 || fail "rotproof $cmd --threads 1 failed"
      cmp -s "$tmp/all" "$tmp/flag" || fail "rotproof $cmd: --threads 1 and all threads differ"
    done
    # One setting everywhere: --threads on each computing subcommand, ROTPROOF_THREADS its default.
    for sub in prove table handout validate detect; do
      "$bin" $sub --help | grep -q -- "--threads N" || fail "$sub has no --threads"
      "$bin" $sub --help | grep -q "ROTPROOF_THREADS" || fail "$sub --threads does not name ROTPROOF_THREADS"
    done
    run 2 prove --threads 0
    "$bin" vectors --random 50 >"$tmp/v.csv"
    ROTPROOF_THREADS=1 "$bin" validate "$tmp/v.csv" >"$tmp/one" || fail "validate with ROTPROOF_THREADS=1"
    "$bin" validate --threads 2 "$tmp/v.csv" >"$tmp/two" || fail "validate --threads 2"
    cmp -s "$tmp/one" "$tmp/two" || fail "validate: one thread and two differ"
    ;;
  convention-all)
    # --convention all is the 24 single runs, byte for byte, in `rotproof conventions` order.
    # ROTPROOF_COARSE_CHECKS (the sanitizer build): the passive and one-worker runs at step 90.
    fine=45 finer=30
    [ -n "${ROTPROOF_COARSE_CHECKS:-}" ] && fine=90 finer=90
    python3 "$(dirname "$0")/check_convention_all.py" "$bin" 90 || fail "prove/table --convention all at step 90"
    python3 "$(dirname "$0")/check_convention_all.py" "$bin" $fine --passive || fail "--convention all --passive at step $fine"
    # The same bytes with one worker as with one per core.
    run 0 prove --convention all --step $finer --format json; mv "$tmp/out" "$tmp/all"
    ROTPROOF_THREADS=1 "$bin" prove --convention all --step $finer --format json >"$tmp/one" || fail "one worker failed"
    cmp -s "$tmp/all" "$tmp/one" || fail "prove --convention all: one worker and several differ"
    # A file appears whole or not at all; stdout that cannot be written is exit 3.
    run 0 table --convention all --format json -o "$tmp/t.json"
    [ ! -s "$tmp/out" ] || fail "-o also wrote to stdout"
    python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert len(d) == 24 and all(t["distinct"] == 24 for t in d)' "$tmp/t.json" \
      || fail "table --convention all -o: not 24 tables of 24"
    run 3 table --convention all -o "$tmp/missing-dir/t.md"; err_has "$tmp/missing-dir/t.md"
    "$bin" prove --convention all >/dev/full 2>"$tmp/err"; status=$?
    [ "$status" -eq 3 ] || fail "prove --convention all >/dev/full exited $status, expected 3"; err_has "standard output"
    [ -z "$(ls "$tmp" | grep -v -e '^out$' -e '^err$' -e '^all$' -e '^one$' -e '^t.json$')" ] || fail "stray files: $(ls "$tmp")"
    # A reader that goes away ends the run quietly by SIGPIPE, as for one convention.
    "$bin" prove --convention all | head -c 1 >/dev/null
    status=${PIPESTATUS[0]}
    [ "$status" -eq 141 ] || fail "prove --convention all | head exited $status, expected 141 (SIGPIPE)"
    # An output over the file-size limit is an output that cannot be written: exit 3, the old file
    # stays, no temporary file is left.
    echo "old content" >"$tmp/keep.json"
    (ulimit -c 0; ulimit -f 8; "$bin" table --convention all --format json -o "$tmp/keep.json") 2>"$tmp/err"; status=$?
    [ "$status" -eq 3 ] || fail "table --convention all over the file-size limit exited $status, expected 3"
    err_has "keep.json"
    [ "$(cat "$tmp/keep.json")" = "old content" ] || fail "a failed --convention all run changed the -o file"
    # A worker killed is exit 4, naming the convention it held; the old file stays, no temporary file is left.
    "$bin" table --convention all --step 15 --format json -o "$tmp/keep.json" 2>"$tmp/err" &
    parent=$!
    child=""
    for _ in $(seq 500); do child=$(child_of "$parent"); [ -n "$child" ] && break; sleep 0.01; done
    [ -n "$child" ] || fail "no worker process to kill"
    kill -KILL "$child"
    wait "$parent"; status=$?
    [ "$status" -eq 4 ] || fail "table --convention all with a worker killed exited $status, expected 4: $(cat "$tmp/err")"
    err_has "ended by signal 9"
    [ "$(cat "$tmp/keep.json")" = "old content" ] || fail "a failed --convention all run changed the -o file"
    rm "$tmp/keep.json"
    [ -z "$(ls "$tmp" | grep -v -e '^out$' -e '^err$' -e '^all$' -e '^one$' -e '^t.json$')" ] || fail "stray files: $(ls "$tmp")"
    # What all cannot do is a usage error, with nothing written.
    run 2 table --convention all --format csv; err_has "md or json"
    run 2 prove --convention all --emit maxima; err_has "one convention"
    run 2 handout --convention all; err_has "'all' is for prove and table"
    run 2 validate --convention all; err_has "'all' is for prove and table"
    [ ! -s "$tmp/out" ] || fail "a usage error wrote to stdout"
    run 0 prove --help; out_has "or all: each of the 24"; out_has "With --convention all"
    ;;
  *)
    fail "unknown test case"
    ;;
esac
echo "PASS [$case_name]"
