# Checks `rotproof validate` on the real-library fixtures: it fails exactly the rows the oracle fails, each with the cause this test's rule names.
# Usage: /usr/bin/python3 check_fixtures.py ROTPROOF FIXTURE_DIR [--self-test]
#   ROTPROOF is the rotproof CLI; FIXTURE_DIR holds index.csv (file, convention, angles, decoder),
#   the fixtures it names and scipy-table-7decimals.csv. Every fixture is validated (--format json)
#   and must meet, with a FAIL line naming fixture, line and reason for each miss:
#     - the failing lines are those expected.py's oracle fails (its own float64 rebuild, off by
#       more than 1e-9), so a row the library decoded correctly passes;
#     - every failing row has exactly one cause, the one the rule below derives from the row itself
#       (the library's angles and the matrix), never from rotproof's output;
#     - no unexplained rows; the Eigen and glm fixtures have no failing row at all.
#   scipy-table-7decimals.csv (scipy_table.py: scipy's matrices printed with 7 decimals) passes
#   every row at --tolerance 1e-7 and, at the default 1e-9, fails each row it fails as
#   rounded-output and nothing else, with a rounding the row really has.
#   Prints one line per fixture and "N passed, N failed" (fixtures); exit 1 on any FAIL.
#   --self-test instead corrupts copies of a few fixtures (and of rotproof's answers, through a
#   wrapper) and asserts that each corruption makes the checker report a FAIL.
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

try:
    import numpy as np
except ImportError:
    print("FAIL: numpy is missing: apt-get install python3-numpy (check_fixtures.py needs Debian's /usr/bin/python3 with it)")
    sys.exit(1)

sys.dont_write_bytecode = True  # importing the oracle must not leave __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import expected  # noqa: E402  (the oracle next to this file; it needs numpy, checked above)

TOLERANCE = expected.TOLERANCE  # rotproof's default, 1e-9
TABLE = "scipy-table-7decimals.csv"
TABLE_TOLERANCE = "1e-7"
# rotproof names precision-lost-at-pole only within 1e-4 degrees of the pole.
PRECISION_POLE_DEGREES = 1e-4
# three.js takes its pole branch when |pole entry| >= 0.9999999 = 1 - 1e-7, so the threshold a
# forced row's cause names (the tightest 1 - 1e-K its pole entry exceeds) has K >= 7.
THREEJS_MIN_K = 7
SHORT = {"pole-snapped": "pole-snapped", "free-angle-forced-to-zero": "forced",
         "precision-lost-at-pole": "precision-lost"}


class Row:
    """One fixture row: its text, the library's angles (degrees and radians) and the matrix."""

    def __init__(self, line, fields, unit):
        self.line = line
        self.text = ",".join(fields)
        self.family = fields[0]
        angles = [float(x) for x in fields[1:4]]
        self.radians = angles if unit == "rad" else [math.radians(x) for x in angles]
        self.degrees = [math.degrees(x) for x in angles] if unit == "rad" else angles
        self.raw_middle = angles[1]
        self.matrix = np.array([float(x) for x in fields[4:13]]).reshape(3, 3)


def read_rows(path, unit):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        next(reader)
        return {line: Row(line, fields, unit) for line, fields in enumerate(reader, start=2)}


def forcing_error(conv, row):
    """The row's rebuild error once its middle angle is the matrix's own (from atan2 of the entries,
    every digit kept; on whichever side of the pole fits better): what is left is the doing of the
    first and third angles. For a row whose third angle is 0 this is how much forcing it to 0 (the
    first angle absorbing what it can) changed the matrix."""
    pole = conv.nearest_pole_degrees(row.degrees[1])
    distance = math.degrees(conv.matrix_pole_distance(row.matrix))
    errors = []
    for middle in (pole - distance, pole + distance):
        t = [row.radians[0], math.radians(middle), row.radians[2]]
        errors.append(float(np.max(np.abs(conv.matrix(t) - row.matrix))))
    return min(errors)


