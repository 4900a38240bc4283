# Wrappers of scipy with the classic mistakes fail, each with exactly its cause; as_euler at the
# poles; the AssertionError message as a user sees it; assert_same_rotation.
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from rotproof.testing import assert_euler_to_matrix, assert_matrix_to_euler, assert_same_rotation

import rotproof


def failing_causes(fn, seq, **kwargs):
    """The AssertionError's result: each failing row's cause ids, and the message."""
    with pytest.raises(AssertionError) as e:
        assert_euler_to_matrix(fn, seq, step=30, random=200, **kwargs)
    return str(e.value)


def check_every_failing_row_has(seq, fn, cause, share=1.0, **kwargs):
    message = failing_causes(fn, seq, **kwargs)
    driver_kwargs = dict(step=30, random=200, stress=True)
    v = rotproof.vectors(seq, **driver_kwargs)
    angles = v.angles if kwargs.get("degrees", True) else np.radians(v.angles)
    out = np.asarray(fn(angles))
    if out.shape[1:] == (4,):
        r = rotproof.validate(angles=angles, quaternion=out, convention=seq, degrees=kwargs.get("degrees", True))
    else:
        r = rotproof.validate(angles=angles, matrix=out, convention=seq, degrees=kwargs.get("degrees", True))
    assert r.summary.failed > 0
    # every failing row (or the share asked) is explained by this cause, and the message says so
    assert r.causes[cause].rows >= share * r.summary.failed, {k: c.rows for k, c in r.causes.items()}
    assert max(r.causes.values(), key=lambda c: c.rows).id == cause
    assert r.causes[cause].title in message or r.causes[cause].text in message, message
    return message


@pytest.mark.parametrize("seq", ["YZX", "zxz"])
def test_transposed_matrix(seq):
    check_every_failing_row_has(seq, lambda a: Rotation.from_euler(seq, a, degrees=True).as_matrix().transpose(0, 2, 1),
                                "transposed-matrix")


@pytest.mark.parametrize("seq", ["YZX", "xyz"])
def test_reversed_order(seq):
    other = seq.swapcase()  # the same letters, the other frame: the rotations in reversed order
    check_every_failing_row_has(seq, lambda a: Rotation.from_euler(other, a, degrees=True).as_matrix(), "reversed-order")


def test_quaternion_xyzw_read_as_wxyz():
    check_every_failing_row_has("ZYX", lambda a: Rotation.from_euler("ZYX", a, degrees=True).as_quat(), "quaternion-xyzw")


def test_radians_where_degrees_are_claimed():
    # the function takes the degrees it is given for radians
    # Degrees taken for radians give matrices anywhere: a few rows land where another cause explains
    # them as well or instead (see the report of issue 17); the cause is still that of 99.5 %.
    check_every_failing_row_has("YZX", lambda a: Rotation.from_euler("YZX", a).as_matrix(), "degrees-as-radians",
                                share=0.995)


def test_degrees_where_radians_are_claimed():
    check_every_failing_row_has("YZX", lambda a: Rotation.from_euler("YZX", a, degrees=True).as_matrix(),
                                "radians-as-degrees", degrees=False)


def test_assertion_message_names_rows_causes_and_summary():
    with pytest.raises(AssertionError) as e:
        assert_euler_to_matrix(lambda a: Rotation.from_euler("YZX", a, degrees=True).as_matrix().transpose(0, 2, 1),
                               "YZX", step=90, random=0, stress=False)
    message = str(e.value)
    print(message)  # the message as a user sees it (pytest -s shows it)
    assert message.startswith("<lambda> (angles -> matrix) against rotproof's intrinsic-YZX (degrees, tolerance 1e-09):")
    assert "row " in message and "transposed" in message and "causes:" in message and "rows: 64" in message


@pytest.mark.filterwarnings("ignore:Gimbal lock detected")
def test_matrix_to_euler_scipy_loses_precision_at_the_poles():
    # scipy 1.10's as_euler takes asin/acos of an entry next to +-1 at gimbal lock: the middle angle
    # is off by about 1e-6 degrees there, which rebuilds the matrix only to about 2e-8.
    decode = lambda m: Rotation.from_matrix(m).as_euler("YZX", degrees=True)  # noqa: E731
    with pytest.raises(AssertionError, match="precision lost next to the singularity") as e:
        assert_matrix_to_euler(decode, "YZX", step=30, stress=False)
    assert "causes:\n  48 rows: precision lost next to the singularity" in str(e.value)
    assert_matrix_to_euler(decode, "YZX", step=30, stress=False, tolerance=1e-7)


def test_non_finite_output_is_an_assertion_naming_rows():
    def broken(a):
        m = Rotation.from_euler("YZX", a, degrees=True).as_matrix()
        m[5] = np.nan
        return m
    with pytest.raises(AssertionError, match=r"1 of \d+ rows are not finite.*\n  row 5 \(grid: 0, 90, 90 degrees\)"):
        assert_euler_to_matrix(broken, "YZX", step=90, random=0, stress=False)


def test_wrong_output_shape_is_a_value_error():
    with pytest.raises(ValueError, match="returned shape"):
        assert_euler_to_matrix(lambda a: np.zeros((3, 3, 3)), "YZX", step=90)
    with pytest.raises(ValueError, match="not an array of numbers"):
        assert_euler_to_matrix(lambda a: "matrices", "YZX", step=90)


def test_assert_same_rotation():
    v = rotproof.vectors("XYZ", random=30)
    assert_same_rotation(v.angles, v.matrix, convention="XYZ")
    assert_same_rotation(v.matrix, v.quaternion)
    assert_same_rotation(v.quaternion, -v.quaternion)
    assert_same_rotation(v.matrix, v.matrix + 1e-12)
    assert_same_rotation(angles=v.angles, axis_angle=v.axis_angle, convention="XYZ")
    with pytest.raises(AssertionError, match="not the same rotation"):
        assert_same_rotation(v.angles, v.matrix.transpose(0, 2, 1), convention="XYZ")
    with pytest.raises(AssertionError, match="differ on"):
        assert_same_rotation(v.matrix, v.matrix[::-1])
    with pytest.raises(ValueError, match="both angles"):
        assert_same_rotation(v.angles, v.angles)
    with pytest.raises(ValueError, match="two representations"):
        assert_same_rotation(v.matrix)
