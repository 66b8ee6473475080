"""Step 5 of the study: the outputs. work_precision.csv, the plot and summary.md."""

from __future__ import annotations

import math
import pathlib
import textwrap
from collections.abc import Iterable, Sequence

from . import analysis
from .analysis import BASELINE, CANDIDATE, CANDIDATE_PEER, GOAL_RATIO, GOAL_RATIO_ERRORS, GOAL_SPEEDUP_ERROR, Metric
from .runs import COMBINED_FIELDS, RUST_METHODS, SCIPY_METHODS, SCIPY_PREFIX, Row, write_rows
from .scenes import BenchScene

# ---------------------------------------------------------------------------------------------
# CSV


def write_csv(path: pathlib.Path, rows: Iterable[Row]) -> None:
    """work_precision.csv: every row (Rust and scipy) with its speedup_vs_lammps."""
    write_rows(path, rows, COMBINED_FIELDS)


# ---------------------------------------------------------------------------------------------
# Plot


def method_order(methods: Iterable[str]) -> list[str]:
    """Known Rust methods, other Rust methods, known scipy methods, other scipy methods."""
    methods = set(methods)
    scipy_known = [SCIPY_PREFIX + m for m in SCIPY_METHODS]
    others = sorted(methods - set(RUST_METHODS) - set(scipy_known))
    return (
        [m for m in RUST_METHODS if m in methods]
        + [m for m in others if not m.startswith(SCIPY_PREFIX)]
        + [m for m in scipy_known if m in methods]
        + [m for m in others if m.startswith(SCIPY_PREFIX)]
    )


