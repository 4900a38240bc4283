# rotproof.validate against numpy + scipy computing the reference themselves, in one Python process on
# the same in-memory arrays; prints the medians and the ratio. Not part of ./run test.
# PYTHONPATH=build/python /usr/bin/python3 tests/bench/python_bench.py [ROWS [REPEATS]]
import os
import statistics
import sys
import time

import numpy as np
from scipy.spatial.transform import Rotation

import rotproof

TOLERANCE = 1e-9


def timed(fn, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), times


def peer_reference(angles, matrices):
    """What a numpy + scipy user writes: scipy builds the reference, numpy compares every entry."""
    reference = Rotation.from_euler("YZX", angles, degrees=True).as_matrix()
    return np.abs(reference - matrices).max(axis=(1, 2)) <= TOLERANCE


def peer_full(angles, matrices):
    """The same plus the validity checks rotproof makes too: orthogonality and determinant."""
    ok = peer_reference(angles, matrices)
    gram = np.einsum("nki,nkj->nij", matrices, matrices)
    ok &= np.abs(gram - np.eye(3)).max(axis=(1, 2)) <= TOLERANCE
    ok &= np.abs(np.linalg.det(matrices) - 1) <= TOLERANCE
    return ok


def main() -> int:
    rows = int(sys.argv[1]) if len(sys.argv) > 1 else 1_000_000
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    # The input of tests/bench/validate_make_input.py, in memory: seed 2024, scipy's matrices.
    rng = np.random.default_rng(2024)
    angles = np.column_stack([rng.uniform(-180, 180, rows), rng.uniform(-90, 90, rows), rng.uniform(-180, 180, rows)])
    matrices = Rotation.from_euler("YZX", angles, degrees=True).as_matrix()
    print(f"bench: {rows} rows (angles {angles.shape}, matrices {matrices.shape}, float64, C order); "
          f"rotproof {rotproof.__version__}, numpy {np.__version__}, load average {os.getloadavg()[0]:.2f}")

    # Untimed first runs check the answers: every row passes in both.
    result = rotproof.validate(angles=angles, matrix=matrices, convention="YZX")
    if not result.ok or result.summary.rows != rows:
        print(f"bench: rotproof did not pass every row: {result.summary}")
        return 1
    if not peer_reference(angles, matrices).all() or not peer_full(angles, matrices).all():
        print("bench: the peer did not pass every row")
        return 1

    runs = {
        "rotproof.validate (both cores)": lambda: rotproof.validate(angles=angles, matrix=matrices, convention="YZX"),
        "rotproof.validate (threads=1)": lambda: rotproof.validate(angles=angles, matrix=matrices, convention="YZX",
                                                                   threads=1),
        "scipy reference + numpy compare": lambda: peer_reference(angles, matrices),
        "scipy + numpy, with orthogonality and det": lambda: peer_full(angles, matrices),
    }
    medians = {}
    for name, fn in runs.items():
        medians[name], times = timed(fn, repeats)
        print(f"{name:43s} median {medians[name]:.3f} s over {repeats} ({' '.join(f'{t:.3f}' for t in times)} s)")
    ours, ours1 = medians["rotproof.validate (both cores)"], medians["rotproof.validate (threads=1)"]
    peer, full = medians["scipy reference + numpy compare"], medians["scipy + numpy, with orthogonality and det"]
    ratio = peer / ours
    verdict = "PASS" if ratio >= 1 else "FAIL"
    print(f"ratio (scipy reference + compare) / rotproof: {ratio:.2f}x (target >= 1x, goal 3x): {verdict}"
          f"{' (goal met)' if ratio >= 3 else ''}")
    print(f"ratio with the peer's validity checks too: {full / ours:.2f}x; one thread: {peer / ours1:.2f}x "
          f"and {full / ours1:.2f}x")

    # Every row failing (read as another convention): the diagnosis cost, as validate_bench.sh shows it.
    wrong, _ = timed(lambda: rotproof.validate(angles=angles, matrix=matrices, convention="ZYX", keep=10), 1)
    print(f"every row failing (convention ZYX, causes on each): {wrong:.3f} s, {wrong / ours:.2f}x the clean run; "
          f"load average {os.getloadavg()[0]:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
