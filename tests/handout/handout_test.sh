#!/usr/bin/env bash
# Handout CLI tests: options and exit codes, reproducible bytes, other conventions, pdflatex.
# handout_test.sh ROTPROOF CASE; each CASE is one CTest test. Tools (pdftotext, pdflatex) are
# installed by ./run: a missing one fails the test.
set -uo pipefail
bin=$1
case_name=$2
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

fail() { echo "FAIL [$case_name]: $*"; exit 1; }
need() { command -v "$1" >/dev/null || fail "$1 is not installed (./run installs it)"; }

# run EXPECTED_STATUS ARGS...: runs rotproof, keeps stdout/stderr in $tmp/out and $tmp/err.
run() {
  local expected=$1; shift
  "$bin" "$@" >"$tmp/out" 2>"$tmp/err"
  local status=$?
  [ "$status" -eq "$expected" ] || fail "rotproof $* exited $status, expected $expected; stderr: $(cat "$tmp/err")"
}
has() { grep -qF -- "$2" "$1" || fail "$1 lacks '$2'"; }

case "$case_name" in
  cli)
    run 0 --help; has "$tmp/out" "handout"
    run 0 handout --help
    has "$tmp/out" "{pdf,svg,tex,html,page}"; has "$tmp/out" "steps 90, 45, 30 and 15 only"; has "$tmp/out" "--convention"; has "$tmp/out" "--step"; has "$tmp/out" "Exit status"
    run 2 handout --step 7; has "$tmp/err" "7"
    run 2 handout --convention no-such-convention; has "$tmp/err" "no-such-convention"
    run 2 handout --format png; has "$tmp/err" "png"
    [ ! -s "$tmp/out" ] || fail "a usage error wrote to stdout"
    run 0 handout -o "$tmp/h.pdf"
    [ "$(head -c 5 "$tmp/h.pdf")" = "%PDF-" ] || fail "-o FILE did not write a PDF"
    [ ! -s "$tmp/out" ] || fail "-o FILE also wrote to stdout"
    run 0 handout
    cmp -s "$tmp/out" "$tmp/h.pdf" || fail "the PDF on stdout differs from the one written with -o"
    run 3 handout -o "$tmp/no-such-dir/h.pdf"
    ;;
  reproducible)
    for format in pdf svg tex html page; do
      run 0 handout --format "$format" -o "$tmp/a.$format"
      run 0 handout --format "$format" -o "$tmp/b.$format"
      cmp "$tmp/a.$format" "$tmp/b.$format" || fail "$format differs between two runs"
    done
    [ "$(head -c 5 "$tmp/a.svg")" = "<?xml" ] || fail "svg does not start with <?xml"
    ;;
  convention)
    need pdftotext
    run 0 handout --convention ZXZ -o "$tmp/zxz.pdf"
    pdftotext "$tmp/zxz.pdf" "$tmp/zxz.txt" || fail "pdftotext failed"
    has "$tmp/zxz.txt" "Euler angles: intrinsic-ZXZ"
    has "$tmp/zxz.txt" "R = Rz(alpha) Rx(beta) Rz(gamma)"
    has "$tmp/zxz.txt" "beta = 0 or 180"
    run 0 handout --convention yaw-pitch-roll --passive --format html -o "$tmp/ypr.html"
    has "$tmp/ypr.html" "passive"
    has "$tmp/ypr.html" "yaw-pitch-roll"
    ;;
  pdflatex)
    need pdflatex; need pdftotext
    run 0 handout --format tex -o "$tmp/handout.tex"
    (cd "$tmp" && pdflatex -interaction=nonstopmode -halt-on-error handout.tex >"$tmp/latex.log" 2>&1) ||
      fail "pdflatex failed: $(grep -A3 '^!' "$tmp/latex.log" | head -20)"
    pdftotext "$tmp/handout.pdf" - | sed 's/\xe2\x88\x92/-/g' >"$tmp/handout.txt" || fail "pdftotext failed"  # math minus
    has "$tmp/handout.txt" "Euler angles: heading-attitude-bank"
    has "$tmp/handout.txt" "6 heading 90, attitude 90, bank 0"
    [ "$(grep -c '^SINGULAR$' "$tmp/handout.txt")" -eq 8 ] || fail "expected 8 cells marked SINGULAR"
    [ "$(pdfinfo "$tmp/handout.pdf" | awk '/^Pages:/ {print $2}')" -eq 3 ] || fail "expected 3 pages (page 1 overflowed?)"
    has "$tmp/handout.txt" "24 heading -90, attitude 0, bank -90"
    ! grep -q "Overfull \\\\hbox" "$tmp/handout.log" || fail "overfull boxes: $(grep -A1 'Overfull' "$tmp/handout.log" | head -6)"
    ;;
  html)
    run 0 handout --format html -o "$tmp/h.html"
    python3 - "$tmp/h.html" <<'PY' || fail "the HTML does not parse as expected"
