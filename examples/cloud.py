#!/usr/bin/env python3
"""Clouds (issue H): 10^4 sand parcels in an upward air stream, free and in a 2 m riser, through fmpy.

    python examples/cloud.py [--cloud-fmu target/fmu/PolydisperseCloud.fmu] [--riser-fmu target/fmu/Riser.fmu]
                             [--out out] [--quick]

Both FMUs come from `cargo xtask scene examples/scenes/polydisperse-cloud.toml examples/scenes/riser.toml`
(`scripts/run` builds them): 10^4 parcels of 10^4 quartz grains each (2650 kg/m3), radii log-normal
(median 30 um, geometric standard deviation 1.6, truncated to 10-100 um), starting at rest in a
0.1 m x 0.1 m x 0.4 m box around z = 1 m, in air rising at 0.3 m/s, under drag, gravity and buoyancy.
PolydisperseCloud has no domain; Riser removes a parcel once it leaves the duct z in [0, 2] m and counts
its mass by face (top, bottom).

Each scene runs through `fmpy.simulate_fmu` at its start values with an explicit output set (never every
output): the cloud aggregates, and for PolydisperseCloud the height `particle[i].position.z` of every
parcel. The parcels' drawn radii and densities (the calculated parameters `particle[i].radius|density`)
are read once with `fmpy.fmi2.FMU2Slave` after initialization. The terminal velocity of each parcel
(the Schiller-Naumann force balance with buoyancy, by scipy's brentq) is computed here, from the
equations, for the figures' guides and the predicted cut: a parcel whose terminal velocity is below the
gas speed rises, every other falls.

Writes into --out (default out/):

* PolydisperseCloud.csv, Riser.csv: time and every recorded aggregate, one row per communication step;
* PolydisperseCloud_parcels.csv: per parcel, radius, density, terminal velocity and height at a few times;
* Riser_parcels.csv: per parcel, radius, density, terminal velocity, the face it is predicted to leave by;
* cloud.png: (a) the parcels' heights against their radius at a few times, (b) cloud.force_on_fluid.z of
  both scenes over time, with the weight less buoyancy of the airborne mass;
* riser.png: (c) the mass escaped through the top and the bottom and the mass still in the riser over
  time, the predicted final split and the mean residence time.

`--quick` (the test's): 1 s of PolydisperseCloud and 4 s of Riser instead of 5 s and 60 s.

About fmpy (0.3.32) and 10^4 outputs: its Recorder tests `name in output` for each of the model's
variables, so with a list of 10^4 names and 3*10^4 variables that is 3*10^8 string comparisons (seconds;
for all 30 014 outputs of PolydisperseCloud, 15 s). A `frozenset` makes each test a hash look-up; the
recorded columns keep the model description's order either way.
"""

from __future__ import annotations

import math
import pathlib
import shutil
import sys
import tempfile
import time

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from scipy.optimize import brentq

from common import FMU_DIR, REPO, arguments, missing_fmu, pyplot, save_figure, write_rows

#: Schiller-Naumann: k = 6 pi mu r (1 + SN_C Re^SN_E).
SN_C, SN_E = 0.15, 0.687


# ---------------------------------------------------------------------------------------------
# Physics, from the equations (never from the FMU)


def drag_coefficient(radius, slip, rho_f, mu):
    """k(|w|) = 6 pi mu r (1 + 0.15 Re^0.687), Re = rho_f |w| 2r / mu: the drag is -k w."""
    re = rho_f * np.abs(slip) * 2.0 * radius / mu
    return 6.0 * math.pi * mu * radius * (1.0 + SN_C * re**SN_E)


def terminal_speed(radius: float, rho_p: float, rho_f: float, mu: float, g: float) -> float:
    """The settling speed s > 0 relative to the gas: k(s) s = (rho_p - rho_f) V g (brentq).

    Schiller-Naumann drag is never weaker than Stokes drag, so the Stokes speed bounds the root."""
    weight = (rho_p - rho_f) * 4.0 / 3.0 * math.pi * radius**3 * g
    stokes = weight / (6.0 * math.pi * mu * radius)
    return brentq(lambda s: drag_coefficient(radius, s, rho_f, mu) * s - weight, 0.0, stokes, xtol=1e-15, rtol=1e-14)


# ---------------------------------------------------------------------------------------------
# FMU access


