# Decodes rotproof's rows at and near gimbal lock with scipy's Rotation.as_euler for one sequence, writing a fixture CSV.
# Usage: /usr/bin/python3 scipy_decode.py SEQ STRESS.csv GRID.csv > scipy-FRAME-SEQ.csv
#   SEQ is scipy's spelling: 'YZX' intrinsic, 'yzx' extrinsic (rotproof reads the same spelling).
#   STRESS.csv is `rotproof vectors --stress --convention SEQ`: its `pole` and `near-pole-*` rows
#   are kept. GRID.csv is `rotproof vectors --step 45 --convention SEQ`: its rows whose middle
#   angle is at the pole (Tait-Bryan +-90, proper Euler 0 or 180) are kept, as family `grid`.
#   Output: family, the convention's angle names, m00 ... m22; the angles are what
#   Rotation.from_matrix(m).as_euler(SEQ, degrees=True) returned, the matrix is the input's text.
import csv
import sys
import warnings

import numpy as np
from scipy.spatial.transform import Rotation

MATRIX = ["m00", "m01", "m02", "m10", "m11", "m12", "m20", "m21", "m22"]
NOT_ANGLES = set(MATRIX) | {"family", "qw", "qx", "qy", "qz", "axis_x", "axis_y", "axis_z", "angle"}


def read(path):
    """The header, the three angle names (in file order) and the rows as dicts of text."""
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        names = [n for n in reader.fieldnames if n not in NOT_ANGLES]
        rows = list(reader)
    if len(names) != 3:
        sys.exit(f"scipy_decode: {path}: expected three angle columns, found {names}")
    return names, rows


def middle_at_pole(degrees, proper):
    """Whether a grid angle (a multiple of 45 in [0, 360)) is where the sequence is singular."""
    turn = float(degrees) % 360.0
    return turn in ((0.0, 180.0) if proper else (90.0, 270.0))


def main():
    if len(sys.argv) != 4:
        sys.exit("usage: scipy_decode.py SEQ STRESS.csv GRID.csv")
    seq, stress_path, grid_path = sys.argv[1:]
    proper = seq[0].lower() == seq[2].lower()
    names, stress = read(stress_path)
    grid_names, grid = read(grid_path)
    if grid_names != names:
        sys.exit(f"scipy_decode: angle names differ: {names} vs {grid_names}")
    rows = [r for r in stress if r["family"] == "pole" or r["family"].startswith("near-pole-")]
    rows += [dict(r, family="grid") for r in grid if middle_at_pole(r[names[1]], proper)]

    matrices = np.array([[float(r[m]) for m in MATRIX] for r in rows]).reshape(-1, 3, 3)
    with warnings.catch_warnings():
        # At gimbal lock scipy warns and sets one angle to zero; that is what the fixture records.
        warnings.simplefilter("ignore")
        angles = Rotation.from_matrix(matrices).as_euler(seq, degrees=True)

    out = sys.stdout
    out.write(",".join(["family", *names, *MATRIX]) + "\n")
    for row, triple in zip(rows, angles):
        fields = [row["family"], *("%.17g" % a for a in triple), *(row[m] for m in MATRIX)]
        out.write(",".join(fields) + "\n")


if __name__ == "__main__":
    main()
