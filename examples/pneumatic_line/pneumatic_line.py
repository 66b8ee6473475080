#!/usr/bin/env python3
"""A pneumatic line: a 1-D gas model of K cells and a cloud of K cells, coupled cell by cell (issue K).

    .venv/bin/python examples/pneumatic_line/pneumatic_line.py [--out out/pneumatic_line] [--quick]

The gas: ``PneumaticLine<K>.fmu`` (pythonfmu, examples/pneumatic_line/line_gas.py, built by
examples/pneumatic_line/build.py), the 10 m riser of examples/gas_plant/riser_gas.py (0.1 m diameter, a
fan at the bottom, wall friction) as K equal cells: one gas velocity U (incompressible gas, constant
cross-section), each cell's pressure drop from its own momentum balance with the solids' force on its gas.

The solids: ``PneumaticLineCloud.fmu``, the scene examples/scenes/pneumatic-line.toml (100 um sand of
2500 kg/m3 fed at rest at the bottom, 0.0625 kg/s in 512 parcels per second; gravity, buoyancy,
Schiller-Naumann drag; outflow at the top), its gas given per cell by ``[fluid.profile]`` with the same K
cells along z (scene variants with other K are written and built by this script).

The master is Jacobi, as libcosim's fixed-step algorithm: both FMUs step over [t_n, t_n + h] with the
inputs of t_n; then each cell's gas velocity ``velocity[k]`` goes to the cloud's ``fluid.velocity[k].z``
and the cloud's source of cell k goes to the gas's ``solids_force[k]`` (explicit coupling: held over
the next step). The source is one of:

* ``momentum_source`` (the default): ``cloud.momentum_source[k].z``, the momentum the parcels took from
  cell k's gas over the step, divided by the step; so the gas receives, one step later, exactly the
  impulse the solids took, and no momentum is made or lost in the exchange;
* ``force_on_fluid``: ``cloud.force_on_fluid[k].z``, the force at the step's end, held over the next
  step as if it had acted all along. The parcels fed during a step (at rest, so with the largest drag)
  weigh in it as if they had been there the whole step: the exchange makes momentum at a steady rate.

What it writes into --out (default out/pneumatic_line):

* ``steady.csv``: the last step of the K = 16, h = 1/128 s run with the momentum source: per cell its
  faces, parcel count, holdup, momentum source, force at the step's end and pressure drop;
* ``history.csv``: that run over time, and the same with the force at the step's end: U, the inlet
  pressure, the holdup, the solids' total source and the exchange's imbalance
  D(t) = sum over steps of (what the gas is handed - what the solids took) x h;
* ``masters.csv``: the same run from the fmpy loop here and from libcosim on
  examples/pneumatic_line/OspSystemStructure.xml (the K = 16 system; a copy with the run's FMU paths
  goes into --out): U, the inlet pressure and the source of cells 1 and 16;
* ``convergence.csv`` and ``tables.md``: the steady U and inlet pressure against K = 1 ... 64 (the
  reference K = 256) and against the communication step (the reference h = 1/512 s), with each source,
  and the imbalance's rate at steady state;
* ``pneumatic_line.png``: (a) U and the inlet pressure over time, (b) the holdup per metre along the
  riser, (c) the pressure along it, (d) the imbalance D(t) of each source.

``--quick`` (the test's): K = 1, 4 and 16, steps 1/64 and 1/128 s, over 5 s.
"""

from __future__ import annotations

import dataclasses
import importlib.util
import os
import pathlib
import re
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))  # common.py and coupled_riser.py, in examples/

from common import FMU_DIR, REPO, arguments, print_written, pyplot, save_figure, write_rows  # noqa: E402
from coupled_riser import OSP_NS, Cosim, Fmu, Riser, build_cloud_fmus  # noqa: E402

SCENE_FILE = REPO / "examples" / "scenes" / "pneumatic-line.toml"
SYSTEM_FILE = HERE / "OspSystemStructure.xml"
DEFAULT_OUT = pathlib.Path("out") / "pneumatic_line"
#: The scene file's number of cells (its variants for other K are written by `cloud_scene`).
SCENE_CELLS = 16
#: The main run's communication step [s]: a power of two, so that each step feeds whole parcels.
STEP = 1.0 / 128.0
SOURCES = ("momentum_source", "force_on_fluid")
EXPLICIT = 1


