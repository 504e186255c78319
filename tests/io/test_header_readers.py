"""Issue 12 test 5 (readers part): thrust and drag CSVs name their columns in the header, with
units, in any order; headerless two-column files keep their meaning; an unknown header is an error
that lists what is understood."""
from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
from support.vehicles import BASE, PRESETS_DIR, edit, write_vehicle

from rocketperf import InputError, simulate
from rocketperf.io.config import load_vehicle
from rocketperf.io.dragfiles import read_drag
from rocketperf.io.motors import read_motor

LBF = 4.4482216152605  # N per pound-force (avoirdupois pound x standard gravity, exact)


def _o3400() -> tuple[np.ndarray, np.ndarray]:
    m = read_motor(PRESETS_DIR / "cesaroni-o3400.eng")
    return np.asarray(m.times), np.asarray(m.thrusts)


def _csv(header: str, a: np.ndarray, b: np.ndarray) -> str:
    return header + "\n" + "".join(f"{float(x)!r},{float(y)!r}\n" for x, y in zip(a, b, strict=True))


def _apogee(tmp_path: Path, name: str, text: str) -> float:
    folder = tmp_path / name
    folder.mkdir()
    (folder / "curve.csv").write_text(text)
    cfg = load_vehicle(write_vehicle(folder, edit('motor = "o3400.eng"', 'motor = "curve.csv"', BASE)))
    # a fixed step: the adaptive one's step sequence (rtol 1e-6) moves with the last bit of the input
    settings = dataclasses.replace(cfg.settings, method="rk4", step=0.01)
    flight = simulate(cfg.vehicle, cfg.site, cfg.launch, cfg.planet, settings)
    return flight.find("apogee")[0].altitude


def test_the_same_curve_in_other_units_and_orders_flies_the_same_apogee(tmp_path):
    t, f = _o3400()
    ref = _apogee(tmp_path, "plain", _csv("", t, f).lstrip("\n"))  # headerless: s, N
    variants = {
        "named_si": _csv("Time (s),Thrust (N)", t, f),
        "lbf_ms": _csv("Time (ms),Thrust (lbf)", t * 1000.0, f / LBF),
        "swapped": _csv("Thrust (N),Time (s)", f, t),
        "swapped_lbf_ms": _csv("thrust [lbf]; time [ms]", f / LBF, t * 1000.0),
    }
    for name, text in variants.items():
        assert _apogee(tmp_path, name, text) == pytest.approx(ref, rel=1e-9), name


def test_thrust_header_units_convert(tmp_path):
    path = tmp_path / "c.csv"
    path.write_text("# a comment\nThrust (lbf), Time (ms)\n0, 0\n100, 250\n0, 1500\n")
    m = read_motor(path)
    np.testing.assert_allclose(m.times, [0.0, 0.25, 1.5], rtol=1e-15)
    np.testing.assert_allclose(m.thrusts, [0.0, 444.82216152605, 0.0], rtol=1e-14)


def test_drag_columns_swapped_by_header(tmp_path):
    path = tmp_path / "d.csv"
    path.write_text("CD,Mach\n0.45,0\n0.47,0.8\n0.61,1.2\n")
    d = read_drag(path)
    np.testing.assert_array_equal(d.mach, [0.0, 0.8, 1.2])
    np.testing.assert_array_equal(d.cd_power_off, [0.45, 0.47, 0.61])


@pytest.mark.parametrize("reader,header,words", [
    (read_motor, "Time (s),Impulse (Ns)", ["column 2 is not understood", "'thrust'", "lbf"]),
    (read_motor, "Time (hours),Thrust (N)", ["column 1 (time) has a unit", "ms"]),
    (read_motor, "Time,Time", ["column 2 is not understood"]),
    (read_drag, "Speed,CD", ["column 1 is not understood", "'mach'", "'cd'"]),
])
def test_an_unknown_header_lists_what_is_understood(tmp_path, reader, header, words):
    path = tmp_path / "x.csv"
    path.write_text(header + "\n0,0\n1,0\n")
    with pytest.raises(InputError) as err:
        reader(path)
    msg = str(err.value)
    assert "line 1" in msg and all(w in msg for w in words), msg
