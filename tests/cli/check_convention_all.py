#!/usr/bin/env python3
"""Checks `--convention all` against the 24 single-convention runs it stands for, byte for byte.

Usage: check_convention_all.py ROTPROOF STEP [--passive]. Prints what differs and exits 1, or 0.
"""
import json
import subprocess
import sys

binary, step, extra = sys.argv[1], sys.argv[2], sys.argv[3:]
suffix = ", passive" if "--passive" in extra else ""
failures = []


def run(*args):
    done = subprocess.run([binary, *args, "--step", step, *extra], capture_output=True)
    if done.returncode != 0:
        sys.exit(f"rotproof {' '.join(args)} exited {done.returncode}: {done.stderr.decode()}")
    return done.stdout


def expect(what, got, wanted):
    if got != wanted:
        at = next((i for i, (a, b) in enumerate(zip(got, wanted)) if a != b), min(len(got), len(wanted)))
        failures.append(f"{what}: differs at byte {at} ({len(got)} bytes, expected {len(wanted)}): "
                        f"{got[at:at + 60]!r} against {wanted[at:at + 60]!r}")


conventions = subprocess.run([binary, "conventions", "--format", "json"], capture_output=True, check=True).stdout
ids = [c["id"] for c in json.loads(conventions)]
assert len(ids) == 24, ids

# prove, text: each convention's certificates under "convention: ID", a blank line between, a count at the end.
single = [run("prove", "--convention", i) for i in ids]
expect("prove text", run("prove", "--convention", "all"),
       b"\n".join(b"convention: " + (i + suffix).encode() + b"\n\n" + s for i, s in zip(ids, single))
       + b"\n24 conventions: 24 with every theorem proven, 0 with a theorem refuted or undecided\n")

# prove, JSON: an array of the single objects, each with "convention" first.
single = [run("prove", "--convention", i, "--format", "json") for i in ids]
whole = run("prove", "--convention", "all", "--format", "json")
expect("prove json", whole, b"[\n" + b",\n".join(b'{\n  "convention": "' + (i + suffix).encode() + b'",\n' + s[2:-1]
                                              for i, s in zip(ids, single)) + b"\n]\n")
parsed = json.loads(whole)
if [p.pop("convention") for p in parsed] != [i + suffix for i in ids] or parsed != [json.loads(s) for s in single]:
    failures.append("prove json: the parsed array is not the single objects")

# table: the JSON objects in an array, the Markdown documents one after another.
single = [run("table", "--convention", i, "--format", "json") for i in ids]
expect("table json", run("table", "--convention", "all", "--format", "json"),
       b"[\n" + b",\n".join(s[:-1] for s in single) + b"\n]\n")
expect("table md", run("table", "--convention", "all"), b"\n".join(run("table", "--convention", i) for i in ids))

for f in failures:
    print(f)
sys.exit(1 if failures else 0)
