"""Issue 16, the items that live in the flight core (each reproduced first on the 2-D core).

- an apogee reached while the flight-path angle is still held (a turn altitude above the
  apogee, a rail longer than the climb, a stall on the rail) does not end the run on a step-size
  underflow: the vehicle is released there and falls to impact;
- a diverging integration (non-finite state, or faster than the propulsion can make it) ends
  with a clear FlightError instead of nonsense;
- an upper stage igniting after the apogee of a vertical flight thrusts up, not into the ground
  (and a non-vertical descending gravity turn that ignites is warned about);
- each way a run can end before liftoff has its own message;
- the stored time series is bounded: memory stays flat in run length;
- a signal handler that raises during a compiled flight ends it (KeyboardInterrupt).
"""
from __future__ import annotations

import math
import signal

import numpy as np
import pytest
from support import G0, stage

from rocketperf import FlightError, InFlight, Launch, Planet, Settings, Site, ThrustCurve, Vehicle, simulate
from rocketperf.models.vehicle import Stage


def _no_underflow(f) -> None:
    assert f.status == "ok" and not any("step size" in w for w in f.warnings), f.warnings
    assert f.impact is not None and f.final.altitude == pytest.approx(0.0, abs=1e-6)


def test_turn_altitude_above_the_apogee():
    """Vertical, held to a turn at 100 km that a 7 km apogee never reaches."""
    f = simulate(Vehicle(stages=(stage(cd=0.3),)), Site(), Launch(turn_altitude=100e3), Planet(), Settings())
    _no_underflow(f)
    kinds = [e.kind for e in f.events]
    assert kinds[-3:] == ["apogee", "turn", "impact"]  # released at the stall
    assert f.apogee.altitude < 100e3


def test_turn_altitude_above_the_apogee_at_an_angle():
    f = simulate(Vehicle(stages=(stage(cd=0.3),)), Site(), Launch(elevation=80.0, turn_altitude=50e3), Planet(),
                 Settings())
    _no_underflow(f)
    ap = f.apogee
    assert ap.speed < 1e-6  # the stall: at rest at the top of the held climb
    # released at rest, it falls straight down: the impact is where the apogee was, over the ground
    assert f.impact.downrange == pytest.approx(ap.downrange, rel=1e-6)


def test_rail_longer_than_the_climb():
    f = simulate(Vehicle(stages=(stage(cd=0.3),)), Site(), Launch(elevation=85.0, rail_length=1e4), Planet(),
                 Settings())
    _no_underflow(f)
    assert "rail_exit" not in [e.kind for e in f.events][:-1] or f.find("rail_exit")[0].time > f.apogee.time


def test_stall_on_the_rail():
    """A thrust that fades below the weight along a long rail: the climb stops on the rail."""
    curve = ThrustCurve(times=np.array([0.0, 0.5, 3.0]), thrusts=np.array([2000.0, 2000.0, 0.0]))
    st = Stage(isp=200.0, area=0.01, structure_mass=40.0, propellant_mass=3.0, propulsion=curve,
               aero=stage().aero)
    f = simulate(Vehicle(stages=(st,)), Site(), Launch(elevation=60.0, rail_length=1000.0), Planet(), Settings())
    _no_underflow(f)
    assert f.apogee.altitude < 1000.0 * math.sin(math.radians(60.0))  # still on the rail at the stall
    assert not f.find("rail_exit")


@pytest.mark.parametrize("settings", [Settings(method="rk4", step=1000.0), Settings(method="euler", step=500.0)])
def test_divergence_is_an_error(settings):
    with pytest.raises(FlightError, match="diverged"):
        simulate(Vehicle(name="v", stages=(stage(cd=0.3),)), Site(), Launch(elevation=85.0, rail_length=5.0),
                 Planet(), settings)


def test_upper_stage_igniting_after_a_vertical_apogee_thrusts_up():
    """Stage 2 ignites 60 s after separation, long after the apogee of the vertical coast: its
    burn, straight up (the body's direction), adds c ln(m0/mf) - g tb to the vertical speed
    (drag-free, uniform gravity: the rocket equation with gravity loss)."""
    lower, upper = stage(structure=20.0), stage(thrust=3000.0, structure=10.0, propellant=5.0, delay=60.0)
    f = simulate(Vehicle(stages=(lower, upper)), Site(), Launch(), Planet(gravity="uniform"), Settings())
    ap, ign, bo = f.apogee, f.find("ignition", 2)[0], f.find("burnout", 2)[0]
    assert f.find("apogee")[0].time < ign.time  # the first apogee: before the ignition
    v_up = (lambda e: e.velocity[0])  # the pad frame's up axis (a vertical flight stays on it)
    c = upper.isp * G0
    tb = upper.propellant_mass * c / 3000.0
    dv = c * math.log(15.0 / 10.0) - G0 * tb
    assert v_up(ign) < 0 and v_up(bo) - v_up(ign) == pytest.approx(dv, rel=1e-7)
    assert not any("towards the ground" in w for w in f.warnings)
    assert ap.time > ign.time  # it climbed again: the highest apogee is after the second burn


