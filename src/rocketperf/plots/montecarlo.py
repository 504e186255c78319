"""Figures of a Monte Carlo study: histograms, the landing points with their dispersion ellipses,
and apogee against each dispersed input."""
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
    """Write ``hist_<result>.png`` for apogee and impact downrange, ``landing.png`` (see
    :func:`plot_landings`) and ``apogee_vs_<input>.png`` for each dispersed input (a sensitivity
    view)."""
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
    landing = plot_landings(mc, folder)
    if landing is not None:
        out.append(landing)
    apogee = mc.column("apogee")
    for name, values in mc.inputs.items():
        sel = ok & np.isfinite(apogee)
        fig, ax = new_figure(f"apogee against {name}")
        ax.plot(values[sel], apogee[sel], ".", markersize=2, alpha=0.5)
        ax.set_xlabel(name)
        ax.set_ylabel("apogee [m]")
        out.append(save(fig, folder / f"apogee_vs_{name.replace('.', '_')}.png"))
    return out


def plot_landings(mc: MonteCarlo, folder: Path) -> Path | None:
    """``landing.png``: every good flight's landing point (east, north of the pad) of the main
    body and of each spent stage, with their dispersion ellipses; None when none landed."""
    ok = np.array([not why for why in mc.failures], dtype=bool)
    ellipses, nominal = mc.landing_ellipses(), mc.nominal_landings()
    fig, ax = new_figure(f"landing points of {mc.n} flights", (7.0, 7.0))
    drawn = False
    for i, (body, (e_col, n_col)) in enumerate(mc.landing_columns().items()):
        found = ellipses[body]
        east, north = mc.column(e_col)[ok], mc.column(n_col)[ok]
        keep = np.isfinite(east) & np.isfinite(north)
        if not np.any(keep):
            continue
        color = f"C{i}"
        ax.plot(east[keep], north[keep], ".", markersize=3, alpha=0.6, color=color, label=body)
        for el in found:
            ring = el.outline()
            ax.plot(ring[:, 0], ring[:, 1], "-", linewidth=1.0, color=color, alpha=0.8)
        if (nom := nominal[body]) is not None:
            ax.plot([nom[0]], [nom[1]], "x", markersize=9, color=color, label=f"{body} nominal")
        drawn = True
    if not drawn:
        return None
    ax.plot([0.0], [0.0], "k^", label="pad")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("east of the pad [m]")
    ax.set_ylabel("north of the pad [m]")
    ax.legend(loc="best", fontsize="small", title="ellipses: 50, 90, 95, 99 %")
    return save(fig, folder / "landing.png")
