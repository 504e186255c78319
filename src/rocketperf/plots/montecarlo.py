"""Figures of a Monte Carlo study: histograms and apogee against each dispersed input."""
from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from rocketperf.plots._figure import new_figure, save

if TYPE_CHECKING:
    from rocketperf.studies.montecarlo import MonteCarlo

_HISTOGRAMS = {"apogee": "apogee above the site [m]", "impact_downrange": "impact downrange [m]"}


def plot_montecarlo(mc: MonteCarlo, outdir: str | os.PathLike[str]) -> list[Path]:
    """Write ``hist_<result>.png`` for apogee and impact downrange, and
    ``apogee_vs_<input>.png`` for each dispersed input (a sensitivity view)."""
    folder = Path(outdir)
    ok = np.array([not why for why in mc.failures], dtype=bool)
    out = []
    for name, label in _HISTOGRAMS.items():
        x = mc.column(name)[ok]
        x = x[np.isfinite(x)]
        if not len(x):
            continue
        fig, ax = new_figure(f"{label.split(' [')[0]} of {mc.n} flights")
        ax.hist(x, bins=min(60, max(10, int(np.sqrt(len(x))))), color="tab:blue", alpha=0.8)
        for p in (5, 50, 95):
            ax.axvline(np.percentile(x, p), color="0.3", linestyle=":", linewidth=1.0)
        ax.set_xlabel(label)
        ax.set_ylabel("flights")
        out.append(save(fig, folder / f"hist_{name}.png"))
    apogee = mc.column("apogee")
    for name, values in mc.inputs.items():
        sel = ok & np.isfinite(apogee)
        fig, ax = new_figure(f"apogee against {name}")
        ax.plot(values[sel], apogee[sel], ".", markersize=2, alpha=0.5)
        ax.set_xlabel(name)
        ax.set_ylabel("apogee [m]")
        out.append(save(fig, folder / f"apogee_vs_{name.replace('.', '_')}.png"))
    return out
