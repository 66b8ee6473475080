#!/usr/bin/env python3
"""Paired timing of two builds of the step_cost bench: is B as fast as A?

    python3 benches/compare_builds.py BEFORE_BINARY AFTER_BINARY [--pairs=12] [-- ARGS...]

Each binary is a ``step_cost`` bench executable (``cargo bench --bench step_cost --no-run``
prints its path) run as ``BINARY --paired ARGS``: it prints one line per case, ``name
ns_per_communication_step internal_steps_per_communication_step``, each the median of its
own blocks. The two are run alternately, in the order A B B A A B B A …, so that a drift of
the machine's speed falls on both alike; per case this prints the median ns of each build, the
ratio of the medians (after / before), the median and the quartiles of the ratios of the
adjacent runs (pair i: after_i / before_i), and the machine's load average before and after.

To measure the build before scenes, check out its commit in a worktree of its own, copy
``benches/step_cost.rs`` into it with ``forces`` changed to the force type of that commit
(``BodyForces { gravity, buoyancy }``), and build it with its own ``CARGO_TARGET_DIR``.
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys


def run(binary: str, args: list[str]) -> dict[str, tuple[float, float]]:
    """One run of `binary --paired args`: case -> (ns per communication step, internal steps)."""
    out = subprocess.run([binary, "--paired", *args], check=True, capture_output=True, text=True).stdout
    cases = {}
    for line in out.splitlines():
        name, ns, steps = line.split()
        cases[name] = (float(ns), float(steps))
    return cases


def quartiles(values: list[float]) -> tuple[float, float, float]:
    """(25th percentile, median, 75th percentile)."""
    q = statistics.quantiles(values, n=4, method="inclusive")
    return q[0], q[1], q[2]


def main(argv: list[str]) -> int:
    extra = argv[argv.index("--") + 1:] if "--" in argv else []
    argv = argv[: argv.index("--")] if "--" in argv else argv
    pairs = next((int(a.split("=", 1)[1]) for a in argv if a.startswith("--pairs=")), 12)
    binaries = [a for a in argv if not a.startswith("--")]
    if len(binaries) != 2:
        print(__doc__)
        return 2
    before, after = binaries
    load = os.getloadavg()
    runs: dict[str, list] = {before: [], after: []}
    for i in range(pairs):
        order = (before, after) if i % 2 == 0 else (after, before)
        for binary in order:
            runs[binary].append(run(binary, extra))
        print(f"pair {i + 1}/{pairs} done, load {os.getloadavg()[0]:.2f}", file=sys.stderr, flush=True)
    print(f"load average (1, 5, 15 min) at the start {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}, "
          f"at the end {' '.join(f'{x:.2f}' for x in os.getloadavg())}; {pairs} runs of each build")
    print(f"{'case':<48}{'before ns':>11}{'after ns':>10}{'ratio':>8}{'paired ratio [p25, p75] (min..max)':>40}"
          f"{'steps b/a':>16}")
    for case in runs[before][0]:
        b = [r[case][0] for r in runs[before]]
        a = [r[case][0] for r in runs[after]]
        ratios = [x / y for x, y in zip(a, b, strict=True)]
        p25, med, p75 = quartiles(ratios)
        steps = f"{runs[before][0][case][1]:.4f}/{runs[after][0][case][1]:.4f}"
        print(f"{case:<48}{statistics.median(b):11.1f}{statistics.median(a):10.1f}"
              f"{statistics.median(a) / statistics.median(b):8.4f}"
              f"{f'{med:.4f} [{p25:.4f}, {p75:.4f}] ({min(ratios):.3f}..{max(ratios):.3f})':>40}{steps:>16}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
