"""rotproof on numpy arrays: validate rotations exactly, detect conventions, test vectors, exact tables.

    import numpy as np, rotproof
    v = rotproof.vectors("YZX", step=15, random=100, stress=True)
    r = rotproof.validate(angles=v.angles, matrix=my_euler_to_matrix(v.angles), convention="YZX")
    assert r.ok, r.text

Conventions are spelled as the CLI spells them (`rotproof conventions`): "heading-attitude-bank"
(the default, intrinsic Y-Z-X), "intrinsic-ZYX", scipy's "YZX" (intrinsic) / "yzx" (extrinsic),
transforms3d's "ryzx" / "syzx", "3-2-1", "yaw-pitch-roll", ... Bad arguments raise ValueError.
"""
from __future__ import annotations

import operator
from typing import List, Optional, Sequence

import numpy as np

from . import _rotproof
from ._results import (Cause, CauseTally, Convention, Failure, Fit, Orientation, Row, Summary, Table,
                       ValidationResult, Vectors)

__version__ = _rotproof.__version__
ArrayError = _rotproof.ArrayError

#: The CLI's default convention: Baker's heading-attitude-bank, intrinsic Y-Z'-X''.
DEFAULT_CONVENTION = "heading-attitude-bank"

__all__ = [
    "validate", "detect", "vectors", "table", "conventions", "find_convention", "DEFAULT_CONVENTION",
    "ValidationResult", "Failure", "Row", "Cause", "CauseTally", "Summary", "Fit", "Vectors", "Table",
    "Orientation", "Convention", "ArrayError",
]


def _count(value, name: str) -> int:
    """An int >= 0 (numpy integers too), else ValueError naming the argument."""
    try:
        n = operator.index(value)
    except TypeError:
        raise ValueError(f"{name}: expected an integer >= 0, got {value!r}") from None
    if n < 0:
        raise ValueError(f"{name}: expected an integer >= 0, got {n}")
    return n


#: More threads than this are a mistake, not a machine: each costs a stack and a slot.
_MAX_THREADS = 1024


def _threads(value) -> int:
    n = _count(value, "threads")
    if n > _MAX_THREADS:
        raise ValueError(f"threads: expected 0 (one per core) to {_MAX_THREADS}, got {n}")
    return n


def _spelling(convention) -> str:
    if not isinstance(convention, str):
        raise ValueError(f"convention: expected a name such as 'YZX' or 'intrinsic-ZYX', got {convention!r}")
    return convention


def _tolerance(tolerance) -> float:
    try:
        return float(tolerance)
    except (TypeError, ValueError):
        raise ValueError(f"tolerance: expected a positive number, got {tolerance!r}") from None


def conventions() -> List[Convention]:
    """The 24 conventions, in the order `rotproof conventions` lists them."""
    return [_convention(d) for d in _rotproof.conventions()]


def find_convention(spelling: str, passive: bool = False) -> Convention:
    """The convention a spelling names (any spelling the CLI accepts); ValueError when none."""
    return _convention(_rotproof.find_convention(_spelling(spelling), bool(passive)))


def _convention(d: dict) -> Convention:
    return Convention(d["id"], d["name"], d["sequence"], d["frame"], d["passive"], tuple(d["angles"]), d["matrix"],
                      tuple(d["aliases"]), d["proper_euler"])


