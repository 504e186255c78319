"""Issue 5: the small-launcher preset reaches orbit; the pitchover solver meets its targets.

Expected values are the issue's own criteria (perigee above 100 km; a 200 km perigee met to
within 1 km) and closed-form facts: a flight-path angle of 0 at cutoff puts the cutoff at an
apsis, so the perigee or the apogee is the cutoff altitude.
"""
from __future__ import annotations

import dataclasses
import json
import math

import pytest

from rocketperf import InputError, Launch, Settings, cli, simulate
from rocketperf.io.config import PRESETS_DIR, RunConfig, load_vehicle
from rocketperf.studies import kick as kick_module
from rocketperf.studies.kick import KickResult, NoSolution, solve_pitchover

KM = 1e3


@pytest.fixture(scope="module")
def preset() -> RunConfig:
    return load_vehicle("small-launcher")


def _solve(cfg: RunConfig, **target: float) -> KickResult:
    return solve_pitchover(cfg.vehicle, cfg.site, cfg.launch, cfg.planet, cfg.settings, **target)


def test_preset_reaches_orbit_with_default_settings(preset):
    assert preset.settings == Settings()  # the file sets no [simulation]: the defaults
    f = simulate(preset.vehicle, preset.site, preset.launch, preset.planet)  # all defaults
    assert f.orbit is not None and f.orbit.in_orbit
    assert f.orbit.perigee_altitude > 100 * KM and f.orbit.eccentricity < 1
    assert [e.kind for e in f.find("orbit")] == ["orbit"]
    assert sum(s.structure_mass + s.propellant_mass + s.payload_mass
               for s in preset.vehicle.stages) == pytest.approx(13_000, rel=0.01)  # liftoff mass


def test_kick_meets_a_200_km_perigee(preset):
    res = _solve(preset, target_perigee=200 * KM)
    assert res.orbit.perigee_altitude == pytest.approx(200 * KM, abs=1 * KM)
    assert res.pitchover == res.roots[0] and 0 < res.pitchover < preset.launch.elevation
    # an independent flight with that kick, the caller's own way
    f = simulate(preset.vehicle, preset.site, dataclasses.replace(preset.launch, pitchover=res.pitchover),
                 preset.planet, preset.settings)
    assert f.orbit is not None and f.orbit.perigee_altitude == pytest.approx(200 * KM, abs=1 * KM)
    assert f.orbit.in_orbit


def test_kick_for_a_horizontal_cutoff(preset):
    res = _solve(preset, target_angle=0.0)
    cut = res.flight.find("burnout", 2)[0]
    assert math.degrees(cut.flight_path_angle) == pytest.approx(0.0, abs=1e-6)
    r_cut = res.flight.planet["radius"] + preset.site.altitude + cut.altitude
    o = res.orbit
    apsis = min((o.perigee_altitude, o.apogee_altitude), key=lambda h: abs(h + res.flight.planet["radius"] - r_cut))
    assert apsis + res.flight.planet["radius"] == pytest.approx(r_cut, rel=1e-6)
    # the preset's own kick was chosen this way (rounded to 0.01 deg)
    assert preset.launch.pitchover == pytest.approx(res.pitchover, abs=0.006)


def test_unreachable_perigee_names_the_best(preset):
    with pytest.raises(NoSolution) as info:
        _solve(preset, target_perigee=1000 * KM)
    err = info.value
    assert isinstance(err, InputError)
    assert err.best is not None and 100 * KM < err.best < 1000 * KM
    assert err.best_pitchover is not None and 0 < err.best_pitchover < 90
    assert "no pitchover in [0, 90] deg" in str(err) and "highest reached" in str(err)


def test_no_flight_reaching_cutoff_is_said(preset):
    with pytest.raises(NoSolution, match="reaches final cutoff"):
        solve_pitchover(preset.vehicle, preset.site, preset.launch, preset.planet,
                        dataclasses.replace(preset.settings, max_time=60.0), target_angle=0.0)


@pytest.mark.parametrize("kwargs, words", [
    ({}, "exactly one"),
    ({"target_perigee": 2e5, "target_angle": 0.0}, "exactly one"),
    ({"target_angle": 95.0}, "target_angle"),
    ({"target_perigee": math.inf}, "target_perigee"),
    ({"target_angle": 0.0, "bounds": (5.0, 2.0)}, "bounds"),
    ({"target_angle": 0.0, "bounds": (0.0, 95.0)}, "bounds"),
])
def test_bad_requests(preset, kwargs, words):
    with pytest.raises(InputError, match=words):
        solve_pitchover(preset.vehicle, preset.site, Launch(turn_altitude=500.0), preset.planet,
                        preset.settings, **kwargs)


