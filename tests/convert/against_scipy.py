#!/usr/bin/python3
"""rotproof convert against scipy (Debian python3-scipy): 10,000 random rotations, each given as
Euler angles in one of the 48 conventions (24, active and passive; scipy's spelling: 'ZYX'
intrinsic, 'zyx' extrinsic) to batch mode (`rotproof convert --from euler:NAME`), must agree with
scipy's from_euler / as_matrix / as_quat / as_rotvec / as_euler for every one of the 24
conventions, active and passive (passive = the inverse rotation), to 1e-12 (angles compared in
radians, modulo a turn; decodes within 1e-4 of a pole skipped, where scipy's double arithmetic
loses the first and third angles). The input convention's own columns must give the input back.
1,000 of scipy's quaternions (as_quat) are read back with --from quaternion and compared the same way.
A negative control checks that the comparison does detect a mismatch. About 15 s on 2 cores.

usage: against_scipy.py ROTPROOF   (ROTPROOF_SCIPY_ROTATIONS=N for another count)"""
import io
import json
import math
import os
import subprocess
import sys

import numpy as np
from scipy.spatial.transform import Rotation

TOL = 1e-12
binary = sys.argv[1]
count = int(os.environ.get("ROTPROOF_SCIPY_ROTATIONS", "10000"))
conventions = json.loads(subprocess.check_output([binary, "conventions", "--format", "json"]))
assert len(conventions) == 24


def scipy_name(c):
    # intrinsic: scipy's uppercase letters; extrinsic: lowercase (rotproof accepts both spellings).
    return c["sequence"] if c["frame"] == "intrinsic" else c["sequence"].lower()


def target(c, passive):
    return "euler:" + scipy_name(c) + (":passive" if passive else "")


TARGETS = [(c, passive) for c in conventions for passive in (False, True)]
TO = ",".join(["matrix", "quaternion-xyzw", "rotvec"] + [target(c, p) for c, p in TARGETS])


def convert(c, passive, angles):
    """rotproof's batch output for rows of angles (degrees) in convention c: {column: array}."""
    text = "a,b,c\n" + "".join(",".join(repr(float(x)) for x in row) + "\n" for row in angles)
    return run_batch(["--from", "euler:" + scipy_name(c)] + (["--passive"] if passive else []), text, len(angles))


def convert_quaternions(quats):
    """rotproof's batch output for scipy's quaternions (x, y, z, w, as as_quat writes them)."""
    text = "qx,qy,qz,qw\n" + "".join(",".join(repr(float(x)) for x in row) + "\n" for row in quats)
    return run_batch(["--from", "quaternion"], text, len(quats))


def run_batch(from_args, text, rows):
    args = [binary, "convert"] + from_args + ["--to", TO, "-"]
    out = subprocess.run(args, input=text.encode(), capture_output=True, check=True).stdout.decode()
    header, _, body = out.partition("\n")
    names = header.split(",")
    values = np.loadtxt(io.StringIO(body), delimiter=",", ndmin=2)
    assert values.shape == (rows, len(names)), (values.shape, len(names))
    return {name: values[:, i] for i, name in enumerate(names)}


def angle_gap_radians(a_deg, b_deg):
    d = np.mod(a_deg - b_deg, 360.0)
    return np.radians(np.minimum(d, 360.0 - d))


def euler_columns(cols, c, passive):
    prefix = target(c, passive)[len("euler:"):] + "."
    return np.column_stack([cols[prefix + name] for name in c["angles"]])