def threejs_rule(conv, row):
    """three.js (Euler.setFromRotationMatrix): |pole entry| >= 0.9999999 takes the pole branch, which
    sets the third angle to 0 and the middle to asin(+-1 clamped) = +-pi/2 only when the entry is
    exactly +-1. So a failing row must have the third angle 0 and a pole entry above that threshold;
    then, when the matrix's own middle angle mends the row (the zero did no harm) ->
    precision-lost-at-pole; else middle exactly +-pi/2 -> pole-snapped (the entry rounded to 1 and
    asin snapped the middle too); otherwise free-angle-forced-to-zero. Returns (cause, why)."""
    p, q = conv.pole_entry
    if row.radians[2] != 0.0:
        return None, f"third angle {row.radians[2]!r} is not 0: three.js fails only by forcing it to 0"
    if abs(row.matrix[p][q]) < 0.9999999:
        return None, f"|m{p}{q}| = {abs(row.matrix[p][q])!r} < 0.9999999: three.js would not take its pole branch"
    if forcing_error(conv, row) <= TOLERANCE:
        # The entry rounded to 1, so asin gave exactly +-pi/2: that lost the middle angle's digits,
        # and with the matrix's own middle angle (on the side of the pole that fits) the zero
        # third angle does no harm.
        return "precision-lost-at-pole", "the matrix's own middle angle makes the row pass"
    if abs(row.raw_middle) == math.pi / 2:
        return "pole-snapped", "middle exactly +-pi/2, third 0"
    return "free-angle-forced-to-zero", "third 0, middle not exactly +-pi/2"


def scipy_rule(conv, row):
    """scipy (Rotation.as_euler) locks (third angle 0, with a warning) on rows within about 1e-6
    degrees of the pole, and its middle angle, from acos of an entry next to +-1, keeps about half
    its digits. The rule:
      third angle 0 and forcing it to 0 changed the matrix by more than the tolerance 1e-9
      (forcing_error: the matrix is not at the pole within 1e-9 as far as this row's angles go)
        -> pole-snapped when the middle angle is exactly at the pole (90, -90; 0, 180),
        -> free-angle-forced-to-zero otherwise;
      else, the zero (if any) did no harm, and the matrix's own middle angle in place of scipy's
      makes the row pass (forcing_error <= 1e-9), with scipy's middle within 1e-4 degrees of the
      pole -> precision-lost-at-pole;
      anything else -> no cause (a FAIL: the row is not one this rule knows).
    "Not at the pole within 1e-9" is judged by what forcing did, not by the matrix's distance from
    the pole alone: a matrix 1.7e-9 rad from the pole whose third angle is truly 15 degrees moves
    by only 1.7e-9 * sin(15) = 4.5e-10 when that angle is forced to 0, so such a row fails only by
    its middle angle's lost digits. Returns (cause, why)."""
    forcing = forcing_error(conv, row)
    facts = (f"third angle {row.degrees[2]!r}; with the matrix's own middle angle the row is off by {forcing:.3g}; "
             f"the matrix is {conv.matrix_pole_distance(row.matrix):.3g} rad from the pole")
    if row.degrees[2] == 0.0 and forcing > TOLERANCE:
        if conv.pole_distance_degrees(row.degrees[1]) == 0.0:
            return "pole-snapped", f"middle exactly at the pole; {facts}"
        return "free-angle-forced-to-zero", f"middle not exactly at the pole; {facts}"
    if forcing > TOLERANCE:
        return None, f"the third angle is not 0 and the matrix's own middle angle does not fix the row; {facts}"
    if conv.pole_distance_degrees(row.degrees[1]) > PRECISION_POLE_DEGREES:
        return None, f"the middle {row.degrees[1]!r} degrees is not within 1e-4 degrees of the pole; {facts}"
    return "precision-lost-at-pole", f"the matrix's own middle angle makes the row pass; {facts}"


def rule_for(decoder):
    """The cause rule for a fixture's library (index.csv's decoder column), or None: Eigen and glm
    decode correctly, so no row of theirs may fail."""
    library = decoder.split()[0].lower()
    return {"three": threejs_rule, "scipy": scipy_rule}.get(library)


