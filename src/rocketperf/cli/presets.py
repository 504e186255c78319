"""``rocketperf presets``: the bundled vehicles, one line each."""
from __future__ import annotations

import argparse

from rocketperf.cli._common import Command, emit
from rocketperf.io.config import list_presets


def run(args: argparse.Namespace) -> int:
    """List the bundled presets, one line each."""
    del args
    presets = list_presets()
    width = max(len(name) for name, _ in presets)
    emit("\n".join(f"{name:<{width}}  {description}" for name, description in presets))
    return 0


COMMAND = Command("presets", "list the bundled vehicles", run)
