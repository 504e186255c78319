"""``rocketperf kick``: the pitchover that meets an orbit target.

Exit status: 0 with a solution, 1 when no kick in range meets the target (the message names the
best value reached), 2 for a bad input.
"""
from __future__ import annotations

import argparse
import sys
from typing import TYPE_CHECKING, Any

from rocketperf.cli._common import Command, emit, emit_json, load_run, simulation_parent, vehicle_parent, warn
from rocketperf.errors import InputError
from rocketperf.io.config import RunConfig
from rocketperf.io.units import parse_quantity
from rocketperf.report import kick_report

if TYPE_CHECKING:  # the solver (and scipy) is imported only when the command runs
    from rocketperf.studies.kick import KickResult, NoSolution

DEFAULT_VEHICLE = "small-launcher"
#: Exit status when the search finds no kick that meets the target.
EXIT_NO_SOLUTION = 1


def _length(text: str) -> float:
    """argparse type of ``--target-perigee``: metres, or a length with its unit ("200km")."""
    where = "--target-perigee"
    try:
        return parse_quantity(text, "length", where)
    except InputError as err:
        raise argparse.ArgumentTypeError(str(err).removeprefix(f"{where}: ")) from None


def _angle(text: str) -> float:
    """argparse type of ``--target-angle``: degrees in (-90, 90)."""
    try:
        value = parse_quantity(text, "angle", "--target-angle")
    except InputError:
        raise argparse.ArgumentTypeError(f"expected an angle in degrees, got {text!r}") from None
    if not -90.0 < value < 90.0:
        raise argparse.ArgumentTypeError(f"must be in (-90, 90) deg, got {text!r}")
    return value


def _arguments(parser: argparse.ArgumentParser) -> None:
    target = parser.add_argument_group("target (give one)").add_mutually_exclusive_group(required=True)
    target.add_argument("--target-perigee", type=_length, metavar="H", dest="target_perigee",
                        help="perigee altitude above sea level at final cutoff: metres, or with a "
                             "unit such as 200km")
    target.add_argument("--target-angle", type=_angle, metavar="DEG", dest="target_angle",
                        help="flight-path angle at final cutoff [deg] (0: cutoff at an apsis)")
    parser.add_argument("--json", action="store_true",
                        help='print only {"pitchover": deg, "orbit": {...}, ...} on stdout')


def kick_summary(result: KickResult, turn_altitude: float, target: dict[str, float]) -> dict[str, Any]:
    """The JSON form of a solution (SI, angles in degrees)."""
    return {"pitchover": result.pitchover, "turn_altitude": turn_altitude, "target": target,
            "achieved": result.achieved, "orbit": result.orbit.as_dict(),
            "roots": list(result.roots), "evaluations": result.evaluations,
            "name": result.flight.name}


def _target(args: argparse.Namespace) -> dict[str, float]:
    if args.target_perigee is not None:
        return {"perigee_altitude": args.target_perigee}
    return {"flight_path_angle": args.target_angle}


def _no_solution(err: NoSolution, as_json: bool) -> int:
    print(f"rocketperf: error: {err}", file=sys.stderr)
    if as_json:
        best = None if err.best is None else {"pitchover": err.best_pitchover, "value": err.best}
        emit_json({"pitchover": None, "orbit": None, "best": best, "error": str(err)})
    return EXIT_NO_SOLUTION


def study(args: argparse.Namespace, cfg: RunConfig) -> int:
    """The pitchover of ``cfg`` that meets the target of ``args``; prints it."""
    from rocketperf.studies.kick import NoSolution, solve_pitchover
    try:
        result = solve_pitchover(cfg.vehicle, cfg.site, cfg.launch, cfg.planet, cfg.settings,
                                 target_perigee=args.target_perigee, target_angle=args.target_angle)
    except NoSolution as err:
        return _no_solution(err, args.json)
    warn(result.flight.warnings)
    if args.json:
        emit_json(kick_summary(result, cfg.launch.turn_altitude, _target(args)))
    else:
        emit(kick_report(result, cfg.launch.turn_altitude, cfg.label))
    return 0


def run(args: argparse.Namespace) -> int:
    return study(args, load_run(args))


COMMAND = Command("kick", "find the pitchover that gives a target perigee or cutoff angle", run,
                  parents=(vehicle_parent(DEFAULT_VEHICLE), simulation_parent), arguments=_arguments)
