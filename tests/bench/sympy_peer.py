# SymPy peer for the rotproof speed benchmark: prove R^T R = I, det R = 1, count 24 orientations.
"""The work `rotproof prove` + `rotproof table` does, written the way a SymPy user would.

R = Ry(h) * Rz(a) * Rx(b) (heading, attitude, bank; intrinsic Y-Z'-X'') with
  Rx(t) = [[1,0,0],[0,c,-s],[0,s,c]], Ry(t) = [[c,0,s],[0,1,0],[-s,0,c]],
  Rz(t) = [[c,-s,0],[s,c,0],[0,0,1]].
1. simplify(R.T*R - eye(3)) must be the zero matrix and simplify(R.det() - 1) must be 0.
2. The 64 combinations h, a, b in {0, pi/2, pi, 3pi/2} give exactly 24 distinct exact matrices.
Exits 1 if any check fails. Run with Debian's interpreter: /usr/bin/python3 sympy_peer.py
"""
import itertools
import sys

from sympy import Matrix, cos, eye, pi, simplify, sin, symbols, zeros


def rx(t):
    c, s = cos(t), sin(t)
    return Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])


def ry(t):
    c, s = cos(t), sin(t)
    return Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rz(t):
    c, s = cos(t), sin(t)
    return Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def main():
    h, a, b = symbols("h a b")
    R = ry(h) * rz(a) * rx(b)

    orth = simplify(R.T * R - eye(3))
    if orth != zeros(3, 3):
        print(f"FAIL: simplify(R^T R - I) = {orth}")
        return 1
    det = simplify(R.det() - 1)
    if det != 0:
        print(f"FAIL: simplify(det R - 1) = {det}")
        return 1

    quarter_turns = [0, pi / 2, pi, 3 * pi / 2]
    distinct = set()
    for hv, av, bv in itertools.product(quarter_turns, repeat=3):
        M = R.subs({h: hv, a: av, b: bv})
        distinct.add(tuple(M))
    if len(distinct) != 24:
        print(f"FAIL: {len(distinct)} distinct matrices, expected 24")
        return 1

    print(f"sympy: R^T R = I proven, det R = 1 proven, 64 combinations, {len(distinct)} distinct")
    return 0


if __name__ == "__main__":
    sys.exit(main())
