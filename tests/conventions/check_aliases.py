# Checks every alias `rotproof conventions` lists against the library it names (scipy, transforms3d).
"""Usage: /usr/bin/python3 check_aliases.py ROTPROOF [--step S] [--self-test]

For every convention of `ROTPROOF conventions --format json` and every alias it lists, the
exact matrices of `ROTPROOF table --convention ID --step S --format json` (default step 30) are
compared, to 1e-12, with the matrices the named library builds from the same angles:

- three letters (scipy): Rotation.from_euler(alias, angles, degrees=True).as_matrix(); scipy
  reads uppercase as intrinsic and lowercase as extrinsic;
- 'r' or 's' and three letters (transforms3d): transforms3d.euler.euler2mat(*radians,
  axes=alias); 'r' is a rotating (intrinsic) frame, 's' a static (extrinsic) one;
- aerospace digits "n-m-k" (1 = x, 2 = y, 3 = z, body axes, intrinsic) and the names below stand
  for a convention; they are checked through scipy with the meaning written down here, which
  this script owns and does not take from rotproof:
      heading-attitude-bank, baker  intrinsic Y-Z'-X'' (Baker, euclideanspace.com)   scipy 'YZX'
      yaw-pitch-roll, aerospace     intrinsic Z-Y'-X'' (Tait-Bryan, aircraft)         scipy 'ZYX'
      roll-pitch-yaw, rpy           fixed axes X, Y, Z (ROS REP 103, tf's 'sxyz')       scipy 'xyz'
                                    and transforms3d's default axes='sxyz'

Angles: angle k of rotproof's angle list is about axis sequence[k], which is also the order both
libraries take. Tested orientations: every orientation of the table whose three canonical angles
are non-zero (so the order of the rotations matters), at its canonical angles and at every grid
combination that reaches it. The same is done for `--passive` (rotproof's transposed matrices)
against scipy's .inv() and transforms3d's transpose.

Prints one line per alias, "OK alias -> id (library, N orientations, M angle triples)" or
"FAIL alias -> id (...): the first mismatch", then a summary line; exits 1 on any failure.

--self-test feeds the same checker deliberately wrong claims (intrinsic and extrinsic swapped,
's' for 'r', a digit alias moved onto the extrinsic convention, a passive table taken as active)
and exits 0 only if every one of them is reported as FAIL: a checker that cannot fail proves
nothing.
"""
import argparse
import concurrent.futures
import functools
import json
import math
import re
import subprocess
import sys

import numpy as np
import scipy
import transforms3d
import transforms3d.euler
from scipy.spatial.transform import Rotation

TOLERANCE = 1e-12

# The meaning of each named alias, independent of rotproof: (scipy sequence, also transforms3d axes or None).
NAMED = {
    "heading-attitude-bank": ("YZX", None),
    "baker": ("YZX", None),
    "yaw-pitch-roll": ("ZYX", None),
    "aerospace": ("ZYX", None),
    "roll-pitch-yaw": ("xyz", "sxyz"),
    "rpy": ("xyz", "sxyz"),
}
DIGIT_AXIS = {"1": "X", "2": "Y", "3": "Z"}
EXACT_RE = re.compile(r"^[0-9sqrt()+\-*/ ]+$")


def run_json(rotproof, *args):
    proc = subprocess.run([rotproof, *args], capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"{rotproof} {' '.join(args)}: exit {proc.returncode}: {proc.stderr.strip()}")
    return json.loads(proc.stdout)


@functools.lru_cache(maxsize=None)
def exact_to_float(text):
    """An exact value as rotproof prints it ("(sqrt(2) + sqrt(6))/4") as a double."""
    if not EXACT_RE.match(text):
        raise ValueError(f"exact_to_float(): not an exact value: {text!r}")
    return float(eval(text, {"__builtins__": {}}, {"sqrt": math.sqrt}))  # noqa: S307 (checked above)


class Cases:
    """The angle triples (degrees, in the convention's angle order) and rotproof's matrix for each."""

    def __init__(self, table):
        names = table["convention"]["angles"]
        angles, matrices = [], []
        self.orientations = 0
        for o in table["orientations"]:
            canonical = [o["angles"][n] for n in names]
            if any(a == 0 for a in canonical):
                continue
            self.orientations += 1
            m = [[exact_to_float(e) for e in row] for row in o["matrix"]]
            for triple in [canonical] + [list(c) for c in o["combinations"]]:
                angles.append(triple)
                matrices.append(m)
        self.angles = np.array(angles, dtype=float)
        self.matrices = np.array(matrices, dtype=float)