def validate(angles=None, matrix=None, quaternion=None, axis_angle=None, *, convention: str = DEFAULT_CONVENTION,
             passive: bool = False, degrees: bool = True, tolerance: float = 1e-9, canonical: bool = False,
             scalar_first: bool = True, column_major: bool = False, family: Optional[Sequence[str]] = None,
             threads: int = 0, keep: Optional[int] = 100_000, show: int = 5) -> ValidationResult:
    """`rotproof validate` on arrays: every row valid by itself, all its representations the same rotation.

    angles: n x 3 in the convention's order (degrees, or radians with degrees=False); matrix:
    n x 3 x 3 or n x 4 x 4 (row-major as numpy's; column_major=True for Eigen's or glm's memory);
    quaternion: n x 4, (w, x, y, z), or (x, y, z, w) with scalar_first=False (scipy's as_quat);
    axis_angle: n x 4, axis then angle. A single row (3, 3 x 3, 4) counts as one. family: a label
    per row, counted per label. tolerance: every entry of each representation within it of a true
    rotation. keep: how many reported rows .rows and .failures hold (None: all; the summary and
    causes count every row). show: failing rows in detail in .text. threads: 0 for every core.
    C-contiguous float64 arrays are read in place, without a copy.
    """
    native = _rotproof.validate(
        angles, matrix, quaternion, axis_angle, family, _spelling(convention), bool(passive), bool(degrees),
        _tolerance(tolerance), bool(canonical), bool(scalar_first), bool(column_major), _threads(threads),
        -1 if keep is None else _count(keep, "keep"))
    return ValidationResult(native, _count(show, "show"))


def detect(angles, matrix=None, quaternion=None, *, tolerance: float = 1e-9, scalar_first: bool = True,
           threads: int = 0) -> List[Fit]:
    """`rotproof detect` on arrays: the conventions (of 24, active or passive, degrees or radians) that fit every
    row of angles and a matrix (n x 3 x 3) or quaternion (n x 4, w first; scalar_first=False for x, y, z, w)."""
    found = _rotproof.detect(angles, matrix, quaternion, _tolerance(tolerance), bool(scalar_first),
                             _threads(threads))
    return [Fit(f["id"], f["name"], f["passive"], f["degrees"], f["sequence"], f["frame"], f["matrix"], tuple(f["aliases"]))
            for f in found["fits"]]


def vectors(convention: str = DEFAULT_CONVENTION, step: int = 90, random: int = 0, seed: int = 1, stress: bool = False,
            *, passive: bool = False, scalar_first: bool = True, degrees: bool = True) -> Vectors:
    """`rotproof vectors` as arrays: every grid triple of multiples of step in [0, 360), then `random` random
    triples (the same seed gives the same rows), then with stress the rows where decoders break (poles, near
    poles, half turns, ...). Expected values are correctly rounded; grid rows carry exact strings."""
    d = _rotproof.vectors(_spelling(convention), bool(passive), _count(step, "step"), _count(random, "random"),
                          _count(seed, "seed"), bool(stress))
    angles, axis_angle, quaternion = d["angles"], d["axis_angle"], d["quaternion"]
    if not degrees:
        angles = np.radians(angles)
        axis_angle[:, 3] = np.radians(axis_angle[:, 3])
    if not scalar_first:
        quaternion = np.ascontiguousarray(quaternion[:, [1, 2, 3, 0]])
    conv = _rotproof.find_convention(convention, bool(passive))
    return Vectors(conv["id"] + (", passive" if passive else ""), angles, d["matrix"], quaternion, axis_angle,
                   d["family"], d["exact"], d["matrix_exact"], d["quaternion_exact"])


def table(convention: str = DEFAULT_CONVENTION, step: int = 90, passive: bool = False) -> Table:
    """`rotproof table`: the distinct orientations of the grid of multiples of step, exact values as strings
    SymPy parses (sympy.sympify("sqrt(2)/2")); on the quarter-turn grid also the group's classes and
    composition table."""
    d = _rotproof.table(_spelling(convention), bool(passive), _count(step, "step"))
    orientations = tuple(
        Orientation(o["index"], tuple(o["angles"]), tuple(tuple(r) for r in o["matrix"]), tuple(o["quaternion"]),
                    tuple(o["axis"]), o["angle"], o["angle_cos"], o["singular"],
                    tuple(tuple(c) for c in o["combinations"]), o.get("class_name"), o.get("axis_kind"))
        for o in d["orientations"])
    return Table(d["convention"], d["name"], d["sequence"], d["frame"], d["passive"], tuple(d["angle_names"]),
                 d["step"], d["combinations"], orientations, tuple(d["classes"]),
                 tuple(tuple(r) for r in d["composition"]))
