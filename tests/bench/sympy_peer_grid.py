# SymPy peer for bench_conventions.sh: one convention's grid, substituted exactly, checked and counted.
"""Usage: /usr/bin/python3 sympy_peer_grid.py STEP [SEQUENCE] [--wrong]

The work `rotproof table --step STEP` does for one convention, written the way a SymPy user would:

  R = R_s0(t0) R_s1(t1) R_s2(t2) from sympy.sin/cos of symbols t0, t1, t2, where SEQUENCE names
  the axes s0 s1 s2 (default YZX: R = Ry(heading) Rz(attitude) Rx(bank), Baker's convention);
  uppercase is intrinsic, lowercase extrinsic (then R = R_s2(t2) R_s1(t1) R_s0(t0)), as in scipy.

For every combination of the angles k * STEP degrees, k = 0 .. 360/STEP - 1 (exact values,
sympy.pi * k * STEP / 180): substitute into R, check that R^T R - I expands to the zero matrix,
and collect the distinct matrices. Prints the combinations and the distinct count.

Exactness: STEP must be a multiple of 15 dividing 360 (15, 30, 45, 60, 90, 120, 180, 360). Then
every sine and cosine lies in Q(sqrt 2, sqrt 3) and SymPy writes it with rationals and the
square roots of 2, 3 and 6 (sqrt(2)*sqrt(3) becomes sqrt(6) on construction), so sympy.expand
gives each entry one canonical form: an entry is zero exactly when it expands to 0, and two
matrices are equal exactly when their expanded entries are equal. No floating point decides.

--wrong replaces Rz by [[c, -s, 0], [s, c, 0], [0, 0, c]], which is not orthogonal unless c = +-1,
to show that the check catches it. Exit status: 0 all checks passed, 1 a check failed, 2 bad arguments.
"""
import itertools
import sys

from sympy import Matrix, cos, expand, eye, pi, sin, symbols


def rotation(axis, t, wrong=False):
    c, s = cos(t), sin(t)
    if axis == "X":
        return Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])
    if axis == "Y":
        return Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    if wrong:
        return Matrix([[c, -s, 0], [s, c, 0], [0, 0, c]])
    return Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def main(argv):
    args = [a for a in argv if a != "--wrong"]
    wrong = len(args) != len(argv)
    if not 1 <= len(args) <= 2 or not args[0].isdigit():
        print(__doc__.splitlines()[0], file=sys.stderr)
        return 2
    step = int(args[0])
    sequence = args[1] if len(args) == 2 else "YZX"
    if step == 0 or step % 15 or 360 % step:
        print(f"sympy_peer_grid: STEP {step} is not a multiple of 15 dividing 360", file=sys.stderr)
        return 2
    if len(sequence) != 3 or not (sequence.isupper() or sequence.islower()) \
            or any(a not in "XYZ" for a in sequence.upper()) \
            or sequence[0].upper() == sequence[1].upper() or sequence[1].upper() == sequence[2].upper():
        print(f"sympy_peer_grid: SEQUENCE {sequence!r} is not an Euler sequence like YZX or yzx", file=sys.stderr)
        return 2
    intrinsic = sequence.isupper()

    t = symbols("t0 t1 t2")
    factors = [rotation(axis, angle, wrong) for axis, angle in zip(sequence.upper(), t)]
    R = factors[0] * factors[1] * factors[2] if intrinsic else factors[2] * factors[1] * factors[0]

    grid = [pi * k * step / 180 for k in range(360 // step)]
    distinct = set()
    combinations = 0
    for values in itertools.product(grid, repeat=3):
        M = R.subs(dict(zip(t, values)))
        residual = (M.T * M - eye(3)).applyfunc(expand)
        if any(e != 0 for e in residual):
            degrees = [v * 180 / pi for v in values]
            print(f"FAIL: at {degrees} degrees R^T R - I = {residual.tolist()}")
            return 1
        distinct.add(tuple(expand(e) for e in M))
        combinations += 1

    frame = "intrinsic" if intrinsic else "extrinsic"
    print(f"sympy: {frame} {sequence.upper()}, step {step}: {combinations} combinations, R^T R = I for each, "
          f"{len(distinct)} distinct")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
