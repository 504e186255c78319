"""One flight's times, to compare two checkouts on the same machine in the same session.

    python benchmarks/flight_times.py [--repeat N]                 # this checkout
    git worktree add /tmp/base2d 07bf68d                           # the last 2-D core
    PYTHONPATH=/tmp/base2d/src python benchmarks/flight_times.py   # it, with this venv

Prints one JSON line: per preset (record=False, the default settings), the compiled core alone,
``pack`` (the Python that builds the core's inputs), the whole ``simulate`` call, and the
right-hand-side evaluations; for the 3-D core also the Python that builds the ``Flight``
(``flight_of`` without the core) and rrc-2018 with a constant wind and with a 25-row wind
profile.  Times are CPU time of this thread (``time.thread_time``: a process that another one
pushes off the CPU does not count the wait), best of N and median of N, in microseconds; on a
shared machine the best is the closest to the uncontended time, and the two checkouts should be
run alternately, several times.
"""
from __future__ import annotations

import argparse
import dataclasses
import json
import statistics
import time
from collections.abc import Callable

import numpy as np

import rocketperf.simulation as sim
from rocketperf import simulate
from rocketperf.io.config import load_vehicle
from rocketperf.pack import pack

PRESETS = ("rrc-2018", "two-stage", "three-stage", "small-launcher")


def times(fn: Callable[[], object], n: int) -> dict[str, float]:
    fn()
    ts = []
    for _ in range(n):
        t0 = time.thread_time()
        fn()
        ts.append(time.thread_time() - t0)
    return {"best": round(min(ts) * 1e6, 1), "median": round(statistics.median(ts) * 1e6, 1)}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=300)
    n = ap.parse_args().repeat
    out: dict[str, dict[str, object]] = {}
    three_d = False
    for name in PRESETS:
        cfg = load_vehicle(name)
        s = dataclasses.replace(cfg.settings, record=False)
        args = (cfg.vehicle, cfg.site, cfg.launch, cfg.planet, s)
        pk = pack(*args)
        three_d = hasattr(pk, "frame")
        core = (lambda pk=pk: sim.run_packed(pk)) if three_d else (lambda pk=pk, s=s: sim.run_packed(pk, s))  # type: ignore[call-arg]
        row: dict[str, object] = {"core": times(core, n), "pack": times(lambda args=args: pack(*args), n),
                                  "simulate": times(lambda args=args: simulate(*args), n),
                                  "rhs": simulate(*args).counts["rhs_evaluations"]}
        if three_d:
            raw = sim.run_packed(pk)
            real = sim.run_packed
            sim.run_packed = lambda _pk, raw=raw: raw  # type: ignore[assignment]
            try:
                row["flight_of"] = times(lambda pk=pk, args=args: sim.flight_of(pk, *args), n)
            finally:
                sim.run_packed = real
        out[name] = row
    if three_d:
        from rocketperf.models.wind import Wind
        cfg = load_vehicle("rrc-2018")
        s = dataclasses.replace(cfg.settings, record=False)
        profile = Wind.profile(np.linspace(1400.0, 12000.0, 25), np.linspace(3.0, 25.0, 25), np.linspace(250.0, 310.0, 25))
        for label, wind in (("constant wind", Wind.constant(8.0, 270.0)), ("wind profile", profile)):
            site = dataclasses.replace(cfg.site, wind=wind)
            pk = pack(cfg.vehicle, site, cfg.launch, cfg.planet, s)
            out[f"rrc-2018, {label}"] = {"core": times(lambda pk=pk: sim.run_packed(pk), n),
                                         "rhs": simulate(cfg.vehicle, site, cfg.launch, cfg.planet,
                                                         s).counts["rhs_evaluations"]}
    print(json.dumps({"core3d" if three_d else "core2d": out}))


if __name__ == "__main__":
    main()
