"""Compare every preset's ``fly --json`` with the saved 2-D baseline (benchmarks/baseline-2d/).

The baseline was written by the 2-D core at commit 07bf68d for four settings a preset:
the defaults, tight tolerances (1e-11), RK45, and RK4 at 0.01 s.  A change of the core (the
3-D core of issue 10 must reproduce the planar case) is judged by the largest relative
difference of any number in the summaries:

    python benchmarks/compare_baseline.py
"""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path
from typing import Any

BASELINE = Path(__file__).resolve().parent / "baseline-2d"
PRESETS = ("rrc-2018", "rrc-2018-satp", "two-stage", "three-stage", "small-launcher")
VARIANTS = {"": [], ".tight": ["--rtol", "1e-11", "--atol", "1e-11"], ".rk45": ["--method", "rk45"],
            ".rk4": ["--method", "rk4", "--step", "0.01"]}


def differences(old: Any, new: Any, path: str = "") -> list[tuple[str, float | str]]:
    """(where, relative difference) of every number, (where, "differs") of anything else."""
    if isinstance(old, dict) and isinstance(new, dict):
        return [d for k in old for d in differences(old[k], new.get(k), f"{path}.{k}")]
    if isinstance(old, list) and isinstance(new, list) and len(old) == len(new):
        return [d for i, (a, b) in enumerate(zip(old, new, strict=True)) for d in differences(a, b, f"{path}[{i}]")]
    if isinstance(old, float) and isinstance(new, float):
        return [] if old == new else [(path, abs(old - new) / max(abs(old), 1e-300))]
    return [] if old == new else [(path, "differs")]


def main() -> int:
    worst = 0.0
    for preset in PRESETS:
        for suffix, options in VARIANTS.items():
            old = json.loads((BASELINE / f"{preset}{suffix}.json").read_text())
            run = subprocess.run([sys.executable, "-m", "rocketperf", "fly", preset, "--json", *options],
                                 capture_output=True, text=True, check=True)
            diffs = differences(old, json.loads(run.stdout))
            numbers = [d for _, d in diffs if isinstance(d, float)]
            other = [w for w, d in diffs if not isinstance(d, float)]
            largest = max(numbers, default=0.0)
            worst = max(worst, largest)
            print(f"{preset + suffix:<26} {len(numbers):4d} numbers differ, largest {largest:.2e}"
                  + (f"; also {', '.join(other[:3])}" if other else ""))
    print(f"largest relative difference: {worst:.2e}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
