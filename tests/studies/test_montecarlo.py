"""Issue 6: Monte Carlo dispersion - statistics against the closed form, reproducibility, errors."""
from __future__ import annotations

import math

import numpy as np
import pytest

from rocketperf import ConstantCD, ConstantThrust, InputError, Launch, Planet, Settings, Site, Stage, Vehicle
from rocketperf.studies.montecarlo import BAD_INPUT, Base, parse_dispersions, run_montecarlo, worker_context

G0 = 9.80665
T, ISP, STRUCT, PROP = 4690.0, 197.0, 24.0, 10.6  # ERRATA Preset 3 stage


def _apex(prop: np.ndarray) -> np.ndarray:
    """ERRATA Eq. 5.3 (corrected): apex of a vertical, drag-free, constant-thrust burn in uniform g."""
    c = ISP * G0
    mdot = T / c
    m0, mf = STRUCT + prop, STRUCT
    tb = prop / mdot
    vbo = c * np.log(m0 / mf) - G0 * tb
    hbo = (c / mdot) * (mf * np.log(mf / m0) + m0 - mf) - 0.5 * G0 * tb ** 2
    return hbo + vbo ** 2 / (2 * G0)


def _base(launch: Launch | None = None) -> Base:
    st = Stage(isp=ISP, area=0.0189, structure_mass=STRUCT, propellant_mass=PROP,
               propulsion=ConstantThrust(thrust=T), aero=ConstantCD(cd=0.0))
    return Base(Vehicle(name="v", stages=(st,)), Site(), launch or Launch(elevation=90.0),
                Planet(gravity="uniform"), Settings())


def test_propellant_dispersion_against_the_closed_form():
    ds = parse_dispersions({"stage.1.propellant_mass": {"sigma_percent": 2.0}}, 1, "d.toml")
    mc = run_montecarlo(_base(), ds, 400, seed=7, jobs=1)
    prop = mc.inputs["stage.1.propellant_mass"]
    # the sampled inputs have the requested spread (sampling error of the std ~ 1/sqrt(2n) = 3.5 %)
    assert prop.std(ddof=1) == pytest.approx(0.02 * PROP, rel=0.15)
    expected = _apex(prop)
    assert mc.column("apogee") == pytest.approx(expected, rel=1e-7)
    stats = mc.statistics()["apogee"]
    assert stats["mean"] == pytest.approx(expected.mean(), rel=1e-7)
    assert stats["std"] == pytest.approx(expected.std(ddof=1), rel=1e-5)
    assert stats["p50"] == pytest.approx(np.percentile(expected, 50), rel=1e-7)
    # linearised: std(apex) = |d apex / d m_p| sigma (central difference of the closed form)
    slope = (_apex(np.array([PROP * 1.001])) - _apex(np.array([PROP * 0.999])))[0] / (0.002 * PROP)
    assert stats["std"] == pytest.approx(abs(slope) * prop.std(ddof=1), rel=0.02)


def test_same_seed_same_flights_whatever_the_jobs():
    ds = parse_dispersions({"stage.1.propellant_mass": {"sigma": 0.2},
                            "launch.elevation": {"low": 80.0, "high": 89.0},
                            "stage.1.cd_scale": {"sigma_percent": 5.0}}, 1, "d.toml")
    railed = _base(Launch(elevation=90.0, rail_length=5.0))  # below 90 deg a flight needs a rail
    one = run_montecarlo(railed, ds, 120, seed=11, jobs=1)
    two = run_montecarlo(railed, ds, 120, seed=11, jobs=2)
    assert not any(one.failures) and np.array_equal(one.results, two.results, equal_nan=True)
    other = run_montecarlo(railed, ds, 120, seed=12, jobs=2)
    assert not np.array_equal(one.results, other.results, equal_nan=True)


def test_two_workers_give_the_flights_of_one_process():
    # workers started by forkserver/spawn (never fork), with failures among the flights
    assert worker_context().get_start_method() in ("forkserver", "spawn")
    ds = parse_dispersions({"stage.1.structure_mass": {"low": -5.0, "high": 30.0},
                            "stage.1.isp": {"sigma_percent": 3.0}}, 1, "d.toml")
    one = run_montecarlo(_base(), ds, 50, seed=5, jobs=1)
    two = run_montecarlo(_base(), ds, 50, seed=5, jobs=2)
    assert two.jobs == 2 and one.failures == two.failures and any(one.failures)
    assert np.array_equal(one.results, two.results, equal_nan=True)
    assert all(np.array_equal(one.inputs[k], two.inputs[k]) for k in one.inputs)


def test_failed_flights_are_counted_with_their_reason():
    # a structure mass dispersed far below zero: those flights fail with a clear reason
    ds = parse_dispersions({"stage.1.structure_mass": {"low": -30.0, "high": 30.0}}, 1, "d.toml")
    mc = run_montecarlo(_base(), ds, 60, seed=1, jobs=1)
    failed = mc.failed()
    assert sum(failed.values()) == int(np.sum(mc.inputs["stage.1.structure_mass"] <= 0))
    assert list(failed) == [BAD_INPUT]  # grouped by kind (issue 16), not by message
    examples = mc.failure_examples()[BAD_INPUT]
    assert 1 <= len(examples) <= 3 and all("structure_mass" in why for why in examples)


@pytest.mark.parametrize("table,match", [
    ({"stage.1.propelant_mass": {"sigma": 1.0}}, "did you mean 'stage.1.propellant_mass'"),
    ({"stage.2.isp": {"sigma": 1.0}}, "unknown input"),
    ({"stage.1.isp": {"sigma": -1.0}}, "must be >= 0"),
    ({"stage.1.isp": {"sigma": 1.0, "low": 1.0}}, "exactly one of"),
    ({"launch.elevation": {"low": 89.0, "high": 85.0}}, "must not exceed"),
    ({"site.density": {"sigma": "big"}}, "expected a finite number"),
    ({"site.density": {"sigma": math.nan}}, "expected a finite number"),
    ({"site.temperature": 3.0}, "expected a table"),
])
def test_bad_dispersions(table, match):
    with pytest.raises(InputError, match=match) as err:
        parse_dispersions(table, 1, "disp.toml")
    assert str(err.value).startswith("disp.toml, dispersion ")
