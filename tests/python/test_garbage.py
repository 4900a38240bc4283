# Garbage in: every call either returns or raises an ordinary Python exception; none kills the
# interpreter (each batch runs in a child interpreter, so a crash shows as its exit signal).
import subprocess
import sys
import textwrap

GARBAGE = textwrap.dedent('''
    import numpy as np, rotproof, rotproof.testing as t
    rng = np.random.default_rng(7)
    values = [None, 0, 1.5, "abc", b"xyz", [], [[]], [[1, 2, 3]], {}, object(), np.array(3.0), np.zeros(0),
              np.zeros((0, 3)), np.zeros((0, 3, 3)), np.zeros((0, 4)), np.full((2, 3), np.nan), np.full((2, 3, 3), 1e308),
              np.full((2, 4), -np.inf), rng.normal(size=(5, 3)), rng.normal(size=(5, 3, 3)) * 1e300,
              rng.normal(size=(5, 4)), rng.normal(size=(5, 4, 4)), np.zeros((5, 3), dtype=np.complex128),
              np.array([["1", "2", "3"]]), np.array([[1, 2, 3]], dtype=object), np.zeros((5, 3), dtype=np.int8),
              np.zeros((3, 3, 3, 3)), np.arange(27.0).reshape(3, 3, 3)[:, ::2, :]]
    kinds = ("angles", "matrix", "quaternion", "axis_angle")
    outcomes = {}
    def attempt(fn, *a, **k):
        try:
            fn(*a, **k)
            outcomes["ok"] = outcomes.get("ok", 0) + 1
        except (ValueError, TypeError, AssertionError) as e:
            outcomes[type(e).__name__] = outcomes.get(type(e).__name__, 0) + 1
    for x in values:
        for y in values[::3]:
            for i, kx in enumerate(kinds):
                ky = kinds[(i + 1) % 4]
                attempt(rotproof.validate, **{kx: x, ky: y})
                attempt(rotproof.validate, **{kx: x}, convention="ZXZ", degrees=False, tolerance=1e-3, canonical=True)
        attempt(rotproof.detect, x, x)
        attempt(rotproof.detect, x, quaternion=x)
        attempt(rotproof.validate, matrix=np.eye(3), convention=x)
        attempt(rotproof.validate, matrix=np.eye(3), tolerance=x)
        attempt(rotproof.validate, matrix=np.eye(3), family=x)
        attempt(rotproof.vectors, "YZX", step=x)
        attempt(rotproof.table, "YZX", step=x)
        attempt(t.assert_euler_to_matrix, lambda a, x=x: x, "YZX", step=90, random=0, stress=False)
        attempt(t.assert_matrix_to_euler, lambda m, x=x: x, "YZX", step=90, random=0, stress=False)
        attempt(t.assert_same_rotation, x, x)
    for bad in ("", "X", "XYZW", "intrinsic-", "3-2-1-", "\\x00", "é", "all", "x" * 10000):
        attempt(rotproof.validate, matrix=np.eye(3), convention=bad)
        attempt(rotproof.table, bad)
    print(sorted(outcomes.items()))
''')


def test_garbage_never_crashes():
    run = subprocess.run([sys.executable, "-c", GARBAGE], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, f"exit {run.returncode}\nstdout: {run.stdout[-2000:]}\nstderr: {run.stderr[-4000:]}"
    assert "ValueError" in run.stdout and "ok" in run.stdout
