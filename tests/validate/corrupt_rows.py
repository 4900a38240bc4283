# Copies a validate CSV with deliberate mistakes on chosen rows; prints "LINE KIND" for each corrupted row.
# corrupt_rows.py IN OUT deg|rad: a sign flipped, two entries swapped, a transposed matrix, the conjugate
# quaternion (when the file has one), and a decoder that snaps to the pole; on grid and on random rows.
import math
import sys


def matrix_yzx(h, a, b):
    """Ry(h) Rz(a) Rx(b), radians, row-major."""
    def mul(p, q):
        return [[sum(p[i][k] * q[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    ry = [[math.cos(h), 0, math.sin(h)], [0, 1, 0], [-math.sin(h), 0, math.cos(h)]]
    rz = [[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]]
    rx = [[1, 0, 0], [0, math.cos(b), -math.sin(b)], [0, math.sin(b), math.cos(b)]]
    return mul(mul(ry, rz), rx)


def main() -> int:
    src, dst, unit = sys.argv[1], sys.argv[2], sys.argv[3]
    lines = open(src).read().splitlines()
    names = lines[0].split(",")
    col = {n: i for i, n in enumerate(names)}
    rows = [line.split(",") for line in lines]
    has_q = "qw" in col
    done = []

    def entries(line):
        return [f"m{r}{c}" for r in range(3) for c in range(3)]

    def flip_sign(line):
        row = rows[line - 1]
        name = next(n for n in entries(line) if abs(float(row[col[n]])) > 0.1)
        row[col[name]] = repr(-float(row[col[name]]))
        done.append((line, "sign"))

    def swap(line):
        row = rows[line - 1]
        for p, q in (("m01", "m10"), ("m02", "m20"), ("m12", "m21")):
            if abs(float(row[col[p]]) - float(row[col[q]])) > 1e-3:
                row[col[p]], row[col[q]] = row[col[q]], row[col[p]]
                done.append((line, "swap"))
                return
        raise SystemExit(f"line {line}: no pair to swap")

    def transpose(line):
        row = rows[line - 1]
        for r in range(3):
            for c in range(r + 1, 3):
                row[col[f"m{r}{c}"]], row[col[f"m{c}{r}"]] = row[col[f"m{c}{r}"]], row[col[f"m{r}{c}"]]
        done.append((line, "transposed"))

    def conjugate(line):
        row = rows[line - 1]
        for n in ("qx", "qy", "qz"):
            row[col[n]] = repr(-float(row[col[n]]))
        done.append((line, "conjugate"))

    def snap(line):
        # The true rotation has attitude 88.5 degrees; a decoder with a pole tolerance of 0.998
        # (sin 88.5 = 0.99966) reports attitude 90, bank 0 and heading atan2(m02, m22).
        row = rows[line - 1]
        h, a, b = (math.radians(x) for x in (40.0, 88.5, 25.0))
        m = matrix_yzx(h, a, b)
        for r in range(3):
            for c in range(3):
                row[col[f"m{r}{c}"]] = repr(m[r][c])
        if has_q:
            halves = [(math.cos(h / 2), 0, math.sin(h / 2), 0), (math.cos(a / 2), 0, 0, math.sin(a / 2)),
                      (math.cos(b / 2), math.sin(b / 2), 0, 0)]
            def qmul(p, q):
                w1, x1, y1, z1 = p
                w2, x2, y2, z2 = q
                return (w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2)
            q = qmul(qmul(halves[0], halves[1]), halves[2])
            for n, v in zip(("qw", "qx", "qy", "qz"), q):
                row[col[n]] = repr(v)
        decoded = [math.atan2(m[0][2], m[2][2]), math.pi / 2, 0.0]
        if unit == "deg":
            decoded = [math.degrees(x) for x in decoded]
            decoded[1] = 90.0
        for n, v in zip(names[:3], decoded):
            row[col[n]] = repr(v)
        done.append((line, "snapped"))

    # Grid rows are lines 2 .. 13825, random rows follow.
    flip_sign(500)
    swap(3001)
    transpose(7777)
    flip_sign(14000)
    swap(15000)
    transpose(16000)
    if has_q:
        conjugate(9100)
        conjugate(17000)
    snap(18000)
    with open(dst, "w") as out:
        out.write("\n".join(",".join(r) for r in rows) + "\n")
    for line, kind in sorted(done):
        print(line, kind)
    return 0


if __name__ == "__main__":
    sys.exit(main())
