# scipy's Rotation.from_euler through rotproof.testing: it passes in all 24 conventions, in degrees
# and radians, as matrices and as quaternions.
import pytest
from scipy.spatial.transform import Rotation

from conftest import SCIPY_SEQUENCES
from rotproof.testing import assert_euler_to_matrix


@pytest.mark.parametrize("seq", SCIPY_SEQUENCES)
def test_scipy_from_euler_passes(seq):
    # The 30-degree grid: rows on the lattice cost about 30 us each to certify (the step-15 grid's
    # 13,824 rows about 0.4 s, its vectors 0.75 s), and 24 of those would be most of the run.
    result = assert_euler_to_matrix(lambda a: Rotation.from_euler(seq, a, degrees=True).as_matrix(), seq, step=30)
    assert result.ok and result.summary.rows > 1728 + 1000  # the grid, the random rows and the stress rows


@pytest.mark.parametrize("seq", ["YZX", "zyz"])
def test_scipy_from_euler_passes_with_the_defaults(seq):
    result = assert_euler_to_matrix(lambda a: Rotation.from_euler(seq, a, degrees=True).as_matrix(), seq)
    assert result.ok and result.summary.rows > 13824 + 1000  # the step-15 grid, random rows and the stress rows


def test_scipy_from_euler_radians_and_quaternions():
    assert_euler_to_matrix(lambda a: Rotation.from_euler("ZYX", a).as_matrix(), "ZYX", degrees=False, step=30)
    assert_euler_to_matrix(lambda a: Rotation.from_euler("zxz", a, degrees=True).as_quat(), "zxz",
                           scalar_first=False, step=30)
