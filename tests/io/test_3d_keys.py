"""Issue 10: the vehicle file's new keys - [wind], site.longitude, launch.attitude and
weathercock_rate, planet gravity "j2", [[stage]] attitude_program, simulation.output_step - and
their one-line errors that name the file and the key."""
from __future__ import annotations

import math

import numpy as np
import pytest
from support.vehicles import BASE, edit, write_vehicle

from rocketperf import InputError
from rocketperf.io.config import load_vehicle
from rocketperf.models.wind import components


def _with(tmp_path, extra: str, before: str = "[[stage]]"):
    return write_vehicle(tmp_path, BASE.replace(before, extra + "\n" + before, 1))


def test_constant_wind(tmp_path):
    cfg = load_vehicle(_with(tmp_path, '[wind]\nspeed = "5 m/s"\ndirection = "270 deg"\n'))
    w = cfg.site.wind
    assert w is not None and len(w.altitude) == 1
    assert (float(w.east[0]), float(w.north[0])) == pytest.approx((5.0, 0.0), abs=1e-12)  # from the west: eastward


def test_inline_profile_both_forms(tmp_path):
    cfg = load_vehicle(_with(tmp_path, "[wind]\nprofile = [[0, 4, 350], [2000, 8, 10]]\nabove = \"site\"\n"))
    w = cfg.site.wind
    e, n = components(np.array([4.0, 8.0]), np.array([350.0, 10.0]))
    np.testing.assert_allclose(w.east, e, rtol=1e-15)
    np.testing.assert_allclose(w.north, n, rtol=1e-15)
    assert w.above == "site"
    cfg = load_vehicle(_with(tmp_path, '[wind]\nprofile = [[0, 1, 2], [100, 3, 4]]\ncolumns = "east-north"\n'))
    assert cfg.site.wind.east.tolist() == [1.0, 3.0] and cfg.site.wind.north.tolist() == [2.0, 4.0]


@pytest.mark.parametrize("header,rows,east", [
    ("altitude_m,speed_m_s,direction_deg", ["0,10,90", "1000,20,90"], [-10.0, -20.0]),
    ("Altitude, East, North", ["0, 3, 4", "500, 5, 6"], [3.0, 5.0]),
])
def test_wind_csv(tmp_path, header, rows, east):
    (tmp_path / "wind.csv").write_text("# a sounding\n" + header + "\n" + "\n".join(rows) + "\n")
    cfg = load_vehicle(_with(tmp_path, '[wind]\nfile = "wind.csv"\n'))
    np.testing.assert_allclose(cfg.site.wind.east, east, atol=1e-12)


def test_attitude_keys_and_program(tmp_path):
    (tmp_path / "pitch.csv").write_text("time,elevation,azimuth\n0,90,90\n10,45,90\n")
    text = edit("rail_length = \"17 ft\"", 'rail_length = "17 ft"\nattitude = "weathercock"\nweathercock_rate = 12.5')
    text = text.replace('drag = "drag.csv"', 'drag = "drag.csv"\nattitude_program = "pitch.csv"')
    cfg = load_vehicle(write_vehicle(tmp_path, text))
    assert cfg.launch.attitude == "weathercock" and cfg.launch.weathercock_rate == 12.5
    p = cfg.vehicle.stages[0].attitude_program
    assert p.time.tolist() == [0.0, 10.0] and p.elevation.tolist() == [90.0, 45.0]
    inline = BASE.replace('drag = "drag.csv"', 'drag = "drag.csv"\nattitude_program = [[0, 88, 45], [5, 60, 50]]')
    p = load_vehicle(write_vehicle(tmp_path, inline)).vehicle.stages[0].attitude_program
    assert p.azimuth.tolist() == [45.0, 50.0]


def test_site_planet_and_simulation_keys(tmp_path):
    text = edit("density = 1.1084", 'density = 1.1084\nlatitude = "32.99 deg"\nlongitude = "-106.97 deg"')
    text = text.replace("[launch]", '[planet]\ngravity = "j2"\nrotation_rate = 7.292115e-5\n\n[launch]')
    text = text.replace('until = "apogee"', 'until = "apogee"\noutput_step = "20 ms"\nmax_points = 5000')
    cfg = load_vehicle(write_vehicle(tmp_path, text))
    assert cfg.site.longitude == pytest.approx(-106.97) and cfg.planet.gravity == "j2"
    assert cfg.settings.output_step == pytest.approx(0.02) and cfg.settings.max_points == 5000
    assert math.isclose(cfg.planet.j2, 1.08263e-3)


@pytest.mark.parametrize("extra,where,what", [
    ("[wind]\nspeed = 5\n", "key direction", "missing"),
    ("[wind]\nspeed = 5\ndirection = 3\nprofile = [[0, 1, 2]]\n", "wind", "give one of"),
    ("[wind]\nspeed = -5\ndirection = 3\n", "key speed", "must be >= 0"),
    ("[wind]\nprofile = [[0, 1], [10, 2]]\n", "key profile", "expected 3 numbers"),
    ("[wind]\nprofile = [[10, 1, 2], [0, 2, 3]]\n", "key profile", "altitude must increase"),
    ("[wind]\nfile = \"nowhere.csv\"\n", "key file", "cannot read"),
    ("[wind]\nspeed = 5\ndirection = 3\nabove = \"moon\"\n", "key above", "choose one of"),
    ("[wind]\nspeeed = 5\n", "key speeed", "did you mean 'speed'"),
])
def test_wind_errors_name_file_and_key(tmp_path, extra, where, what):
    path = _with(tmp_path, extra)
    with pytest.raises(InputError) as err:
        load_vehicle(path)
    msg = str(err.value)
    assert msg.startswith(f"{path}, wind") and where in msg and what in msg and "\n" not in msg


@pytest.mark.parametrize("old,new,where,what", [
    ('rail_length = "17 ft"', 'rail_length = "17 ft"\nattitude = "spin"', "key attitude", "choose one of"),
    ('rail_length = "17 ft"', 'rail_length = "17 ft"\nattitude = "weathercock"', "key weathercock_rate", "rate > 0"),
    ('drag = "drag.csv"', 'drag = "drag.csv"\nattitude_program = [[0, 95, 0]]', "attitude_program",
     "[-90, 90]"),
    ('drag = "drag.csv"', 'drag = "drag.csv"\nattitude_program = [[2, 80, 0], [1, 70, 0]]', "attitude_program",
     "time must increase"),
])
def test_attitude_errors_name_file_and_key(tmp_path, old, new, where, what):
    path = write_vehicle(tmp_path, BASE.replace(old, new))
    with pytest.raises(InputError) as err:
        load_vehicle(path)
    msg = str(err.value)
    assert msg.startswith(str(path)) and where in msg and what in msg and "\n" not in msg
