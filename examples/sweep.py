#!/usr/bin/env python3
"""Terminal velocity and 99 % settling time of a sphere over diameter x density x fluid, on Dask distributed.

Every case is a particle released at rest in a fluid at rest, under Schiller-Naumann drag, gravity and
buoyancy (the FMU's `gravity.enabled` and `buoyancy.enabled` are switched on where the FMU declares them).
Per case the sweep records the terminal velocity v_t (the FMU's velocity at the stop time; negative =
settling, positive = rising) and the 99 % settling time t99, the time until |v - v_t| < 1 % of |v_t|.

The default grid, 71 diameters (1 um ... 5 mm) x 71 particle densities (100 ... 20000 kg/m3) x 2 fluids
(air and water at 20 C), is 10 082 cases; neutrally buoyant cases (rho_p = rho_f, no settling) are left out.

Stop time and communication grid, from the Stokes relaxation time tau = rho_p d^2 / (18 mu_f):
    The Schiller-Naumann drag is never weaker than Stokes drag, k(v) >= 6 pi mu_f r, so a particle released
    at rest approaches v_t monotonically and at least as fast as in the Stokes regime:
    |v(t) - v_t| <= |v_t| exp(-t/tau). Hence t99 <= tau ln 100 = 4.61 tau for every case, and at
    t = 25 tau the velocity is within exp(-25) = 1.4e-11 of v_t (21 tau would give 1e-9). Each case is run
    on a geometric communication grid t_k = 1e-4 tau * 1.05^k up to 5 tau (222 steps; the first point is
    below the lower bound t99 >= 0.99 v_t/g' of any case up to Re ~ 1e6, since v <= g' t), then in one
    communication step to the stop time 25 tau (the FMU's adaptive integrator takes what it needs). So no
    case is truncated; the column `settled` says that the crossing was found inside the grid, past its
    first interval, and `residual` = |dv/dt(stop)| tau / |v_t| (an FMU output derivative) bounds what is
    left of the approach at the stop time. t99 is interpolated between the two grid points around the
    crossing, linearly in log |v - v_t| (the approach is exponential near the end): within 5e-6 relative of
    the t99 of a grid about 25 times finer (growth 1.002), and = tau ln 100 to 6e-6 in the Stokes regime.

Distribution, as fmpy's `parameter_variation.py` example does it: the cases are cut into partitions, each
partition is one task that instantiates the FMU once and runs its cases one after the other with
fmi2Reset in between, and returns plain tuples of floats. The FMU is extracted once per worker (a worker
plugin carries the .fmu's bytes, so remote workers need no shared file system) and removed afterwards.

    python examples/sweep.py                                  # full sweep on a LocalCluster (one worker per core)
    python examples/sweep.py --workers 2 --diameters 10 --densities 10
    python examples/sweep.py --scheduler tcp://127.0.0.1:8786 # a running scheduler (dask scheduler / dask worker)
    python examples/sweep.py --workers 0                      # in this process, without Dask (the reference)

Writes <out>/sweep.csv (one row per case, numbers as the shortest repr that reads back exactly) and
<out>/sweep.png (|v_t| and t99 over diameter x density, one column per fluid, log axes). Prints the wall
time and the cases per second. Workers of a remote scheduler need fmpy and numpy.
"""

from __future__ import annotations

import csv
import hashlib
import math
import os
import pathlib
import shutil
import sys
import tempfile
import time

import numpy as np
from distributed.diagnostics.plugin import WorkerPlugin

from common import REPO, arguments, pyplot, save_figure, write_rows

DEFAULT_FMU = REPO / "target" / "fmu" / "ParticleDrag.fmu"

#: Fluids at 20 C: name -> (density [kg/m3], dynamic viscosity [Pa.s]).
FLUIDS = {"air": (1.2, 1.8e-5), "water": (998.2, 1.002e-3)}
#: Settled when |v - v_t| < SETTLED * |v_t|.
SETTLED = 0.01
#: The communication grid, in units of tau: geometric from FIRST_TAU by GROWTH up to WINDOW_TAU, then STOP_TAU.
FIRST_TAU = 1e-4
GROWTH = 1.05
WINDOW_TAU = 5.0
STOP_TAU = 25.0