def plot(rows: Sequence[Row], scenes: Sequence[BenchScene], metric: Metric, path: pathlib.Path) -> None:
    """One log-log panel per scene: error vs seconds per simulated second, a curve per method.

    Points are joined in order of work (internal steps per communication step, then coarse
    to fine parameter). Rust methods solid, scipy dashed; each method keeps its colour in
    every panel.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    methods = method_order(r.method for r in rows)
    palette = list(plt.get_cmap("tab10").colors) + list(plt.get_cmap("Dark2").colors)
    colours = {m: palette[i % len(palette)] for i, m in enumerate(methods)}
    markers = "osD^v<>ph*"
    columns = min(3, len(scenes))
    nrows = math.ceil(len(scenes) / columns)
    fig, axes = plt.subplots(
        nrows, columns, figsize=(5.2 * columns, 4.0 * nrows + 1.2), squeeze=False, layout="constrained"
    )
    handles = {}
    # The grid may have more panels than scenes (hidden below): zip stops at the last scene.
    for ax, scene in zip(axes.flat, scenes, strict=False):
        for i, method in enumerate(methods):
            pts = sorted(
                (r for r in rows if r.scene == scene.name and r.method == method and r.usable),
                key=lambda r: (r.internal_steps_per_step or 0.0, -r.parameter),
            )
            if not pts:
                continue
            (line,) = ax.loglog(
                [metric.error(r) for r in pts],
                [metric.cost(r) for r in pts],
                linestyle="--" if method.startswith(SCIPY_PREFIX) else "-",
                marker=markers[i % len(markers)],
                markersize=4,
                color=colours[method],
                label=method,
            )
            handles.setdefault(method, line)
        ax.set_title(textwrap.fill(f"{scene.name}: {scene.title}", 55), fontsize=9)
        ax.axvline(metric.error_floors[scene.name], color="grey", linewidth=0.8, linestyle=":")
        ax.set_xlabel("error (max relative, position and velocity)")
        ax.set_ylabel("wall seconds per simulated second")
        ax.grid(True, which="major", alpha=0.4)
        ax.grid(True, which="minor", alpha=0.1)
    for ax in list(axes.flat)[len(scenes):]:
        ax.set_visible(False)
    ncol = min(5, max(1, len(handles)))
    fig.legend(
        [handles[m] for m in methods if m in handles],
        [m for m in methods if m in handles],
        loc="outside lower center",
        ncol=ncol,
        fontsize=9,
        frameon=False,
    )
    fig.suptitle(
        "Work-precision: ParticleDrag integrators (solid) vs scipy solve_ivp (dashed)\n"
        "dotted line: accuracy of the reference (smaller errors are drawn on it)",
        fontsize=11,
    )
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    plt.close(fig)


# ---------------------------------------------------------------------------------------------
# Summary


def fmt_ratio(numerator: float | None, denominator: float | None) -> str:
    """numerator/denominator as '3.1x', or 'n/a' when either is missing."""
    if numerator is None or denominator is None:
        return "n/a"
    return f"{numerator / denominator:.3g}x"


def cheapest_table(curves: dict, scenes: Sequence[BenchScene]) -> list[str]:
    """Markdown: cheapest method per scene and error level, vs runner-up and velocity_verlet."""
    lines = [
        "| scene | error | cheapest | cost [s/sim s] | runner-up | cheaper than runner-up | "
        f"cheaper than {BASELINE} |",
        "|---|---|---|---|---|---|---|",
    ]
    for scene in scenes:
        for error in analysis.SUMMARY_ERRORS:
            best = analysis.cheapest(curves, scene.name, error)
            if best is None:
                lines.append(f"| {scene.name} | {error:.0e} | (no method reaches it) | | | | |")
                continue
            runner = fmt_ratio(best.runner_up_cost, best.cost) + (" (within noise)" if best.within_noise else "")
            lines.append(
                f"| {scene.name} | {error:.0e} | {best.method} | {best.cost:.3g} | {best.runner_up or 'n/a'} | "
                f"{runner} | {fmt_ratio(best.baseline_cost, best.cost)} |"
            )
    return lines


def unreached_reason(rows: Sequence[Row], curves: dict, scene: str, method: str, error: float) -> str | None:
    """Why `method` has no cost at `error` on `scene` (None if it has one)."""
    curve = curves.get((scene, method))
    if curve is not None:
        return None if curve.reaches(error) else f"{method} reaches only {curve.errors[0]:.1e}"
    statuses = sorted({r.status for r in rows if r.scene == scene and r.method == method})
    return f"{method}: " + (f"no usable run ({'/'.join(statuses)})" if statuses else "no runs")


def goal_lines(rows: Sequence[Row], curves: dict, metric: Metric, scenes: Sequence[BenchScene]) -> list[str]:
    """The two exponential-Rosenbrock goals: speed-up over DOP853, and cost ratio to the best."""
    lines = [
        f"Goal (a): speed-up of {CANDIDATE} over {CANDIDATE_PEER} at error {GOAL_SPEEDUP_ERROR:.0e} "
        "(per simulated second):",
        "",
    ]
    for scene in scenes:
        result = analysis.speedup(rows, curves, metric, scene.name, GOAL_SPEEDUP_ERROR, CANDIDATE, CANDIDATE_PEER)
        if result.lower_bound:
            text = f">= {result.value:.3g}x"
            reasons = [f"every {CANDIDATE_PEER} run timed out: > {result.peer_floor:.3g} s per simulated second"]
        else:
            text = "n/a" if result.value is None else f"{result.value:.3g}x"
            reasons = [
                unreached_reason(rows, curves, scene.name, m, GOAL_SPEEDUP_ERROR) for m in (CANDIDATE, CANDIDATE_PEER)
            ]
        why = "; ".join(r for r in reasons if r)
        lines.append(f"- {scene.name}: {text}" + (f" ({why})" if why else ""))
    lines += [
        "",
        f"Goal (b): cost of {CANDIDATE} / cost of the cheapest method (goal <= {GOAL_RATIO}; "
        "'-' = it does not reach that error):",
        "",
        "| scene | " + " | ".join(f"{e:.0e}" for e in GOAL_RATIO_ERRORS) + " |",
        "|---|" + "---|" * len(GOAL_RATIO_ERRORS),
    ]
    for scene in scenes:
        cells = []
        for error in GOAL_RATIO_ERRORS:
            cell = analysis.ratio_to_cheapest(curves, scene.name, error, CANDIDATE)
            if cell is None:
                cells.append("-")
                continue
            ratio, best = cell
            cells.append(f"{ratio:.2f}" if ratio <= GOAL_RATIO else f"{ratio:.2f} ✗ ({best})")
        lines.append(f"| {scene.name} | " + " | ".join(cells) + " |")
    met, total = analysis.goal_ratio_met(curves, [s.name for s in scenes], GOAL_RATIO_ERRORS, CANDIDATE, GOAL_RATIO)
    lines += ["", f"Goal (b) met in {met} of {total} cells where {CANDIDATE} reaches the error "
              f"(✗ = ratio > {GOAL_RATIO})."]
    return lines


def summary(
    rows: Sequence[Row], curves: dict, metric: Metric, scenes: Sequence[BenchScene], notes: Sequence[str]
) -> str:
    """The whole summary.md text."""
    lines = [
        "# Work-precision summary",
        "",
        "Cost = wall seconds per simulated second of one particle, interpolated (log-log) on the "
        "lower envelope of each method's (error, cost) points; a method qualifies at an error "
        "only if its curve reaches it.",
        "",
        *[f"- {n}" for n in notes],
        "",
        "## Cheapest method",
        "",
        f"'within noise': the runner-up is less than {analysis.NOISE_RATIO}x dearer, a tie within the timing "
        "noise of single runs.",
        "",
        *cheapest_table(curves, scenes),
        "",
        "## Goals",
        "",
        *goal_lines(rows, curves, metric, scenes),
        "",
    ]
    return "\n".join(lines)