def _line_build():
    spec = importlib.util.spec_from_file_location("pneumatic_line_build", HERE / "build.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


# ---------------------------------------------------------------------------------------------
# The FMUs


def cloud_scene(cells: int, workdir: pathlib.Path) -> pathlib.Path:
    """The cloud scene of `cells` cells: the scene file itself for its own K, else a copy with
    ``cells`` and the model name changed."""
    if cells == SCENE_CELLS:
        return SCENE_FILE
    text = SCENE_FILE.read_text()
    text = re.sub(r'(?m)^name\s*=\s*"PneumaticLineCloud"', f'name = "PneumaticLineCloud{cells}"', text, count=1)
    text = re.sub(r"(?m)^cells\s*=\s*\d+", f"cells = {cells}", text, count=1)
    path = workdir / f"pneumatic-line-{cells}.toml"
    path.write_text(text)
    return path


@dataclasses.dataclass
class Line:
    """The gas and the cloud FMU of one number of cells, extracted."""

    cells: int
    gas: Fmu
    cloud: Fmu

    @property
    def links(self) -> list[tuple[str, str]]:
        """(gas output, cloud input) per cell: the gas velocity to the cloud."""
        return [(f"velocity[{k}]", f"fluid.velocity[{k}].z") for k in range(1, self.cells + 1)]

    def sources(self, source: str) -> list[tuple[str, str]]:
        """(cloud output, gas input) per cell: the solids' source to the gas."""
        return [(f"cloud.{source}[{k}].z", f"solids_force[{k}]") for k in range(1, self.cells + 1)]


def build_lines(cells: list[int], workdir: pathlib.Path) -> dict[int, Line]:
    """The gas FMU and the cloud FMU of each K in `cells` (pythonfmu; one ``cargo xtask scene`` call)."""
    build = _line_build()
    gas = {k: build.build_fmu(k, FMU_DIR) for k in cells}
    clouds = build_cloud_fmus([cloud_scene(k, workdir) for k in cells])
    return {k: Line(k, Fmu(gas[k], workdir), Fmu(cloud, workdir)) for k, cloud in zip(cells, clouds, strict=True)}


# ---------------------------------------------------------------------------------------------
# The fmpy master


@dataclasses.dataclass
class Run:
    """One coupled run, at t_0 ... t_N (row n after step n; row 0 after initialization)."""

    cells: int
    step: float
    source: str
    time: np.ndarray
    velocity: np.ndarray
    inlet_pressure: np.ndarray
    holdup: np.ndarray
    #: per cell: the cloud's momentum source, its force at the step's end, the gas's pressure drop,
    #: the parcel count, the holdup (rows as above, a column per cell)
    momentum_source: np.ndarray
    force_on_fluid: np.ndarray
    pressure_drop: np.ndarray
    count: np.ndarray
    cell_holdup: np.ndarray
    wall: float

    @property
    def handed(self) -> np.ndarray:
        """What the master hands the gas after each step (summed over the cells) [N]."""
        return (self.momentum_source if self.source == "momentum_source" else self.force_on_fluid).sum(axis=1)

    @property
    def imbalance(self) -> np.ndarray:
        """D(t_n) = sum over steps m <= n of (handed_m - taken_m) h [N s]: the momentum the exchange made
        (the source of step n, handed to the gas for step n + 1, counted as handed already)."""
        taken = self.momentum_source.sum(axis=1)
        return np.concatenate([[0.0], np.cumsum((self.handed[1:] - taken[1:]) * self.step)])


def run(line: Line, step: float, stop: float, source: str = "momentum_source") -> Run:
    """The Jacobi fmpy loop from 0 to `stop`, the gas started at its no-load operating point."""
    n = round(stop / step)
    k = line.cells
    gv, cv = line.gas.vr, line.cloud.vr
    gas, cloud = line.gas.instance("gas"), line.cloud.instance("cloud")
    to_cloud = [gv[g] for g, _ in line.links], [cv[c] for _, c in line.links]
    to_gas = [cv[c] for c, _ in line.sources(source)], [gv[g] for _, g in line.sources(source)]
    cells = range(1, k + 1)
    watched = [cv[f"cloud.{what}[{i}]{axis}"] for what, axis in (("momentum_source", ".z"), ("force_on_fluid", ".z"),
                                                                 ("holdup", "")) for i in cells]
    watched.append(cv["cloud.holdup"])
    counts = [cv[f"cloud.count[{i}]"] for i in cells]
    gas_out = [gv["velocity"], gv["inlet_pressure"]] + [gv[f"pressure_drop[{i}]"] for i in cells]
    rows = np.empty((n + 1, 2 + 4 * k + 1))
    count = np.empty((n + 1, k), dtype=np.int64)

    def record(row: int) -> None:
        rows[row, : 2 + k] = gas.getReal(gas_out)
        rows[row, 2 + k:] = cloud.getReal(watched)
        count[row] = cloud.getInteger(counts)

    start = time.perf_counter()
    try:
        for slave in (gas, cloud):
            slave.setupExperiment(startTime=0.0)
        line.gas.set_start(gas, {"initial_velocity": Riser().steady_velocity(), "coupling": EXPLICIT})
        gas.enterInitializationMode()
        cloud.enterInitializationMode()
        # The initial transfer, as libcosim's: the outputs in initialization mode to the inputs.
        cloud.setReal(to_cloud[1], gas.getReal(to_cloud[0]))
        gas.setReal(to_gas[1], cloud.getReal(to_gas[0]))
        cloud.exitInitializationMode()
        gas.exitInitializationMode()
        record(0)
        for i in range(n):
            t = i * step
            gas.doStep(currentCommunicationPoint=t, communicationStepSize=step)
            cloud.doStep(currentCommunicationPoint=t, communicationStepSize=step)
            # Every output first, then every input.
            velocity, handed = gas.getReal(to_cloud[0]), cloud.getReal(to_gas[0])
            cloud.setReal(to_cloud[1], velocity)
            gas.setReal(to_gas[1], handed)
            record(i + 1)
    finally:
        wall = time.perf_counter() - start
        for slave in (gas, cloud):
            slave.terminate()
            slave.freeInstance()
    at = 2 + k
    return Run(k, step, source, np.arange(n + 1) * step, rows[:, 0], rows[:, 1], rows[:, -1],
               rows[:, at: at + k], rows[:, at + k: at + 2 * k], rows[:, 2: 2 + k], count,
               rows[:, at + 2 * k: at + 3 * k], wall)


# ---------------------------------------------------------------------------------------------
# libcosim


def write_system(path: pathlib.Path, line: Line, step: float) -> pathlib.Path:
    """examples/pneumatic_line/OspSystemStructure.xml with the run's FMU paths (relative to `path`) and step."""
    ET.register_namespace("", OSP_NS)
    tree = ET.parse(SYSTEM_FILE)
    root = tree.getroot()
    ns = {"o": OSP_NS}
    root.find("o:BaseStepSize", ns).text = repr(step)
    for sim in root.iterfind("o:Simulators/o:Simulator", ns):
        fmu = line.gas.path if sim.get("name") == "gas" else line.cloud.path
        sim.set("source", os.path.relpath(fmu.resolve(), path.parent.resolve()))
    ET.indent(tree, space="    ")
    tree.write(path, encoding="utf-8", xml_declaration=True)
    return path


def run_libcosim(system: pathlib.Path, line: Line, steps: int) -> np.ndarray:
    """libcosim on the system structure: rows (t, U, inlet pressure, source of cell 1, source of cell K)."""
    cosim = Cosim.load(system)
    ends = ["cloud.momentum_source[1].z", f"cloud.momentum_source[{line.cells}].z"]
    rows = []
    for i in range(steps):
        cosim.advance(i)
        rows.append([(i + 1) * cosim.step] + cosim.read("gas", ["velocity", "inlet_pressure"])
                    + cosim.read("cloud", ends))
    return np.array(rows)


# ---------------------------------------------------------------------------------------------
# The studies


@dataclasses.dataclass
class Settings:
    """What a study runs: the cells, the steps and the simulated time."""

    cells: list[int]
    steps: list[float]
    stop: float

    @staticmethod
    def quick() -> Settings:
        return Settings([1, 4, 16], [1.0 / 64.0, 1.0 / 128.0], 5.0)

    @staticmethod
    def full() -> Settings:
        return Settings([1, 4, 16, 64, 256], [1.0 / 32.0, 1.0 / 64.0, 1.0 / 128.0, 1.0 / 256.0, 1.0 / 512.0], 8.0)


def steady_rate(r: Run) -> float:
    """The imbalance's growth over the last second [N s per s]."""
    last = r.time >= r.time[-1] - 1.0
    return float(np.polyfit(r.time[last], r.imbalance[last], 1)[0])


def study(lines: dict[int, Line], settings: Settings, out: pathlib.Path) -> dict:
    """Every run of the example; writes the CSV files, returns what the figure and tables need."""
    main = lines[SCENE_CELLS]
    results: dict = {"settings": settings}
    runs = {}
    for source in SOURCES:
        r = run(main, STEP, settings.stop, source)
        runs[source] = r
        print(f"  K = {SCENE_CELLS}, h = 1/{round(1 / STEP)} s, {source}: U = {r.velocity[-1]:.12g} m/s, inlet "
              f"pressure {r.inlet_pressure[-1]:.10g} Pa, holdup {r.holdup[-1]:.6g} kg, imbalance "
              f"{r.imbalance[-1]:.3e} N s ({r.wall:.1f} s)", flush=True)
    results["runs"] = runs
    main_run = runs["momentum_source"]
    faces = np.linspace(0.0, Riser().length, SCENE_CELLS + 1)
    write_rows(out / "steady.csv", ["cell", "z_low_m", "z_high_m", "count", "holdup_kg", "momentum_source_N",
                                    "force_on_fluid_N", "pressure_drop_Pa"],
               [(i + 1, faces[i], faces[i + 1], main_run.count[-1, i], main_run.cell_holdup[-1, i],
                 main_run.momentum_source[-1, i], main_run.force_on_fluid[-1, i], main_run.pressure_drop[-1, i])
                for i in range(SCENE_CELLS)])
    other = runs["force_on_fluid"]
    write_rows(out / "history.csv", ["time_s", "U_m_s", "inlet_pressure_Pa", "holdup_kg", "source_N", "imbalance_Ns",
                                     "U_force_m_s", "inlet_pressure_force_Pa", "handed_force_N",
                                     "imbalance_force_Ns"],
               zip(main_run.time, main_run.velocity, main_run.inlet_pressure, main_run.holdup,
                   main_run.momentum_source.sum(axis=1), main_run.imbalance, other.velocity, other.inlet_pressure,
                   other.handed, other.imbalance, strict=True))

    with tempfile.TemporaryDirectory(prefix="pneumatic-line-osp-") as tmp:
        system = write_system(pathlib.Path(tmp) / "OspSystemStructure.xml", main, STEP)
        start = time.perf_counter()
        lc = run_libcosim(system, main, len(main_run.time) - 1)
        lc_wall = time.perf_counter() - start
    write_system(out / "OspSystemStructure.xml", main, STEP)
    fm = np.column_stack([main_run.time[1:], main_run.velocity[1:], main_run.inlet_pressure[1:],
                          main_run.momentum_source[1:, 0], main_run.momentum_source[1:, -1]])
    difference = float(np.max(np.abs(fm[:, 1:] - lc[:, 1:]) / np.maximum(np.abs(fm[:, 1:]), 1e-300)))
    write_rows(out / "masters.csv", ["time_s", "U_fmpy", "inlet_pressure_fmpy", "source_1_fmpy",
                                     f"source_{SCENE_CELLS}_fmpy", "U_libcosim", "inlet_pressure_libcosim",
                                     "source_1_libcosim", f"source_{SCENE_CELLS}_libcosim"],
               (list(a) + list(b[1:]) for a, b in zip(fm, lc, strict=True)))
    print(f"  fmpy loop vs libcosim, {len(lc)} steps: largest relative difference {difference:.3g} "
          f"(fmpy {main_run.wall:.1f} s, libcosim {lc_wall:.1f} s)", flush=True)
    results["masters"] = difference

    # Each study's runs, then each run against the finest of its study and source over the coarser's
    # communication points (the steps are powers of two: every coarse point is a fine one).
    table = []
    for name, values in (("cells", settings.cells), ("step", settings.steps)):
        done = {}
        for value in values:
            k, h = (value, STEP) if name == "cells" else (SCENE_CELLS, value)
            for source in SOURCES:
                r = runs[source] if (k, h) == (SCENE_CELLS, STEP) else run(lines[k], h, settings.stop, source)
                done[value, source] = r
                print(f"  K = {k}, h = 1/{round(1 / h)} s, {source}: U = {r.velocity[-1]:.12g} m/s, inlet pressure "
                      f"{r.inlet_pressure[-1]:.10g} Pa ({r.wall:.1f} s)", flush=True)
        finest = max(values) if name == "cells" else min(values)
        for (_, source), r in done.items():
            ref = done[finest, source]
            every = round(r.step / ref.step)
            error = float(np.max(np.abs(r.velocity - ref.velocity[::every])))
            table.append((name, r.cells, r.step, source, r.velocity[-1], r.inlet_pressure[-1], error,
                          steady_rate(r), r.wall))
    write_rows(out / "convergence.csv", ["study", "cells", "step_s", "source", "U_m_s", "inlet_pressure_Pa",
                                         "largest_U_error_m_s", "imbalance_rate_N", "wall_s"], table)
    results["table"] = table
    return results


# ---------------------------------------------------------------------------------------------
# Output


def write_tables(results: dict, path: pathlib.Path) -> pathlib.Path:
    """tables.md: the convergence in K and in h, each run against the finest of its study and source."""
    table = results["table"]
    lines = []
    for name, label in (("cells", "K"), ("step", "h [s]")):
        rows = [r for r in table if r[0] == name]
        lines += [f"| {label} | source | steady U [m/s] | steady inlet pressure [Pa] | largest U error over the run "
                  "[m/s] | imbalance at steady state [N s/s] |", "|---|---|---|---|---|---|"]
        for r in rows:
            what = f"1/{round(1 / r[2])}" if name == "step" else str(r[1])
            lines.append(f"| {what} | `{r[3]}` | {r[4]:.12g} | {r[5]:.10g} | {r[6]:.3e} | {r[7]:+.3e} |")
        lines.append("")
    path.write_text("\n".join(lines))
    return path


def plot(results: dict, path: pathlib.Path) -> pathlib.Path:
    plt = pyplot()
    runs = results["runs"]
    main_run, other = runs["momentum_source"], runs["force_on_fluid"]
    fig, axes = plt.subplots(2, 2, figsize=(12, 8))
    ax = axes[0, 0]
    ax.plot(main_run.time, main_run.velocity, color="tab:blue", label="gas U")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("U [m/s]")
    twin = ax.twinx()
    twin.plot(main_run.time, main_run.inlet_pressure, color="tab:red", label="inlet pressure")
    twin.set_ylabel("inlet pressure [Pa]")
    ax.set_title("(a) gas velocity and fan pressure as the sand fills the riser")
    ax.legend(loc="center right")
    twin.legend(loc="lower right")

    faces = np.linspace(0.0, Riser().length, SCENE_CELLS + 1)
    width = faces[1] - faces[0]
    ax = axes[0, 1]
    ax.bar(faces[:-1], main_run.cell_holdup[-1] / width, width=width, align="edge", color="tab:brown",
           edgecolor="white")
    ax.set_xlabel("z [m] (inlet at 0)")
    ax.set_ylabel("holdup [kg/m]")
    ax.set_title(f"(b) sand holdup per cell at t = {main_run.time[-1]:g} s: denser where it accelerates")

    ax = axes[1, 0]
    pressure = np.concatenate([[0.0], np.cumsum(main_run.pressure_drop[-1][::-1])])[::-1]
    ax.plot(faces, pressure, "o-", color="tab:red", ms=3, label="with the sand")
    fan_only = main_run.inlet_pressure[0] * (1.0 - faces / faces[-1])
    ax.plot(faces, fan_only, "--", color="grey", label="gas alone, at the start")
    ax.set_xlabel("z [m]")
    ax.set_ylabel("pressure above the outlet's [Pa]")
    ax.set_title("(c) pressure along the riser, at the cell faces")
    ax.legend()

    ax = axes[1, 1]
    ax.plot(main_run.time, main_run.imbalance, color="tab:blue", label="momentum source (impulse over the step)")
    ax.plot(other.time, other.imbalance, color="tab:orange", label="force at the step's end")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("D(t) [N s]")
    ax.set_title(f"(d) momentum made by the exchange, h = 1/{round(1 / STEP)} s")
    ax.legend()
    fig.tight_layout()
    return save_figure(fig, path)


def main(argv=None) -> int:
    parser = arguments(__doc__, out=DEFAULT_OUT)
    parser.add_argument("--quick", action="store_true", help="a small subset (the test's)")
    args = parser.parse_args(argv)
    settings = Settings.quick() if args.quick else Settings.full()
    args.out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="pneumatic-line-") as tmp:
        workdir = pathlib.Path(tmp)
        start = time.perf_counter()
        lines = build_lines(settings.cells, workdir)
        print(f"built the gas and cloud FMUs of K = {settings.cells} ({time.perf_counter() - start:.1f} s)", flush=True)
        start = time.perf_counter()
        results = study(lines, settings, args.out)
        wall = time.perf_counter() - start
    tables = write_tables(results, args.out / "tables.md")
    png = plot(results, args.out / "pneumatic_line.png")
    print_written(args.out, "all runs", wall, args.out / "OspSystemStructure.xml", tables, png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
