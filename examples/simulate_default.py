#!/usr/bin/env python3
"""Simulate the default ParticleDrag scene with fmpy and write a CSV and a plot.

The scene: a 100 um sand grain (radius 50 um, density 2650 kg/m3) thrown at (2, 0, 3) m/s
into an upward air stream (fluid.velocity.z = 1 m/s; air at 1.2 kg/m3 and 1.8e-5 Pa.s),
with gravity and buoyancy, for 1 s with 0.01 s communication steps.

Writes <out>/trajectory.csv (time, position, velocity, drag force, Reynolds number,
solver.steps) and <out>/trajectory.png (x-z path, velocity and Reynolds number over time),
and prints a short summary including the terminal velocity the grain tends to.

    python examples/simulate_default.py [--fmu path/to/ParticleDrag.fmu] [--out out]

The FMU defaults to $PARTICLE_DRAG_FMU, else target/fmu/ParticleDrag.fmu (build it with
`cargo xtask package`).
"""

from __future__ import annotations

import math
import os
import pathlib
import sys

import numpy as np

from common import FMU_DIR, REPO, arguments, missing_fmu, pyplot, save_figure, write_rows

DEFAULT_FMU = pathlib.Path(os.environ.get("PARTICLE_DRAG_FMU", FMU_DIR / "ParticleDrag.fmu"))

RADIUS = 50e-6  # m (100 um diameter)
PARTICLE_DENSITY = 2650.0  # kg/m3
FLUID_DENSITY = 1.2  # kg/m3 (the FMU's start value of fluid.density)
FLUID_VISCOSITY = 1.8e-5  # Pa.s (the FMU's start value of fluid.viscosity)
GRAVITY = (0.0, 0.0, -9.80665)  # m/s2 (the FMU's start values of gravity.x|y|z)
FLUID_VELOCITY = (0.0, 0.0, 1.0)  # m/s
INITIAL_VELOCITY = (2.0, 0.0, 3.0)  # m/s

START_VALUES = {
    "particle.radius": RADIUS,
    "particle.density": PARTICLE_DENSITY,
    "particle.initial_velocity.x": INITIAL_VELOCITY[0],
    "particle.initial_velocity.y": INITIAL_VELOCITY[1],
    "particle.initial_velocity.z": INITIAL_VELOCITY[2],
    "fluid.velocity.x": FLUID_VELOCITY[0],
    "fluid.velocity.y": FLUID_VELOCITY[1],
    "fluid.velocity.z": FLUID_VELOCITY[2],
    "gravity.enabled": True,
    "buoyancy.enabled": True,
}

COLUMNS = [
    "time",
    "particle.position.x", "particle.position.y", "particle.position.z",
    "particle.velocity.x", "particle.velocity.y", "particle.velocity.z",
    "particle.drag_force.x", "particle.drag_force.y", "particle.drag_force.z",
    "particle.reynolds",
    "solver.steps",
]


def terminal_velocity() -> np.ndarray:
    """u_f + s g_hat with k(s) s = m |g| (1 - rho_f/rho_p), k = 6 pi mu r (1 + 0.15 Re^0.687)."""
    from scipy.optimize import brentq

    g = np.array(GRAVITY)
    g_norm = float(np.linalg.norm(g))
    mass = 4.0 / 3.0 * math.pi * RADIUS**3 * PARTICLE_DENSITY
    weight = mass * g_norm * abs(1.0 - FLUID_DENSITY / PARTICLE_DENSITY)
    stokes = 6.0 * math.pi * FLUID_VISCOSITY * RADIUS
    re_per_speed = 2.0 * RADIUS * FLUID_DENSITY / FLUID_VISCOSITY
    s = brentq(lambda s: stokes * (1.0 + 0.15 * (re_per_speed * s) ** 0.687) * s - weight, 0.0, weight / stokes,
               xtol=1e-300, rtol=1e-15)
    direction = g / g_norm * math.copysign(1.0, 1.0 - FLUID_DENSITY / PARTICLE_DENSITY)
    return np.array(FLUID_VELOCITY) + s * direction


