"""A valid vehicle file written with units, and helpers that write and edit it for a test."""
from __future__ import annotations

import shutil
from pathlib import Path

from rocketperf.io.config import PRESETS_DIR

__all__ = ["BASE", "FT", "LB", "R_AIR", "TWO_MOTORS", "edit", "write_vehicle"]

LB = 0.45359237  # [kg] exact (NIST SP 811, appendix B)
FT = 0.3048  # [m] exact (NIST SP 811, appendix B)
R_AIR = 287.05  # [J/(kg K)] the project's dry-air gas constant (constants.py)

#: A valid vehicle: thesis Preset 1 at Spaceport America (Table 3), written with units.
BASE = """\
name = "test rocket"
description = "for the tests"

[site]
altitude = "1400.556 m"
temperature = "37 degC"
density = 1.1084

[launch]
elevation = 87
rail_length = "17 ft"

[simulation]
until = "apogee"

[[stage]]
isp = 197
diameter = "0.155194 m"
structure_mass = "55 lb"
propellant_mass = "23.369 lb"
payload_mass = "8.8 lb"
motor = "o3400.eng"
drag = "drag.csv"
"""

TWO_MOTORS = """\
; hand made: two motors in one file
SMALL 29 98 P 0.1 0.2 X
0.1 10
0.5 0
BIG 98 1239 P 10.6 18.6 X
0.1 4000
6.0 0
"""


def write_vehicle(folder: Path, text: str = BASE, name: str = "rrc.toml") -> Path:
    """``text`` as ``folder/name`` beside copies of the O3400 curve and Table 6 drag."""
    folder.mkdir(parents=True, exist_ok=True)
    shutil.copy(PRESETS_DIR / "cesaroni-o3400.eng", folder / "o3400.eng")
    shutil.copy(PRESETS_DIR / "rrc-2018-drag.csv", folder / "drag.csv")
    path = folder / name
    path.write_text(text, encoding="utf-8")
    return path


def edit(old: str, new: str, text: str = BASE) -> str:
    assert old in text, old
    return text.replace(old, new, 1)
