"""Issue 10 at the command line: the time series no longer moves the answer, the 3-D columns and
JSON keys, and the Monte Carlo dispersions of the wind and the azimuth."""
from __future__ import annotations

import csv
import json
import math

import numpy as np
import pytest
from support.cli import cli
from support.vehicles import BASE, write_vehicle

from rocketperf.io.config import load_vehicle
from rocketperf.report import CSV_COLUMNS, CSV_RECOVERY, CSV_TRACK
from rocketperf.studies.montecarlo import RESULTS, Base, parse_dispersions, run_montecarlo


def _json(*args: str) -> dict:
    run = cli("fly", *args, "--json")
    assert run.returncode == 0, run.stderr
    return json.loads(run.stdout)


def _rows(path) -> list[list[str]]:
    with open(path, newline="") as fh:
        return list(csv.reader(fh))


def test_csv_and_output_step_do_not_change_the_answer(tmp_path):
    """Before issue 10, --csv forced a 0.1 s step and moved rrc-2018's apogee by 0.2 m."""
    plain = _json("rrc-2018")
    with_csv = _json("rrc-2018", "--csv", str(tmp_path / "a.csv"))
    fine = _json("rrc-2018", "--csv", str(tmp_path / "b.csv"), "--output-step", "0.01")
    for s in (with_csv, fine):
        assert s["apogee"] == plain["apogee"] and s["impact"] == plain["impact"]
        assert s["events"] == plain["events"]
    rows_a = _rows(tmp_path / "a.csv")
    rows_b = _rows(tmp_path / "b.csv")
    assert len(rows_b) > 4 * len(rows_a) > 4 * 1000  # 80 s every 50 ms, and every 10 ms


def test_all_columns(tmp_path):
    out = tmp_path / "f.csv"
    text = BASE.replace("[launch]", '[wind]\nspeed = 6\ndirection = 300\n\n[launch]\nazimuth = 45')
    text = text.replace("density = 1.1084", 'density = 1.1084\nlatitude = 32.99\nlongitude = -106.97')
    run = cli("fly", str(write_vehicle(tmp_path, text)), "--csv", str(out), "--columns", "all")
    assert run.returncode == 0, run.stderr
    rows = _rows(out)
    assert rows[0] == list(CSV_COLUMNS) + list(CSV_TRACK) + list(CSV_RECOVERY)
    first = dict(zip(rows[0], map(float, rows[1]), strict=True))
    assert first["latitude_deg"] == pytest.approx(32.99) and first["longitude_deg"] == pytest.approx(-106.97)
    assert first["east_m"] == 0.0 and first["north_m"] == 0.0 and first["crossrange_m"] == 0.0
    we, wn = -6 * math.sin(math.radians(300)), -6 * math.cos(math.radians(300))
    assert (first["wind_east_m_s"], first["wind_north_m_s"]) == pytest.approx((we, wn))
    assert first["air_speed_m_s"] == pytest.approx(6.0)  # at rest on the pad, in the wind
    assert first["heading_deg"] == pytest.approx(45.0)  # at rest: the launch azimuth


def test_json_has_the_track_and_the_orbit_plane():
    s = _json("small-launcher", "--until", "burnout")
    assert len(s["positions"]) == len(s["events"])
    assert [p["kind"] for p in s["positions"]] == [e["kind"] for e in s["events"]]
    plane = s["orbit_plane"]
    assert set(plane) == {"inclination", "raan", "argument_of_perigee"}
    # launched due east from 39.26 S, no rotation: the orbit's inclination is the latitude
    assert plane["inclination"] == pytest.approx(39.26, abs=1e-6)
    assert s["final_position"]["latitude"] < 0 and s["impact_point"] is None
    rrc = _json("rrc-2018")
    assert set(rrc["impact_point"]) == {"downrange", "crossrange", "east", "north", "latitude", "longitude"}
    assert rrc["impact_point"]["downrange"] == rrc["impact"]["downrange"]


def test_montecarlo_disperses_wind_and_azimuth():
    cfg = load_vehicle("rrc-2018")
    base = Base(cfg.vehicle, cfg.site, cfg.launch, cfg.planet, cfg.settings)
    ds = parse_dispersions({"wind.speed": {"low": 0.0, "high": 12.0}, "wind.direction": {"low": 0.0, "high": 360.0},
                            "launch.azimuth": {"low": 0.0, "high": 360.0}}, 1, "d.toml")
    mc = run_montecarlo(base, ds, 24, seed=3, jobs=1)
    assert not any(mc.failures)
    east, north = mc.column("impact_east"), mc.column("impact_north")
    assert np.all(np.isfinite(east)) and np.std(east) > 100.0 and np.std(north) > 100.0
    assert "impact_crossrange" in RESULTS and mc.statistics()["impact_east"] is not None
    # one flight by hand: the same inputs give the same impact point
    i = 7
    b = base.with_values({k: float(v[i]) for k, v in mc.inputs.items()})
    from rocketperf import simulate
    f = simulate(b.vehicle, b.site, b.launch, b.planet, b.settings)
    assert f.impact.east == pytest.approx(east[i], rel=1e-12)
    assert b.launch.azimuth == pytest.approx(mc.inputs["launch.azimuth"][i])
    e, n = b.site.wind.east[0], b.site.wind.north[0]
    assert math.hypot(e, n) == pytest.approx(mc.inputs["wind.speed"][i])
