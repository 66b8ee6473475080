#!/usr/bin/env python3
"""A gust: simulate a scene FMU with fmpy while the gas speed steps (or ramps) up, and plot it.

    python examples/gust.py [--fmu target/fmu/ParticleDrag.fmu] [--out out] [--axis x] [--speed 5]
                            [--time 0.2] [--shape step|ramp] [--ramp-duration 0.1]
                            [--stop-time 1] [--step 0.01] [--no-buoyancy]

The default: the 100 um sand grain of ParticleDrag.fmu starts at rest in still air with gravity
(and buoyancy) on and settles; at t = 0.2 s the air's x velocity (input ``fluid.velocity.x``) steps
from its start value 0 to 5 m/s, and the grain is blown along until it moves with the gas
horizontally while still settling through it. Any scene FMU (``cargo xtask scene
examples/scenes/<file>.toml``, written to target/fmu/) works: ``gravity.enabled`` and
``buoyancy.enabled`` are switched on where the scene declares them (elsewhere the scene decides),
every other value is the scene's start value.

Writes <out>/gust.csv (time, the gust input the FMU used over the step that ends at that time,
and every output of the scene) and <out>/gust.png (x-z path, velocity with the fluid speed,
Reynolds number, drag force), and prints a summary.

How fmpy (0.3.32) feeds the input table to a Co-Simulation FMU -- read from fmpy/simulation.py:

* The input is a structured numpy array: a ``time`` column and one column per input. At the start
  of every communication step [t_k, t_k+1] fmpy interpolates the table linearly at t_k, calls
  fmi2SetReal, then fmi2DoStep. So the FMU holds each input constant over the step (zero-order
  hold at the left end).
* Input derivatives: although our FMU declares ``canInterpolateInputs="true"``, fmpy passes none
  unless ``simulate_fmu(..., set_input_derivatives=True)``. With that option fmpy 0.3.32 fails
  for this FMU anyway: its derivative buffer has a fixed length of 9 (``(value_type * 9)()`` in
  ``Input.__init__``), so any table with another number of continuous Real inputs (ours has 5)
  raises ``ValueError: Can only assign sequence of same size`` at the first step. (And where a
  communication point falls exactly on a table row that is not an event, the derivative it would
  pass is the slope of the segment *before* the row: 0 at the start of a ramp, the ramp's slope
  after its end.) This script therefore uses the zero-order hold.
* A step change is written as two rows with the same time, (t_g, before) and (t_g, after). fmpy
  treats a repeated time as an input event: because the FMU can handle variable communication
  steps, fmpy ends a step exactly at t_g (even off the output grid) and from t_g on applies the
  value *after* the event. A step is therefore exact whatever the communication step: the
  gas is at the old speed up to t_g and at the new speed after it.
* A ramp (rows (t_g, before), (t_g + T, after)) is sampled at every t_k and held, so the FMU sees a
  staircase with the resolution of the communication step (first order in the step; the ramp's
  corners are written as events too, so steps end on them).
* The outputs recorded at t_k+1 are those after the step, computed with the inputs of that step:
  the drag force and Reynolds number at t_g are still those of the old gas speed; the jump shows
  at the next point. (Scenes with fluid.acceleration inputs get them at their start value, 0: a
  step's infinite acceleration cannot be given to them.)
"""

from __future__ import annotations

import os
import pathlib
import sys

import numpy as np

from common import REPO, arguments, missing_fmu, pyplot, save_figure, write_rows

DEFAULT_FMU = pathlib.Path(os.environ.get("PARTICLE_DRAG_FMU", REPO / "target" / "fmu" / "ParticleDrag.fmu"))


