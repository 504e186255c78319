"""``rocketperf handcalc``: closed-form burnout and apogee estimates beside the simulation."""
from __future__ import annotations

import argparse

from rocketperf.cli._common import (
    Command,
    emit,
    emit_json,
    json_parent,
    load_run,
    simulation_parent,
    vehicle_parent,
)
from rocketperf.errors import InputError
from rocketperf.io.config import RunConfig
from rocketperf.report import handcalc_table


def per_stage_values(text: str | None, option: str) -> list[float] | None:
    """``"400"`` or ``"100,250,400"`` (one per stage) -> floats; None stays None."""
    if text is None:
        return None
    try:
        return [float(x) for x in str(text).split(",")]
    except ValueError:
        raise InputError(f"{option}: expected a number or a comma-separated list, got {text!r}") from None


def _arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--speed", metavar="V", default=None,
                        help="average speed for the drag [m/s], one or one per stage (a,b,c); "
                             "default: the simulated flight's time average, liftoff to apogee")
    parser.add_argument("--density", metavar="RHO", default=None,
                        help="average air density for the drag [kg/m^3], one or one per stage")


def study(args: argparse.Namespace, cfg: RunConfig) -> int:
    """The hand calculation of ``cfg`` with the options of ``args``; prints it."""
    from rocketperf.studies.handcalc import hand_calculation
    hc = hand_calculation(cfg.vehicle, cfg.site, cfg.launch, cfg.planet, cfg.settings,
                          speed=per_stage_values(args.speed, "--speed"),
                          density=per_stage_values(args.density, "--density"))
    if args.json:
        emit_json(hc.as_dict())
    else:
        emit(handcalc_table(hc, cfg.vehicle.name))
    return 0


def run(args: argparse.Namespace) -> int:
    return study(args, load_run(args))


COMMAND = Command("handcalc", "closed-form burnout and apogee estimates beside the simulation (thesis 5.1)",
                  run, parents=(vehicle_parent(), simulation_parent, json_parent()), arguments=_arguments)
