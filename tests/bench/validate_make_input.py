# Writes the benchmark input: N rows of random heading, attitude, bank (degrees) and the nine matrix entries.
import sys

import numpy as np
from scipy.spatial.transform import Rotation


def main() -> int:
    path, rows = sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 1_000_000
    rng = np.random.default_rng(2024)
    angles = np.column_stack([rng.uniform(-180, 180, rows), rng.uniform(-90, 90, rows), rng.uniform(-180, 180, rows)])
    matrices = Rotation.from_euler("YZX", angles, degrees=True).as_matrix().reshape(rows, 9)
    header = "heading,attitude,bank," + ",".join(f"m{r}{c}" for r in range(3) for c in range(3))
    np.savetxt(path, np.hstack([angles, matrices]), fmt="%.17g", delimiter=",", header=header, comments="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
