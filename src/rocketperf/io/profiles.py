"""Wind profiles and attitude programs: small column tables, in a CSV file or inline in TOML.

A CSV file has a header row naming its columns (any order, case-insensitive; the names and
their aliases are in :data:`WIND_COLUMNS` and :data:`PROGRAM_COLUMNS`), or, for an attitude
program, no header and the three columns in order.  Values are plain numbers in SI units and
degrees.  Blank lines and text after ``#`` are ignored.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from rocketperf.errors import InputError
from rocketperf.io._text import read_table_lines, split_fields
from rocketperf.io.units import is_number, parse_number
from rocketperf.models.attitude import AttitudeProgram
from rocketperf.models.wind import Wind

__all__ = ["PROGRAM_COLUMNS", "WIND_COLUMNS", "program_from_rows", "read_program", "read_wind",
           "wind_from_rows"]

#: Columns of a wind profile: name -> accepted header names.
WIND_COLUMNS: dict[str, tuple[str, ...]] = {
    "altitude": ("altitude", "altitude_m", "alt", "height", "height_m", "z"),
    "speed": ("speed", "speed_m_s", "wind_speed"),
    "direction": ("direction", "direction_deg", "wind_direction", "from"),
    "east": ("east", "east_m_s", "u", "wind_east"),
    "north": ("north", "north_m_s", "v", "wind_north"),
}
#: Columns of an attitude program: name -> accepted header names (in this order without a header).
PROGRAM_COLUMNS: dict[str, tuple[str, ...]] = {
    "time": ("time", "time_s", "t"),
    "elevation": ("elevation", "elevation_deg", "pitch", "pitch_deg"),
    "azimuth": ("azimuth", "azimuth_deg", "yaw", "yaw_deg"),
}
#: The two forms of a wind profile's columns.
WIND_FORMS = {"speed-direction": ("altitude", "speed", "direction"), "east-north": ("altitude", "east", "north")}


def _columns(names: list[str], known: Mapping[str, tuple[str, ...]], where: str) -> dict[str, int]:
    out: dict[str, int] = {}
    for i, raw in enumerate(names):
        name = raw.strip().strip('"').casefold()
        for column, accepted in known.items():
            if name in accepted:
                if column in out:
                    raise InputError(f"{where}: column {column!r} is given twice")
                out[column] = i
                break
        else:
            raise InputError(f"{where}: unknown column {raw!r}; known: "
                             f"{', '.join(a for names_ in known.values() for a in names_[:1])}")
    return out


def _read(path: Path, known: Mapping[str, tuple[str, ...]], default: Sequence[str] | None,
          label: str) -> tuple[dict[str, np.ndarray], str]:
    lines = read_table_lines(path, "#")
    if not lines:
        raise InputError(f"{path}: no rows in the {label}")
    first = split_fields(lines[0][1])
    if any(is_number(f) for f in first):
        if default is None:
            raise InputError(f"{path}, line {lines[0][0]}: the {label} needs a header row naming its "
                             f"columns (for example {', '.join(k for k in known)})")
        cols, body = {c: i for i, c in enumerate(default)}, lines
    else:
        cols, body = _columns(first, known, f"{path}, line {lines[0][0]}"), lines[1:]
    values: dict[str, list[float]] = {c: [] for c in cols}
    for lineno, text in body:
        where = f"{path}, line {lineno}"
        fields = split_fields(text)
        if len(fields) != len(cols):
            raise InputError(f"{where}: row has {len(fields)} columns; expected {len(cols)}: {', '.join(cols)}")
        for c, i in cols.items():
            values[c].append(parse_number(fields[i], where, c))
    return {c: np.array(v, dtype=float) for c, v in values.items()}, str(path)


def _wind(cols: Mapping[str, np.ndarray], above: str, where: str) -> Wind:
    if "altitude" not in cols:
        raise InputError(f"{where}: the wind profile needs an altitude column")
    if {"speed", "direction"} <= set(cols) and not {"east", "north"} & set(cols):
        return Wind.profile(cols["altitude"], cols["speed"], cols["direction"], above=above, name=where)
    if {"east", "north"} <= set(cols) and not {"speed", "direction"} & set(cols):
        return Wind(altitude=cols["altitude"], east=cols["east"], north=cols["north"], above=above, name=where)
    raise InputError(f"{where}: give the wind as speed and direction, or as east and north components "
                     f"(columns: {', '.join(cols)})")


def read_wind(path: Path, above: str = "sea_level") -> Wind:
    """A wind profile from a CSV file (altitude, then speed and direction or east and north)."""
    cols, where = _read(path, WIND_COLUMNS, None, "wind profile")
    return _wind(cols, above, where)


def wind_from_rows(rows: object, form: str, above: str, where: str) -> Wind:
    """A wind profile from TOML rows ``[[altitude, a, b], ...]`` of the ``form`` in :data:`WIND_FORMS`."""
    if form not in WIND_FORMS:
        raise InputError(f"{where}: columns must be one of {', '.join(WIND_FORMS)}, got {form!r}")
    names = WIND_FORMS[form]
    table = _rows(rows, len(names), where, names)
    return _wind({c: table[:, i] for i, c in enumerate(names)}, above, where)


def read_program(path: Path) -> AttitudeProgram:
    """An attitude program from a CSV file: time [s], elevation [deg], azimuth [deg]."""
    cols, where = _read(path, PROGRAM_COLUMNS, tuple(PROGRAM_COLUMNS), "attitude program")
    missing = [c for c in PROGRAM_COLUMNS if c not in cols]
    if missing:
        raise InputError(f"{where}: the attitude program has no {', '.join(missing)} column")
    return AttitudeProgram(time=cols["time"], elevation=cols["elevation"], azimuth=cols["azimuth"], name=where)


def program_from_rows(rows: object, where: str) -> AttitudeProgram:
    """An attitude program from TOML rows ``[[time, elevation, azimuth], ...]``."""
    table = _rows(rows, 3, where, tuple(PROGRAM_COLUMNS))
    return AttitudeProgram(time=table[:, 0], elevation=table[:, 1], azimuth=table[:, 2], name=where)


def _rows(rows: object, width: int, where: str, names: Sequence[str]) -> np.ndarray:
    if not isinstance(rows, list) or not rows:
        raise InputError(f"{where}: expected a list of rows [{', '.join(names)}], got {rows!r}")
    out = np.empty((len(rows), width))
    for i, row in enumerate(rows):
        if not isinstance(row, list) or len(row) != width:
            raise InputError(f"{where}, row {i + 1}: expected {width} numbers [{', '.join(names)}], got {row!r}")
        for j, x in enumerate(row):
            if isinstance(x, bool) or not isinstance(x, (int, float)):
                raise InputError(f"{where}, row {i + 1}: {names[j]} must be a number, got {x!r}")
            out[i, j] = float(x)
    if not np.all(np.isfinite(out)):
        raise InputError(f"{where}: every value must be a finite number")
    return out
