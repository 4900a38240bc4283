"""Assertions for pytest (plain functions): another implementation checked against rotproof's test vectors.

    from scipy.spatial.transform import Rotation
    from rotproof.testing import assert_euler_to_matrix

    def test_scipy_yzx():
        assert_euler_to_matrix(lambda a: Rotation.from_euler("YZX", a, degrees=True).as_matrix(), "YZX")

A failure raises AssertionError whose message is validate's text: the first failing rows, each
named by its test vector, with their likely causes, then the causes at a glance and the summary.
"""
from __future__ import annotations

from typing import Callable, Optional

import numpy as np

from . import DEFAULT_CONVENTION, ValidationResult, _count, _rotproof, _spelling, _threads, _tolerance
from . import validate as _validate

__all__ = ["assert_euler_to_matrix", "assert_matrix_to_euler", "assert_same_rotation"]

_SHOWN_BAD_ROWS = 5


def _driver(convention, passive, degrees, tolerance, canonical, step, random, seed, stress, threads):
    return _rotproof.Conformance(_spelling(convention), bool(passive), bool(degrees), _tolerance(tolerance),
                                 bool(canonical), _count(step, "step"), _count(random, "random"), _count(seed, "seed"),
                                 bool(stress), _threads(threads))


def _name(fn) -> str:
    return getattr(fn, "__name__", None) or repr(fn)


def _output(value, fn, rows: int, what: str) -> np.ndarray:
    """The function's result as a float64 array with one row per input row, or a clear error."""
    try:
        out = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise ValueError(f"{_name(fn)} returned something that is not an array of numbers ({type(value).__name__}): {e}") from None
    if out.ndim == 0 or out.shape[0] != rows:
        raise ValueError(f"{_name(fn)} returned shape {out.shape}; expected {what} for each of the {rows} rows it was given")
    return out


def _non_finite(out: np.ndarray, fn, inputs: np.ndarray, driver, header: str) -> None:
    """NaN or infinity in the function's output is a failure of the function, shown row by row."""
    __tracebackhide__ = True  # pytest shows the caller's line, not these frames
    bad = np.flatnonzero(~np.isfinite(out.reshape(len(out), -1)).all(axis=1))
    if len(bad) == 0:
        return
    vectors = driver.vectors()  # only now: building the vectors' lists costs a little
    lines = [f"{header}: {len(bad)} of {len(out)} rows are not finite (NaN or infinity)"]
    for i in bad[:_SHOWN_BAD_ROWS]:
        named = ", ".join(f"{a:.17g}" for a in vectors["angles"][i])  # as validate's text names a row
        lines.append(f"  row {i} ({vectors['family'][i]}: {named} degrees): given "
                     f"{np.array2string(inputs[i].ravel(), precision=17, separator=', ')}, returned "
                     f"{np.array2string(out[i].ravel(), separator=', ')}")
    if len(bad) > _SHOWN_BAD_ROWS:
        lines.append(f"  ... and {len(bad) - _SHOWN_BAD_ROWS} more (rows {', '.join(map(str, bad[_SHOWN_BAD_ROWS:_SHOWN_BAD_ROWS + 5]))}, ...)")
    raise AssertionError("\n".join(lines))


def _header(fn, what: str, convention: str, passive: bool, degrees: bool, tolerance: float) -> str:
    return (f"{_name(fn)} ({what}) against rotproof's {convention}{', passive' if passive else ''} "
            f"({'degrees' if degrees else 'radians'}, tolerance {tolerance:g})")


def _verdict(native, header: str, show: int) -> ValidationResult:
    __tracebackhide__ = True  # pytest shows the caller's line, not these frames
    result = ValidationResult(native, show)
    if not result.ok:
        raise AssertionError(f"{header}:\n{result.text}")
    return result


def assert_euler_to_matrix(fn: Callable[[np.ndarray], np.ndarray], convention: str = DEFAULT_CONVENTION, *,
                           degrees: bool = True, tolerance: float = 1e-9, step: int = 15, random: int = 1000,
                           seed: int = 1, stress: bool = True, passive: bool = False, scalar_first: bool = True,
                           column_major: bool = False, show: int = 5, threads: int = 0) -> ValidationResult:
    """fn(angles) -> matrices, vectorised: angles n x 3 (degrees, or radians with degrees=False, in the
    convention's order); fn returns n x 3 x 3 (or n x 4 x 4; column_major for Eigen's or glm's memory)
    matrices, or n x 4 quaternions ((w, x, y, z); scalar_first=False for scipy's as_quat). Every row must
    be the convention's rotation of its angles within tolerance: the grid of multiples of step, `random`
    random triples and (stress) the rows at and near the poles, half turns, ... Returns the result when
    every row passes, else raises AssertionError with validate's text."""
    __tracebackhide__ = True  # pytest shows the caller's line, not these frames
    driver = _driver(convention, passive, degrees, tolerance, False, step, random, seed, stress, threads)
    angles = driver.angles()
    header = _header(fn, "angles -> matrix", _rotproof.find_convention(convention, bool(passive))["id"], passive,
                     degrees, float(tolerance))
    out = _output(fn(angles.copy()), fn, driver.rows, "a 3 x 3 matrix or a quaternion")
    _non_finite(out, fn, angles, driver, header)
    if out.ndim == 2 and out.shape[1] == 4:
        return _verdict(driver.check_quaternions(out, bool(scalar_first)), header, _count(show, "show"))
    return _verdict(driver.check_matrices(out, bool(column_major)), header, _count(show, "show"))