def run_validate(rotproof, path, convention, unit, tolerance=None):
    """rotproof validate --format json: (exit status, document)."""
    command = [rotproof, "validate", "--convention", convention, "--angles", unit, "--format", "json"]
    if tolerance is not None:
        command += ["--tolerance", tolerance]
    done = subprocess.run(command + [path], capture_output=True, text=True)
    if done.returncode not in (0, 1):
        raise RuntimeError(f"validate exited {done.returncode}: {done.stderr.strip()[:500]}")
    return done.returncode, json.loads(done.stdout)


def failing_rows(doc):
    """rotproof's failing rows: line -> (set of cause ids, set of cause texts)."""
    rows = {}
    for failure in doc["failures"]:
        ids, texts = rows.setdefault(failure["line"], (set(), set()))
        ids.update(failure.get("causes", []))
        if "cause" in failure:
            texts.add(failure["cause"])
    return rows


def check_consistency(name, status, doc, rows, fail):
    """What every document must say of itself: the exit status, the summary and the causes' counts."""
    if status != (1 if rows else 0):
        fail(f"exit status {status} with {len(rows)} failing rows")
    if doc["summary"]["failed"] != len(rows):
        fail(f"summary says {doc['summary']['failed']} failed, the failures name {len(rows)} rows")
    if doc["unexplained"]["rows"] != 0:
        fail(f"{doc['unexplained']['rows']} unexplained rows (lines {doc['unexplained']['lines']})")
    for cause in doc["causes"]:
        count = sum(1 for ids, _ in rows.values() if cause["id"] in ids)
        if cause["rows"] != count:
            fail(f"cause {cause['id']} counts {cause['rows']} rows, the failures give it to {count}")


def check_fixture(rotproof, folder, entry):
    """One fixture of index.csv: (summary line, FAIL lines)."""
    name = entry["file"]
    path = os.path.join(folder, name)
    problems = []

    def fail(reason, line=None):
        problems.append(f"FAIL {name}" + (f" line {line}" if line else "") + f": {reason}")

    conv = expected.Convention(entry["convention"])
    oracle = {r[0]: r for r in expected.check_fixture(path, conv, entry["angles"])}
    table = read_rows(path, entry["angles"])
    try:
        status, doc = run_validate(rotproof, path, entry["convention"], entry["angles"])
    except (RuntimeError, ValueError) as e:
        fail(str(e))
        return f"{name}: not validated", problems
    rows = failing_rows(doc)
    check_consistency(name, status, doc, rows, fail)

    oracle_failing = {line for line, r in oracle.items() if r[4] is not None}
    for line in sorted(oracle_failing - set(rows)):
        fail(f"the oracle fails it (error {oracle[line][3]:.3g}), rotproof passes it: {table[line].text}", line)
    for line in sorted(set(rows) - oracle_failing):
        fail(f"rotproof fails it, the oracle passes it (error {oracle[line][3]:.3g}): {table[line].text}", line)

    rule = rule_for(entry["decoder"])
    if rule is None and rows:
        fail(f"{entry['decoder']} decodes correctly, yet {len(rows)} rows fail (lines {sorted(rows)[:10]})")
    for line in sorted(set(rows) & oracle_failing) if rule else []:
        want, why = rule(conv, table[line])
        ids, texts = rows[line]
        if want is None:
            fail(f"the rule names no cause ({why}); rotproof says {sorted(ids)}: {table[line].text}", line)
        elif ids != {want}:
            fail(f"causes {sorted(ids)}, the rule says {want} ({why}): {table[line].text}", line)
        elif want == "free-angle-forced-to-zero" and rule is threejs_rule:
            ks = {int(k) for text in texts for k in re.findall(r"1 - 1e-(\d+)", text)}
            if not ks:
                fail(f"the forced row's cause names no threshold 1 - 1e-K: {sorted(texts)}", line)
            elif min(ks) < THREEJS_MIN_K:
                fail(f"threshold 1 - 1e-{min(ks)}, three.js tests 1 - 1e-7 (K >= 7): {sorted(texts)}", line)

    counts = {short: sum(1 for ids, _ in rows.values() if cause in ids) for cause, short in SHORT.items()}
    summary = (f"{name}: {len(table)} rows, {len(rows)} failing: "
               + ", ".join(f"{n} {short}" for short, n in counts.items()))
    return summary, problems