def write_csv(path: pathlib.Path, result) -> None:
    rows = ([int(row[c]) if c == "solver.steps" else float(row[c]) for c in COLUMNS] for row in result)
    write_rows(path, COLUMNS, rows)


def write_plot(path: pathlib.Path, result, v_terminal: np.ndarray) -> None:
    plt = pyplot()
    t = result["time"]
    fig, (ax_path, ax_v, ax_re) = plt.subplots(1, 3, figsize=(15, 4.5), constrained_layout=True)

    x, z = result["particle.position.x"], result["particle.position.z"]
    ax_path.plot(x, z, color="tab:brown")
    ax_path.plot(x[0], z[0], "o", color="tab:brown", label="start")
    ax_path.set_xlabel("x [m]")
    ax_path.set_ylabel("z [m]")
    ax_path.set_title("Path in the x-z plane")
    ax_path.grid(True, alpha=0.3)
    ax_path.legend()

    for c, color in zip("xyz", ["tab:blue", "tab:green", "tab:red"], strict=True):
        ax_v.plot(t, result[f"particle.velocity.{c}"], color=color, label=f"v{c}")
        ax_v.axhline(v_terminal["xyz".index(c)], color=color, ls=":", lw=1)
    ax_v.set_xlabel("time [s]")
    ax_v.set_ylabel("velocity [m/s]")
    ax_v.set_title("Velocity (dotted: terminal velocity)")
    ax_v.grid(True, alpha=0.3)
    ax_v.legend()

    ax_re.plot(t, result["particle.reynolds"], color="tab:purple")
    ax_re.set_xlabel("time [s]")
    ax_re.set_ylabel("Re [1]")
    ax_re.set_title("Particle Reynolds number")
    ax_re.grid(True, alpha=0.3)

    fig.suptitle("100 um sand grain thrown into an upward air stream (ParticleDrag FMU)")
    save_figure(fig, path, dpi=120)


def main(argv=None) -> int:
    parser = arguments(__doc__, out=REPO / "out", fmu=DEFAULT_FMU)
    parser.add_argument("--stop-time", type=float, default=1.0, help="simulated time [s] (default: 1)")
    parser.add_argument("--output-interval", type=float, default=0.01, help="communication step [s] (default: 0.01)")
    args = parser.parse_args(argv)

    if not args.fmu.is_file():
        print(missing_fmu(args.fmu, "cargo xtask package") + " or pass --fmu (or set PARTICLE_DRAG_FMU)",
              file=sys.stderr)
        return 2

    import fmpy

    result = fmpy.simulate_fmu(
        str(args.fmu),
        start_time=0.0,
        stop_time=args.stop_time,
        output_interval=args.output_interval,
        start_values=START_VALUES,
        output=COLUMNS[1:],
    )

    args.out.mkdir(parents=True, exist_ok=True)
    csv_path, png_path = args.out / "trajectory.csv", args.out / "trajectory.png"
    write_csv(csv_path, result)
    v_terminal = terminal_velocity()
    write_plot(png_path, result, v_terminal)

    last = result[-1]
    x = np.array([last[f"particle.position.{c}"] for c in "xyz"])
    v = np.array([last[f"particle.velocity.{c}"] for c in "xyz"])
    tau = PARTICLE_DENSITY * (2 * RADIUS) ** 2 / (18 * FLUID_VISCOSITY)
    print(f"ParticleDrag: {len(result) - 1} steps of {args.output_interval:g} s to t = {last['time']:g} s "
          f"(Stokes time {tau * 1e3:.1f} ms)")
    print(f"  final position  [m]   = ({x[0]: .6f}, {x[1]: .6f}, {x[2]: .6f})")
    print(f"  final velocity  [m/s] = ({v[0]: .6f}, {v[1]: .6f}, {v[2]: .6f}), Re = {last['particle.reynolds']:.4f}")
    print(f"  terminal velocity     = ({v_terminal[0]: .6f}, {v_terminal[1]: .6f}, {v_terminal[2]: .6f}) m/s "
          f"(|v - v_terminal| = {np.linalg.norm(v - v_terminal):.2e} m/s)")
    print(f"  wrote {csv_path} and {png_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