def gust_signals(model_description, axis: str, speed: float, t_gust: float, stop_time: float,
                 shape: str = "step", ramp_duration: float = 0.1, start_values: dict | None = None) -> np.ndarray:
    """The fmpy input table of the gust: fluid.velocity.<axis> from its start value to `speed`.

    Every other Real input of the model gets a column at its start value (from `start_values`,
    else the model description), so that fmpy sets all inputs and prints no warning.
    """
    start_values = start_values or {}
    name = f"fluid.velocity.{axis}"
    inputs = [v for v in model_description.modelVariables if v.causality == "input" and v.type == "Real"]
    if name not in {v.name for v in inputs}:
        raise ValueError(f"the FMU has no input {name}")
    before = float(start_values.get(name, next(v.start for v in inputs if v.name == name) or 0.0))
    if shape == "step":
        rows = [(0.0, before), (t_gust, before), (t_gust, speed), (max(stop_time, t_gust), speed)]
    elif shape == "ramp":
        t_end = t_gust + ramp_duration
        # Corners as events (repeated rows): fmpy ends a communication step on each of them.
        rows = [(0.0, before), (t_gust, before), (t_gust, before), (t_end, speed), (t_end, speed),
                (max(stop_time, t_end), speed)]
    else:
        raise ValueError(f"shape must be 'step' or 'ramp', not {shape!r}")
    signals = np.zeros(len(rows), dtype=[("time", np.float64)] + [(v.name, np.float64) for v in inputs])
    signals["time"] = [t for t, _ in rows]
    for v in inputs:
        signals[v.name] = float(start_values.get(v.name, v.start if v.start is not None else 0.0))
    signals[name] = [u for _, u in rows]
    return signals


def simulate(fmu: pathlib.Path | str, axis: str = "x", speed: float = 5.0, t_gust: float = 0.2,
             shape: str = "step", ramp_duration: float = 0.1, stop_time: float = 1.0, step: float = 0.01,
             buoyancy: bool = True):
    """Runs fmpy.simulate_fmu with the gust. Returns (result, signals, start_values, model_description)."""
    from fmpy import read_model_description, simulate_fmu

    md = read_model_description(str(fmu))
    names = {v.name for v in md.modelVariables}
    start_values = {}
    if "gravity.enabled" in names:
        start_values["gravity.enabled"] = True
    if buoyancy and "buoyancy.enabled" in names:
        start_values["buoyancy.enabled"] = True
    signals = gust_signals(md, axis, speed, t_gust, stop_time, shape, ramp_duration, start_values)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    result = simulate_fmu(str(fmu), start_time=0.0, stop_time=stop_time, output_interval=step,
                          start_values=start_values, input=signals, output=[f"fluid.velocity.{axis}"] + outputs)
    return result, signals, start_values, md


def write_csv(path: pathlib.Path, result) -> None:
    names = list(result.dtype.names)
    write_rows(path, names, ([row[c].item() for c in names] for row in result))


def write_plot(path: pathlib.Path, result, axis: str, title: str) -> None:
    plt = pyplot()

    names = set(result.dtype.names)
    t = result["time"]
    colors = dict(zip("xyz", ["tab:blue", "tab:green", "tab:red"], strict=True))
    panels = [p for p, stem in [("path", "particle.position.x"), ("velocity", "particle.velocity.x"),
                                ("reynolds", "particle.reynolds"), ("drag", "particle.drag_force.x")] if stem in names]
    fig, axes = plt.subplots(1, len(panels), figsize=(4.3 * len(panels), 4.0), constrained_layout=True, squeeze=False)
    for ax, panel in zip(axes[0], panels, strict=True):
        if panel == "path":
            ax.plot(result["particle.position.x"], result["particle.position.z"], color="tab:brown")
            ax.plot(result["particle.position.x"][0], result["particle.position.z"][0], "o", color="tab:brown",
                    label="start")
            ax.set(xlabel="x [m]", ylabel="z [m]", title="Trajectory (x-z)")
            ax.legend()
        elif panel == "velocity":
            for c in "xyz":
                ax.plot(t, result[f"particle.velocity.{c}"], color=colors[c], label=f"v{c}")
            # The input as the FMU held it over each step: a step function drawn from the left ends.
            ax.step(t, np.concatenate((result[f"fluid.velocity.{axis}"][1:], result[f"fluid.velocity.{axis}"][-1:])),
                    where="post", color=colors[axis], ls="--", lw=1, label=f"fluid u{axis}")
            ax.set(xlabel="time [s]", ylabel="velocity [m/s]", title="Velocity and fluid speed")
            ax.legend()
        elif panel == "reynolds":
            ax.plot(t, result["particle.reynolds"], color="tab:purple")
            ax.set(xlabel="time [s]", ylabel="Re [1]", title="Particle Reynolds number")
        else:
            for c in "xyz":
                ax.plot(t, result[f"particle.drag_force.{c}"], color=colors[c], label=f"F{c}")
            ax.set(xlabel="time [s]", ylabel="drag force [N]", title="Drag force")
            ax.legend()
        ax.grid(True, alpha=0.3)
    fig.suptitle(title)
    save_figure(fig, path, dpi=110)


