"""Issue 11 test 5: the landing dispersion ellipse against the bivariate normal's closed form.

For a bivariate normal sample with standard deviations s1 > s2 along axes at azimuth a, the
ellipse holding the share p has semi-axes k s1 and k s2 with k = sqrt(-2 ln(1 - p)) (chi-square
with two degrees of freedom: P(r^2 <= k^2) = 1 - exp(-k^2 / 2)), its major axis at a, and holds
the share p of the points (within the binomial error).
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from rocketperf.studies.landing import landing_ellipse, landing_radii
from rocketperf.studies.montecarlo import Base, parse_dispersions, run_montecarlo

N = 400_000


def _sample(s1: float, s2: float, azimuth: float, centre: tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(11)
    a, b = s1 * rng.standard_normal(N), s2 * rng.standard_normal(N)
    th = math.radians(azimuth)
    return centre[0] + a * math.sin(th) + b * math.cos(th), centre[1] + a * math.cos(th) - b * math.sin(th)


@pytest.mark.parametrize("p", [0.3934693402873666, 0.5, 0.95, 0.99])
def test_ellipse_of_a_bivariate_normal_sample(p: float):
    s1, s2, az = 400.0, 120.0, 35.0
    east, north = _sample(s1, s2, az, (250.0, -80.0))
    e = landing_ellipse(east, north, p)
    k = math.sqrt(-2.0 * math.log(1.0 - p))
    if p == 0.3934693402873666:  # 1 - exp(-1/2): the 1-sigma ellipse
        assert k == pytest.approx(1.0, rel=1e-12)
    assert e is not None and e.count == N
    # sampling error of a standard deviation ~ 1/sqrt(2N) = 0.11 %: 4 of them
    assert e.semi_major == pytest.approx(k * s1, rel=5e-3)
    assert e.semi_minor == pytest.approx(k * s2, rel=5e-3)
    assert e.azimuth == pytest.approx(az, abs=0.2)
    assert e.east == pytest.approx(250.0, abs=4 * s1 / math.sqrt(N))
    assert e.north == pytest.approx(-80.0, abs=4 * s1 / math.sqrt(N))
    # the share of the points inside: p within 5 binomial standard deviations
    th = math.radians(e.azimuth)
    de, dn = east - e.east, north - e.north
    u, v = de * math.sin(th) + dn * math.cos(th), de * math.cos(th) - dn * math.sin(th)
    inside = np.mean((u / e.semi_major) ** 2 + (v / e.semi_minor) ** 2 <= 1.0)
    assert inside == pytest.approx(p, abs=5 * math.sqrt(p * (1 - p) / N))
    # its outline lies on it
    o = e.outline(36)
    uo = (o[:, 0] - e.east) * math.sin(th) + (o[:, 1] - e.north) * math.cos(th)
    vo = (o[:, 0] - e.east) * math.cos(th) - (o[:, 1] - e.north) * math.sin(th)
    assert np.allclose((uo / e.semi_major) ** 2 + (vo / e.semi_minor) ** 2, 1.0, atol=1e-12)


def test_radii_of_an_isotropic_normal_sample_are_rayleigh_quantiles():
    """R_p about the mean of an isotropic 2-D normal (sigma) is the Rayleigh quantile
    sigma sqrt(-2 ln(1 - p)): 1.1774, 2.1460, 2.4477 sigma for 50, 90, 95 %."""
    sigma = 150.0
    east, north = _sample(sigma, sigma, 0.0, (30.0, 40.0))
    r = landing_radii(east, north)
    assert r is not None
    for p in (50, 90, 95):
        assert r[f"R{p}"] == pytest.approx(sigma * math.sqrt(-2 * math.log(1 - p / 100)), rel=5e-3)


def test_too_few_points_have_no_ellipse():
    assert landing_ellipse(np.array([1.0, 2.0]), np.array([0.0, 1.0]), 0.5) is None


def test_a_study_reports_the_landing_ellipses_of_the_main_body_and_each_spent_stage():
    from rocketperf.io.config import load_vehicle
    from rocketperf.models.site import Launch

    cfg = load_vehicle("two-stage")
    base = Base(cfg.vehicle, cfg.site, Launch(elevation=85.0, rail_length=10.0), cfg.planet, cfg.settings)
    disp = parse_dispersions({"launch.elevation": {"low": 84.0, "high": 86.0},
                              "launch.azimuth": {"low": 0.0, "high": 90.0}}, 2, "t")
    mc = run_montecarlo(base, disp, 8, seed=1, jobs=1)
    out = mc.as_dict()["landing_ellipses"]
    assert set(out) == {"main", "stage 1"}
    assert [e["probability"] for e in out["stage 1"]] == [0.5, 0.9, 0.95, 0.99]
    # the ellipses are the ones of the landing points the study kept
    e = landing_ellipse(mc.column("stage1_landing_east"), mc.column("stage1_landing_north"), 0.9)
    assert e is not None and out["stage 1"][1]["semi_major"] == e.semi_major > 0
    assert np.all(np.isfinite(mc.column("landing_latitude")))
    radii = mc.as_dict()["landing_radii"]["stage 1"]
    assert radii is not None and radii["R50"] <= radii["R90"] <= radii["R95"]
    nominal = mc.as_dict()["nominal_landing"]["main"]
    assert nominal is not None and set(nominal) == {"east", "north"}


def test_wind_scale_multiplies_the_whole_wind():
    from rocketperf.io.config import load_vehicle

    cfg = load_vehicle("rrc-2018-recovery")
    base = Base(cfg.vehicle, cfg.site, cfg.launch, cfg.planet, cfg.settings)
    assert base.nominal("wind.scale") == 1.0
    wind = base.with_values({"wind.scale": 2.5}).site.wind
    assert cfg.site.wind is not None and wind is not None
    assert np.allclose(wind.east, 2.5 * cfg.site.wind.east) and np.allclose(wind.north, 2.5 * cfg.site.wind.north)
    assert parse_dispersions({"wind.scale": {"low": 0.5, "high": 1.5}}, 1, "t")[0].name == "wind.scale"
