"""Issue 2 test 7: bad inputs raise a clear error naming the field."""
from __future__ import annotations

import math

import numpy as np
import pytest
from support import stage

from rocketperf import (
    ConstantCD,
    DragProfile,
    InputError,
    Launch,
    Planet,
    Settings,
    Site,
    Stage,
    ThrustCurve,
    Vehicle,
    simulate,
)


@pytest.mark.parametrize("key,value", [("structure_mass", 0.0), ("structure_mass", -1.0),
                                       ("propellant_mass", -10.6), ("isp", 0.0),
                                       ("propellant_mass", math.nan), ("area", math.inf)])
def test_stage_masses_and_numbers(key, value):
    base = dict(isp=197.0, area=0.02, structure_mass=24.0, propellant_mass=10.6,
                propulsion=stage().propulsion, aero=ConstantCD(cd=0.3))
    base[key] = value
    with pytest.raises(InputError, match=key):
        Stage(**base)


def test_thrust_curve_time_must_increase():
    with pytest.raises(InputError, match="time must increase"):
        ThrustCurve(times=np.array([0.0, 1.0, 0.5]), thrusts=np.array([0.0, 10.0, 0.0]))
    with pytest.raises(InputError, match="finite"):
        ThrustCurve(times=np.array([0.0, np.nan]), thrusts=np.array([1.0, 0.0]))


def test_drag_table_empty_or_not_monotonic():
    with pytest.raises(InputError, match="at least one"):
        DragProfile(mach=np.array([]), cd=np.array([]))
    with pytest.raises(InputError, match="Mach must increase"):
        DragProfile(mach=np.array([0.0, 0.5, 0.5]), cd=np.array([0.3, 0.3, 0.4]))


@pytest.mark.parametrize("angle", [0.0, -5.0, 90.5, math.nan])
def test_elevation_outside_0_90(angle):
    with pytest.raises(InputError, match=r"launch\.elevation"):
        Launch(elevation=angle)


def test_names_and_choices():
    with pytest.raises(InputError, match=r"site\.atmosphere.*thesis"):
        Site(atmosphere="mars")
    with pytest.raises(InputError, match=r"planet\.gravity"):
        Planet(gravity="flat")
    with pytest.raises(InputError, match=r"simulation\.method.*rk4"):
        Settings(method="rk7")
    with pytest.raises(InputError, match=r"simulation\.until"):
        Settings(until="never")
    with pytest.raises(InputError, match=r"site\.temperature"):
        Site(temperature=-3.0)
    with pytest.raises(InputError, match="needs at least one stage"):
        Vehicle(stages=())


def test_leaving_the_drag_table_is_reported():
    """Thesis correction 2.7: beyond the table the end CD is held, with a warning."""
    table = DragProfile(mach=np.array([0.1, 0.5]), cd=np.array([0.4, 0.3]))
    st = Stage(isp=197.0, area=0.0189, structure_mass=24.0, propellant_mass=10.6,
               propulsion=stage().propulsion, aero=table)
    f = simulate(Vehicle(stages=(st,)), Site(), Launch(elevation=90.0), Planet(), Settings(until="apogee"))
    assert f.max_mach.value > 0.5
    assert any("beyond its drag table" in w for w in f.warnings)
    assert any("starts at Mach 0.1" in w for w in f.warnings)