def main(argv=None) -> int:
    parser = arguments(__doc__, out=pathlib.Path("out"), fmu=DEFAULT_FMU, fmu_help="a scene FMU")
    parser.add_argument("--axis", choices="xyz", default="x", help="the gust's direction (default: x)")
    parser.add_argument("--speed", type=float, default=5.0, help="fluid speed after the gust [m/s] (default: 5)")
    parser.add_argument("--time", type=float, default=0.2, help="time of the gust [s] (default: 0.2)")
    parser.add_argument("--shape", choices=["step", "ramp"], default="step", help="step (default) or ramp")
    parser.add_argument("--ramp-duration", type=float, default=0.1, help="duration of a ramp [s] (default: 0.1)")
    parser.add_argument("--stop-time", type=float, default=1.0, help="simulated time [s] (default: 1)")
    parser.add_argument("--step", type=float, default=0.01, help="communication step [s] (default: 0.01)")
    parser.add_argument("--no-buoyancy", action="store_true", help="leave buoyancy.enabled at its start value")
    args = parser.parse_args(argv)

    if not args.fmu.is_file():
        print(missing_fmu(args.fmu, "cargo xtask scene examples/scenes/*.toml") + " or pass --fmu", file=sys.stderr)
        return 2

    result, signals, start_values, md = simulate(args.fmu, args.axis, args.speed, args.time, args.shape,
                                                 args.ramp_duration, args.stop_time, args.step, not args.no_buoyancy)
    args.out.mkdir(parents=True, exist_ok=True)
    csv_path, png_path = args.out / "gust.csv", args.out / "gust.png"
    write_csv(csv_path, result)
    name = md.coSimulation.modelIdentifier
    before = float(signals[f"fluid.velocity.{args.axis}"][0])
    what = f"{args.shape} of fluid.velocity.{args.axis} {before:g} -> {args.speed:g} m/s at t = {args.time:g} s"
    switches = ", ".join(f"{k} = {v}" for k, v in start_values.items()) or "the scene's effects"
    write_plot(png_path, result, args.axis, f"{name}: {what}")

    t = result["time"]
    print(f"{name}: {what}; {switches}")
    print(f"  {len(t) - 1} communication steps to t = {t[-1]:g} s (output interval {args.step:g} s); inputs held "
          "over each step (fmpy passes no input derivatives)")
    names = set(result.dtype.names)
    if "particle.velocity.x" in names:
        v = np.array([result[f"particle.velocity.{c}"][-1] for c in "xyz"])
        slip = v["xyz".index(args.axis)] - args.speed
        print(f"  final velocity [m/s] = ({v[0]: .6f}, {v[1]: .6f}, {v[2]: .6f}); "
              f"v{args.axis} - fluid speed = {slip:.3e} m/s")
        after = t >= args.time
        lag = np.abs(result[f"particle.velocity.{args.axis}"] - args.speed) > 0.01 * abs(args.speed - before)
        late = t[after & lag]
        if late.size and late[-1] < t[-1]:
            settled = t[np.searchsorted(t, late[-1], side="right")]
            print(f"  v{args.axis} within 1 % of the speed change from t = {settled:g} s "
                  f"({settled - args.time:g} s after the gust)")
    if "particle.reynolds" in names:
        k = int(np.argmax(result["particle.reynolds"]))
        print(f"  largest Reynolds number {result['particle.reynolds'][k]:.4g} at t = {t[k]:g} s, "
              f"final {result['particle.reynolds'][-1]:.4g}")
    print(f"  wrote {csv_path} and {png_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
