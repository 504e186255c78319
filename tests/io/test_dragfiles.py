"""Tests of rocketperf.io.dragfiles on small hand-made tables."""

from pathlib import Path

import numpy as np
import pytest

from rocketperf.errors import InputError
from rocketperf.io.dragfiles import DragData, read_drag

RASAERO = """\
Mach,Alpha,CD,CD Power-Off,CD Power-On,CA Power-Off,CA Power-On,CN Total,CN(alpha),CP,Thrust(lb)
0.01,0,0.50,0.52,0.45,0.52,0.45,0.00,11.2,60.1,0
0.01,2,0.55,0.57,0.50,0.57,0.50,0.39,11.2,60.1,0
0.01,4,0.60,0.62,0.55,0.62,0.55,0.78,11.2,60.1,0
0.50,0,0.48,0.49,0.42,0.49,0.42,0.00,11.3,60.2,0
0.50,2,0.53,0.54,0.47,0.54,0.47,0.40,11.3,60.2,0
0.50,4,0.58,0.59,0.52,0.59,0.52,0.80,11.3,60.2,0
1.10,0,0.80,0.83,0.71,0.83,0.71,0.00,12.0,61.0,0
1.10,2,0.85,0.88,0.76,0.88,0.76,0.42,12.0,61.0,0
1.10,4,0.90,0.93,0.81,0.93,0.81,0.84,12.0,61.0,0
"""


def write(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def fails(path: Path, *parts: str) -> str:
    """Read `path`, expect InputError naming the file and `parts`."""
    with pytest.raises(InputError) as err:
        read_drag(path)
    msg = str(err.value)
    assert msg.startswith(str(path)), msg
    for part in parts:
        assert part in msg, msg
    return msg


def test_plain_table_with_header_and_comments(tmp_path: Path) -> None:
    text = "# my rocket\nMach, CD\n0.0, 0.45\n0.8,0.47  # subsonic\n\n1.2 ; 0.61\n3\t0.4\n"
    drag = read_drag(write(tmp_path, "cd.csv", text))
    assert isinstance(drag, DragData)
    np.testing.assert_array_equal(drag.mach, [0.0, 0.8, 1.2, 3.0])
    np.testing.assert_array_equal(drag.cd_power_off, [0.45, 0.47, 0.61, 0.4])
    np.testing.assert_array_equal(drag.cd_power_on, drag.cd_power_off)
    with pytest.raises(ValueError):
        drag.mach[0] = 1.0  # read-only


def test_plain_table_without_header(tmp_path: Path) -> None:
    drag = read_drag(write(tmp_path, "cd.txt", "0.1 0.5\n0.9 0.55\n"))
    np.testing.assert_array_equal(drag.mach, [0.1, 0.9])


def test_rasaero_keeps_alpha_zero_rows(tmp_path: Path) -> None:
    drag = read_drag(write(tmp_path, "rasaero.csv", RASAERO))
    np.testing.assert_array_equal(drag.mach, [0.01, 0.50, 1.10])
    np.testing.assert_array_equal(drag.cd_power_off, [0.52, 0.49, 0.83])
    np.testing.assert_array_equal(drag.cd_power_on, [0.45, 0.42, 0.71])


def test_rasaero_old_mach_number_header_any_case(tmp_path: Path) -> None:
    text = RASAERO.replace("Mach,Alpha,CD,CD Power-Off,CD Power-On",
                           " Mach Number , ALPHA,CD, cd power-off ,CD POWER-ON")
    drag = read_drag(write(tmp_path, "old.CSV", text))
    np.testing.assert_array_equal(drag.mach, [0.01, 0.50, 1.10])
    np.testing.assert_array_equal(drag.cd_power_on, [0.45, 0.42, 0.71])


def test_rasaero_missing_column(tmp_path: Path) -> None:
    text = RASAERO.replace("CD Power-On,", "CD PowerOn,")
    fails(write(tmp_path, "r.csv", text), "line 1", "no 'CD Power-On' column",
          "Mach, Alpha, CD Power-Off, CD Power-On")


def test_rasaero_short_row_and_bad_alpha(tmp_path: Path) -> None:
    lines = RASAERO.splitlines()
    short = "\n".join([*lines[:3], "0.02,0,0.5", *lines[3:]]) + "\n"
    fails(write(tmp_path, "a.csv", short), "line 4", "row has 3 columns")
    bad = RASAERO.replace("0.50,2,", "0.50,two,")
    fails(write(tmp_path, "b.csv", bad), "line 6", "Alpha is not a number")


def test_rasaero_mach_not_increasing(tmp_path: Path) -> None:
    text = RASAERO.replace("1.10,0,", "0.30,0,")
    fails(write(tmp_path, "r.csv", text), "line 8", "Mach 0.3 is not above",
          "line 5", "strictly increasing")


def test_plain_mach_not_increasing(tmp_path: Path) -> None:
    fails(write(tmp_path, "cd.csv", "Mach,CD\n0.5,0.4\n0.5,0.45\n"), "line 3",
          "Mach 0.5 is not above the previous Mach 0.5")


def test_negative_cd_and_negative_mach(tmp_path: Path) -> None:
    fails(write(tmp_path, "a.csv", "0,0.4\n1,-0.1\n"), "line 2",
          "CD power-off -0.1 is negative", ">= 0")
    fails(write(tmp_path, "b.csv", "-0.5,0.4\n1,0.4\n"), "line 1",
          "Mach -0.5 is negative")


def test_bad_number_and_column_count(tmp_path: Path) -> None:
    fails(write(tmp_path, "a.csv", "0,0.4\n1,inf\n"), "line 2", "CD is not finite")
    fails(write(tmp_path, "b.csv", "0,0.4,1\n1,0.3,1\n"), "line 1", "3 columns",
          "expected 2: Mach, CD")


def test_too_few_rows(tmp_path: Path) -> None:
    fails(write(tmp_path, "a.csv", "Mach,CD\n0.3,0.4\n"), "1 usable rows",
          "at least 2")
    only_alpha_2 = "\n".join(RASAERO.splitlines()[i] for i in (0, 2, 5)) + "\n"
    fails(write(tmp_path, "b.csv", only_alpha_2), "0 usable rows")


def test_empty_and_missing_file(tmp_path: Path) -> None:
    fails(write(tmp_path, "e.csv", "# nothing here\n\n"), "drag table is empty")
    fails(tmp_path / "absent.csv", "cannot read the file")