def compare(cols, rotation):
    """Largest disagreement per part of rotproof's columns with scipy's rotations; skipped decodes."""
    errors = {}
    m = np.stack([np.column_stack([cols[f"m{r}{k}"] for k in range(3)]) for r in range(3)], axis=1)
    errors["matrix"] = float(np.abs(m - rotation.as_matrix()).max())
    q = np.column_stack([cols[k] for k in ("qx", "qy", "qz", "qw")])
    s = rotation.as_quat()
    errors["quaternion"] = float(np.minimum(np.abs(q - s).max(axis=1), np.abs(q + s).max(axis=1)).max())
    rv = np.radians(np.column_stack([cols[k] for k in ("rotvec_x", "rotvec_y", "rotvec_z")]))
    away_from_half_turn = np.linalg.norm(rv, axis=1) < math.radians(179.999)  # there the sign is a choice
    errors["rotvec"] = float(np.abs(rv - rotation.as_rotvec())[away_from_half_turn].max(initial=0.0))
    worst, skipped = 0.0, 0
    for c, passive in TARGETS:
        ours = euler_columns(cols, c, passive)
        theirs = (rotation.inv() if passive else rotation).as_euler(scipy_name(c), degrees=True)
        proper = c["sequence"][0] == c["sequence"][2]
        middle = np.radians(ours[:, 1])
        pole = np.abs(np.sin(middle)) if proper else np.abs(np.cos(middle))
        regular = pole >= 1e-4
        skipped += int((~regular).sum())
        worst = max(worst, float(angle_gap_radians(ours, theirs)[regular].max(initial=0.0)))
    errors["euler"] = worst
    return errors, skipped


def main():
    rng = np.random.default_rng(18)
    draws = np.column_stack([rng.uniform(-179.0, 179.0, count), rng.uniform(-89.0, 89.0, count),
                             rng.uniform(-179.0, 179.0, count)])
    worst, failures, skipped_total = {}, [], 0
    for k, (c, passive) in enumerate(TARGETS):
        rows = np.arange(k, count, len(TARGETS))
        if rows.size == 0:
            continue
        angles = draws[rows].copy()
        if c["sequence"][0] == c["sequence"][2]:
            angles[:, 1] += 90.0  # proper Euler: the middle angle in (1, 179)
        cols = convert(c, passive, angles)
        rotation = Rotation.from_euler(scipy_name(c), angles, degrees=True)
        if passive:
            rotation = rotation.inv()
        errors, skipped = compare(cols, rotation)
        skipped_total += skipped
        # The input convention's own columns give the input back (the draws are canonical).
        errors["input"] = float(angle_gap_radians(euler_columns(cols, c, passive), angles).max())
        for part, e in errors.items():
            worst[part] = max(worst.get(part, 0.0), e)
            if not e <= TOL:
                failures.append(f"{rows.size} rotations from {target(c, passive)}: {part} differs by {e:.3g}")
    # scipy's own quaternions (doubles, unit to rounding) read back: the same rotations.
    rotation = Rotation.from_euler("ZYX", draws[:1000], degrees=True)
    errors, skipped = compare(convert_quaternions(rotation.as_quat()), rotation)
    skipped_total += skipped
    for part, e in errors.items():
        worst["from-quaternion " + part] = e
        if not e <= TOL:
            failures.append(f"1000 rotations from scipy's as_quat: {part} differs by {e:.3g}")
    # Negative control: passive conversions compared as if active must be caught.
    c = next(c for c in conventions if c["id"] == "intrinsic-ZYX")
    control_angles = draws[:20]
    control, _ = compare(convert(c, True, control_angles), Rotation.from_euler("ZYX", control_angles, degrees=True))
    if control["matrix"] <= TOL or control["euler"] <= TOL:
        failures.append(f"negative control: passive rotations compared as active passed ({control}): the test cannot fail")
    print(f"{count} rotations from 48 conventions and 1000 from scipy's quaternions, each converted by rotproof's "
          f"batch mode and by scipy to the matrix, quaternion, rotation vector and 48 conventions' angles; largest differences: "
          + ", ".join(f"{p} {e:.2g}" for p, e in sorted(worst.items()))
          + f"; {skipped_total} decodes within 1e-4 of a pole skipped")
    if failures:
        print(f"{len(failures)} disagreements beyond {TOL}:")
        for f in failures[:20]:
            print("  " + f)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
