#!/usr/bin/env python3
"""Entry point of the work-precision study (the ParticleDrag integrators against scipy's solve_ivp).

A benchmark, not a test: it prints and writes numbers; nothing passes or fails.

    scripts/bench               # full run (all scenes, rtol 1e-3 .. 1e-12)
    scripts/bench --quick       # smoke run (three scenes, four tolerances)
    scripts/bench --skip-cargo  # reuse target/bench/rust_runs.csv

The study itself is the package python/particle_drag_bench (scenes and references, runs, peers,
analysis, report; its docstring describes the steps), on the shared reference model
python/particle_drag_reference. scripts/bench puts python/ on PYTHONPATH; by hand:

    PYTHONPATH=python .venv/bin/python benches/work_precision.py --quick
"""

import sys

try:
    from particle_drag_bench.main import main
except ModuleNotFoundError as e:
    if e.name not in ("particle_drag_bench", "particle_drag_reference"):
        raise
    sys.exit(f"{e}: run scripts/bench, or put python/ on PYTHONPATH (see {__file__})")

if __name__ == "__main__":
    sys.exit(main())