#: A case: (case, fluid, diameter [m], particle density [kg/m3], fluid density [kg/m3], viscosity [Pa.s]).
CASE_COLUMNS = ("case", "fluid", "diameter_m", "particle_density_kg_m3", "fluid_density_kg_m3", "viscosity_Pa_s")
#: A result: the case, then what the FMU gave.
RESULT_COLUMNS = CASE_COLUMNS + (
    "tau_s",
    "stop_time_s",
    "v_terminal_m_s",
    "reynolds_terminal",
    "t99_s",
    "t99_over_tau",
    "residual",
    "settled",
)


# ---------------------------------------------------------------------------------------------
# The cases


def make_cases(
    n_diameters: int = 71,
    n_densities: int = 71,
    fluids: list[str] | None = None,
    diameters: tuple[float, float] = (1e-6, 5e-3),
    densities: tuple[float, float] = (100.0, 20000.0),
) -> list[tuple]:
    """The full factorial grid (log-spaced diameters and densities) as plain tuples, numbered from 0.

    Neutrally buoyant cases (rho_p within 1e-9 of rho_f) have no terminal velocity and are left out.
    """
    cases = []
    for fluid in fluids or list(FLUIDS):
        rho_f, mu = FLUIDS[fluid]
        for d in np.geomspace(*diameters, n_diameters):
            for rho_p in np.geomspace(*densities, n_densities):
                if abs(rho_p - rho_f) <= 1e-9 * rho_f:
                    continue
                cases.append((len(cases), fluid, float(d), float(rho_p), rho_f, mu))
    return cases


def partitions(cases: list[tuple], size: int) -> list[list[tuple]]:
    """Consecutive slices of at most `size` cases."""
    return [cases[i : i + size] for i in range(0, len(cases), size)]


# ---------------------------------------------------------------------------------------------
# One partition on one FMU instance (runs on a worker)


def settling_time(times: list[float], velocities: list[float], v_terminal: float) -> tuple[float, bool]:
    """First time with |v - v_t| < SETTLED |v_t|, interpolated linearly in log |v - v_t| between the grid
    points around it; (nan, False) if the grid does not bracket it past its first interval."""
    limit = SETTLED * abs(v_terminal)
    previous_t, previous_d = times[0], abs(velocities[0] - v_terminal)
    for k in range(1, len(times)):
        d = abs(velocities[k] - v_terminal)
        if d < limit:
            if k == 1 or d == 0.0:
                return float(times[k]), False
            fraction = math.log(previous_d / limit) / math.log(previous_d / d)
            return previous_t + fraction * (times[k] - previous_t), True
        previous_t, previous_d = times[k], d
    return math.nan, False