class Scene:
    """An extracted scene FMU, its model description, its start values and its parcels."""

    def __init__(self, fmu: pathlib.Path, workdir: pathlib.Path):
        started = time.perf_counter()
        self.fmu = fmu
        self.unzipdir = extract(str(fmu), unzipdir=str(workdir / fmu.stem))
        self.md = read_model_description(self.unzipdir)
        self.name = self.md.coSimulation.modelIdentifier
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.start = {v.name: float(v.start) for v in self.md.modelVariables
                      if v.start is not None and v.type == "Real"}
        self.count = sum(1 for name in self.variables if name.endswith("].radius"))
        self.radius, self.density = self.parcels()
        fluid = self.start["fluid.density"], self.start["fluid.viscosity"]
        self.rho_f, self.mu = fluid
        self.u = np.array([self.start[f"fluid.velocity.{c}"] for c in "xyz"])
        self.g = -self.start["gravity.z"]
        self.parcel_size = self.start["cloud.parcel_size"]
        self.terminal = np.array([terminal_speed(r, p, self.rho_f, self.mu, self.g)
                                  for r, p in zip(self.radius, self.density, strict=True)])
        self.mass = self.parcel_size * self.density * 4.0 / 3.0 * math.pi * self.radius**3
        print(f"{self.name}: {self.count} parcels, {len(self.md.modelVariables)} variables "
              f"(extracted and read in {time.perf_counter() - started:.1f} s)")

    def vrs(self, names) -> list[int]:
        return [self.variables[n].valueReference for n in names]

    def parcels(self) -> tuple[np.ndarray, np.ndarray]:
        """The drawn radius and density of every parcel: calculated parameters, known after
        fmi2ExitInitializationMode."""
        fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzipdir,
                        modelIdentifier=self.name, instanceName="parcels")
        fmu.instantiate()
        try:
            fmu.setupExperiment(startTime=0.0)
            fmu.enterInitializationMode()
            fmu.exitInitializationMode()
            n = sum(1 for name in self.variables if name.endswith("].radius"))
            radius = np.array(fmu.getReal(self.vrs([f"particle[{i}].radius" for i in range(1, n + 1)])))
            density = np.array(fmu.getReal(self.vrs([f"particle[{i}].density" for i in range(1, n + 1)])))
            fmu.terminate()
        finally:
            fmu.freeInstance()
        return radius, density

    def aggregates(self) -> list[str]:
        """Every output but the per-parcel ones, in model-description order."""
        return [v.name for v in self.md.modelVariables
                if v.causality == "output" and not v.name.startswith("particle[")]

    def simulate(self, stop: float, step: float, extra: list[str] = ()) -> np.ndarray:
        """simulate_fmu from 0 to `stop` with communication step `step`, recording the aggregates
        and `extra`; prints progress about every tenth of the run."""
        output = frozenset(self.aggregates()) | frozenset(extra)
        started = time.perf_counter()
        marks = iter(np.linspace(stop / 10, stop, 10))
        mark = [next(marks)]

        def progress(t, _recorder) -> bool:
            if t >= mark[0] - 1e-9 * stop:
                print(f"  {self.name}: t = {t:6.2f} s of {stop:g} s ({time.perf_counter() - started:5.1f} s wall)",
                      flush=True)
                mark[0] = next(marks, math.inf)
            return True

        result = simulate_fmu(self.unzipdir, model_description=self.md, start_time=0.0, stop_time=stop,
                              output_interval=step, output=output, step_finished=progress)
        print(f"  {self.name}: {len(result) - 1} communication steps of {step:g} s, {len(output)} outputs recorded, "
              f"{time.perf_counter() - started:.1f} s wall")
        return result


def write_table(path: pathlib.Path, columns: dict[str, np.ndarray]) -> None:
    write_rows(path, list(columns), zip(*columns.values(), strict=True))
    print(f"wrote {path}")


def nearest_rows(t: np.ndarray, times) -> list[int]:
    return [int(np.argmin(np.abs(t - s))) for s in times]


# ---------------------------------------------------------------------------------------------
# Figures