def rounding_holds(value_text, truth, kind, digits):
    """Whether the text is the true value rounded to that many decimal places or significant digits:
    a whole number of units of the last kept digit, within half a unit of the truth."""
    value = float(value_text)
    if kind == "decimal places":
        exponent = -digits
    elif value == 0.0:
        return abs(truth) < 1e-15  # %.Ng keeps a tiny value's digits; 0 only for a true 0 (here float noise)
    else:
        exponent = math.floor(math.log10(abs(value))) - digits + 1
    units = value * 10.0 ** -exponent
    return abs(units - round(units)) < 1e-6 and abs(value - truth) * 10.0 ** -exponent <= 0.5 + 1e-6


def check_table(rotproof, path):
    """scipy-table-7decimals.csv: (summary line, FAIL lines)."""
    name = os.path.basename(path)
    problems = []

    def fail(reason, line=None):
        problems.append(f"FAIL {name}" + (f" line {line}" if line else "") + f": {reason}")

    if not os.path.exists(path):
        fail("missing: write it with scipy_table.py (generate.sh does)")
        return f"{name}: missing", problems
    conv = expected.Convention("intrinsic-YZX")
    truths, texts = {}, {}
    with open(path, newline="") as f:
        reader = csv.reader(f)
        if next(reader) != ["heading", "attitude", "bank", *expected.MATRIX]:
            fail("unexpected header")
            return f"{name}: bad header", problems
        for line, fields in enumerate(reader, start=2):
            truths[line] = conv.matrix([math.radians(float(x)) for x in fields[:3]]).reshape(9)
            texts[line] = fields
    # The table itself: every entry the truth printed with 7 decimals (within 5e-8).
    for line, fields in texts.items():
        error = max(abs(float(v) - t) for v, t in zip(fields[3:], truths[line]))
        if error > 5e-8 * (1 + 1e-9):
            fail(f"an entry is {error:.3g} from the true matrix, more than 7 decimals allow", line)

    try:
        status, doc = run_validate(rotproof, path, "intrinsic-YZX", "deg", TABLE_TOLERANCE)
        rows = failing_rows(doc)
        if status != 0 or rows:
            fail(f"at --tolerance {TABLE_TOLERANCE} exit {status}, {len(rows)} failing rows (lines {sorted(rows)[:10]}), "
                 f"checks {sorted({f['check'] for f in doc['failures']})}")
        status, doc = run_validate(rotproof, path, "intrinsic-YZX", "deg")
    except (RuntimeError, ValueError) as e:
        fail(str(e))
        return f"{name}: not validated", problems
    rows = failing_rows(doc)
    check_consistency(name, status, doc, rows, fail)
    oracle_failing = {line for line, fields in texts.items()
                      if max(abs(float(v) - t) for v, t in zip(fields[3:], truths[line])) > TOLERANCE}
    if set(rows) != oracle_failing:
        fail(f"failing lines differ from the rows off by more than 1e-9: rotproof only {sorted(set(rows) - oracle_failing)}, "
             f"oracle only {sorted(oracle_failing - set(rows))}")
    others = sorted({c["id"] for c in doc["causes"]} - {"rounded-output"})
    if others:
        fail(f"causes other than rounded-output: {others}")
    said = {"decimal places": 0, "significant digits": 0}
    for line in sorted(rows):
        ids, cause_texts = rows[line]
        if ids != {"rounded-output"}:
            fail(f"causes {sorted(ids)}, expected exactly rounded-output", line)
            continue
        claims = {m for text in cause_texts for m in re.findall(r"rounded to (\d+) (decimal places|significant digits)", text)}
        tolerances = {float(x) for text in cause_texts for x in re.findall(r"passes with --tolerance (\S+?)\)?$", text)}
        if len(claims) != 1:
            fail(f"the cause says no single rounding (N decimal places or N significant digits): {sorted(cause_texts)}", line)
            continue
        digits, kind = claims.pop()
        said[kind] += 1
        # The rule: a rounding rotproof names must be one the row has (7 decimals always; 7
        # significant digits only when no entry is below 0.1, or the entries below happen to agree).
        if int(digits) != 7 and kind == "decimal places":
            fail(f"says {digits} decimal places, the table has 7", line)
        if not all(rounding_holds(v, t, kind, int(digits)) for v, t in zip(texts[line][3:], truths[line])):
            fail(f"says rounded to {digits} {kind}, which the row's entries are not: {','.join(texts[line])}", line)
        error = max(abs(float(v) - t) for v, t in zip(texts[line][3:], truths[line]))
        if len(tolerances) != 1 or not error <= min(tolerances) <= float(TABLE_TOLERANCE):
            fail(f"'passes with --tolerance X' should name one X from the row's error {error:.3g} to {TABLE_TOLERANCE}: "
                 f"{sorted(cause_texts)}", line)
    summary = (f"{name}: {len(texts)} rows, 0 failing at --tolerance {TABLE_TOLERANCE}; {len(rows)} failing at 1e-9, "
               f"all rounded-output ({said['decimal places']} say 7 decimal places, {said['significant digits']} "
               f"say 7 significant digits; the file's cause: {[c['text'] for c in doc['causes']]})")
    return summary, problems


