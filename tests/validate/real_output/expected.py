# Independent oracle for the real-library fixtures: which rows fail to rebuild their matrix, and why.
# Usage: /usr/bin/python3 expected.py FIXTURE_DIR [--rows] [--format text|json]
#   Reads FIXTURE_DIR/index.csv (file, convention, angles, decoder) and every fixture it names.
#   Per row: the library's angles are turned into a matrix here (float64, numpy, nothing from
#   rotproof) and compared with the row's matrix; the row fails when an entry differs by more
#   than 1e-9. Failing rows are classified:
#     free-angle-forced-to-zero  the third angle is exactly 0, the matrix is near the pole
#                                (|pole entry| > 0.9999999, three.js's test) but not at it.
#     precision-lost-at-pole     the middle angle is within 2e-5 degrees of the pole and the
#                                rebuild error is below 1e-6 (asin/acos of an entry next to +-1).
#     other                      anything else (printed in full).
#   A row that fits both (scipy sets the free angle to 0 and loses the middle angle's digits)
#   is precision-lost-at-pole when putting the matrix's own middle angle (from atan2 of the
#   entries, accurate at the pole) in place of the library's makes it pass, else
#   free-angle-forced-to-zero. "At the pole" allows the other entries of the pole entry's row and
#   column to be below 1e-20 (rotproof rounds some exact zeros to ~1e-58).
#   Prints one summary line per fixture; --rows also prints every failing row. Exit 0.
import csv
import json
import math
import os
import sys

import numpy as np

TOLERANCE = 1e-9
POLE_ENTRY = 0.9999999  # three.js: Math.abs(m13) < 0.9999999 decides "not at the pole"
POLE_DEGREES = 2e-5  # the near-pole-1e-5 family sits 1e-5 degrees from the pole
PRECISION_ERROR = 1e-6
AT_POLE_RESIDUE = 1e-20
MATRIX = ["m00", "m01", "m02", "m10", "m11", "m12", "m20", "m21", "m22"]
AXIS = {"X": 0, "Y": 1, "Z": 2}


def axis_rotation(axis, t):
    """The active rotation by t radians about axis 0 (x), 1 (y) or 2 (z)."""
    c, s = math.cos(t), math.sin(t)
    if axis == 0:
        return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
    if axis == 1:
        return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


class Convention:
    """intrinsic-ABC: R = R_A(t1) R_B(t2) R_C(t3); extrinsic-ABC: R = R_C(t3) R_B(t2) R_A(t1)."""

    def __init__(self, name):
        frame, seq = name.split("-")
        if frame not in ("intrinsic", "extrinsic") or len(seq) != 3 or any(a not in AXIS for a in seq):
            raise ValueError(f"Convention(): not a convention: {name}")
        self.name = name
        self.extrinsic = frame == "extrinsic"
        self.axes = [AXIS[a] for a in seq]
        self.proper = self.axes[0] == self.axes[2]
        # The entry that is +-sin(middle) (Tait-Bryan) or cos(middle) (proper Euler): row of the
        # outermost factor's axis, column of the innermost one.
        outer, inner = (self.axes[2], self.axes[0]) if self.extrinsic else (self.axes[0], self.axes[2])
        self.pole_entry = (outer, inner)

    def matrix(self, t):
        r = [axis_rotation(a, x) for a, x in zip(self.axes, t)]
        return r[2] @ r[1] @ r[0] if self.extrinsic else r[0] @ r[1] @ r[2]

    def pole_distance_degrees(self, middle_degrees):
        """How far the middle angle is from the nearest singular value (Tait-Bryan: 90 + 180k; proper: 180k)."""
        shifted = middle_degrees if self.proper else middle_degrees - 90.0
        r = abs(math.fmod(shifted, 180.0))
        return min(r, 180.0 - r)

    def at_pole(self, m):
        """At the pole: the pole entry is +-1 and the rest of its row and column are (all but) 0."""
        p, q = self.pole_entry
        rest = [m[p][j] for j in range(3) if j != q] + [m[i][q] for i in range(3) if i != p]
        return abs(m[p][q]) == 1.0 and all(abs(x) < AT_POLE_RESIDUE for x in rest)

    def matrix_pole_distance(self, m):
        """The matrix's own distance from the pole, radians: the rest of the pole entry's row is
        cos(middle) (Tait-Bryan) or sin(middle) (proper Euler) times a unit vector, so this atan2
        keeps every digit where asin/acos of the pole entry would lose half of them."""
        p, q = self.pole_entry
        rest = [m[p][j] for j in range(3) if j != q]
        return math.atan2(math.hypot(*rest), abs(m[p][q]))

    def nearest_pole_degrees(self, middle_degrees):
        """The singular value of the middle angle nearest to it."""
        if self.proper:
            return 180.0 * round(middle_degrees / 180.0)
        return 90.0 + 180.0 * round((middle_degrees - 90.0) / 180.0)


