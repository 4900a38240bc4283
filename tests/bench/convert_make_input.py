# The convert benchmark's input: ROWS random heading, attitude, bank triples (degrees, seed 2026,
# %.17g), written as CSV. usage: convert_make_input.py FILE ROWS
import sys

import numpy as np

path, rows = sys.argv[1], int(sys.argv[2])
rng = np.random.default_rng(2026)
angles = np.column_stack([rng.uniform(-180, 180, rows), rng.uniform(-90, 90, rows), rng.uniform(-180, 180, rows)])
np.savetxt(path, angles, delimiter=",", header="heading,attitude,bank", comments="", fmt="%.17g")
