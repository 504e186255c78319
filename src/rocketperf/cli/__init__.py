"""The ``rocketperf`` command line: thin - parse, call the library, print.

Each command is one module of this package with a :class:`~rocketperf.cli._common.Command`
named ``COMMAND``; :data:`COMMANDS` lists them in the order of ``--help``.  Shared option sets,
loading and output checks are in :mod:`rocketperf.cli._common`; the commands import only from
there and from the library below.

Errors of the input (:class:`InputError`), of the run (:class:`FlightError`) and of the file
system (:class:`OSError`) end as one line ``rocketperf: error: <message>`` on stderr and exit
status 2.
"""
from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from rocketperf import __version__
from rocketperf.cli import compare, converge, fly, handcalc, kick, montecarlo, presets
from rocketperf.cli._common import EXIT_ERROR, Command
from rocketperf.errors import InputError
from rocketperf.simulation import FlightError

__all__ = ["COMMANDS", "build_parser", "main"]

#: Every command, by name, in the order of ``--help``.
COMMANDS: dict[str, Command] = {m.COMMAND.name: m.COMMAND for m in
                                (fly, presets, handcalc, converge, compare, kick, montecarlo)}
#: Exit status of Ctrl-C (128 + SIGINT).
EXIT_INTERRUPTED = 130


def build_parser() -> argparse.ArgumentParser:
    """The parser of every command in :data:`COMMANDS`."""
    parser = argparse.ArgumentParser(
        prog="rocketperf", description="Flight performance of single- and multi-stage rockets "
                                       "(3-D point-mass model over a rotating Earth, with wind; up to and including orbit).")
    parser.add_argument("--version", action="version", version=f"rocketperf {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for command in COMMANDS.values():
        help_text = command.help[0].upper() + command.help[1:] + "."
        p = sub.add_parser(command.name, help=command.help, description=help_text,
                           parents=[make() for make in command.parents])
        if command.arguments is not None:
            command.arguments(p)
        p.set_defaults(run=command.run)
    return parser


def _message(err: BaseException) -> str:
    if isinstance(err, OSError) and err.filename is not None:
        return f"{err.filename}: {err.strerror or err}"
    return str(err)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line ``argv`` (default ``sys.argv[1:]``); returns the exit status."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as stop:  # --help, --version, or a usage error (status 2)
        return int(stop.code or 0)
    try:
        return int(args.run(args))
    except (InputError, FlightError, OSError) as err:
        print(f"rocketperf: error: {_message(err)}", file=sys.stderr)
        return EXIT_ERROR
    except KeyboardInterrupt:
        print("rocketperf: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