def library_matrices(alias, angles_deg, passive):
    """(library name, matrices) for the alias, or raises KeyError if no library is known for it."""
    if re.fullmatch(r"[XYZ]{3}|[xyz]{3}", alias):
        seqs = [("scipy " + scipy.__version__, alias, "scipy")]
    elif re.fullmatch(r"[rs][xyz]{3}", alias):
        seqs = [("transforms3d " + transforms3d.__version__, alias, "transforms3d")]
    elif re.fullmatch(r"[123]-[123]-[123]", alias):
        seqs = [("scipy " + scipy.__version__ + ", digits as body axes",
                 "".join(DIGIT_AXIS[d] for d in alias.split("-")), "scipy")]
    elif alias in NAMED:
        seq, t3d = NAMED[alias]
        seqs = [("scipy " + scipy.__version__ + f" '{seq}'", seq, "scipy")]
        if t3d:
            seqs.append((f"transforms3d '{t3d}'", t3d, "transforms3d"))
    else:
        raise KeyError(alias)
    out = []
    for label, seq, lib in seqs:
        if lib == "scipy":
            rot = Rotation.from_euler(seq, angles_deg, degrees=True)
            if passive:
                rot = rot.inv()
            mats = rot.as_matrix()
        else:
            rad = np.radians(angles_deg)
            mats = np.array([transforms3d.euler.euler2mat(*r, axes=seq) for r in rad])
            if passive:
                mats = np.transpose(mats, (0, 2, 1))
        out.append((label, mats))
    return out


def check(alias, conv_id, cases, passive):
    """(ok, line) for one alias against one table's cases."""
    tag = " --passive" if passive else ""
    try:
        libs = library_matrices(alias, cases.angles, passive)
    except KeyError:
        return False, f"FAIL {alias} -> {conv_id}{tag} (no library known for this alias)"
    if cases.orientations == 0:
        return False, f"FAIL {alias} -> {conv_id}{tag} (no orientation with three non-zero angles)"
    labels = []
    for label, mats in libs:
        err = np.abs(mats - cases.matrices).max(axis=(1, 2))
        bad = np.nonzero(err > TOLERANCE)[0]
        if bad.size:
            i = bad[0]
            return False, (f"FAIL {alias} -> {conv_id}{tag} ({label}: {bad.size} of {len(err)} angle triples "
                           f"differ; first {cases.angles[i].tolist()}: error {err[i]:.3g})")
        labels.append(label)
    return True, (f"OK {alias} -> {conv_id}{tag} ({'; '.join(labels)}, {cases.orientations} orientations, "
                  f"{len(cases.angles)} angle triples)")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("rotproof")
    parser.add_argument("--step", default="30")
    parser.add_argument("--self-test", action="store_true")
    args = parser.parse_args()

    conventions = run_json(args.rotproof, "conventions", "--format", "json")
    if len(conventions) != 24:
        print(f"FAIL: {len(conventions)} conventions listed, expected 24")
        return 1
    cases = {}

    def cases_for(conv_id, passive):
        key = (conv_id, passive)
        if key not in cases:
            extra = ["--passive"] if passive else []
            cases[key] = Cases(run_json(args.rotproof, "table", "--convention", conv_id, *extra,
                                        "--step", args.step, "--format", "json"))
        return cases[key]

    if args.self_test:
        # Wrong claims, each of which the checker must reject.
        wrong = [
            ("yzx", "intrinsic-YZX", False, False),   # extrinsic letters on the intrinsic convention
            ("ZYX", "extrinsic-ZYX", False, False),   # intrinsic letters on the extrinsic convention
            ("syzx", "intrinsic-YZX", False, False),  # transforms3d static for rotating
            ("rxyz", "extrinsic-XYZ", False, False),  # transforms3d rotating for static
            ("2-3-1", "extrinsic-YZX", False, False),  # digits are intrinsic
            ("rpy", "intrinsic-XYZ", False, False),   # rpy is fixed axes
            ("ZXZ", "intrinsic-ZXZ", True, False),    # the passive table checked as active
            ("ZXZ", "intrinsic-ZXZ", False, True),    # the active table checked as passive
            ("YZX", "intrinsic-ZYX", False, False),   # another sequence
        ]
        missed = 0
        for alias, conv_id, table_passive, check_passive in wrong:
            ok, line = check(alias, conv_id, cases_for(conv_id, table_passive), check_passive)
            if ok:
                missed += 1
                print(f"MISSED wrong claim: {line}")
            else:
                print(f"caught wrong claim: {line}")
        print(f"self-test: {len(wrong) - missed} passed, {missed} failed")
        return 1 if missed else 0

    # The 48 tables are independent processes: fetch them a few at a time.
    with concurrent.futures.ThreadPoolExecutor(max_workers=4) as pool:
        list(pool.map(lambda key: cases_for(*key), [(c["id"], p) for c in conventions for p in (False, True)]))

    failures = total = 0
    for conv in conventions:
        for alias in conv["aliases"]:
            for passive in (False, True):
                ok, line = check(alias, conv["id"], cases_for(conv["id"], passive), passive)
                total += 1
                failures += 0 if ok else 1
                print(line)
    # Every scipy and transforms3d spelling of the 24 sequences must be claimed by some convention.
    claimed = {a for c in conventions for a in c["aliases"]}
    for seq in sorted({c["sequence"] for c in conventions}):
        for spelling in (seq.upper(), seq.lower(), "r" + seq.lower(), "s" + seq.lower()):
            if spelling not in claimed:
                total += 1
                failures += 1
                print(f"FAIL {spelling}: not listed as an alias of any convention")
    print(f"aliases: {total - failures} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
