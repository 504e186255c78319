"""Issue 5: the trajectory over the curved Earth, to scale."""
from __future__ import annotations

import dataclasses
import math
import os
import stat

import numpy as np
import pytest

from rocketperf import simulate
from rocketperf.io.config import load_vehicle
from rocketperf.plots.orbit import FILE_NAME, curved_coordinates, plot_trajectory_curved

R = 6_378_100.0


def test_curved_coordinates_closed_forms():
    # a quarter of the way round at 100 km: x = R + h, y = -R; half way: x = 0, y = -2R - h
    ground = R + 500.0  # a site 500 m up
    x, y = curved_coordinates(np.array([0.0, 100e3, 100e3]),
                              np.array([0.0, math.pi / 2 * ground, math.pi * ground]), R, 500.0)
    assert x == pytest.approx([0.0, ground + 100e3, 0.0], abs=1e-6)
    assert y == pytest.approx([500.0, -R, -2 * R - 100e3 - 500.0], abs=1e-6)


@pytest.mark.parametrize("until", ["burnout", "impact"])
def test_plot_written_atomically(tmp_path, until):
    cfg = load_vehicle("small-launcher")
    f = simulate(cfg.vehicle, cfg.site, cfg.launch, cfg.planet,
                 dataclasses.replace(cfg.settings, until=until))
    out = tmp_path / "figures"  # created when missing
    path = plot_trajectory_curved(f, f.planet["radius"], cfg.site.altitude, out)
    assert path == out / FILE_NAME
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert [p.name for p in out.iterdir()] == [FILE_NAME]  # no temporary file left


@pytest.mark.skipif(os.name != "posix", reason="file modes are POSIX")
@pytest.mark.parametrize("umask, mode", [(0o022, 0o644), (0o077, 0o600), (0o002, 0o664)])
def test_plot_file_mode_follows_the_umask(tmp_path, umask, mode):
    cfg = load_vehicle("small-launcher")
    f = simulate(cfg.vehicle, cfg.site, cfg.launch, cfg.planet,
                 dataclasses.replace(cfg.settings, until="burnout"))
    old = os.umask(umask)
    try:
        path = plot_trajectory_curved(f, f.planet["radius"], cfg.site.altitude, tmp_path)
    finally:
        os.umask(old)
    assert stat.S_IMODE(path.stat().st_mode) == mode  # as any new file, not the temporary's 0600


def test_plot_needs_a_time_series(tmp_path):
    cfg = load_vehicle("small-launcher")
    f = simulate(cfg.vehicle, cfg.site, cfg.launch, cfg.planet,
                 dataclasses.replace(cfg.settings, until="burnout", record=False))
    with pytest.raises(ValueError, match="record=True"):
        plot_trajectory_curved(f, f.planet["radius"], 0.0, tmp_path)
    assert list(tmp_path.iterdir()) == []