def check_all(rotproof, folder, quiet=False):
    """Every fixture of FOLDER/index.csv and FOLDER/scipy-table-7decimals.csv: the FAIL lines.
    Prints a line per fixture and the count of fixtures passed and failed unless quiet."""
    with open(os.path.join(folder, "index.csv"), newline="") as f:
        index = list(csv.DictReader(f))
    passed = failed = 0
    problems = []
    results = (check_fixture(rotproof, folder, e) for e in index)
    for summary, fixture_problems in [*results, check_table(rotproof, os.path.join(folder, TABLE))]:
        if not quiet:
            print(summary)
            for p in fixture_problems:
                print("  " + p)
        problems += fixture_problems
        passed, failed = (passed, failed + 1) if fixture_problems else (passed + 1, failed)
    if not quiet:
        print(f"{passed} passed, {failed} failed")
    return problems


# ---- self-test: each corruption must make the checker report a FAIL ----

WRAPPER = '''#!/usr/bin/python3
# A rotproof that lies: runs the real one and tampers with its JSON (check_fixtures.py --self-test).
import json, subprocess, sys
done = subprocess.run([REAL] + sys.argv[1:], capture_output=True, text=True)
if "json" not in sys.argv or done.returncode not in (0, 1):
    sys.stdout.write(done.stdout); sys.stderr.write(done.stderr); sys.exit(done.returncode)
doc = json.loads(done.stdout)
TAMPER
json.dump(doc, sys.stdout)
sys.exit(done.returncode)
'''

TAMPERING = [
    # (what the lying rotproof does, its code, a text the checker's FAIL lines must contain)
    ("drops a failing row's failures",
     'line = doc["failures"][0]["line"]\n'
     'doc["failures"] = [f for f in doc["failures"] if f["line"] != line]',
     "rotproof passes it"),
    ("relabels a pole-snapped row forced",
     'line = next(f["line"] for f in doc["failures"] if f["causes"] == ["pole-snapped"])\n'
     'for f in doc["failures"]:\n'
     '    if f["line"] == line: f["causes"] = ["free-angle-forced-to-zero"]',
     "the rule says pole-snapped"),
    ("reports an unexplained row",
     'doc["unexplained"] = {"rows": 1, "lines": [doc["failures"][0]["line"]]}',
     "unexplained rows"),
    ("names the threshold 1 - 1e-6 for three.js",
     'for f in doc["failures"]:\n'
     '    f["cause"] = f.get("cause", "").replace("> 1 - 1e-7:", "> 1 - 1e-6:")',
     "three.js tests 1 - 1e-7"),
]


