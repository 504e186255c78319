"""``rocketperf fly``: fly a vehicle and print its events, apogee and maxima."""
from __future__ import annotations

import argparse
from pathlib import Path

from rocketperf.cli._common import (
    Command,
    check_output_dir,
    check_output_file,
    emit,
    emit_json,
    fly_run,
    json_parent,
    load_run,
    plot_parent,
    simulation_parent,
    vehicle_parent,
    warn,
    write_atomic,
)
from rocketperf.report import CSV_SETS, DISPLAY, flight_csv, human_report


def _arguments(parser: argparse.ArgumentParser) -> None:
    out = parser.add_argument_group("output")
    out.add_argument("--csv", type=Path, metavar="PATH", help="write the time series as CSV")
    out.add_argument("--columns", choices=list(CSV_SETS), default="standard",
                     help="CSV columns: standard (the 14 of docs/cli.md) or all (adds the 3-D track: "
                          "crossrange, east, north, latitude, longitude, heading, air speed, wind)")
    out.add_argument("--units", choices=list(DISPLAY), default="si",
                     help="units of the readable summary (JSON and CSV are always SI)")


def run(args: argparse.Namespace) -> int:
    """Fly a vehicle and print its events, apogee and maxima."""
    if args.csv is not None:
        check_output_file(args.csv, "--csv")
    if args.plot is not None:
        check_output_dir(args.plot, "--plot")
    cfg = load_run(args)
    flight = fly_run(cfg)
    warn(flight.warnings)
    notes = []
    if args.csv is not None:
        write_atomic(args.csv, flight_csv(flight, args.columns))
        notes.append(f"time series written to {args.csv}")
    if args.plot is not None:
        from rocketperf.plots import plot_flight, plot_trajectory_curved  # matplotlib only now
        written = plot_flight(flight, args.plot)
        written.append(plot_trajectory_curved(flight, cfg.planet.radius, cfg.site.altitude, args.plot))
        notes.append(f"{len(written)} figures written to {args.plot}")
    if args.json:
        emit_json(flight.summary())
    else:
        emit("\n".join([human_report(flight, cfg, args.units), *notes]))
    return 0


COMMAND = Command("fly", "fly a vehicle and print its events, apogee and maxima", run,
                  parents=(vehicle_parent(), simulation_parent, json_parent("summary"), plot_parent()),
                  arguments=_arguments)