import html.parser, sys
class P(html.parser.HTMLParser):
    def __init__(self):
        super().__init__(); self.stack = []; self.svgs = 0; self.cells = 0
    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "svg": self.svgs += 1
        if tag == "section" and "cell" in a.get("class", ""): self.cells += 1
        assert tag != "script", "script"
        assert "src" not in a and "href" not in a, tag
p = P(); p.feed(open(sys.argv[1], encoding="utf-8").read())
assert p.svgs == 31, p.svgs
assert p.cells == 24, p.cells
PY
    ;;
  page)
    # Each step a page draws: one self-contained file (nothing fetched), its data for that step.
    for step in 90 45 30 15; do
      run 0 handout --format page --step "$step" -o "$tmp/p$step.html"
      python3 "$here/check_page_file.py" "$tmp/p$step.html" "$step" || fail "the step-$step page is not what it should be"
    done
    # Negative controls: a page that fetches something, or holds another step's grid, is refused.
    sed 's|</body>|<img src="a.png" alt=""></body>|' "$tmp/p90.html" >"$tmp/p-fetch.html"
    ! python3 "$here/check_page_file.py" "$tmp/p-fetch.html" 90 2>/dev/null || fail "a page that fetches was accepted"
    ! python3 "$here/check_page_file.py" "$tmp/p45.html" 90 2>/dev/null || fail "the step-45 page passed as step 90"
    rm "$tmp/p-fetch.html"
    run 0 table --step 45 --format json -o "$tmp/t45.json"
    python3 - "$tmp/p45.html" "$tmp/t45.json" <<'PY' || fail "the step-45 page's orientations differ from the table's"
import json, re, sys
data = json.loads(re.search(r'id="rotproof-data">(.*?)</script>', open(sys.argv[1]).read(), re.S).group(1))
table = json.load(open(sys.argv[2]))
s = data["strings"]
assert len(data["orientations"]) == table["distinct"]
for row, o in zip(data["orientations"], table["orientations"]):
    assert row[0] == o["index"] and row[1:4] == list(o["angles"].values()), (row[:4], o["index"])
    assert [s[i] for i in row[5:14]] == [e for r in o["matrix"] for e in r], o["index"]
    assert [s[i] for i in row[14:18]] == list(o["quaternion"].values()), o["index"]
PY
    # The title names the convention and its frame once.
    run 0 handout --format page --convention ZXZ --passive --step 90
    has "$tmp/out" "<title>Euler angles: intrinsic-ZXZ, passive, step 90 degrees</title>"
    ! grep -q "(passive)" "$tmp/out" || fail "the page's title says passive twice"
    for step in 60 120 180 360; do
      run 2 handout --format page --step "$step"; has "$tmp/err" "steps 90, 45, 30 and 15, not $step"
      [ ! -s "$tmp/out" ] || fail "a refused step wrote to stdout"
    done
    # -o is atomic: a refused run leaves the old file as it was, a failed write leaves no file.
    echo "before" >"$tmp/keep.html"
    run 2 handout --format page --step 60 -o "$tmp/keep.html"
    [ "$(cat "$tmp/keep.html")" = "before" ] || fail "a refused run changed the -o file"
    run 0 handout --format page -o "$tmp/keep.html"
    run 0 handout --format page
    cmp -s "$tmp/out" "$tmp/keep.html" || fail "the page on stdout differs from the one written with -o"
    run 3 handout --format page -o "$tmp/no-such-dir/p.html"
    [ -z "$(ls -A "$tmp" | grep -v -e '^p[0-9]*\.html$' -e '^t45.json$' -e '^keep.html$' -e '^out$' -e '^err$')" ] ||
      fail "left files behind: $(ls -A "$tmp")"
    ;;
  *) fail "unknown case" ;;
esac
echo "ok [$case_name]"
