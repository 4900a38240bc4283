# The prologue of the CLI case scripts (cli_test.sh, validate_cli_test.sh, convert_cli_test.sh):
# sourced by each as `source case_lib.sh ROTPROOF CASE`; sets bin, case_name, tmp (removed on
# exit) and py, and defines fail, run, out_has and err_has.
set -uo pipefail
bin=$1
case_name=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
py=/usr/bin/python3

fail() { echo "FAIL [$case_name]: $*"; exit 1; }
# run EXPECTED_STATUS ARGS...: runs rotproof, keeps stdout/stderr in $tmp/out and $tmp/err.
run() {
  local expected=$1; shift
  "$bin" "$@" >"$tmp/out" 2>"$tmp/err"
  local status=$?
  [ "$status" -eq "$expected" ] || fail "rotproof $* exited $status, expected $expected; stdout: $(head -c 2000 "$tmp/out"); stderr: $(cat "$tmp/err")"
}
out_has() { grep -qF -- "$1" "$tmp/out" || fail "stdout lacks '$1': $(head -c 3000 "$tmp/out")"; }
err_has() { grep -qF -- "$1" "$tmp/err" || fail "stderr lacks '$1': $(cat "$tmp/err")"; }
