"""Helpers shared by the tests: small vehicles with closed-form answers.

Importable as ``support`` (``pythonpath = ["tests"]`` in pyproject.toml), so the
suite runs with ``--import-mode=importlib``; fixtures stay in the conftest.py files.
"""
from __future__ import annotations

import math

from rocketperf import ConstantCD, ConstantThrust, Launch, Planet, Settings, Site, Stage, Vehicle, simulate

__all__ = ["G0", "fly_vertical", "stage", "vertical_closed_form"]

G0 = 9.80665  # standard gravity [m/s^2], CGPM 1901


def stage(thrust: float = 4690.0, isp: float = 197.0, structure: float = 24.0,
          propellant: float = 10.6, payload: float = 0.0, cd: float = 0.0, delay: float = 0.0) -> Stage:
    """A constant-thrust stage (defaults: thesis correction 3.3's Preset 3 stage)."""
    return Stage(isp=isp, area=math.pi * 0.155194 ** 2 / 4, structure_mass=structure,
                 propellant_mass=propellant, payload_mass=payload, propulsion=ConstantThrust(thrust=thrust),
                 aero=ConstantCD(cd=cd), ignition_delay=delay)


def vertical_closed_form(T: float, isp: float, m0: float, mf: float, g: float) -> dict[str, float]:
    """Thesis correction 1.7 (Eq. 5.3): vertical, drag-free, constant thrust, constant g."""
    c = isp * G0
    mdot = T / c
    tb = (m0 - mf) / mdot
    vbo = c * math.log(m0 / mf) - g * tb
    hbo = (c / mdot) * (mf * math.log(mf / m0) + m0 - mf) - 0.5 * g * tb * tb
    apex = hbo + vbo * vbo / (2 * g)
    t_apex = tb + vbo / g
    return {"tb": tb, "vbo": vbo, "hbo": hbo, "apex": apex, "t_apex": t_apex,
            "t_impact": t_apex + math.sqrt(2 * apex / g), "v_impact": math.sqrt(2 * g * apex)}


def fly_vertical(settings: Settings, planet: Planet, st: Stage | None = None):
    """Fly a one-stage vehicle (default :func:`stage`) straight up from the default site."""
    return simulate(Vehicle(name="v", stages=(st or stage(),)), Site(), Launch(elevation=90.0),
                    planet, settings)
