#!/usr/bin/env python3
"""Simulate a scene FMU with fmpy at its start values and write a CSV and a plot.

Any FMU built by `cargo xtask scene examples/scenes/<file>.toml` works: the script reads which
outputs the scene has from the model description, simulates the default experiment (or
--stop-time/--step), and writes <out>/<Name>.csv (time and every output) and <out>/<Name>.png
(the trajectory in the x-z plane, the velocity and, where the scene has them, the Reynolds number
and the drag force over time, on a logarithmic time axis: a particle's transient takes
milliseconds, its approach to the terminal velocity seconds). The output interval is the
experiment's step or 1/2000 of the run, whichever is shorter, so that the transient is sampled.

    python examples/simulate_scene.py target/fmu/BubbleInWater.fmu [--out out] [--stop-time 1] [--step 0.01]
"""

from __future__ import annotations

import pathlib

import numpy as np
from fmpy import read_model_description, simulate_fmu

from common import arguments, pyplot, save_figure, write_rows


def main() -> None:
    parser = arguments(__doc__, out=pathlib.Path("out"))
    parser.add_argument("fmu", type=pathlib.Path, help="a scene FMU (cargo xtask scene FILE)")
    parser.add_argument("--stop-time", type=float, default=None, help="[s], default: the DefaultExperiment's")
    parser.add_argument("--step", type=float, default=None, help="communication step [s]; default: the experiment's")
    args = parser.parse_args()

    md = read_model_description(str(args.fmu))
    name = md.coSimulation.modelIdentifier
    experiment = md.defaultExperiment
    stop = args.stop_time if args.stop_time is not None else float(experiment.stopTime)
    step = args.step if args.step is not None else min(float(experiment.stepSize), stop / 2000)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    result = simulate_fmu(str(args.fmu), stop_time=stop, output_interval=step, output=outputs)

    args.out.mkdir(parents=True, exist_ok=True)
    table = args.out / f"{name}.csv"
    write_rows(table, ["time"] + outputs, ([float(row[c]) for c in ["time"] + outputs] for row in result))
    print(f"{name}: {md.description}")
    print(f"wrote {table} ({len(result)} rows)")

    picture = plot(result, outputs, name, md.description, args.out / f"{name}.png")
    print(f"wrote {picture}")
    final = {o: float(result[o][-1]) for o in outputs if o.startswith("particle.velocity")}
    print("velocity at the end [m/s]:", ", ".join(f"{k.rsplit('.', 1)[-1]} = {v:.6g}" for k, v in final.items()))


def plot(result: np.ndarray, outputs: list[str], name: str, description: str, path: pathlib.Path) -> pathlib.Path:
    """The panels the scene's outputs allow."""
    plt = pyplot()

    t = result["time"]
    panels = []
    if "particle.position.x" in outputs:
        panels.append(("path", "x [m]", "z [m]", "path in the x-z plane"))
    if "particle.velocity.x" in outputs:
        panels.append(("velocity", "t [s]", "velocity [m/s]", "velocity"))
    if "particle.reynolds" in outputs:
        panels.append(("reynolds", "t [s]", "Re", "particle Reynolds number"))
    if "particle.drag_force.x" in outputs:
        panels.append(("drag", "t [s]", "drag force [N]", "drag force"))
    # Over time on a log axis from the first sample after the start (the transient is there).
    later = t > 0
    fig, axes = plt.subplots(1, max(len(panels), 1), figsize=(4.2 * max(len(panels), 1), 3.6), squeeze=False)
    for letter, ax, (kind, xlabel, ylabel, title) in zip("abcd", axes[0], panels, strict=False):
        if kind == "path":
            ax.plot(result["particle.position.x"], result["particle.position.z"])
        elif kind == "reynolds":
            ax.plot(t[later], result["particle.reynolds"][later])
        else:
            stem = "particle.velocity" if kind == "velocity" else "particle.drag_force"
            for axis in "xyz":
                ax.plot(t[later], result[f"{stem}.{axis}"][later], label=axis)
            ax.legend()
        if kind != "path":
            ax.set_xscale("log")
            xlabel += " (log scale)"
        ax.set_title(f"({letter}) {title}", fontsize=9)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
    fig.suptitle(f"{name}: {description}", fontsize=9)
    fig.tight_layout()
    save_figure(fig, path, dpi=110)
    return path


if __name__ == "__main__":
    main()