def simulate_partition(cases: list[tuple], fmu_args: dict, vrs: dict, plugin: str | None = None) -> list[tuple]:
    """Runs `cases` on one FMU instance (fmi2Reset between cases) and returns one tuple per case
    (RESULT_COLUMNS). The extracted FMU is `fmu_args["unzipDirectory"]`, or that of the worker `plugin`."""
    from fmpy.fmi2 import FMU2Slave

    if plugin is not None:
        from distributed import get_worker

        fmu_args = dict(fmu_args, unzipDirectory=get_worker().plugins[plugin].unzipdir)
    fmu = FMU2Slave(instanceName="sweep", **fmu_args)
    fmu.instantiate()
    real = [vrs[n] for n in ("particle.radius", "particle.density", "fluid.density", "fluid.viscosity")]
    zero = [vrs[n] for n in vrs if n.startswith(("fluid.velocity.", "particle.initial_velocity."))]
    switches = [vrs[n] for n in ("gravity.enabled", "buoyancy.enabled") if n in vrs]
    velocity, reynolds = vrs["particle.velocity.z"], vrs["particle.reynolds"]
    results = []
    try:
        for n, (case, fluid, d, rho_p, rho_f, mu) in enumerate(cases):
            if n:
                fmu.reset()
            tau = rho_p * d * d / (18.0 * mu)
            stop = STOP_TAU * tau
            fmu.setupExperiment(startTime=0.0, stopTime=stop)
            fmu.setReal(real, [d / 2.0, rho_p, rho_f, mu])
            fmu.setReal(zero, [0.0] * len(zero))
            if switches:
                fmu.setBoolean(switches, [True] * len(switches))
            fmu.enterInitializationMode()
            fmu.exitInitializationMode()
            times, velocities = [0.0], [0.0]
            t, next_t = 0.0, FIRST_TAU * tau
            while next_t < WINDOW_TAU * tau:
                fmu.doStep(currentCommunicationPoint=t, communicationStepSize=next_t - t)
                t = next_t
                times.append(t)
                velocities.append(fmu.getReal([velocity])[0])
                next_t = t * GROWTH
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=stop - t)
            v_terminal, re = fmu.getReal([velocity, reynolds])
            acceleration = fmu.getRealOutputDerivatives([velocity], [1])[0]
            t99, settled = settling_time(times, velocities, v_terminal)
            residual = abs(acceleration) * tau / abs(v_terminal)
            results.append(
                (case, fluid, d, rho_p, rho_f, mu, tau, stop, v_terminal, re, t99, t99 / tau, residual, settled)
            )
        fmu.terminate()
    finally:
        fmu.freeInstance()  # fmi2FreeInstance, then the shared library is unloaded
    return results


class ExtractedFMU(WorkerPlugin):
    """Worker plugin: extracts the FMU (shipped as bytes) once into the worker's directory when it is
    registered (or the worker starts), and removes it when it is unregistered (or the worker closes)."""

    idempotent = True

    def __init__(self, fmu_bytes: bytes, name: str):
        self.fmu_bytes = fmu_bytes
        self.name = name
        self.unzipdir = None

    def setup(self, worker) -> None:
        from fmpy import extract

        base = pathlib.Path(getattr(worker, "local_directory", None) or tempfile.gettempdir())
        directory = pathlib.Path(tempfile.mkdtemp(prefix=f"{self.name}-", dir=base))
        archive = directory / "model.fmu"
        archive.write_bytes(self.fmu_bytes)
        self.unzipdir = extract(str(archive), unzipdir=str(directory / "unzipped"))

    def teardown(self, worker) -> None:
        if self.unzipdir is not None:
            shutil.rmtree(pathlib.Path(self.unzipdir).parent, ignore_errors=True)
            self.unzipdir = None


# ---------------------------------------------------------------------------------------------
# The sweep


def _fmu_arguments(fmu: pathlib.Path) -> tuple[dict, dict]:
    from fmpy import read_model_description

    md = read_model_description(str(fmu))
    fmu_args = {"guid": md.guid, "modelIdentifier": md.coSimulation.modelIdentifier}
    return fmu_args, {v.name: v.valueReference for v in md.modelVariables}


def run_sweep(cases: list[tuple], fmu: pathlib.Path = DEFAULT_FMU, client=None, partition_size: int = 100,
              show_progress: bool = True, timeout: float | None = None) -> list[tuple]:
    """Runs every case and returns the results (RESULT_COLUMNS) in case order.

    With a dask.distributed `client`: one task per partition, the FMU extracted once per worker. Without one:
    the same partitions, one after the other, in this process (the FMU extracted once here). `timeout` [s]
    bounds the wait for the distributed results.
    """
    fmu = pathlib.Path(fmu)
    fmu_args, vrs = _fmu_arguments(fmu)
    parts = partitions(cases, partition_size)
    if client is None:
        from fmpy import extract

        unzipdir = extract(str(fmu))
        try:
            args = dict(fmu_args, unzipDirectory=unzipdir)
            chunks = [simulate_partition(part, args, vrs) for part in parts]
        finally:
            shutil.rmtree(unzipdir, ignore_errors=True)
    else:
        from distributed import progress, wait

        if __name__ != "__main__":
            # Imported as a module (e.g. by a test): the workers import the same file under the same name
            # (as __main__, a script's functions and classes travel by value).
            client.upload_file(__file__)
        data = fmu.read_bytes()
        name = f"sweep-fmu-{hashlib.sha256(data).hexdigest()[:16]}"
        client.register_plugin(ExtractedFMU(data, name), name=name)
        try:
            futures = client.map(simulate_partition, parts, fmu_args=fmu_args, vrs=vrs, plugin=name, pure=False)
            if show_progress:
                progress(futures)
                print(file=sys.stdout, flush=True)
            wait(futures, timeout=timeout)  # raises TimeoutError, e.g. when workers keep dying
            chunks = client.gather(futures)
            del futures
        finally:
            client.unregister_worker_plugin(name)  # its teardown removes the extracted FMU
    return sorted((row for chunk in chunks for row in chunk), key=lambda row: row[0])