def middle_explains(conv, degrees, matrix):
    """Whether the row passes once its middle angle is the matrix's own (on either side of the pole)."""
    pole = conv.nearest_pole_degrees(degrees[1])
    distance = math.degrees(conv.matrix_pole_distance(matrix))
    for middle in (pole - distance, pole + distance):
        t = [math.radians(degrees[0]), math.radians(middle), math.radians(degrees[2])]
        if float(np.max(np.abs(conv.matrix(t) - matrix))) <= TOLERANCE:
            return True
    return False


def classify(conv, degrees, matrix, error):
    """The row's class, and whether it met the conditions of both named classes."""
    p, q = conv.pole_entry
    forced = degrees[2] == 0.0 and not conv.at_pole(matrix) and abs(matrix[p][q]) > POLE_ENTRY
    imprecise = conv.pole_distance_degrees(degrees[1]) <= POLE_DEGREES and error < PRECISION_ERROR
    both = forced and imprecise
    if imprecise and (not forced or middle_explains(conv, degrees, matrix)):
        return "precision-lost-at-pole", both
    if forced:
        return "free-angle-forced-to-zero", both
    return "other", both


def check_fixture(path, conv, unit):
    """Every row's verdict: (line, family, angles text, error, class or None, met both classes)."""
    results = []
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        if header[0] != "family" or header[4:] != MATRIX or len(header) != 13:
            raise ValueError(f"check_fixture(): {path}: unexpected header {header}")
        for line, fields in enumerate(reader, start=2):
            angles = [float(x) for x in fields[1:4]]
            radians = angles if unit == "rad" else [math.radians(x) for x in angles]
            degrees = [math.degrees(x) for x in angles] if unit == "rad" else angles
            m = np.array([float(x) for x in fields[4:13]]).reshape(3, 3)
            error = float(np.max(np.abs(conv.matrix(radians) - m)))
            verdict, both = (None, False) if error <= TOLERANCE else classify(conv, degrees, m, error)
            results.append((line, fields[0], fields[1:4], error, verdict, both))
    return results


def main():
    args = sys.argv[1:]
    show_rows = "--rows" in args
    as_json = "--format" in args and args[args.index("--format") + 1] == "json"
    dirs = [a for i, a in enumerate(args) if not a.startswith("--") and (i == 0 or args[i - 1] != "--format")]
    if len(dirs) != 1:
        sys.exit("usage: expected.py FIXTURE_DIR [--rows] [--format text|json]")
    folder = dirs[0]
    classes = ["free-angle-forced-to-zero", "precision-lost-at-pole", "other"]
    report = []
    with open(os.path.join(folder, "index.csv"), newline="") as f:
        index = list(csv.DictReader(f))
    for entry in index:
        conv = Convention(entry["convention"])
        results = check_fixture(os.path.join(folder, entry["file"]), conv, entry["angles"])
        failing = [r for r in results if r[4] is not None]
        counts = {c: sum(1 for r in failing if r[4] == c) for c in classes}
        near = sum(1 for r in results if abs(r[3] - TOLERANCE) < 1e-3 * TOLERANCE)
        report.append({"file": entry["file"], "convention": entry["convention"], "angles": entry["angles"],
                       "rows": len(results), "failing": len(failing), "classes": counts,
                       "failing_rows": [{"line": r[0], "family": r[1], "angles": r[2], "error": r[3], "class": r[4],
                                         "both_classes": r[5]}
                                        for r in failing],
                       "near_tolerance": near})
    if as_json:
        json.dump(report, sys.stdout, indent=1)
        sys.stdout.write("\n")
        return
    for fixture in report:
        counts = ", ".join(f"{c}: {n}" for c, n in fixture["classes"].items())
        print(f"{fixture['file']} ({fixture['convention']}, {fixture['angles']}): rows {fixture['rows']}, "
              f"failing {fixture['failing']} ({counts})")
        if fixture["near_tolerance"]:
            print(f"  note: {fixture['near_tolerance']} rows have an error within 0.1% of the tolerance")
        for r in fixture["failing_rows"]:
            if show_rows or r["class"] == "other":
                print(f"  line {r['line']} {r['family']}: angles {','.join(r['angles'])}, "
                      f"error {r['error']:.3g}, {r['class']}{' (met both)' if r['both_classes'] else ''}")


if __name__ == "__main__":
    main()
