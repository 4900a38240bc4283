# rotproof.validate on arrays: verdicts, failures, causes, text, layouts, no copy, the GIL released.
import threading
import time

import numpy as np
import pytest

import rotproof


@pytest.fixture(scope="module")
def vec():
    return rotproof.vectors("YZX", step=45, random=200, stress=True)


def test_passing_rows(vec):
    r = rotproof.validate(angles=vec.angles, matrix=vec.matrix, quaternion=vec.quaternion,
                          axis_angle=vec.axis_angle, convention="YZX")
    assert r.ok and r.failures == [] and r.causes == {}
    s = r.summary
    assert (s.rows, s.passed, s.failed, s.matrix_size) == (len(vec), len(vec), 0, 3)
    assert "rows: %d, passed: %d, failed: 0" % (len(vec), len(vec)) in r.text
    assert str(r) == r.text


def test_failures_carry_index_check_entry_and_cause(vec):
    m = vec.matrix.copy()
    m[7] = m[7].T  # one transposed matrix (row 7 is a grid row whose matrix is not symmetric)
    assert not np.allclose(m[7], vec.matrix[7])
    r = rotproof.validate(angles=vec.angles, matrix=m, convention="YZX")
    assert not r.ok and r.summary.failed == 1
    f = r.failures[0]
    assert f.index == 7 and f.check and f.entry.startswith("m") and f.error > 1e-9
    assert f.expected_exact is not None  # a grid row: the exact value is known
    assert "transposed-matrix" in f.causes and f.cause
    assert r.causes["transposed-matrix"].rows == 1 and r.causes["transposed-matrix"].first_indices == (7,)
    assert "row 7" in r.text and "transposed" in r.text


def test_single_rows_and_4x4():
    v = rotproof.vectors("ZYX", random=3)
    r = rotproof.validate(angles=v.angles[5], matrix=v.matrix[5], convention="ZYX")
    assert r.ok and r.summary.rows == 1
    m4 = np.zeros((len(v), 4, 4))
    m4[:, :3, :3] = v.matrix
    m4[:, 3, 3] = 1
    m4[:, :3, 3] = 5.0  # a translation: reported, not judged
    r = rotproof.validate(angles=v.angles, matrix=m4, convention="ZYX")
    assert r.ok and r.summary.matrix_size == 4 and r.summary.translation_rows == len(v)


def test_layouts_radians_and_quaternion_order():
    v = rotproof.vectors("XZX", random=20)
    assert rotproof.validate(angles=v.angles, matrix=np.ascontiguousarray(v.matrix.transpose(0, 2, 1)),
                             column_major=True, convention="XZX").ok
    assert rotproof.validate(angles=np.radians(v.angles), matrix=v.matrix, degrees=False, convention="XZX").ok
    xyzw = v.quaternion[:, [1, 2, 3, 0]]
    assert rotproof.validate(angles=v.angles, quaternion=xyzw, scalar_first=False, convention="XZX").ok
    r = rotproof.validate(angles=v.angles, quaternion=xyzw, convention="XZX")
    assert not r.ok and "quaternion-xyzw" in r.cause_ids()
    assert rotproof.validate(angles=v.angles, matrix=v.matrix.transpose(0, 2, 1), passive=True, convention="XZX").ok


def test_matrix_alone_and_keep():
    v = rotproof.vectors("YZX", random=50)
    assert rotproof.validate(matrix=v.matrix).ok
    scaled = v.matrix * 1.01
    r = rotproof.validate(matrix=scaled, keep=3)
    assert r.summary.failed == len(v) and len(r.rows) == 3
    assert r.causes["uniform-scale"].rows == len(v)  # the tally counts every row, kept or not


def test_no_copy_of_c_contiguous_float64(vec):
    angles = np.ascontiguousarray(vec.angles)
    matrix = np.ascontiguousarray(vec.matrix)
    r = rotproof.validate(angles=angles, matrix=matrix, convention="YZX")
    assert r._native.pointers["angles"] == angles.ctypes.data
    assert r._native.pointers["matrix"] == matrix.ctypes.data
    # a strided view or another dtype is copied (and still checked right)
    view = np.asfortranarray(vec.matrix)
    r = rotproof.validate(angles=angles, matrix=view, convention="YZX")
    assert r._native.pointers["matrix"] != view.ctypes.data and r.ok
    grid = [i for i, f in enumerate(vec.family) if f == "grid"]
    whole = vec.angles[grid].astype(np.int64)  # the grid's angles are whole degrees
    r = rotproof.validate(angles=whole, matrix=vec.matrix[grid], convention="YZX")
    assert r._native.pointers["angles"] != whole.ctypes.data and r.ok
    r = rotproof.validate(angles=vec.angles.tolist(), matrix=vec.matrix.tolist(), convention="YZX")
    assert r.ok