def write_csv(results: list[tuple], path: pathlib.Path) -> pathlib.Path:
    """One row per case; floats as repr (the shortest decimal that reads back as the same double)."""
    return write_rows(path, RESULT_COLUMNS, results)


def read_csv(path: pathlib.Path) -> list[dict]:
    """The CSV back as dicts of floats (case: int, fluid: str, settled: bool)."""
    rows = []
    with path.open(newline="") as f:
        for raw in csv.DictReader(f):
            row = {k: float(v) for k, v in raw.items() if k not in ("case", "fluid", "settled")}
            row.update(case=int(raw["case"]), fluid=raw["fluid"], settled=raw["settled"] == "True")
            rows.append(row)
    return rows


# ---------------------------------------------------------------------------------------------
# The settling-velocity map


def _edges(centres: np.ndarray) -> np.ndarray:
    """Cell edges of log-spaced centres (geometric midpoints)."""
    if len(centres) == 1:
        return np.array([centres[0] / 1.2, centres[0] * 1.2])
    mid = np.sqrt(centres[1:] * centres[:-1])
    return np.concatenate(([centres[0] ** 2 / mid[0]], mid, [centres[-1] ** 2 / mid[-1]]))


def plot(results: list[tuple], path: pathlib.Path) -> pathlib.Path:
    """|v_t| (top) and t99 (bottom) over diameter x particle density, one column per fluid, log axes, with the
    terminal Reynolds numbers 1 and 1000 (Stokes / Newton regime) and rho_p = rho_f (below it: rising)."""
    plt = pyplot()
    from matplotlib.colors import LogNorm

    col = {name: i for i, name in enumerate(RESULT_COLUMNS)}
    fluids = list(dict.fromkeys(row[col["fluid"]] for row in results))
    speed = np.array([abs(r[col["v_terminal_m_s"]]) for r in results])
    t99 = np.array([r[col["t99_s"]] for r in results])
    norms = (LogNorm(speed[speed > 0].min(), speed.max()), LogNorm(np.nanmin(t99), np.nanmax(t99)))
    fig, axes = plt.subplots(2, len(fluids), figsize=(5.2 * len(fluids), 8.4), squeeze=False, sharex=True,
                             sharey=True, layout="constrained")
    for j, fluid in enumerate(fluids):
        rows = [r for r in results if r[col["fluid"]] == fluid]
        d = np.unique([r[col["diameter_m"]] for r in rows])
        rho = np.unique([r[col["particle_density_kg_m3"]] for r in rows])
        maps = {key: np.full((len(rho), len(d)), np.nan) for key in ("v", "t99", "re")}
        for r in rows:
            i, k = np.searchsorted(rho, r[col["particle_density_kg_m3"]]), np.searchsorted(d, r[col["diameter_m"]])
            maps["v"][i, k] = abs(r[col["v_terminal_m_s"]])
            maps["t99"][i, k] = r[col["t99_s"]]
            maps["re"][i, k] = r[col["reynolds_terminal"]]
        rho_f, mu = rows[0][col["fluid_density_kg_m3"]], rows[0][col["viscosity_Pa_s"]]
        labels = (("v", r"$|v_t|$, terminal velocity [m/s]"), ("t99", r"$t_{99}$, 99 % settling time [s]"))
        for i, (key, label) in enumerate(labels):
            ax = axes[i, j]
            mesh = ax.pcolormesh(_edges(d) * 1e6, _edges(rho), maps[key], norm=norms[i], cmap="viridis")
            if len(d) > 1 and len(rho) > 1:
                contours = ax.contour(d * 1e6, rho, np.log10(maps["re"]), levels=[0.0, 3.0], colors="white",
                                      linewidths=0.9)
                ax.clabel(contours, fmt={0.0: "Re = 1", 3.0: "Re = 1000"}, fontsize=8)
            if rho[0] < rho_f < rho[-1]:
                ax.axhline(rho_f, color="orange", linestyle="--", linewidth=0.9)
                ax.text(d[0] * 1e6 * 1.1, rho_f * 0.85, r"$\rho_p = \rho_f$: rises below", color="orange",
                        fontsize=8, va="top")
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_title(rf"{fluid} ($\rho_f$ = {rho_f:g} kg/m$^3$, $\mu_f$ = {mu:g} Pa s)", fontsize=10)
            if i == 1:
                ax.set_xlabel(r"diameter [$\mu$m]")
            if j == 0:
                ax.set_ylabel(r"particle density $\rho_p$ [kg/m$^3$]")
            if j == len(fluids) - 1:
                fig.colorbar(mesh, ax=axes[i, :], label=label)
    fig.suptitle(f"Settling-velocity map: a sphere released at rest, Schiller-Naumann drag, gravity and buoyancy "
                 f"({len(results)} cases)", fontsize=11)
    path.parent.mkdir(parents=True, exist_ok=True)
    save_figure(fig, path, dpi=110)
    return path


