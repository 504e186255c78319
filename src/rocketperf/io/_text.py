"""Reading small text tables: the helpers shared by the motor and drag readers."""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from rocketperf.errors import InputError
from rocketperf.io import files
from rocketperf.io.units import is_number, parse_number

Row = tuple[float, float, str]  # first value, second value, where (file and line)


def read_bytes(path: Path | str) -> bytes:
    """Return a motor or drag file's content (:func:`rocketperf.io.files.read_bytes`: a regular
    file of at most :data:`~rocketperf.io.files.TABLE_LIMIT`), or raise `InputError` naming it."""
    return files.read_bytes(path, str(path), limit=files.TABLE_LIMIT)


def read_table_lines(path: Path | str, comment: str) -> list[tuple[int, str]]:
    """Return ``(line number, stripped text)`` of a text file's content lines.

    Blank lines and text from `comment` to the end of a line are dropped.
    The file is decoded as UTF-8 (:func:`rocketperf.io.files.decode`: a byte-order mark is
    dropped, a byte that is not UTF-8 is an error naming its line).
    """
    text = files.decode(read_bytes(path), str(path))
    kept = [(n, line.split(comment, 1)[0].strip())
            for n, line in enumerate(text.splitlines(), start=1)]
    return [(n, line) for n, line in kept if line]


def split_fields(text: str) -> list[str]:
    """Split a table row on commas, semicolons or whitespace."""
    return re.split(r"\s*[,;]\s*|\s+", text.strip())


def two_column_rows(rows: list[tuple[int, str]], src: str,
                    columns: tuple[str, str]) -> list[Row]:
    """Parse ``(line number, text)`` rows of two numbers each.

    A first row without any number is a header and is skipped.  Returns
    ``(first, second, where)`` per row; `columns` name them in messages, which
    never show the file's text.
    """
    if rows and not any(is_number(f) for f in split_fields(rows[0][1])):
        rows = rows[1:]
    table: list[Row] = []
    for lineno, text in rows:
        where, fields = f"{src}, line {lineno}", split_fields(text)
        if len(fields) != 2:
            raise InputError(f"{where}: row has {len(fields)} columns; "
                             f"expected 2: {columns[0]}, {columns[1]}")
        table.append((parse_number(fields[0], where, columns[0], echo=False),
                      parse_number(fields[1], where, columns[1], echo=False), where))
    return table


def frozen_array(values: list[float]) -> np.ndarray:
    """Return `values` as a read-only float array."""
    array = np.array(values, dtype=float)
    array.setflags(write=False)
    return array
