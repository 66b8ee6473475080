"""The work-precision study from end to end: references, Rust runs, scipy peers, analysis, outputs."""

from __future__ import annotations

import argparse
import shutil
import time
from collections.abc import Sequence

import numpy as np

from . import analysis, peers, report, runs, scenes
from .paths import COMBINED_CSV, DOCS_PLOT_PATH, PLOT_PATH, REPO, RUST_CSV, SCENES_PATH, SUMMARY_PATH

FULL_RTOLS = [10.0**-e for e in range(3, 13)]
QUICK_RTOLS = [1e-3, 1e-6, 1e-9, 1e-12]
QUICK_SCENES = ["intermediate", "stiff", "bubble"]

DESCRIPTION = "Work-precision benchmark of the ParticleDrag integrators against scipy's solve_ivp."
USAGE_NOTES = """\
A benchmark, not a test: it prints and writes numbers; nothing passes or fails.

    scripts/bench               # full run (all scenes, rtol 1e-3 .. 1e-12)
    scripts/bench --quick       # smoke run (three scenes, four tolerances)
    scripts/bench --skip-cargo  # reuse target/bench/rust_runs.csv
"""


def parse_args(argv: Sequence[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(
        description=DESCRIPTION, epilog=USAGE_NOTES, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument(
        "--quick",
        action="store_true",
        help=f"smoke run: scenes {QUICK_SCENES}, rtol {QUICK_RTOLS}, budget {peers.QUICK_BUDGET_S} s",
    )
    parser.add_argument(
        "--skip-cargo",
        action="store_true",
        help=f"do not run cargo bench; use an existing {RUST_CSV.relative_to(REPO)}",
    )
    return parser.parse_args(argv)


def main(argv: Sequence[str] | None = None) -> int:
    args = parse_args(argv)
    wall = time.perf_counter()
    all_scenes = scenes.load_scenes(SCENES_PATH)
    selected = [s for s in all_scenes if s.name in QUICK_SCENES] if args.quick else all_scenes
    rtols, budget = (QUICK_RTOLS, peers.QUICK_BUDGET_S) if args.quick else (FULL_RTOLS, peers.FULL_BUDGET_S)
    comm_steps = {s.name: s.comm_step for s in selected}
    notes = [f"mode: {'quick' if args.quick else 'full'}; scenes: {', '.join(comm_steps)}"]

    # The Rust bench reads every scene's reference, so all of them are written even in --quick.
    references = scenes.build_references(all_scenes)

    if args.skip_cargo:
        print(f"\n== Rust runs: skipped (--skip-cargo), using {RUST_CSV.relative_to(REPO)} ==")
    elif (failure := runs.run_rust_bench(args.quick)) is not None:
        notes.append(failure)
    rust_rows = runs.load_rust_rows(list(comm_steps))
    if not rust_rows:
        notes.append("no Rust rows: scipy methods only")

    scipy_rows = peers.run_scipy(selected, references, rtols, budget)
    rows = rust_rows + scipy_rows
    floors = {name: max(max(r.checks.values()), np.finfo(float).eps) for name, r in references.items()}
    metric = analysis.Metric(comm_steps, floors)
    notes.append("reference accuracy (error floor): " + ", ".join(f"{s} {floors[s]:.1e}" for s in comm_steps))
    curves = analysis.build_curves(rows, metric)
    analysis.add_speedups(rows, curves, metric)
    report.write_csv(COMBINED_CSV, rows)

    report.plot(rows, selected, metric, PLOT_PATH)
    written = [COMBINED_CSV, PLOT_PATH, SUMMARY_PATH]
    if not args.quick:
        # Only a full run replaces the plot docs/integrators.md shows.
        DOCS_PLOT_PATH.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(PLOT_PATH, DOCS_PLOT_PATH)
        written.append(DOCS_PLOT_PATH)

    text = report.summary(rows, curves, metric, selected, notes)
    SUMMARY_PATH.write_text(text)
    print("\n" + text)
    for path in written:
        print(f"wrote {path.relative_to(REPO)}")
    print(f"total {time.perf_counter() - wall:.1f} s")
    return 0