def test_descending_gravity_turn_ignition_is_warned():
    lower = stage(structure=20.0, cd=0.3)
    upper = stage(thrust=3000.0, structure=10.0, propellant=5.0, delay=40.0, cd=0.3)
    f = simulate(Vehicle(stages=(lower, upper)), Site(), Launch(elevation=70.0, rail_length=5.0), Planet(),
                 Settings())
    ign = f.find("ignition", 2)[0]
    assert ign.flight_path_angle < 0
    assert any("stage 2 ignites" in w and "towards the ground" in w for w in f.warnings)


def test_no_liftoff_causes_have_their_own_messages():
    v = Vehicle(name="v", stages=(stage(),))
    ramp = Vehicle(name="v", stages=(Stage(isp=197.0, area=0.02, structure_mass=24.0, propellant_mass=10.6,
                                            propulsion=ThrustCurve(times=np.array([0.0, 2.0]),
                                                                   thrusts=np.array([0.0, 4000.0])),
                                            aero=stage().aero),))
    # (an adaptive step underflow before liftoff needs tolerances below 1e-14, which Settings refuses)
    with pytest.raises(FlightError, match="max_time") as e2:
        simulate(ramp, Site(), Launch(elevation=85.0, rail_length=5.0), Planet(), Settings(max_time=1e-3))
    with pytest.raises(FlightError, match="does not lift off") as e3:
        simulate(Vehicle(name="v", stages=(stage(thrust=100.0),)), Site(), Launch(), Planet(), Settings())
    assert "does not lift off before max_time" in str(e2.value)
    assert "never exceeds the weight" in str(e3.value)
    assert simulate(v, Site(), Launch(), Planet(), Settings(until="apogee")).apogee is not None


def test_the_time_series_is_bounded():
    """200,000 Euler steps, and a 3-orbit coast read every millisecond: at most max_points points
    kept, from the start to the end, in time order."""
    f = simulate(Vehicle(stages=(stage(),)), Site(), Launch(), Planet(gravity="uniform"),
                 Settings(method="euler", step=1e-3, max_points=1000, until="impact"))
    assert f.counts["steps"] > 100_000 and 500 <= len(f.time) <= 1000
    assert f.time[0] == 0.0 and f.time[-1] == pytest.approx(f.final.time) and np.all(np.diff(f.time) >= 0)
    coast = Vehicle(stages=(stage(thrust=1e-6, propellant=1e-12, structure=100.0),))
    r0 = Planet().radius + 300e3
    period = 2 * math.pi * math.sqrt(r0 ** 3 / Planet().mu)
    g = simulate(coast, Site(), Launch(), Planet(), Settings(max_time=3 * period, output_step=1e-3, max_points=4096),
                 InFlight(speed=math.sqrt(Planet().mu / r0), flight_path_angle=0.0, altitude=300e3))
    assert len(g.time) <= 4096 and g.time[-1] == pytest.approx(3 * period) and np.all(np.diff(g.time) >= 0)
    assert g.output_step >= 3 * period / 4096  # the interval doubled until the points fit


def test_a_raising_signal_handler_interrupts_the_flight():
    """SIGALRM after 0.3 s of a flight of a million Euler steps: KeyboardInterrupt within 1 s."""
    import time

    def handler(signum, frame):
        raise KeyboardInterrupt

    old = signal.signal(signal.SIGALRM, handler)
    try:
        simulate(Vehicle(stages=(stage(),)), Site(), Launch(), Planet(), Settings(method="euler", step=1e-4,
                                                                                   until="apogee"))  # compiled
        signal.setitimer(signal.ITIMER_REAL, 0.3)
        t0 = time.perf_counter()
        with pytest.raises(KeyboardInterrupt):
            simulate(Vehicle(stages=(stage(),)), Site(), Launch(), Planet(gravity="uniform"),
                     Settings(method="euler", step=1e-6, max_time=1e5, record=False))
        assert time.perf_counter() - t0 < 1.3
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