def plot_cloud(cloud: Scene, cloud_result, snapshots, riser: Scene, riser_result, path: pathlib.Path) -> None:
    plt = pyplot()

    fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(12, 4.8))
    t = cloud_result["time"]
    order = np.argsort(cloud.radius)
    r_um = cloud.radius * 1e6
    z0 = np.array([cloud_result[f"particle[{i}].position.z"][0] for i in range(1, cloud.count + 1)])
    centre = 0.5 * (z0.min() + z0.max())
    colours = plt.cm.viridis(np.linspace(0.0, 0.9, len(snapshots)))
    for row, colour in zip(nearest_rows(t, snapshots), colours, strict=True):
        z = np.array([cloud_result[f"particle[{i}].position.z"][row] for i in range(1, cloud.count + 1)])
        ax_a.scatter(r_um, z, s=1.0, color=colour, alpha=0.5, rasterized=True, label=f"t = {t[row]:g} s")
        # Where a parcel from the middle of the box would be after moving at its terminal velocity
        # all the time (the transient, at most a relaxation time ~0.3 s, lags behind it).
        ax_a.plot(r_um[order], centre + (cloud.u[2] - cloud.terminal[order]) * t[row], color="k", lw=0.6, ls="--")
    cut = float(np.interp(cloud.u[2], cloud.terminal[order], cloud.radius[order]))
    ax_a.axvline(cut * 1e6, color="grey", lw=0.8, ls=":")
    ax_a.text(cut * 1e6 * 1.03, ax_a.get_ylim()[0] * 0.9 + ax_a.get_ylim()[1] * 0.1,
              f"v_t = u = {cloud.u[2]:g} m/s\nat r = {cut * 1e6:.1f} um", fontsize=8, color="grey")
    ax_a.set_xscale("log")
    ax_a.set_xlabel("parcel radius [um]")
    ax_a.set_ylabel("height z [m]")
    ax_a.set_title(f"(a) {cloud.name}: {cloud.count} parcels in a {cloud.u[2]:g} m/s updraft\n"
                   "dashed: z_mid + (u - v_t(r)) t", fontsize=9)
    ax_a.legend(markerscale=6, fontsize=8, loc="lower left")
    ax_a.grid(True, alpha=0.3)

    # The cloud underneath, wide and pale: the two scenes agree until the first parcels leave the riser.
    for scene, result, colour, width in [(cloud, cloud_result, "C0", 3.0), (riser, riser_result, "C3", 1.2)]:
        ts, f = result["time"][1:], result["cloud.force_on_fluid.z"][1:]
        ax_b.plot(ts, f, color=colour, lw=width, alpha=0.6 if width > 2 else 1.0,
                  label=f"{scene.name}: cloud.force_on_fluid.z")
        steady = -result["cloud.mass"][1:] * scene.g * (1.0 - scene.rho_f / scene.density.mean())
        ax_b.plot(ts, steady, color="k" if width > 2 else colour, ls="--", lw=0.8,
                  label=f"{scene.name}: -cloud.mass g (1 - rho_f/rho_p)")
    ax_b.axhline(cloud_result["cloud.force_on_fluid.z"][0], color="grey", lw=0.8, ls=":",
                 label="t = 0: every parcel at rest in the updraft")
    ax_b.set_xscale("log")
    ax_b.set_xlabel("t [s] (log)")
    ax_b.set_ylabel("force on the gas, z [N]")
    ax_b.set_title("(b) force of the cloud (10^8 grains) on the gas; dashed: weight less buoyancy of\n"
                   "the mass still airborne, which the drag carries once every parcel is at its terminal slip",
                   fontsize=9)
    ax_b.legend(fontsize=7)
    ax_b.grid(True, alpha=0.3, which="both")
    fig.tight_layout()
    save_figure(fig, path, dpi=110)
    print(f"wrote {path}")


def plot_riser(riser: Scene, result, predicted: dict, path: pathlib.Path) -> None:
    plt = pyplot()

    t = result["time"]
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    initial = result["cloud.mass"][0]
    ax.plot(t, result["cloud.mass"] / initial, color="k", label="cloud.mass (in the riser)")
    ax.plot(t, result["cloud.escaped_mass.top"] / initial, color="C0", label="cloud.escaped_mass.top")
    ax.plot(t, result["cloud.escaped_mass.bottom"] / initial, color="C3", label="cloud.escaped_mass.bottom")
    ax.axhline(predicted["top"] / initial, color="C0", ls="--", lw=0.8,
               label=f"v_t < u: {predicted['top'] / initial:.3f} of the mass should leave at the top")
    ax.axhline(predicted["bottom"] / initial, color="C3", ls="--", lw=0.8,
               label=f"v_t > u: {predicted['bottom'] / initial:.3f} at the bottom")
    residence = result["cloud.mean_residence_time"][-1]
    ax.axvline(residence, color="grey", ls=":", lw=1.0,
               label=f"cloud.mean_residence_time at t = {t[-1]:g} s: {residence:.2f} s")
    ax.set_xlabel("t [s]")
    ax.set_ylabel(f"fraction of the initial mass ({initial * 1e3:.2f} g)")
    ax.set_title(f"(c) {riser.name}: {riser.count} parcels in a 2 m riser, gas at {riser.u[2]:g} m/s; "
                 f"{result['cloud.count'][-1]} parcels left in it at t = {t[-1]:g} s", fontsize=9)
    ax.legend(fontsize=7, loc="center right")
    ax.grid(True, alpha=0.3)
    ax.set_ylim(-0.02, 1.02)
    fig.tight_layout()
    save_figure(fig, path, dpi=110)
    print(f"wrote {path}")


