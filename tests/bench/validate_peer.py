# The numpy + scipy pipeline a user would write to check the benchmark input: load, rebuild, compare, validate.
import sys

import numpy as np
from scipy.spatial.transform import Rotation


def main() -> int:
    data = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1)
    tolerance = 1e-9
    angles, found = data[:, :3], data[:, 3:12].reshape(-1, 3, 3)
    expected = Rotation.from_euler("YZX", angles, degrees=True).as_matrix()
    agree = np.abs(found - expected).max(axis=(1, 2)) <= tolerance
    gram = np.einsum("nki,nkj->nij", found, found)
    orthogonal = np.abs(gram - np.eye(3)).max(axis=(1, 2)) <= tolerance
    unit_det = np.abs(np.linalg.det(found) - 1) <= tolerance
    ok = agree & orthogonal & unit_det
    failed = np.flatnonzero(~ok)
    print(f"rows: {len(ok)}, passed: {int(ok.sum())}, failed: {len(failed)}")
    return 0 if len(failed) == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