def assert_matrix_to_euler(fn: Callable[[np.ndarray], np.ndarray], convention: str = DEFAULT_CONVENTION, *,
                           degrees: bool = True, tolerance: float = 1e-9, step: int = 15, random: int = 1000,
                           seed: int = 1, stress: bool = True, passive: bool = False, canonical: bool = False,
                           show: int = 5, threads: int = 0) -> ValidationResult:
    """fn(matrices) -> angles, vectorised: matrices n x 3 x 3 (row-major, numpy's), fn returns n x 3 angles
    (degrees, or radians with degrees=False). Angles pass whenever the convention's matrix of them is the
    given one within tolerance (another choice of the free angle at a singularity is a note; canonical=True
    makes angles outside the canonical ranges fail). Raises AssertionError with validate's text."""
    __tracebackhide__ = True  # pytest shows the caller's line, not these frames
    driver = _driver(convention, passive, degrees, tolerance, canonical, step, random, seed, stress, threads)
    matrices = driver.matrices()
    header = _header(fn, "matrix -> angles", _rotproof.find_convention(convention, bool(passive))["id"], passive,
                     degrees, float(tolerance))
    out = _output(fn(matrices.copy()), fn, driver.rows, "three angles")
    if out.shape[1:] != (3,):
        raise ValueError(f"{_name(fn)} returned shape {out.shape}; expected n x 3 angles")
    _non_finite(out, fn, matrices, driver, header)
    return _verdict(driver.check_angles(out), header, _count(show, "show"))


def _kind(x) -> str:
    """What a positional argument of assert_same_rotation is, by its shape."""
    shape = np.shape(x)
    if len(shape) >= 2 and shape[-2:] in ((3, 3), (4, 4)):
        return "matrix"
    if len(shape) >= 1 and shape[-1] == 4:
        return "quaternion"
    if len(shape) >= 1 and shape[-1] == 3:
        return "angles"
    raise ValueError(f"cannot tell what an array of shape {shape} is: expected angles (n x 3), matrices "
                     "(n x 3 x 3 or n x 4 x 4) or quaternions (n x 4); name it with angles=, matrix=, quaternion=")


def _same_kind(kind: str, x, y, tolerance: float, **checks) -> None:
    """Two matrices or two quaternions: each valid by itself, and entrywise within 2 tolerance (both within
    tolerance of one rotation), q and -q alike."""
    __tracebackhide__ = True  # pytest shows the caller's line, not these frames
    for label, value in (("a", x), ("b", y)):
        r = _validate(**{kind: value}, tolerance=tolerance, **checks)
        if not r.ok:
            raise AssertionError(f"{label} is not a valid rotation:\n{r.text}")
    a, b = np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64)
    if a.shape != b.shape:
        raise ValueError(f"a has shape {a.shape} and b {b.shape}: one row of b per row of a")
    width = a.shape[-1] * a.shape[-2] if kind == "matrix" else 4
    a, b = a.reshape(-1, width), b.reshape(-1, width)
    diff = np.abs(a - b).max(axis=1)
    if kind == "quaternion":
        diff = np.minimum(diff, np.abs(a + b).max(axis=1))
    bad = np.flatnonzero(diff > 2 * tolerance)
    if len(bad):
        lines = [f"a and b differ on {len(bad)} of {len(a)} rows (by more than 2 x tolerance {tolerance:g}):"]
        for i in bad[:_SHOWN_BAD_ROWS]:
            lines.append(f"  row {i}: a {np.array2string(a[i], precision=17, separator=', ')}, "
                         f"b {np.array2string(b[i], precision=17, separator=', ')}, largest difference {diff[i]:.3g}")
        raise AssertionError("\n".join(lines))


def assert_same_rotation(a=None, b=None, *, angles=None, matrix=None, quaternion=None, axis_angle=None,
                         convention: str = DEFAULT_CONVENTION, passive: bool = False, degrees: bool = True,
                         tolerance: float = 1e-9, scalar_first: bool = True, column_major: bool = False,
                         show: int = 5) -> Optional[ValidationResult]:
    """a and b (and any representations named by keyword) are the same rotations, row by row, each valid.

    Positional arrays are told apart by shape: n x 3 x 3 or n x 4 x 4 matrices, n x 4 quaternions ((w, x,
    y, z); scalar_first=False for (x, y, z, w)), n x 3 angles in the convention (degrees unless
    degrees=False); an axis-angle must be named (axis_angle=). Raises AssertionError with validate's text.
    """
    __tracebackhide__ = True  # pytest shows the caller's line, not these frames
    named = {k: v for k, v in (("angles", angles), ("matrix", matrix), ("quaternion", quaternion),
                               ("axis_angle", axis_angle)) if v is not None}
    checks = dict(convention=convention, passive=passive, degrees=degrees, scalar_first=scalar_first,
                  column_major=column_major)
    positional = [x for x in (a, b) if x is not None]
    kinds = [_kind(x) for x in positional]
    if len(positional) == 2 and kinds[0] == kinds[1] and not named:
        if kinds[0] == "angles":
            raise ValueError("a and b are both angles: give one of them as a matrix or quaternion")
        _same_kind(kinds[0], positional[0], positional[1], _tolerance(tolerance), **checks)
        return None
    for kind, x in zip(kinds, positional):
        if kind in named:
            raise ValueError(f"two {kind} arguments: compare two different representations, or two matrices "
                             "(or two quaternions) positionally as a and b")
        named[kind] = x
    if len(named) < 2:
        raise ValueError("assert_same_rotation needs two representations (a and b, or angles=, matrix=, "
                         "quaternion=, axis_angle=)")
    result = _validate(**named, tolerance=tolerance, show=show, **checks)
    if not result.ok:
        raise AssertionError(f"not the same rotation (tolerance {float(tolerance):g}):\n{result.text}")
    return result
