# Writes a table in the style of scipy's own tests: heading-attitude-bank angles and scipy's matrix for them printed to 7 decimals.
# Usage: /usr/bin/python3 scipy_table.py OUT.csv
#   scipy's test_rotation.py states its expected matrices with 7 decimals; this table does the
#   same for 40 triples (6 on 15-degree multiples, the rest not): columns heading, attitude, bank
#   (degrees, rotproof's intrinsic-YZX, scipy's 'YZX') and m00 ... m22, the entries of
#   Rotation.from_euler('YZX', angles, degrees=True).as_matrix() written with '%.7f'. So every
#   entry is within 5e-8 of the true one: `rotproof validate --convention intrinsic-YZX
#   --tolerance 1e-7` passes every row, the default tolerance 1e-9 fails most of them as rounded.
#   The angles come from fixed integer formulas, so the same scipy gives the same bytes.
import sys

from scipy.spatial.transform import Rotation

MATRIX = ["m00", "m01", "m02", "m10", "m11", "m12", "m20", "m21", "m22"]

# On 15-degree multiples (the kind of values a published table uses); attitude is never +-90,
# so no row is at gimbal lock and rounding is the only thing wrong with the table.
ON_FIFTEENS = [(30, 45, 60), (-45, 30, -120), (90, 15, -30), (135, -60, 45), (180, 75, -150), (-165, -15, 105)]
VARIED = 34


def millidegrees_text(milli):
    """An angle given in thousandths of a degree, as exact decimal text (e.g. -12345 -> -12.345)."""
    sign = "-" if milli < 0 else ""
    return f"{sign}{abs(milli) // 1000}.{abs(milli) % 1000:03d}"


def varied_triples():
    """Spread-out angles with three decimals, off the 15-degree grid: heading and bank in
    (-180, 180), attitude in (-88, 88)."""
    triples = []
    for k in range(VARIED):
        heading = (k * 97313 + 13721) % 359000 - 179500
        attitude = (k * 41171 + 7303) % 176000 - 88000
        bank = (k * 151607 + 2909) % 359000 - 179500
        triples.append(tuple(millidegrees_text(m) for m in (heading, attitude, bank)))
    return triples


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: scipy_table.py OUT.csv")
    rows = [tuple(str(a) for a in t) for t in ON_FIFTEENS] + varied_triples()
    angles = [[float(a) for a in row] for row in rows]
    matrices = Rotation.from_euler("YZX", angles, degrees=True).as_matrix()
    with open(sys.argv[1], "w") as out:
        out.write(",".join(["heading", "attitude", "bank", *MATRIX]) + "\n")
        for row, m in zip(rows, matrices):
            out.write(",".join([*row, *("%.7f" % x for x in m.reshape(9))]) + "\n")


if __name__ == "__main__":
    main()