def random_rows(n, seq="YZX"):
    """Random angles (off the lattice, cheap to check) and scipy's matrices of them."""
    from scipy.spatial.transform import Rotation
    rng = np.random.default_rng(5)
    angles = np.column_stack([rng.uniform(-180, 180, n), rng.uniform(-90, 90, n), rng.uniform(-180, 180, n)])
    return angles, Rotation.from_euler(seq, angles, degrees=True).as_matrix()


def test_gil_released_while_checking():
    angles, matrix = random_rows(400_000)
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    time.sleep(0.01)
    start = time.perf_counter()
    r = rotproof.validate(angles=angles, matrix=matrix, convention="YZX", threads=1)
    end = time.perf_counter()
    stop.set()
    t.join()
    assert r.ok
    inside = [x for x in ticks if start < x < end]
    # with the GIL held the other thread would not run at all during the call
    assert end - start < 0.02 or len(inside) >= 3, (end - start, len(inside))


def test_calls_from_several_python_threads_at_once():
    angles, m = random_rows(20_000, "ZYX")
    m[::50] = m[::50].transpose(0, 2, 1)
    expected = rotproof.validate(angles=angles, matrix=m, convention="ZYX")
    same = []

    def work():
        for _ in range(5):
            r = rotproof.validate(angles=angles, matrix=m, convention="ZYX")
            same.append(r.summary == expected.summary and r.failures == expected.failures)

    threads = [threading.Thread(target=work) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(same) == 20 and all(same) and expected.summary.failed > 0


@pytest.mark.parametrize("kwargs, message", [
    (dict(angles=np.zeros((4, 2)), matrix=np.zeros((4, 3, 3))), "angles: expected an n x 3"),
    (dict(angles=np.zeros((4, 3)), matrix=np.zeros((4, 3, 2))), "matrix: expected an n x 3 x 3"),
    (dict(angles=np.zeros((4, 3)), quaternion=np.zeros((4, 3))), "quaternion: expected an n x 4"),
    (dict(angles=np.zeros((4, 3)), matrix=np.zeros((5, 3, 3))), "matrix has 5 rows, angles has 4"),
    (dict(), "no representation"),
    (dict(angles=np.zeros((2, 3)), matrix=np.eye(3)[None].repeat(2, 0), convention="XYZW"), "XYZW"),
    (dict(matrix=np.eye(3), tolerance=-1), "tolerance"),
    (dict(matrix=np.eye(3), tolerance=float("nan")), "tolerance"),
    (dict(matrix=np.eye(3), tolerance="big"), "tolerance"),
    (dict(angles="abc", matrix=np.eye(3)), "angles"),
    (dict(angles=[[1, 2, 3], [4, 5]], matrix=np.eye(3)), "angles"),
    (dict(matrix=np.eye(3), family="grid"), "family"),
    (dict(matrix=np.eye(3)[None].repeat(2, 0), family=["a"]), "family has 1 entries"),
    (dict(matrix=np.eye(3), threads=-1), "threads"),
    (dict(matrix=np.eye(3), threads=2**31), "threads: expected 0"),
    (dict(matrix=np.eye(3), convention=3), "convention"),
])
def test_bad_arguments_raise_value_error(kwargs, message):
    with pytest.raises(ValueError, match=message):
        rotproof.validate(**kwargs)


def test_nan_names_the_array_row_and_column():
    v = rotproof.vectors("YZX")
    q = v.quaternion.copy()
    q[12, 3] = np.nan
    with pytest.raises(ValueError, match=r"quaternion.*12.*3.*nan") as e:
        rotproof.validate(angles=v.angles, quaternion=q)
    assert isinstance(e.value, rotproof.ArrayError)
    m = v.matrix.copy()
    m[3, 1, 2] = np.inf
    with pytest.raises(ValueError, match="inf"):
        rotproof.validate(angles=v.angles, matrix=m)
