#!/usr/bin/python3
"""rotproof convert against scipy (Debian python3-scipy): random rotations, each given as Euler
angles in one of the 48 conventions (24, active and passive) to `rotproof convert --format json`,
must agree with scipy's from_euler / as_matrix / as_quat / as_rotvec / as_euler for every one of
the 24 conventions (scipy's spelling; passive = the inverse rotation) to 1e-12 (angles compared
in radians, modulo a turn). One process per rotation (convert has no batch mode yet): 1,000
rotations by default, about 25 s on 2 cores (10,000 take about 4 minutes: ROTPROOF_SCIPY_ROTATIONS=10000).
A negative control checks that the comparison does detect a mismatch.

usage: against_scipy.py ROTPROOF"""
import json
import math
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np
from scipy.spatial.transform import Rotation

TOL = 1e-12
binary = sys.argv[1]
count = int(os.environ.get("ROTPROOF_SCIPY_ROTATIONS", "1000"))
conventions = json.loads(subprocess.check_output([binary, "conventions", "--format", "json"]))
assert len(conventions) == 24


def scipy_name(c):
    # intrinsic: scipy's uppercase letters; extrinsic: lowercase (also listed among the aliases).
    return c["sequence"] if c["frame"] == "intrinsic" else c["sequence"].lower()


def angle_gap_radians(a_deg, b_deg):
    d = (a_deg - b_deg) % 360.0
    return math.radians(min(d, 360.0 - d))


def convert(conv_id, passive, angles):
    args = [binary, "convert", "--euler=" + ",".join(repr(float(a)) for a in angles), "--convention", conv_id,
            "--format", "json"] + (["--passive"] if passive else [])
    return json.loads(subprocess.check_output(args))


def compare(doc, rotation):
    """Largest disagreements of one conversion with scipy: {part: error}; skipped decodes near a pole."""
    errors = {}
    m = np.array([[float(x) for x in row] for row in doc["matrix_decimal"]])
    errors["matrix"] = float(np.abs(m - rotation.as_matrix()).max())
    qd = doc["quaternion_decimal"]
    q = np.array([float(qd[k]) for k in ("x", "y", "z", "w")])
    s = rotation.as_quat()
    errors["quaternion"] = float(min(np.abs(q - s).max(), np.abs(q + s).max()))
    angle = float(doc["angle_decimal"])
    skipped = 0
    if angle < 179.999:  # at a half turn the rotation vector's sign is a choice
        rv = np.radians([float(x) for x in doc["rotvec_decimal"]])
        errors["rotvec"] = float(np.abs(rv - rotation.as_rotvec()).max())
    worst = 0.0
    for entry in doc["conventions"]:
        c = next(c for c in conventions if c["id"] == entry["id"])
        r = rotation.inv() if entry["passive"] else rotation
        theirs = r.as_euler(scipy_name(c), degrees=True)
        ours = [float(x) for x in entry["angles_decimal"]]
        proper = c["sequence"][0] == c["sequence"][2]
        pole = abs(math.sin(math.radians(ours[1]))) if proper else abs(math.cos(math.radians(ours[1])))
        if pole < 1e-4:  # first and third are ill-conditioned there, in scipy's double arithmetic
            skipped += 1
            continue
        # Compared as rotations' angles: the same triple up to whole turns.
        worst = max(worst, max(angle_gap_radians(o, t) for o, t in zip(ours, theirs)))
    errors["euler"] = worst
    return errors, skipped


def one(k, rng_angles):
    c = conventions[k % 24]
    passive = (k // 24) % 2 == 1
    a, b, g = rng_angles
    proper = c["sequence"][0] == c["sequence"][2]
    angles = [a, (b + 90.0) if proper else b, g]
    doc = convert(c["id"], passive, angles)
    rotation = Rotation.from_euler(scipy_name(c), angles, degrees=True)
    if passive:
        rotation = rotation.inv()
    errors, skipped = compare(doc, rotation)
    # The input convention's own entry gives the input angles back (they are canonical here).
    own = next(e for e in doc["conventions"] if e["id"] == c["id"] and e["passive"] == passive)
    errors["input"] = max(angle_gap_radians(float(o), t) for o, t in zip(own["angles_decimal"], angles))
    return k, errors, skipped


def main():
    rng = np.random.default_rng(18)
    draws = [(rng.uniform(-179.0, 179.0), rng.uniform(-89.0, 89.0), rng.uniform(-179.0, 179.0)) for _ in range(count)]
    worst = {}
    failures = []
    skipped_total = 0
    with ThreadPoolExecutor(max_workers=2) as pool:
        for k, errors, skipped in pool.map(lambda k: one(k, draws[k]), range(count)):
            skipped_total += skipped
            for part, e in errors.items():
                worst[part] = max(worst.get(part, 0.0), e)
                if not e <= TOL:
                    failures.append(f"rotation {k} ({conventions[k % 24]['id']}{', passive' if (k // 24) % 2 else ''}, "
                                    f"{draws[k]}): {part} differs by {e:.3g}")
    # Negative control: a passive conversion compared as if active must be caught.
    doc = convert("ZYX", True, [30.0, 20.0, 10.0])
    control, _ = compare(doc, Rotation.from_euler("ZYX", [30.0, 20.0, 10.0], degrees=True))
    if control["matrix"] <= TOL or control["euler"] <= TOL:
        failures.append(f"negative control: a passive rotation compared as active passed ({control}): the test cannot fail")
    print(f"{count} rotations x 48 conventions, each converted by rotproof and by scipy; largest differences: "
          + ", ".join(f"{p} {e:.2g}" for p, e in sorted(worst.items())) + f"; {skipped_total} decodes within 1e-4 of a pole skipped")
    if failures:
        print(f"{len(failures)} disagreements beyond {TOL}:")
        for f in failures[:20]:
            print("  " + f)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