# ---------------------------------------------------------------------------------------------


def main(argv: list[str] | None = None) -> int:
    parser = arguments(__doc__, out=REPO / "out")
    parser.add_argument("--cloud-fmu", type=pathlib.Path, default=FMU_DIR / "PolydisperseCloud.fmu",
                        help="default: %(default)s")
    parser.add_argument("--riser-fmu", type=pathlib.Path, default=FMU_DIR / "Riser.fmu", help="default: %(default)s")
    parser.add_argument("--step", type=float, default=0.05, help="communication step [s] (default: %(default)s)")
    parser.add_argument("--quick", action="store_true", help="1 s of the cloud and 4 s of the riser (for the test)")
    args = parser.parse_args(argv)
    for fmu in (args.cloud_fmu, args.riser_fmu):
        if not fmu.is_file():
            build = "cargo xtask scene examples/scenes/polydisperse-cloud.toml examples/scenes/riser.toml"
            print(missing_fmu(fmu, build) + " (scripts/run does)", file=sys.stderr)
            return 2
    cloud_stop, riser_stop = (1.0, 4.0) if args.quick else (5.0, 60.0)
    snapshots = [0.0, 0.5, 1.0] if args.quick else [0.0, 1.0, 2.5, 5.0]
    args.out.mkdir(parents=True, exist_ok=True)
    workdir = pathlib.Path(tempfile.mkdtemp(prefix="cloud-example-"))
    try:
        cloud = Scene(args.cloud_fmu, workdir)
        heights = [f"particle[{i}].position.z" for i in range(1, cloud.count + 1)]
        cloud_result = cloud.simulate(cloud_stop, args.step, heights)
        riser = Scene(args.riser_fmu, workdir)
        riser_result = riser.simulate(riser_stop, args.step)
    finally:
        shutil.rmtree(workdir, ignore_errors=True)

    # Tables.
    write_table(args.out / f"{cloud.name}.csv", {n: cloud_result[n] for n in ["time", *cloud.aggregates()]})
    write_table(args.out / f"{riser.name}.csv", {n: riser_result[n] for n in ["time", *riser.aggregates()]})
    t = cloud_result["time"]
    parcels = {"parcel": np.arange(1, cloud.count + 1), "radius": cloud.radius, "density": cloud.density,
               "terminal_velocity": cloud.terminal}
    for row in nearest_rows(t, snapshots):
        parcels[f"z_at_{t[row]:g}s"] = np.array([cloud_result[h][row] for h in heights])
    write_table(args.out / f"{cloud.name}_parcels.csv", parcels)
    rises = riser.terminal < riser.u[2]
    write_table(args.out / f"{riser.name}_parcels.csv",
                {"parcel": np.arange(1, riser.count + 1), "radius": riser.radius, "density": riser.density,
                 "terminal_velocity": riser.terminal, "predicted_face": np.where(rises, "top", "bottom")})

    # Summary.
    f = cloud_result["cloud.force_on_fluid.z"]
    weight = cloud_result["cloud.mass"][-1] * cloud.g * (1.0 - cloud.rho_f / cloud.density.mean())
    print(f"{cloud.name}: force on the gas {f[0]:.5g} N at t = 0 (every parcel at rest: the drag k(u) u of the "
          f"still grains), {f[-1]:.5g} N at t = {t[-1]:g} s; -(weight - buoyancy) = {-weight:.5g} N")
    predicted = {"top": float(riser.mass[rises].sum()), "bottom": float(riser.mass[~rises].sum())}
    end = {k: float(riser_result[k][-1]) for k in riser.aggregates()}
    initial = float(riser_result["cloud.mass"][0])
    print(f"{riser.name} at t = {riser_result['time'][-1]:g} s: {end['cloud.escaped_count']:.0f} parcels out, "
          f"{end['cloud.count']:.0f} in; top {end['cloud.escaped_mass.top'] / initial:.4f} of the mass "
          f"(predicted finally {predicted['top'] / initial:.4f}), "
          f"bottom {end['cloud.escaped_mass.bottom'] / initial:.4f} ({predicted['bottom'] / initial:.4f}); "
          f"mean residence time {end['cloud.mean_residence_time']:.3f} s")

    # Figures.
    plot_cloud(cloud, cloud_result, snapshots, riser, riser_result, args.out / "cloud.png")
    plot_riser(riser, riser_result, predicted, args.out / "riser.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