def write_index(folder, entries):
    with open(os.path.join(folder, "index.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=["file", "convention", "angles", "decoder"], lineterminator="\n")
        writer.writeheader()
        writer.writerows(entries)


def copy_csv(src, dst, change=None):
    """Copies a CSV; change(rows), when given, edits its rows (lists of fields, header excluded)."""
    with open(src, newline="") as f:
        rows = list(csv.reader(f))
    if change:
        change(rows[1:])
    with open(dst, "w") as f:
        f.write("".join(",".join(r) + "\n" for r in rows))


def self_test(rotproof, folder):
    """Runs the checker on corrupted copies (one three.js and one Eigen fixture and the scipy table)
    and through lying rotproofs; each must give a FAIL line with the expected reason, and the
    untouched copies none."""
    with open(os.path.join(folder, "index.csv"), newline="") as f:
        index = {e["file"]: e for e in csv.DictReader(f)}
    threejs, eigen = index["threejs-YZX.csv"], index["eigen-YZX.csv"]
    conv = expected.Convention(threejs["convention"])
    rows = read_rows(os.path.join(folder, threejs["file"]), threejs["angles"])
    oracle = expected.check_fixture(os.path.join(folder, threejs["file"]), conv, threejs["angles"])
    forced = next(r[0] for r in oracle if r[4] is not None and threejs_rule(conv, rows[r[0]])[0] == "free-angle-forced-to-zero")
    passing = next(r[0] for r in oracle if r[4] is None and r[1] == "grid" and rows[r[0]].radians[2] != 0.0)

    def swap(table):  # the angles of a forced row and of a passing grid row exchanged
        a, b = table[forced - 2], table[passing - 2]
        a[1:4], b[1:4] = b[1:4], a[1:4]

    def nudge(table):  # a correct Eigen row's first angle moved by 1e-6 rad
        table[10][1] = repr(float(table[10][1]) + 1e-6)

    def shift(table):  # one table entry 3e-7 off: more than 7 decimals allow
        table[3][5] = "%.7f" % (float(table[3][5]) + 3e-7)

    # (title, fixture to corrupt: an index entry or TABLE, corruption, lying rotproof's code, expected FAIL text)
    cases = [("the untouched copies", None, None, None, None),
             (f"three.js: the angles of lines {forced} and {passing} swapped", threejs, swap, None,
              f"FAIL threejs-YZX.csv line {passing}: the rule names no cause"),
             ("Eigen: one row's first angle off by 1e-6 rad", eigen, nudge, None, "decodes correctly, yet 1 rows fail"),
             ("scipy table: one entry off by 3e-7", TABLE, shift, None, f"at --tolerance {TABLE_TOLERANCE} exit 1")]
    cases += [(f"a rotproof that {what}", None, None, code, text) for what, code, text in TAMPERING]

    passed = failed = 0
    with tempfile.TemporaryDirectory() as tmp:
        for k, (title, target, change, tamper, text) in enumerate(cases):
            case = os.path.join(tmp, f"case{k}")
            os.mkdir(case)
            for e in (threejs, eigen):
                copy_csv(os.path.join(folder, e["file"]), os.path.join(case, e["file"]), change if e is target else None)
            write_index(case, [threejs, eigen])
            copy_csv(os.path.join(folder, TABLE), os.path.join(case, TABLE), change if target == TABLE else None)
            program = rotproof
            if tamper:
                program = os.path.join(case, "rotproof-tampered")
                with open(program, "w") as f:
                    f.write(WRAPPER.replace("REAL", repr(os.path.abspath(rotproof))).replace("TAMPER", tamper))
                os.chmod(program, 0o755)
            problems = check_all(program, case, quiet=True)
            ok = any(text in p for p in problems) if text else not problems
            passed, failed = (passed + 1, failed) if ok else (passed, failed + 1)
            if text:
                hits = [p for p in problems if text in p]
                said = f"reported: {hits[0]}" if hits else f"no FAIL line contains '{text}' ({len(problems)} others: {problems[:3]})"
            else:
                said = "no FAIL line" if not problems else f"{len(problems)} FAIL lines: {problems[:3]}"
            print(f"{'ok' if ok else 'FAIL'}: {title}: {said}"[:600])
    print(f"self-test: {passed} passed, {failed} failed")
    return failed == 0


def main():
    args = [a for a in sys.argv[1:] if a != "--self-test"]
    if len(args) != 2 or any(a.startswith("--") for a in args):
        sys.exit("usage: check_fixtures.py ROTPROOF FIXTURE_DIR [--self-test]")
    rotproof, folder = args
    if "--self-test" in sys.argv[1:]:
        sys.exit(0 if self_test(rotproof, folder) else 1)
    sys.exit(1 if check_all(rotproof, folder) else 0)


if __name__ == "__main__":
    main()
