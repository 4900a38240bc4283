# The peer of the convert benchmark, as a numpy + scipy user writes it: read the angles, convert
# with scipy (intrinsic YZX in, the quaternion and intrinsic ZYX angles out), write them with
# numpy at 17 significant digits. usage: convert_peer.py IN.csv OUT.csv
import sys

import numpy as np
from scipy.spatial.transform import Rotation

angles = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1, ndmin=2)
rotation = Rotation.from_euler("YZX", angles, degrees=True)
q = rotation.as_quat()  # x, y, z, w
euler = rotation.as_euler("ZYX", degrees=True)
out = np.column_stack([q[:, 3], q[:, 0], q[:, 1], q[:, 2], euler])
np.savetxt(sys.argv[2], out, delimiter=",", header="qw,qx,qy,qz,yaw,pitch,roll", comments="", fmt="%.17g")
