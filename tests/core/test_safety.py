"""No silent nonsense from the core (issue 16): held apogees, divergence, braking burns after a
vertical apogee, memory flat in run length (Ctrl-C in a long compiled flight: tests/cli/test_interrupt.py)."""
from __future__ import annotations

import math

import numpy as np
import pytest
from support import G0, stage, vertical_closed_form

from rocketperf import ConstantCD, FlightError, Launch, Planet, Settings, Site, Stage, Vehicle, simulate
from rocketperf import simulation as sim
from rocketperf.io.config import load_vehicle
from rocketperf.models.propulsion import ThrustToWeight
from rocketperf.models.wind import Wind


def test_a_turn_crossed_twice_in_one_step_is_found():
    """One long adaptive step climbed through the turn altitude, over the apogee and back below
    it: the turn must still happen at the turn altitude, and the flight go on to impact."""
    st = Stage(isp=447.17, area=0.0814, structure_mass=102.18, propellant_mass=4.087, payload_mass=102.18,
               propulsion=ThrustToWeight(ratio=1.89), aero=ConstantCD(cd=0.0))
    f = simulate(Vehicle(name="v", stages=(st,)), Site(),
                 Launch(elevation=5.936, rail_length=1.02, turn_altitude=214.25), Planet(), Settings())
    turn = f.find("turn")[0]
    assert turn.altitude == pytest.approx(214.25, abs=1e-6)  # the input
    assert f.events[-1].kind == "impact" and f.warnings == ()


def test_an_apogee_below_the_turn_altitude_falls_straight_down():
    """Turn altitude above the apogee: at the apogee the vehicle is at rest and, without thrust,
    its acceleration is gravity alone, so it moves off straight down (-90 deg) to impact."""
    v = Vehicle(name="v", stages=(stage(cd=0.3),))
    f = simulate(v, Site(), Launch(elevation=80.0, rail_length=5.0, turn_altitude=1e6), Planet(), Settings())
    kinds = [e.kind for e in f.events]
    assert kinds[-3:] == ["apogee", "turn", "impact"] and f.warnings == ()
    turn = f.find("turn")[0]
    assert turn.speed == 0.0  # released at rest: its angle is the direction it moves off in, below
    after = np.nonzero(f.time > turn.time)[0][0]
    assert f.flight_path_angle[after] == pytest.approx(-math.pi / 2, abs=1e-12)
    assert f.impact is not None and f.impact.altitude == pytest.approx(0.0, abs=1e-6)


def test_a_stage_fired_while_falling_back_brakes_the_fall():
    """Vertical, vacuum, uniform gravity: stage 2 ignites 35 s after stage 1's burnout, after the
    apogee. Its thrust points up (the body does not turn round), so at its burnout the vehicle
    climbs at v_bo1 - 35 g + c ln(m0/mf) - g t_b2 (Tsiolkovsky, constant g)."""
    s1 = stage(propellant=10.6, structure=24.0)
    s2 = stage(propellant=10.6, structure=24.0, payload=5.0, delay=35.0)
    f = simulate(Vehicle(name="v", stages=(s1, s2)), Site(), Launch(elevation=90.0),
                 Planet(gravity="uniform"), Settings(rtol=1e-10, atol=1e-10))
    m0_1, m0_2 = 24.0 + 10.6 + 24.0 + 10.6 + 5.0, 24.0 + 10.6 + 5.0
    one = vertical_closed_form(4690.0, 197.0, m0_1, m0_1 - 10.6, G0)
    c = 197.0 * G0
    tb2 = 10.6 * c / 4690.0
    climb = one["vbo"] - 35.0 * G0 + c * math.log(m0_2 / (m0_2 - 10.6)) - G0 * tb2
    bo2 = f.find("burnout", 2)[0]
    assert climb > 0 and bo2.speed == pytest.approx(climb, rel=1e-7)
    assert bo2.flight_path_angle == pytest.approx(math.pi / 2)


def test_a_divergent_fixed_step_run_is_an_error():
    """The issue's case: rrc-2018 with RK4 at 1000 s steps reported an apogee of -1.97e13 m."""
    cfg = load_vehicle("rrc-2018")
    with pytest.raises(FlightError, match="diverged") as err:
        simulate(cfg.vehicle, cfg.site, cfg.launch, cfg.planet, Settings(method="rk4", step=1000.0))
    assert err.value.kind == sim.DIVERGED_KIND


def test_the_record_stays_bounded():
    """A run of 80,000 steps kept in at most max_points points, every other one dropped when full;
    the events (not decimated) are those of the same run with the whole record."""
    v = Vehicle(name="v", stages=(stage(cd=0.3),))
    run = (v, Site(), Launch(elevation=90.0), Planet())
    whole = simulate(*run, Settings(method="rk4", step=1e-3))
    short = simulate(*run, Settings(method="rk4", step=1e-3, max_points=1000))
    assert len(whole.time) > 50_000 and 500 <= len(short.time) <= 1000
    assert np.all(np.diff(short.time) > 0) and short.time[0] == 0.0
    assert [(e.kind, e.time, e.altitude) for e in short.events] == \
        [(e.kind, e.time, e.altitude) for e in whole.events]


def test_wind_without_a_rail_or_turn_altitude_is_refused():
    """A vertical launch with no rail and no turn altitude starts its gravity turn at zero speed:
    in wind the air-relative velocity is the wind's, sideways, and the thrust would point along it
    (the two-stage preset in a 5 m/s wind hit the ground 0.005 s after liftoff). It is refused with
    its fix, as a tipped launch is; with a rail the same wind flies."""
    v = Vehicle(name="v", stages=(stage(cd=0.3),))
    windy = Site(wind=Wind.constant(5.0, 270.0))
    with pytest.raises(sim.PreflightError, match="rail_length or a turn_altitude") as err:
        simulate(v, windy, Launch(elevation=90.0), Planet(), Settings())
    assert err.value.kind == sim.TIPS_OVER
    f = simulate(v, windy, Launch(elevation=90.0, rail_length=3.0), Planet(), Settings())
    assert f.apogee.altitude > 1000.0 and f.events[-1].kind == "impact"
    calm = simulate(v, Site(), Launch(elevation=90.0), Planet(), Settings())  # no wind: the thesis's vertical flight
    assert calm.events[-1].kind == "impact"
