"""The two things every figure needs: a new Agg figure and an atomic PNG write.

matplotlib is imported here, lazily, and in no module outside :mod:`rocketperf.plots`.
"""
from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure


def new_figure(title: str, size: tuple[float, float] = (8.0, 5.0)) -> tuple[Figure, Axes]:
    """A figure (no pyplot, no display) with one gridded axes titled ``title``."""
    from matplotlib.figure import Figure  # lazy: plotting is optional at start-up

    fig = Figure(figsize=size, layout="constrained")
    ax = fig.add_subplot()
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    return fig, ax


def _umask() -> int:
    """The process's file-mode creation mask (read by setting it and setting it back)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def save(fig: Figure, path: Path) -> Path:
    """Write ``fig`` as PNG to a temporary name beside ``path``, then rename it to ``path``.

    The file gets the mode of any new file (``0o666`` less the umask), not the ``0o600`` of
    the temporary file.
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}-", suffix=".png.tmp", dir=path.parent)
    os.close(fd)
    try:
        fig.savefig(tmp, format="png", dpi=120)
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return path