@pytest.fixture()
def kick_cli():
    """``rocketperf`` in-process."""
    return cli.main


def test_cli_kick_200km(kick_cli, capsys):
    assert kick_cli(["kick", "small-launcher", "--target-perigee", "200km"]) == 0
    out = capsys.readouterr().out
    assert "pitchover" in out and "perigee               200.000 km" in out


def test_cli_kick_json(kick_cli, capsys):
    assert kick_cli(["kick", "--target-perigee", "200 km", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert set(doc) >= {"pitchover", "orbit"}
    assert isinstance(doc["pitchover"], float)
    assert set(doc["orbit"]) == {"semi_major_axis", "eccentricity", "perigee_altitude",
                                 "apogee_altitude", "period", "energy", "in_orbit"}
    assert doc["orbit"]["perigee_altitude"] == pytest.approx(200 * KM, abs=1 * KM)


def test_cli_kick_without_solution(kick_cli, capsys):
    assert kick_cli(["kick", "--target-perigee", "1000km"]) == 1
    err = capsys.readouterr().err
    assert err.startswith("rocketperf: error: kick: no pitchover") and "highest reached" in err


@pytest.mark.parametrize("argv", [["kick"], ["kick", "--target-perigee", "200 kg"],
                                  ["kick", "--target-angle", "90"],
                                  ["kick", "--target-angle", "0", "--target-perigee", "2e5"]])
def test_cli_kick_usage_errors(kick_cli, capsys, argv):
    assert kick_cli(argv) == 2
    assert "error" in capsys.readouterr().err


def test_a_target_between_scan_points_is_still_found(preset):
    # with a 5 deg scan no two neighbouring scan points straddle 200 km (the window of kicks
    # that reach orbit is narrower than that): the refinement around the closest point finds it
    res = solve_pitchover(preset.vehicle, preset.site, preset.launch, preset.planet, preset.settings,
                          target_perigee=200 * KM, scan_step=5.0)
    assert res.orbit.perigee_altitude == pytest.approx(200 * KM, abs=1 * KM)


# ----------------------------------------------------------------------------- issue 16

def test_settings_that_end_the_solution_before_cutoff_are_one_line(tmp_path, kick_cli, capsys):
    # a cutoff after the apogee (a descending flight-path angle at cutoff) with until = "apogee":
    # the search flies every kick to cutoff, the solution's own flight stops at apogee.  It was
    # a RuntimeError traceback ("the solution's flight did not reach final cutoff").
    text = (PRESETS_DIR / "small-launcher.toml").read_text(encoding="utf-8")
    path = tmp_path / "apogee.toml"
    path.write_text(text + '\n[simulation]\nuntil = "apogee"\n', encoding="utf-8")
    assert kick_cli(["kick", str(path), "--target-angle", "-10"]) == 2
    captured = capsys.readouterr()
    lines = captured.err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("rocketperf: error: kick: the flight with the pitchover")
    assert "until = apogee" in lines[0] and captured.out == ""


class _Holed:
    """A stand-in objective: ``kick - 3`` up to 3.5 deg, 0.5 beyond, no value on (8, 9) deg.

    Brent's method on [0, 10] steps first to the secant point 8.57 deg, which has no value;
    the bracket is then scanned more finely and solved on a sub-bracket with values."""

    def __call__(self, kick: float) -> float | None:
        if 8.0 < kick < 9.0:
            return None
        return kick - 3.0 if kick <= 3.5 else 0.5

    def strict(self, kick: float) -> float:
        f = self(kick)
        if f is None:
            raise kick_module._NoValue(kick)
        return f


def test_a_kick_without_a_value_inside_a_bracket_is_stepped_around():
    assert kick_module._root(_Holed(), 0.0, 10.0, 1e-9) == pytest.approx(3.0, abs=1e-8)

    class Nowhere(_Holed):  # no sub-bracket with values at both ends: no root, no traceback
        def __call__(self, kick: float) -> float | None:
            return None if 0.0 < kick < 10.0 else (-1.0 if kick == 0.0 else 1.0)

    assert kick_module._root(Nowhere(), 0.0, 10.0, 1e-9) is None