# ---------------------------------------------------------------------------------------------
# Command line


def main(argv: list[str] | None = None) -> None:
    parser = arguments(__doc__, out=REPO / "out" / "sweep", fmu=DEFAULT_FMU)
    parser.add_argument("--scheduler", default=None, help="address of a running scheduler, e.g. tcp://host:8786")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                        help="LocalCluster worker processes (1 thread each; default: %(default)s); 0 = no Dask")
    parser.add_argument("--diameters", type=int, default=71, help="number of diameters (default: %(default)s)")
    parser.add_argument("--densities", type=int, default=71, help="number of densities (default: %(default)s)")
    parser.add_argument("--fluids", default=",".join(FLUIDS), help=f"of {', '.join(FLUIDS)} (default: %(default)s)")
    parser.add_argument("--partition-size", type=int, default=100, help="cases per task (default: %(default)s)")
    parser.add_argument("--no-plot", action="store_true", help="write the CSV only")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = parser.parse_args(argv)

    cases = make_cases(args.diameters, args.densities, args.fluids.split(","))
    print(f"{len(cases)} cases ({args.diameters} diameters x {args.densities} densities x {args.fluids}), "
          f"{args.partition_size} per partition, FMU {args.fmu}")
    if args.scheduler is None and args.workers == 0:
        where = "this process (no Dask)"
        start = time.perf_counter()
        results = run_sweep(cases, args.fmu, None, args.partition_size)
        wall = time.perf_counter() - start
    else:
        from distributed import Client, LocalCluster

        if args.scheduler is not None:
            cluster, client = None, Client(args.scheduler)
            where = f"scheduler {args.scheduler} ({len(client.scheduler_info()['workers'])} workers)"
        else:
            cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                                   host="127.0.0.1", dashboard_address=None)
            client = Client(cluster)
            where = f"LocalCluster, {args.workers} worker processes x 1 thread"
        try:
            start = time.perf_counter()
            results = run_sweep(cases, args.fmu, client, args.partition_size, not args.no_progress)
            wall = time.perf_counter() - start
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    table = write_csv(results, args.out / "sweep.csv")
    unsettled = sum(1 for row in results if not row[-1])
    print(f"{where}: {len(results)} cases in {wall:.2f} s wall = {len(results) / wall:.0f} cases/s")
    print(f"wrote {table}; settled inside the grid: {len(results) - unsettled} of {len(results)}, "
          f"largest residual at the stop time {max(row[-2] for row in results):.2g}")
    if not args.no_plot:
        print(f"wrote {plot(results, args.out / 'sweep.png')}")


if __name__ == "__main__":
    main()
