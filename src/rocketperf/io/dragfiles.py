"""Drag coefficient tables: plain ``Mach, CD`` CSV or a RASAero II export.

A RASAero II aerodynamics CSV export is recognised by a header holding both
``Alpha`` and ``CD Power-Off`` columns; only its ``Alpha == 0`` rows are
kept.  Any other file is a plain two-column table ``Mach, CD`` whose CD is
used both power-off and power-on.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from rocketperf.errors import InputError
from rocketperf.io._text import frozen_array, named_two_column_rows, read_table_lines
from rocketperf.io.units import parse_number
from rocketperf.models.limits import plausible

__all__ = ["DragData", "read_drag"]

#: RASAero II columns used, each with its accepted (case-folded) names.
RASAERO_COLUMNS: dict[str, tuple[str, ...]] = {
    "Mach": ("mach", "mach number"),
    "Alpha": ("alpha",),
    "CD Power-Off": ("cd power-off",),
    "CD Power-On": ("cd power-on",),
}
_Row = tuple[float, float, float, str]  # Mach, CD off, CD on, where


@dataclass(frozen=True, kw_only=True)
class DragData:
    """Drag coefficient against Mach number.

    Attributes
    ----------
    mach : numpy.ndarray
        Mach numbers [-], strictly increasing, >= 0.
    cd_power_off : numpy.ndarray
        Drag coefficient with the motor off (coasting) [-], >= 0.
    cd_power_on : numpy.ndarray
        Drag coefficient with the motor burning [-], >= 0; equal to
        `cd_power_off` for a plain two-column table.
    """

    mach: np.ndarray
    cd_power_off: np.ndarray
    cd_power_on: np.ndarray


def _cell_names(text: str) -> list[str]:
    return [c.strip().strip('"').strip().casefold() for c in text.split(",")]


def _is_rasaero(names: list[str]) -> bool:
    return "alpha" in names and "cd power-off" in names


def _rasaero_indices(names: list[str], where: str) -> dict[str, int]:
    indices: dict[str, int] = {}
    for column, accepted in RASAERO_COLUMNS.items():
        found = [i for i, name in enumerate(names) if name in accepted]
        if not found:
            raise InputError(f"{where}: RASAero II header has no {column!r} "
                             f"column; required: {', '.join(RASAERO_COLUMNS)} "
                             "(or 'Mach Number' for 'Mach')")
        indices[column] = found[0]
    return indices


def _rasaero_rows(rows: list[tuple[int, str]], src: str) -> list[_Row]:
    indices = _rasaero_indices(_cell_names(rows[0][1]), f"{src}, line {rows[0][0]}")
    needed = max(indices.values()) + 1
    table: list[_Row] = []
    for lineno, text in rows[1:]:
        where = f"{src}, line {lineno}"
        cells = [c.strip().strip('"') for c in text.split(",")]
        if len(cells) < needed:
            raise InputError(f"{where}: row has {len(cells)} columns; at least "
                             f"{needed} expected, as in the header")
        value = {c: parse_number(cells[i], where, c, echo=False) for c, i in indices.items()}
        if value["Alpha"] == 0.0:
            table.append((value["Mach"], value["CD Power-Off"],
                          value["CD Power-On"], where))
    return table


#: Header names (any case) of a plain drag table's Mach column and CD column.
MACH_NAMES = ("mach", "mach number", "m", "ma")
CD_NAMES = ("cd", "c_d", "drag coefficient", "coefficient of drag")


def _plain_rows(rows: list[tuple[int, str]], src: str) -> list[_Row]:
    return [(mach, cd, cd, where)
            for mach, cd, where in named_two_column_rows(rows, src, ("Mach", "CD"), (MACH_NAMES, CD_NAMES),
                                                         (None, None))]


def _check(table: list[_Row], src: str) -> None:
    if len(table) < 2:
        raise InputError(f"{src}: the drag table has {len(table)} usable rows; "
                         "at least 2 are needed (Alpha = 0 rows for RASAero II)")
    for k, (mach, cd_off, cd_on, where) in enumerate(table):
        if mach < 0.0:
            raise InputError(f"{where}: Mach {mach:g} is negative; Mach must be >= 0")
        for label, cd in (("CD power-off", cd_off), ("CD power-on", cd_on)):
            if cd < 0.0:
                raise InputError(f"{where}: {label} {cd:g} is negative; "
                                 "CD must be >= 0")
            plausible(f"{where}: {label}", cd, "drag coefficient")
        plausible(f"{where}: Mach", mach, "Mach number")
        if k > 0 and mach <= table[k - 1][0]:
            raise InputError(f"{where}: Mach {mach:g} is not above the previous "
                             f"Mach {table[k - 1][0]:g} ({table[k - 1][3]}); Mach "
                             "must be strictly increasing")


def read_drag(path: Path | str) -> DragData:
    """Read a drag table: plain ``Mach, CD`` CSV or RASAero II CSV export.

    Parameters
    ----------
    path : pathlib.Path or str
        The file.  Plain tables may be separated by commas, semicolons or
        whitespace, may have a header row and ``#`` comments.

    Returns
    -------
    DragData
        Mach [-] with power-off and power-on CD [-] (equal for plain tables;
        ``Alpha == 0`` rows of a RASAero II export).

    Raises
    ------
    InputError
        Unreadable file, bad row, missing RASAero column, fewer than 2 rows,
        Mach not strictly increasing or negative, or negative CD.
    """
    rows = read_table_lines(path, "#")
    if not rows:
        raise InputError(f"{path}: the drag table is empty; expected rows "
                         "'Mach, CD' or a RASAero II aerodynamics CSV export")
    if _is_rasaero(_cell_names(rows[0][1])):
        table = _rasaero_rows(rows, str(path))
    else:
        table = _plain_rows(rows, str(path))
    _check(table, str(path))
    return DragData(mach=frozen_array([r[0] for r in table]),
                    cd_power_off=frozen_array([r[1] for r in table]),
                    cd_power_on=frozen_array([r[2] for r in table]))
