"""What rotproof.validate, detect, vectors and table return: plain classes over the C++ values.

Rows, failures and causes are NamedTuples: a run can report a hundred thousand rows, and a tuple
is built about ten times faster than a frozen dataclass.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Dict, List, NamedTuple, Optional, Tuple

import numpy as np


class Cause(NamedTuple):
    """A likely cause of one failing row: its stable id (e.g. "transposed-matrix"), this row's text, its measure."""

    id: str
    text: str
    measure: Optional[float]


class Failure(NamedTuple):
    """One failed check of one row. index is the row's 0-based index into the arrays; entry names the worst entry."""

    index: int
    check: str
    entry: str
    expected: float
    expected_exact: Optional[str]
    found: float
    error: float
    allowed: float
    family: Optional[str]
    cause: Optional[str]  # every cause's text, joined with "; " (as validate's JSON "cause"); None when none
    causes: Tuple[str, ...]  # the causes' ids


class Row(NamedTuple):
    """A reported row (failing, or with notes): its failures, notes and causes."""

    index: int
    max_error: float
    failures: Tuple[Failure, ...]
    notes: Tuple[str, ...]
    causes: Tuple[Cause, ...]
    family: Optional[str]
    precise: bool  # a verdict was close and decided in CLN
    translation: bool  # 4x4 with a non-zero translation column

    @property
    def failed(self) -> bool:
        return bool(self.failures)


@dataclass(frozen=True)
class CauseTally:
    """One cause over every failing row: how many, the first indices, the range of its measure, the sentence."""

    id: str
    title: str
    rows: int
    first_indices: Tuple[int, ...]
    low: Optional[float]
    high: Optional[float]
    measure_name: str
    text: str


@dataclass(frozen=True)
class Summary:
    rows: int
    passed: int
    failed: int
    max_error: float
    max_error_index: int  # 0 when there are no rows
    notes: int
    precise_rows: int
    translation_rows: int
    matrix_size: int
    families: Tuple[Tuple[str, int, int], ...]  # (family, rows, failed) in order of first appearance


def _row(d: dict) -> Row:
    causes = tuple(Cause(*c) for c in d["causes"])
    joined = "; ".join(c.text for c in causes) or None
    ids = tuple(c.id for c in causes)
    failures = tuple(
        Failure(d["index"], check, entry, expected, exact, found, error, allowed, d["family"], joined, ids)
        for check, entry, expected, exact, found, error, allowed in d["failures"]
    )
    return Row(d["index"], d["max_error"], failures, tuple(d["notes"]), causes, d["family"], d["precise"], d["translation"])


class ValidationResult:
    """validate's verdicts: .ok, .summary, .failures (one per failed check), .rows, .causes, .text.

    Converted from the C++ result when first read, so a large passing run returns at once.
    """

    def __init__(self, native, show: int = 5):
        self._native = native
        self._show = show
        self._rows: Optional[List[Row]] = None

    @property
    def ok(self) -> bool:
        return self._native.ok

    @property
    def summary(self) -> Summary:
        s = self._native.summary()
        s["families"] = tuple(tuple(f) for f in s["families"])
        return Summary(**s)

    @property
    def rows(self) -> List[Row]:
        """Every reported row (failing or with notes), up to validate's keep."""
        if self._rows is None:
            self._rows = [_row(d) for d in self._native.rows()]
        return self._rows

    @property
    def failures(self) -> List[Failure]:
        return [f for r in self.rows for f in r.failures]

    @property
    def notes(self) -> List[Tuple[int, str]]:
        return [(r.index, n) for r in self.rows for n in r.notes]

    @property
    def causes(self) -> Dict[str, CauseTally]:
        """Per cause id that some failing row has: its tally over every failing row (kept or not)."""
        out = {}
        for c in self._native.causes():
            out[c["id"]] = CauseTally(
                c["id"], c["title"], c["rows"], tuple(c["first_indices"]), c["low"], c["high"], c["measure_name"], c["text"]
            )
        return out

    @property
    def unexplained(self) -> Tuple[int, Tuple[int, ...]]:
        """The failing rows no cause explains: (how many, the first indices)."""
        u = self._native.unexplained()
        return u["rows"], tuple(u["first_indices"])

    def cause_ids(self) -> set:
        """Every cause id named on a reported row."""
        return {c.id for r in self.rows for c in r.causes}

    @property
    def text(self) -> str:
        return self._native.text(self._show)

    def text_with(self, show: int) -> str:
        """validate's text with the first `show` failing rows in detail."""
        return self._native.text(show)

    def __str__(self) -> str:
        return self.text

    def __repr__(self) -> str:
        s = self._native.summary()
        return f"<rotproof.ValidationResult ok={self.ok} rows={s['rows']} failed={s['failed']}>"


@dataclass(frozen=True)
class Fit:
    """A convention detect found fitting every row. spelling passes back to validate as convention=."""

    convention: str
    name: str
    passive: bool
    degrees: bool
    sequence: str
    frame: str
    matrix: str
    aliases: Tuple[str, ...]

    @property
    def spelling(self) -> str:
        return self.convention


@dataclass
class Vectors:
    """rotproof's test vectors: row i of each array is one vector (angles in degrees, the convention's order)."""

    convention: str
    angles: np.ndarray  # n x 3
    matrix: np.ndarray  # n x 3 x 3
    quaternion: np.ndarray  # n x 4, (w, x, y, z) or (x, y, z, w) as asked
    axis_angle: np.ndarray  # n x 4: axis x, y, z, angle in degrees in [0, 180]
    family: List[str]
    exact: np.ndarray  # n bools: the exact strings are known
    matrix_exact: List[Optional[Tuple[Tuple[str, str, str], ...]]] = field(repr=False)
    quaternion_exact: List[Optional[Tuple[str, str, str, str]]] = field(repr=False)

    def __len__(self) -> int:
        return len(self.angles)


@dataclass(frozen=True)
class Orientation:
    """One orientation of a table; every exact value a string SymPy and Maxima parse."""

    index: int
    angles: Tuple[int, int, int]
    matrix: Tuple[Tuple[str, str, str], ...]
    quaternion: Tuple[str, str, str, str]
    axis: Tuple[str, str, str]
    angle: Optional[int]  # degrees; None off the 15-degree lattice, then angle_cos says it
    angle_cos: str
    singular: bool
    combinations: Tuple[Tuple[int, int, int], ...]
    class_name: Optional[str] = None  # step 90 only
    axis_kind: Optional[str] = None


@dataclass(frozen=True)
class Table:
    convention: str
    name: str
    sequence: str
    frame: str
    passive: bool
    angle_names: Tuple[str, str, str]
    step: int
    combinations: int
    orientations: Tuple[Orientation, ...]
    classes: Tuple[dict, ...]  # step 90: {"name", "axis_kind", "members"}
    composition: Tuple[Tuple[int, ...], ...]  # step 90: composition[i][j], 1-based indices

    def __len__(self) -> int:
        return len(self.orientations)


@dataclass(frozen=True)
class Convention:
    """One of the 24 conventions as `rotproof conventions` lists it; id and every alias are accepted spellings."""

    id: str
    name: str
    sequence: str
    frame: str
    passive: bool
    angles: Tuple[str, str, str]
    matrix: str
    aliases: Tuple[str, ...]
    proper_euler: bool
