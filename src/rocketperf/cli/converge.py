"""``rocketperf converge``: step-size convergence of a fixed-step method and its observed order."""
from __future__ import annotations

import argparse
import math

from rocketperf.cli._common import (
    Command,
    declare_outputs,
    emit,
    emit_json,
    json_parent,
    load_run,
    plot_parent,
    simulation_parent,
    vehicle_parent,
)
from rocketperf.errors import InputError
from rocketperf.integrate.tableaux import METHODS
from rocketperf.io.config import RunConfig
from rocketperf.report import converge_table

#: The fixed-step method of the study when --method is not given.
DEFAULT_METHOD = "rk4"


def parse_steps(text: str | None) -> list[float] | None:
    """``"1,0.5,0.25"`` (the steps) or ``"1:0.001"`` (halving from 1 s to the step nearest
    0.001 s on a log scale, here 2^-10 s) [s]."""
    if text is None:
        return None
    try:
        if ":" in text:
            start, stop = (float(x) for x in text.split(":"))
            if not (start > 0 and 0 < stop <= start):
                raise ValueError
            out = [start]
            while out[-1] / 2 >= stop / math.sqrt(2.0):
                out.append(out[-1] / 2)
            return out
        return [float(x) for x in text.split(",")]
    except ValueError:
        raise InputError(f"--steps: expected steps such as 1,0.5,0.25 or START:STOP such as 1:0.001 "
                         f"(positive seconds), got {text!r}") from None


def _arguments(parser: argparse.ArgumentParser) -> None:
    fixed = ", ".join(m for m, t in METHODS.items() if not t.adaptive)
    study = parser.add_argument_group("convergence", f"--method picks a fixed-step method ({fixed}); "
                                                     f"default {DEFAULT_METHOD}")
    study.add_argument("--steps", default=None, metavar="LIST|START:STOP",
                       help="steps [s]: 1,0.5,0.25, or START:STOP halving from START to the step "
                            "nearest STOP (default 1:0.001, i.e. 1 s to 2^-10 s)")
    study.add_argument("--all-methods", action="store_true",
                       help="also fly every fixed-step method at the same steps and tabulate them")


def study(args: argparse.Namespace, cfg: RunConfig) -> int:
    """The convergence study of ``cfg`` with the options of ``args``; prints it."""
    from rocketperf.studies.converge import convergence
    outputs = declare_outputs(args, cfg, folders=["plot"])
    conv = convergence(cfg.vehicle, cfg.site, cfg.launch, cfg.planet, cfg.settings,
                       method=args.method or DEFAULT_METHOD, steps=parse_steps(args.steps),
                       all_methods=args.all_methods, keep_flights=args.plot is not None)
    if args.plot is not None:
        from rocketperf.plots import plot_convergence
        with outputs.staging_folder(args.plot, "--plot") as folder:
            plot_convergence(conv, folder)
    outputs.commit()
    if args.json:
        emit_json(conv.as_dict())
    else:
        emit(converge_table(conv, cfg.vehicle.name))
    return 0


def run(args: argparse.Namespace) -> int:
    return study(args, load_run(args))


COMMAND = Command("converge", "step-size convergence of a fixed-step method and its observed order "
                              "(thesis 5.2)", run,
                  parents=(vehicle_parent(), simulation_parent, json_parent(), plot_parent()),
                  arguments=_arguments)
