#!/usr/bin/env python3
"""A riser's gas and a particle cloud, coupled both ways: two FMUs under two masters.

    python examples/coupled_riser.py [--out out/coupled_riser] [--quick] [--cloud-fmu FMU] [--gas-fmu FMU]

The gas: ``RiserGas.fmu`` (pythonfmu, examples/gas_plant/riser_gas.py; built by
examples/gas_plant/build.py into target/fmu/), one momentum balance of the gas in a 10 m riser of
0.1 m diameter with a fan curve and wall friction,

    M dU/dt = A dp0 (1 - Q|Q|/Q_max^2) - A f (L/D) rho_g U|U|/2 + F_p,     M = rho_g A L,  Q = A U.

The particles: ``CoupledRiserCloud.fmu``, the scene examples/scenes/coupled-riser.toml (100 parcels
of 100 um sand, Schiller-Naumann drag, gravity, buoyancy, loading 10; built with ``cargo xtask scene``).
At t = 0 the gas is at its no-load operating point and the grains rise at their terminal slip below it;
then the gas feels their weight. The gas velocity U feeds the cloud's ``fluid.velocity.z``; the cloud's
``cloud.force_on_fluid.z`` (F_p) and ``cloud.force_coefficient`` (C = -dF_p/dU at frozen particle
velocities) feed the gas.

The masters, both Jacobi (both FMUs step over [t_n, t_n + h] with the inputs of t_n held; then every
output is read, then every input set), with the same calls in the same order:

1. an fmpy loop over two ``FMU2Slave`` instances (``Plant.run``);
2. libcosim (libcosimpy) on the system structure examples/gas_plant/OspSystemStructure.xml, whose
   fixed-step algorithm is this Jacobi scheme (a copy with the run's FMU paths and values is written
   next to the results).

The coupling (RiserGas parameter ``coupling``): explicit holds F_p over the step; semi-implicit
takes F_p(U) = F_n - C (U - U_n) inside the gas's step, the drag's stiff dependence on the gas
velocity integrated exactly. With the particles frozen, explicit coupling multiplies a gas velocity
error by 1 - h C/M per step: unstable once h C/M > 2 (with the Jacobi lag of the force, from about 1.1
here: ``linear_spectral_radius``), and C/M = loading (1 + alpha)/tau_k (tau_k = m/k, the relaxation
time at the slip, alpha = dln k/dln|w|) is 200 per second at a loading of 10.

What it computes (each a CSV in --out; tables.md has them as Markdown, coupled_riser.png as plots):

* ``masters.csv``: the fmpy loop and libcosim at loading 10, semi-implicit, h = 10 ms: U, particle
  velocity, F_p and C over 1 s from both;
* ``loading.csv``: the steady gas velocity over the solids loading 0...10 (solids mass / gas mass in
  the riser, set through ``cloud.parcel_size``), against the steady momentum balance
  A dp_fan(A U) - F_wall(U) = W (brentq), W = N m_p g (1 - rho_g/rho_p): with every grain at its
  terminal slip the drag on it carries its weight less buoyancy, so the force on the gas is -W
  whatever U and whatever the drag law;
* ``convergence.csv``: the largest and the time-averaged error in U(t), and the largest in the
  particle velocity, against a reference with a 32 times smaller step than the smallest (16 with
  --quick), both couplings, h from 80 ms down, and the observed order;
* ``methods.csv``: coupling step x the cloud's ``solver.method`` against the same errors and the
  wall time (total, and the cloud FMU's doStep alone; the fastest of 3 runs);
* ``stability.csv``: explicit vs semi-implicit at loading 10 with h from tau/32 to tau (tau = the
  Stokes relaxation time, 82 ms): h C/M, the linear theory's spectral radius, and what the run did
  (converged, oscillating, diverged).

Every run prints a progress line. --quick runs a small subset (what tests/python/test_gas_plant.py
checks) in about 10 s once both FMUs are built.
"""

from __future__ import annotations

import dataclasses
import importlib.util
import math
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import time
import tomllib
import xml.etree.ElementTree as ET

import numpy as np

from common import FMU_DIR, REPO, arguments, print_written, pyplot, save_figure, write_rows

SCENE_FILE = REPO / "examples" / "scenes" / "coupled-riser.toml"
SYSTEM_FILE = REPO / "examples" / "gas_plant" / "OspSystemStructure.xml"
DEFAULT_OUT = pathlib.Path("out") / "coupled_riser"
OSP_NS = "http://opensimulationplatform.com/MSMI/OSPSystemStructure"
G = 9.80665

EXPLICIT, SEMI_IMPLICIT = 1, 2
COUPLINGS = {"explicit": EXPLICIT, "semi-implicit": SEMI_IMPLICIT}
#: solver.method items (docs/integrators.md); read from the model description where it declares them.
METHOD_ITEMS = {"exponential_rosenbrock": 1, "exponential_euler": 2, "velocity_verlet": 3, "explicit_euler": 4,
                "rk4": 5, "dopri5": 6, "exponential_rosenbrock_43": 7}
#: A run whose gas speed leaves [-DIVERGED, DIVERGED] x the no-load speed has diverged.
DIVERGED = 10.0


# ---------------------------------------------------------------------------------------------
# The plant's parameters and the hand balance


@dataclasses.dataclass(frozen=True)
class Riser:
    """RiserGas's parameters (its start values; the example changes none of them)."""

    length: float = 10.0
    diameter: float = 0.1
    gas_density: float = 1.2
    friction_factor: float = 0.02
    dp0: float = 3000.0
    q_max: float = 0.25 * math.pi * 0.1**2 * 12.0

    @property
    def area(self) -> float:
        return 0.25 * math.pi * self.diameter**2

    @property
    def gas_mass(self) -> float:
        return self.gas_density * self.area * self.length

    def gas_force(self, u: float) -> float:
        """A dp_fan(A U) - F_wall(U) [N]."""
        q = self.area * u / self.q_max
        fan = self.area * self.dp0 * (1.0 - q * abs(q))
        wall = self.area * self.friction_factor * self.length / self.diameter * 0.5 * self.gas_density * u * abs(u)
        return fan - wall

    def steady_velocity(self, weight: float = 0.0) -> float:
        """The root of A dp_fan(A U) - F_wall(U) = weight on (0, U(free delivery)] (brentq)."""
        from scipy.optimize import brentq

        return brentq(lambda u: self.gas_force(u) - weight, 0.0, self.q_max / self.area, xtol=1e-14, rtol=1e-15)


@dataclasses.dataclass(frozen=True)
class Cloud:
    """The scene's cloud (read from the TOML file): monodisperse, so one grain mass and one tau."""

    count: int
    parcel_size: float
    radius: float
    density: float
    fluid_density: float
    fluid_viscosity: float

    @classmethod
    def from_scene(cls, path: pathlib.Path = SCENE_FILE) -> Cloud:
        data = tomllib.loads(path.read_text())
        c, f = data["cloud"], data.get("fluid", {})
        return cls(int(c["count"]), float(c.get("parcel_size", 1.0)), float(c["radius"]), float(c["density"]),
                   float(f.get("density", 1.2)), float(f.get("viscosity", 1.8e-5)))

    @property
    def grain_mass(self) -> float:
        return self.density * 4.0 / 3.0 * math.pi * self.radius**3

    @property
    def tau(self) -> float:
        """The Stokes relaxation time rho_p (2r)^2 / (18 mu) [s]."""
        return self.density * (2.0 * self.radius) ** 2 / (18.0 * self.fluid_viscosity)

    def parcel_size_for(self, loading: float, gas_mass: float) -> float:
        return loading * gas_mass / (self.count * self.grain_mass)

    def weight(self, parcel_size: float) -> float:
        """W = N m_p g (1 - rho_f/rho_p) [N]: the solids' weight less buoyancy."""
        return self.count * parcel_size * self.grain_mass * G * (1.0 - self.fluid_density / self.density)


# ---------------------------------------------------------------------------------------------
# Building the FMUs


def build_gas_fmu(out_dir: pathlib.Path = FMU_DIR) -> pathlib.Path:
    """examples/gas_plant/build.py's ``build_fmu``: ``RiserGas.fmu`` by pythonfmu, into `out_dir`."""
    spec = importlib.util.spec_from_file_location("gas_plant_build", REPO / "examples" / "gas_plant" / "build.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.build_fmu(out_dir)


def build_cloud_fmu(scene: pathlib.Path = SCENE_FILE) -> pathlib.Path:
    """``cargo xtask scene <scene>``; returns the FMU it wrote."""
    return build_cloud_fmus([scene])[0]


def build_cloud_fmus(scenes: list[pathlib.Path]) -> list[pathlib.Path]:
    """``cargo xtask scene <scenes>`` (the venv first on PATH, one build job); returns the FMUs it wrote."""
    env = dict(os.environ, CARGO_BUILD_JOBS=os.environ.get("CARGO_BUILD_JOBS", "1"))
    venv_bin = REPO / ".venv" / "bin"
    if venv_bin.is_dir():
        env["PATH"] = f"{venv_bin}{os.pathsep}{env.get('PATH', '')}"
    done = subprocess.run(["cargo", "xtask", "scene", *map(str, scenes)], cwd=REPO, env=env, capture_output=True,
                          text=True)
    # Each scene's main FMU (the ARM Linux one, <Name>-aarch64.fmu, is written beside it).
    written = [line.removeprefix("wrote ").strip() for line in done.stdout.splitlines()
               if line.startswith("wrote ") and not line.strip().endswith("-aarch64.fmu")]
    if done.returncode != 0 or len(written) != len(scenes):
        raise RuntimeError(f"cargo xtask scene failed (exit {done.returncode}):\n{done.stdout}{done.stderr}")
    return [pathlib.Path(w) for w in written]


# ---------------------------------------------------------------------------------------------
# The fmpy master


class Fmu:
    """One extracted FMU: its model description, value references and solver.method items."""

    def __init__(self, path: pathlib.Path, workdir: pathlib.Path):
        from fmpy import extract, read_model_description

        self.path = pathlib.Path(path)
        self.md = read_model_description(str(path))
        self.name = self.md.coSimulation.modelIdentifier
        self.unzipdir = extract(str(path), unzipdir=str(workdir / self.name))
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.vr = {n: v.valueReference for n, v in self.vars.items()}
        method = self.vars.get("solver.method")
        items = getattr(getattr(method, "declaredType", None), "items", None) if method else None
        self.methods = {i.name: int(i.value) for i in items} if items else dict(METHOD_ITEMS)

    def instance(self, name: str):
        from fmpy.fmi2 import FMU2Slave

        slave = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzipdir, modelIdentifier=self.name,
                          instanceName=name)
        slave.instantiate()
        return slave

    def set_start(self, slave, values: dict) -> None:
        for name, value in values.items():
            t = self.vars[name].type
            if t == "Real":
                slave.setReal([self.vr[name]], [float(value)])
            elif t == "Boolean":
                slave.setBoolean([self.vr[name]], [bool(value)])
            else:  # Integer and Enumeration
                slave.setInteger([self.vr[name]], [int(value)])


@dataclasses.dataclass
class Run:
    """One coupled run: values at t_0 ... t_N (shorter if it diverged)."""

    step: float
    time: np.ndarray
    gas_velocity: np.ndarray
    particle_velocity: np.ndarray
    force: np.ndarray
    coefficient: np.ndarray
    wall: float
    cloud_wall: float
    diverged: str = ""


@dataclasses.dataclass
class Plant:
    """The two extracted FMUs, the riser and the cloud they simulate."""

    gas: Fmu
    cloud: Fmu
    riser: Riser
    scene: Cloud
    #: loading -> a cloud FMU built from the scene with that parcel size (only where the cloud FMU has no
    #: parameter cloud.parcel_size; see `prepare_loadings`)
    variants: dict = dataclasses.field(default_factory=dict)

    @property
    def u0(self) -> float:
        """The no-load operating point: where the gas starts."""
        return self.riser.steady_velocity()

    @property
    def loading(self) -> float:
        """The scene's own loading (solids / gas mass in the riser)."""
        return self.scene.count * self.scene.parcel_size * self.scene.grain_mass / self.riser.gas_mass

    def prepare_loadings(self, loadings, workdir: pathlib.Path) -> None:
        """Where the cloud FMU cannot take the parcel size as a start value, builds one scene FMU per loading
        (the scene with its parcel size and model name changed), in one ``cargo xtask scene`` call."""
        if "cloud.parcel_size" in self.cloud.vars:
            return
        wanted = [x for x in loadings if x > 0.0 and not math.isclose(x, self.loading, rel_tol=1e-9)]
        if not wanted:
            return
        text = SCENE_FILE.read_text()
        files = []
        for i, loading in enumerate(wanted):
            size = self.scene.parcel_size_for(loading, self.riser.gas_mass)
            variant = re.sub(r'(?m)^name\s*=\s*"[^"]*"', f'name = "{self.cloud.name}Loading{i}"', text, count=1)
            variant = re.sub(r"(?m)^parcel_size\s*=\s*[^#\n]*", f"parcel_size = {size!r}  ", variant, count=1)
            path = workdir / f"loading{i}.toml"
            path.write_text(variant)
            files.append(path)
        print(f"  {self.cloud.name} has no parameter cloud.parcel_size: building {len(files)} scene variants",
              flush=True)
        for loading, fmu in zip(wanted, build_cloud_fmus(files), strict=True):
            self.variants[loading] = Fmu(fmu, workdir)

    def cloud_case(self, loading: float | None, method: str | None) -> tuple[Fmu, dict]:
        """The cloud FMU and its start values for `loading` (None: the scene's) and `method` (None: the scene's)."""
        cloud, values = self.cloud, {}
        if loading is not None and not math.isclose(loading, self.loading, rel_tol=1e-9):
            if "cloud.parcel_size" in self.cloud.vars:
                values["cloud.parcel_size"] = self.scene.parcel_size_for(loading, self.riser.gas_mass)
            else:
                cloud = self.variants[loading]
        if method is not None:
            values["solver.method"] = cloud.methods[method]
        return cloud, values

    def run(self, step: float, stop: float, coupling: int = SEMI_IMPLICIT, loading: float | None = None,
            method: str | None = None, gas_only: bool = False) -> Run:
        """The Jacobi master loop (the libcosim fixed-step algorithm's order) from t = 0 to `stop`."""
        from fmpy.fmi1 import FMICallException

        n = round(stop / step)
        cloud_fmu, cloud_values = (None, {}) if gas_only else self.cloud_case(loading, method)
        gv, cv = self.gas.vr, (cloud_fmu or self.cloud).vr
        gas = self.gas.instance("gas")
        cloud = None if gas_only else cloud_fmu.instance("cloud")
        rows = np.full((n + 1, 4), np.nan)
        diverged, cloud_wall = "", 0.0
        out_gas = [gv["velocity"]]
        out_cloud = [cv["cloud.mean_velocity.z"], cv["cloud.force_on_fluid.z"], cv["cloud.force_coefficient"]]
        limit = DIVERGED * self.u0
        t, who = 0.0, "gas"
        start = time.perf_counter()
        try:
            gas.setupExperiment(startTime=0.0)
            self.gas.set_start(gas, {"initial_velocity": self.u0 if not gas_only else 0.0, "coupling": coupling})
            gas.enterInitializationMode()
            if cloud is not None:
                cloud.setupExperiment(startTime=0.0)
                cloud_fmu.set_start(cloud, cloud_values)
                cloud.enterInitializationMode()
                # The initial transfer, as libcosim's: outputs in initialization mode to the inputs.
                cloud.setReal([cv["fluid.velocity.z"]], gas.getReal(out_gas))
                gas.setReal([gv["force_on_fluid"], gv["force_coefficient"]], cloud.getReal(out_cloud)[1:])
                cloud.exitInitializationMode()
            gas.exitInitializationMode()
            u = gas.getReal(out_gas)
            p = cloud.getReal(out_cloud) if cloud is not None else [0.0, 0.0, 0.0]
            rows[0] = u + p
            for k in range(n):
                t = k * step
                who = "gas"
                gas.doStep(currentCommunicationPoint=t, communicationStepSize=step)
                if cloud is not None:
                    who = "cloud"
                    tick = time.perf_counter()
                    cloud.doStep(currentCommunicationPoint=t, communicationStepSize=step)
                    cloud_wall += time.perf_counter() - tick
                # Every output first, then every input (outputs computed with the inputs of the step).
                u = gas.getReal(out_gas)
                if cloud is not None:
                    p = cloud.getReal(out_cloud)
                    cloud.setReal([cv["fluid.velocity.z"]], u)
                    gas.setReal([gv["force_on_fluid"], gv["force_coefficient"]], p[1:])
                rows[k + 1] = u + p
                if not abs(u[0]) <= limit:
                    diverged = f"|U| > {DIVERGED:g} U0 at t = {t + step:.4g} s"
                    break
        except FMICallException as e:
            status = {1: "fmi2Warning", 2: "fmi2Discard", 3: "fmi2Error", 4: "fmi2Fatal"}.get(e.status, e.status)
            diverged = f"the {who} FMU refused the step to t = {t + step:.4g} s ({status})"
        finally:
            wall = time.perf_counter() - start
            for slave in (gas, cloud):
                if slave is not None:
                    try:
                        slave.terminate()
                    except Exception:  # noqa: BLE001 - an FMU in the error state may refuse
                        pass
                    slave.freeInstance()
        last = n if not diverged else int(np.max(np.nonzero(~np.isnan(rows[:, 0]))[0]))
        rows = rows[: last + 1]
        return Run(step, np.arange(last + 1) * step, rows[:, 0], rows[:, 1], rows[:, 2], rows[:, 3], wall,
                   cloud_wall, diverged)


# ---------------------------------------------------------------------------------------------
# The libcosim master


def write_system(path: pathlib.Path, gas_fmu: pathlib.Path, cloud_fmu: pathlib.Path, step: float, u0: float,
                 coupling: int, parcel_size: float | None = None) -> pathlib.Path:
    """examples/gas_plant/OspSystemStructure.xml with the run's FMU paths (relative to `path`), step and values."""
    ET.register_namespace("", OSP_NS)
    tree = ET.parse(SYSTEM_FILE)
    root = tree.getroot()
    ns = {"o": OSP_NS}
    root.find("o:BaseStepSize", ns).text = repr(step)
    for sim in root.iterfind("o:Simulators/o:Simulator", ns):
        fmu = gas_fmu if sim.get("name") == "gas" else cloud_fmu
        sim.set("source", os.path.relpath(fmu.resolve(), path.parent.resolve()))
        values = sim.find("o:InitialValues", ns)
        if values is None:
            values = ET.SubElement(sim, f"{{{OSP_NS}}}InitialValues")
        wanted = ({"initial_velocity": ("Real", repr(u0)), "coupling": ("Integer", str(coupling))}
                  if sim.get("name") == "gas" else
                  ({"cloud.parcel_size": ("Real", repr(parcel_size))} if parcel_size is not None else {}))
        for v in list(values):
            if v.get("variable") in wanted:
                values.remove(v)
        for name, (kind, text) in wanted.items():
            v = ET.SubElement(values, f"{{{OSP_NS}}}InitialValue", variable=name)
            ET.SubElement(v, f"{{{OSP_NS}}}{kind}", value=text)
    ET.indent(tree, space="    ")
    tree.write(path, encoding="utf-8", xml_declaration=True)
    return path


@dataclasses.dataclass
class Cosim:
    """libcosim running a system structure of a ``gas`` and a ``cloud`` simulator, with a last-value observer."""

    execution: object
    observer: object
    #: simulator name -> (slave index, variable name -> value reference)
    slaves: dict
    step: float

    @staticmethod
    def load(system: pathlib.Path) -> Cosim:
        from libcosimpy.CosimExecution import CosimExecution
        from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
        from libcosimpy.CosimObserver import CosimObserver

        log_output_level(CosimLogLevel.ERROR)
        execution = CosimExecution.from_osp_config_file(str(system))
        slaves = {}
        for name in ("gas", "cloud"):
            index = execution.slave_index_from_instance_name(name)
            slaves[name] = (index, {v.name.decode(): v.reference for v in execution.slave_variables(index)})
        observer = CosimObserver.create_last_value()
        assert execution.add_observer(observer=observer)
        step = float(ET.parse(system).getroot().find(f"{{{OSP_NS}}}BaseStepSize").text)
        return Cosim(execution, observer, slaves, step)

    def advance(self, k: int) -> None:
        """Step `k` (from 0), or an error saying which failed."""
        if not self.execution.step():
            raise RuntimeError(f"libcosim: step {k + 1} failed")

    def read(self, simulator: str, names: list[str]) -> list[float]:
        """The last values of `names` of `simulator`."""
        index, refs = self.slaves[simulator]
        return self.observer.last_real_values(index, [refs[n] for n in names])


def run_libcosim(system: pathlib.Path, steps: int) -> np.ndarray:
    """libcosim on the system structure: rows (t, U, v_p, F_p, C) after each of `steps` steps."""
    cosim = Cosim.load(system)
    rows = []
    for k in range(steps):
        cosim.advance(k)
        u = cosim.read("gas", ["velocity"])
        p = cosim.read("cloud", ["cloud.mean_velocity.z", "cloud.force_on_fluid.z", "cloud.force_coefficient"])
        rows.append([(k + 1) * cosim.step] + u + p)
    return np.array(rows)


# ---------------------------------------------------------------------------------------------
# The studies


def error_against(run: Run, ref: Run) -> tuple[float, float, float]:
    """(largest |U - U_ref|, time average of |U - U_ref|, largest |v_p - v_p,ref|) over the run's communication
    points, which lie on the reference's grid; infinite for a run that diverged."""
    ratio = round(run.step / ref.step)
    assert abs(ratio * ref.step - run.step) < 1e-9 * run.step, (run.step, ref.step)
    idx = np.arange(len(run.time)) * ratio
    if run.diverged or idx[-1] >= len(ref.time):
        return math.inf, math.inf, math.inf
    eu = np.abs(run.gas_velocity - ref.gas_velocity[idx])
    return float(np.max(eu)), float(np.mean(eu[1:])), float(np.max(np.abs(run.particle_velocity -
                                                                           ref.particle_velocity[idx])))


def linear_spectral_radius(h: float, c: float, m_gas: float, m_solids: float, damping: float, coupling: int) -> float:
    """Spectral radius of one Jacobi step of the linearised coupled system, the stability prediction.

    Perturbations of the steady state: the particle velocity v (slip relaxing at the rate C/m_s along the slip,
    exactly over the step, the gas velocity U_n held), the force on the gas F = C (v - U) as the cloud reports
    it after its step (with the U it held), and the gas velocity U under the fan and wall's damping D = -dG/dU
    and the force: explicit U_{n+1} = U_n + h (F_n - D U_n)/M; semi-implicit the exact solution of
    M dU/dt = F_n - C (U - U_n) - D U over the step (what RiserGas integrates). Stable when < 1.
    """
    decay = math.exp(-h * c / m_solids)

    def step(x):
        v, u, f = x
        v_next = u + (v - u) * decay
        if coupling == EXPLICIT:
            u_next = u + h * (f - damping * u) / m_gas
        else:
            target = (f + c * u) / (c + damping)
            u_next = target + (u - target) * math.exp(-h * (c + damping) / m_gas)
        return np.array([v_next, u_next, c * (v_next - u)])

    jacobian = np.column_stack([step(e) for e in np.eye(3)])
    return float(np.max(np.abs(np.linalg.eigvals(jacobian))))


def classify(run: Run, u_steady: float) -> tuple[str, float]:
    """("diverged" | "oscillating" | "converged", |U - U_ss| at the end): oscillating = the last quarter's
    swing of U exceeds 1 % of U_ss."""
    if run.diverged:
        return "diverged", math.inf
    tail = run.gas_velocity[-max(len(run.gas_velocity) // 4, 2):]
    swing = float(np.max(tail) - np.min(tail))
    end = abs(float(run.gas_velocity[-1]) - u_steady)
    return ("oscillating" if swing > 0.01 * u_steady else "converged"), end


def progress(done: int, total: int, what: str) -> None:
    print(f"  [{done:3d}/{total}] {what}", flush=True)


@dataclasses.dataclass
class Settings:
    """What a run of the example covers (full or --quick)."""

    loadings: list[float]
    loading_step: float
    loading_stop: float
    steps: list[float]
    stop: float
    refinement: int
    method_steps: list[float]
    methods: list[str]
    tau_fractions: list[int]
    stability_stop: float
    master_step: float
    master_stop: float
    #: runs of each cell of the method table (the wall times are the fastest: the machine may be shared)
    repeats: int = 1

    @classmethod
    def full(cls) -> Settings:
        return cls(loadings=[0.0, 0.5, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10], loading_step=0.01, loading_stop=8.0,
                   steps=[0.08, 0.04, 0.02, 0.01, 0.005, 0.0025, 0.00125, 0.000625], stop=0.8, refinement=32,
                   method_steps=[0.04, 0.01, 0.0025],
                   methods=list(METHOD_ITEMS),
                   tau_fractions=[32, 16, 12, 10, 8, 4, 2, 1], stability_stop=4.0, master_step=0.01, master_stop=1.0,
                   repeats=3)

    @classmethod
    def quick(cls) -> Settings:
        return cls(loadings=[0.0, 5.0, 10.0], loading_step=0.02, loading_stop=8.0,
                   steps=[0.005, 0.0025, 0.00125, 0.000625], stop=0.4, refinement=16, method_steps=[0.01],
                   methods=["exponential_rosenbrock", "exponential_euler", "velocity_verlet"],
                   tau_fractions=[32, 1], stability_stop=4.0, master_step=0.01, master_stop=0.5)


def study(plant: Plant, settings: Settings, out: pathlib.Path, workdir: pathlib.Path) -> dict:
    """Runs every study, writes its CSV files; returns what the plot and the summary need."""
    riser, scene = plant.riser, plant.scene
    u0, m_gas, tau, loading = plant.u0, riser.gas_mass, scene.tau, plant.loading
    results: dict = {"u0": u0, "tau": tau, "gas_mass": m_gas, "loading": loading, "stop": settings.stop}

    # (1, 2) the two masters, at the scene's own loading
    print(f"== fmpy loop vs libcosim: loading {loading:.6g}, semi-implicit, h = {settings.master_step:g} s",
          flush=True)
    fm = plant.run(settings.master_step, settings.master_stop, SEMI_IMPLICIT)
    system = write_system(out / "OspSystemStructure.xml", plant.gas.path, plant.cloud.path, settings.master_step, u0,
                          SEMI_IMPLICIT)
    tick = time.perf_counter()
    lc = run_libcosim(system, len(fm.time) - 1)
    lc_wall = time.perf_counter() - tick
    ours = np.column_stack([fm.gas_velocity, fm.particle_velocity, fm.force, fm.coefficient])[1:]
    difference = float(np.max(np.abs(ours - lc[:, 1:]) / np.maximum(np.abs(ours), 1e-300)))
    write_rows(out / "masters.csv", ["time_s", "U_fmpy", "v_p_fmpy", "F_p_fmpy", "C_fmpy", "U_libcosim",
                                     "v_p_libcosim", "F_p_libcosim", "C_libcosim"],
               [[float(t), *map(float, a), *map(float, b)] for t, a, b in zip(lc[:, 0], ours, lc[:, 1:], strict=True)])
    results["masters"] = (fm, lc, difference)
    print(f"  {len(lc)} steps: fmpy loop {fm.wall:.3f} s, libcosim {lc_wall:.3f} s; largest relative difference "
          f"{difference:.2e}")

    # (3) loading sweep
    print(f"== steady gas velocity over the loading ({len(settings.loadings)} loadings, h = "
          f"{settings.loading_step:g} s to t = {settings.loading_stop:g} s)", flush=True)
    plant.prepare_loadings(settings.loadings, workdir)
    rows = []
    for i, x in enumerate(settings.loadings):
        r = plant.run(settings.loading_step, settings.loading_stop, SEMI_IMPLICIT, x, gas_only=x == 0.0)
        weight = scene.weight(scene.parcel_size_for(x, m_gas))
        balance = riser.steady_velocity(weight)
        u_end, v_end = float(r.gas_velocity[-1]), float(r.particle_velocity[-1]) if x else math.nan
        rows.append([x, weight, u_end, balance, (u_end - balance) / balance, v_end, float(-r.force[-1]),
                     float(abs(r.gas_velocity[-1] - r.gas_velocity[-2]) / settings.loading_step)])
        progress(i + 1, len(settings.loadings), f"loading {x:4g}: U = {u_end:.9g} m/s, balance {balance:.9g} m/s "
                 f"({rows[-1][4]:+.1e}); -F_p = {rows[-1][6]:.6g} N, W = {weight:.6g} N")
    write_rows(out / "loading.csv", ["loading", "weight_N", "U_cosim_m_s", "U_balance_m_s", "relative_difference",
                                     "v_particles_m_s", "minus_F_p_N", "final_dU_dt_m_s2"], rows)
    results["loadings"] = rows

    # (4) convergence in the communication step, both couplings
    h_ref = settings.steps[-1] / settings.refinement
    print(f"== convergence: loading {loading:.6g}, h = {settings.steps[0]:g} ... {settings.steps[-1]:g} s, "
          f"reference h = {h_ref:.3g} s, to t = {settings.stop:g} s", flush=True)
    refs, conv = {}, []
    total, done = 2 * (len(settings.steps) + 1), 0
    for cname, coupling in COUPLINGS.items():
        refs[cname] = plant.run(h_ref, settings.stop, coupling)
        done += 1
        progress(done, total, f"{cname} reference, h = {h_ref:.3g} s ({refs[cname].wall:.2f} s wall)")
    ref = refs["semi-implicit"]
    between = error_against(refs["explicit"], ref)
    results["reference"], results["reference_difference"] = ref, between
    print(f"  the two references differ by {between[0]:.2e} m/s (U) and {between[2]:.2e} m/s (v_p)")
    for cname, coupling in COUPLINGS.items():
        previous = None
        for h in settings.steps:
            r = plant.run(h, settings.stop, coupling)
            e_max, e_mean, e_p = error_against(r, ref)
            # The observed order between two runs that both follow the solution (errors below 1 m/s, 10 % of U).
            order = math.log2(previous / e_mean) if previous is not None and max(previous, e_mean) < 1.0 else math.nan
            conv.append([cname, h, h / tau, e_max, e_mean, e_p, order, r.wall, r.diverged])
            previous = e_mean
            done += 1
            progress(done, total, f"{cname} h = {h:g} s: U error max {e_max:.3e}, mean {e_mean:.3e} m/s"
                     + (f" (order {order:.2f})" if math.isfinite(order) else "") + f"; v_p error max {e_p:.3e} m/s"
                     + (f"; {r.diverged}" if r.diverged else ""))
    write_rows(out / "convergence.csv", ["coupling", "step_s", "step_over_tau", "max_error_U_m_s",
                                         "mean_error_U_m_s", "max_error_v_p_m_s", "observed_order_mean", "wall_s",
                                         "diverged"], conv)
    results["convergence"] = conv

    # (5) coupling step x solver.method
    print(f"== coupling step x solver.method ({len(settings.method_steps)} x {len(settings.methods)}, "
          f"semi-implicit; error against the reference above; fastest of {settings.repeats} runs)", flush=True)
    table = []
    total, done = len(settings.method_steps) * len(settings.methods), 0
    for h in settings.method_steps:
        for method in settings.methods:
            runs = [plant.run(h, settings.stop, SEMI_IMPLICIT, method=method) for _ in range(settings.repeats)]
            r = min(runs, key=lambda x: x.wall)
            r.cloud_wall = min(x.cloud_wall for x in runs)
            e_max, e_mean, e_p = error_against(r, ref)
            per_step = 1e6 * r.cloud_wall / (len(r.time) - 1)
            table.append([h, method, e_max, e_mean, e_p, r.wall, r.cloud_wall, per_step, r.diverged])
            done += 1
            progress(done, total, f"h = {h:g} s, {method}: U error max {e_max:.3e}, mean {e_mean:.3e}; v_p error "
                     f"max {e_p:.3e}; wall {r.wall:.3f} s (cloud doStep {per_step:.1f} us/step)")
    write_rows(out / "methods.csv", ["step_s", "method", "max_error_U_m_s", "mean_error_U_m_s", "max_error_v_p_m_s",
                                     "wall_s", "cloud_dostep_s", "cloud_us_per_step", "diverged"], table)
    results["methods"] = table

    # (6) explicit vs semi-implicit at the scene's loading, steps up to tau
    u_ss = riser.steady_velocity(scene.weight(scene.parcel_size))
    damping = -(riser.gas_force(u_ss * (1 + 1e-6)) - riser.gas_force(u_ss * (1 - 1e-6))) / (2e-6 * u_ss)
    print(f"== stability: loading {loading:.6g}, h = tau/{max(settings.tau_fractions)} ... tau "
          f"(tau = {tau * 1e3:.1f} ms), to t = {settings.stability_stop:g} s; steady U = {u_ss:.6g} m/s", flush=True)
    stab, series = [], {}
    total, done = 2 * len(settings.tau_fractions), 0
    for cname, coupling in COUPLINGS.items():
        for frac in settings.tau_fractions:
            h = tau / frac
            r = plant.run(h, settings.stability_stop, coupling)
            status, end = classify(r, u_ss)
            c0 = float(r.coefficient[0])
            number = h * c0 / m_gas
            rho = linear_spectral_radius(h, c0, m_gas, loading * m_gas, damping, coupling)
            peak = float(np.nanmax(np.abs(r.gas_velocity)))
            stab.append([cname, frac, h, number, status, end, peak, r.diverged, rho])
            series[(cname, frac)] = r
            done += 1
            progress(done, total, f"{cname} h = tau/{frac} = {h * 1e3:.3g} ms (h C/M = {number:.3g}, linear "
                     f"theory: spectral radius {rho:.3g}): {status}, "
                     f"|U - U_ss| at the end {end:.2e} m/s, max |U| {peak:.3g} m/s"
                     + (f" ({r.diverged})" if r.diverged else ""))
    # Where the linear theory's explicit coupling turns unstable (C at the initial slip, as the runs have it).
    from scipy.optimize import brentq

    c0 = float(series[("explicit", settings.tau_fractions[0])].coefficient[0])
    limit = brentq(lambda x: linear_spectral_radius(x * m_gas / c0, c0, m_gas, loading * m_gas, damping, EXPLICIT)
                   - 1.0, 0.05, 2.0, xtol=1e-6)
    results["explicit_limit"] = (limit, limit * m_gas / c0, c0)
    print(f"  linear theory: explicit coupling unstable from h C/M = {limit:.3f} (h = {limit * m_gas / c0 * 1e3:.2f} "
          f"ms = tau/{tau * c0 / (limit * m_gas):.1f}; C = {c0:.4g} kg/s, C/M = {c0 / m_gas:.4g} 1/s)")
    write_rows(out / "stability.csv", ["coupling", "tau_over_step", "step_s", "h_C_over_M", "status",
                                       "end_error_m_s", "max_abs_U_m_s", "diverged", "linear_spectral_radius"], stab)
    results["stability"] = (stab, series, u_ss)
    return results


# ---------------------------------------------------------------------------------------------
# Plot and main


def plot(results: dict, path: pathlib.Path) -> pathlib.Path:
    plt = pyplot()
    from matplotlib.lines import Line2D
    from matplotlib.ticker import NullFormatter

    fig, axes = plt.subplots(2, 3, figsize=(16, 9.5), constrained_layout=True)
    u0, tau, loading = results["u0"], results["tau"], results["loading"]
    colors = {"explicit": "tab:red", "semi-implicit": "tab:green"}

    ax = axes[0, 0]
    fm, lc, difference = results["masters"]
    ax.plot(fm.time, fm.gas_velocity, color="tab:blue", label="gas U, fmpy loop")
    ax.plot(fm.time, fm.particle_velocity, color="tab:brown", label="particles, fmpy loop")
    every = max(len(lc) // 25, 1)
    ax.plot(lc[::every, 0], lc[::every, 1], "o", ms=4, mfc="none", color="tab:blue", label="gas U, libcosim")
    ax.plot(lc[::every, 0], lc[::every, 2], "s", ms=4, mfc="none", color="tab:brown", label="particles, libcosim")
    ax.set(xlabel="t [s]", ylabel="velocity [m/s]",
           title=f"(a) Loading {loading:.3g}, semi-implicit, h = {fm.step * 1e3:g} ms\n"
                 f"fmpy loop vs libcosim: largest relative difference {difference:.1e}")
    ax.legend(fontsize=8)

    ax = axes[0, 1]
    rows = np.array([r[:5] for r in results["loadings"]], dtype=float)
    per_loading = rows[-1, 1] / rows[-1, 0] if rows[-1, 0] else 0.0
    fine = np.linspace(0.0, rows[-1, 0], 200)
    riser = Riser()
    ax.plot(fine, [riser.steady_velocity(per_loading * x) for x in fine], color="k", lw=1,
            label="hand balance: A dp_fan(A U) - F_wall(U) = W")
    ax.plot(rows[:, 0], rows[:, 2], "o", color="tab:blue", label="co-simulation at its steady state")
    ax.set(xlabel="solids loading (solids mass / gas mass in the riser)", ylabel="steady gas velocity U [m/s]",
           title=f"(b) The gas slows as the loading rises\nlargest |relative difference| "
                 f"{np.max(np.abs(rows[:, 4])):.1e}")
    ax.legend(fontsize=8)

    ax = axes[0, 2]
    conv = results["convergence"]
    for cname, color in colors.items():
        pts = [(r[1], r[4]) for r in conv if r[0] == cname and math.isfinite(r[4])]
        if pts:
            ax.loglog(*zip(*pts, strict=True), "o-", color=color, label=f"{cname}: mean |U - U_ref|")
        pts = [(r[1], r[3]) for r in conv if r[0] == cname and math.isfinite(r[3])]
        if pts:
            ax.loglog(*zip(*pts, strict=True), "^--", ms=4, lw=1, color=color, label=f"{cname}: max |U - U_ref|")
        for h in [r[1] for r in conv if r[0] == cname and not math.isfinite(r[3])]:
            ax.axvline(h, color=color, ls=":", lw=1.5)
    hs = np.array([r[1] for r in conv if r[0] == "semi-implicit"])
    es = np.array([r[4] for r in conv if r[0] == "semi-implicit"])
    ax.loglog(hs, es[-1] * hs / hs[-1], "k:", lw=1, label="order 1")
    ax.axvline(tau, color="gray", lw=1)
    ax.annotate("tau", (tau, 0.02), xycoords=("data", "axes fraction"), color="gray", ha="right")
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set(xlabel="communication step h [s]", ylabel="error in U [m/s]",
           title="(c) Convergence in the communication step\n(red dotted lines: explicit diverged)")
    ax.legend(fontsize=8)

    stab, series, u_ss = results["stability"]
    fracs = sorted({r[1] for r in stab})
    unstable = [f for f in fracs if any(r[1] == f and r[0] == "explicit" and r[4] != "converged" for r in stab)]
    middle = max(unstable) if unstable and max(unstable) != 1 else fracs[-1]
    ref = results["reference"]
    for ax, frac, letter in zip(axes[1, :2], [middle, 1], "de", strict=True):
        for cname, color in colors.items():
            r = series.get((cname, frac))
            if r is None:
                continue
            status = next(s[4] for s in stab if s[0] == cname and s[1] == frac)
            ax.plot(r.time, r.gas_velocity, ".-", ms=3, lw=1, color=color, label=f"{cname}: {status}")
        ax.axhline(u_ss, color="k", lw=1, ls="--", label="steady balance")
        ax.plot(ref.time, ref.gas_velocity, color="gray", lw=1.5, label="reference (tiny step)")
        number = next(s[3] for s in stab if s[0] == "explicit" and s[1] == frac)
        ax.set(xlabel="t [s]", ylabel="gas velocity U [m/s]", ylim=(-0.5 * u0, 2.0 * u0), xlim=(0.0, 2.0),
               title=f"({letter}) Loading {loading:.3g}, h = tau/{frac} = {tau / frac * 1e3:.3g} ms "
                     f"(h C/M = {number:.3g})")
        ax.legend(fontsize=8, loc="lower right")

    ax = axes[1, 2]
    table = results["methods"]
    steps = sorted({r[0] for r in table}, reverse=True)
    markers = dict(zip(steps, "osD^v", strict=False))
    for method in dict.fromkeys(r[1] for r in table):
        pts = sorted((r[5], r[3], r[0]) for r in table if r[1] == method and math.isfinite(r[3]))
        if not pts:
            continue
        line, = ax.loglog([p[0] for p in pts], [p[1] for p in pts], "-", lw=1, label=method)
        for w, e, h in pts:
            ax.plot(w, e, markers[h], color=line.get_color())
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.yaxis.set_minor_formatter(NullFormatter())
    ax.set(xlabel="wall time of the coupled run [s]", ylabel="mean |U - U_ref| [m/s]",
           title="(f) Coupling step x solver.method, semi-implicit")
    # One legend row per method (its colour) and one per communication step (its marker).
    handles, labels = ax.get_legend_handles_labels()
    for h in steps:
        handles.append(Line2D([], [], ls="none", marker=markers[h], color="gray"))
        labels.append(f"h = {h * 1e3:g} ms")
    ax.legend(handles, labels, fontsize=7)

    fig.suptitle("A riser's gas (RiserGas, pythonfmu) coupled both ways with a particle cloud (CoupledRiserCloud)")
    save_figure(fig, path, dpi=100)
    return path


def write_tables(results: dict, path: pathlib.Path) -> pathlib.Path:
    """The tables of docs/workflows.md (Markdown) from this run's results, with the machine and the date."""
    import platform

    fm, lc, difference = results["masters"]
    cores = os.cpu_count()
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else math.nan
    lines = [f"Measured {time.strftime('%Y-%m-%d')} on {platform.machine()} ({cores} cores, load {load:.1f}), "
             f"Python {platform.python_version()}.", ""]
    lines += [f"fmpy loop vs libcosim ({len(lc)} steps of {fm.step * 1e3:g} ms, loading {results['loading']:.3g}, "
              f"semi-implicit): largest relative difference {difference:.1e}.", ""]
    lines += ["| loading | W [N] | steady U, co-simulation [m/s] | steady U, hand balance [m/s] | "
              "relative difference |", "|---|---|---|---|---|"]
    for r in results["loadings"]:
        lines.append(f"| {r[0]:g} | {r[1]:.4f} | {r[2]:.8f} | {r[3]:.8f} | {r[4]:+.1e} |")
    ref, between = results["reference"], results["reference_difference"]
    lines += ["", f"Convergence: reference h = {ref.step * 1e6:.3g} µs (semi-implicit); the explicit reference differs "
              f"from it by {between[0]:.1e} m/s in U and {between[2]:.1e} m/s in v_p."]
    lines += ["", "| coupling | h [ms] | h/tau | max \\|U - U_ref\\| [m/s] | mean \\|U - U_ref\\| [m/s] | order | "
              "max \\|v_p - v_p,ref\\| [m/s] |", "|---|---|---|---|---|---|---|"]
    for r in results["convergence"]:
        if r[8]:
            lines.append(f"| {r[0]} | {r[1] * 1e3:g} | {r[2]:.3g} | diverged | | | |")
        else:
            order = f"{r[6]:.2f}" if math.isfinite(r[6]) else ""
            lines.append(f"| {r[0]} | {r[1] * 1e3:g} | {r[2]:.3g} | {r[3]:.2e} | {r[4]:.2e} | {order} | {r[5]:.2e} |")
    steps = sorted({r[0] for r in results["methods"]}, reverse=True)
    stop = results["stop"]
    lines += ["", "| solver.method | " + " | ".join(f"h = {h * 1e3:g} ms: mean \\|U error\\| [m/s], wall [s] for "
                                                     f"{stop:g} s (cloud doStep [µs/step])" for h in steps) + " |",
              "|---|" + "---|" * len(steps)]
    for method in dict.fromkeys(r[1] for r in results["methods"]):
        cells = []
        for h in steps:
            r = next(x for x in results["methods"] if x[0] == h and x[1] == method)
            cells.append("diverged" if r[8] else f"{r[3]:.2e}, {r[5]:.3f} ({r[7]:.1f})")
        lines.append(f"| `{method}` | " + " | ".join(cells) + " |")
    stab = results["stability"][0]
    lines += ["", "| h | h [ms] | h C/M | explicit: linear theory | explicit: co-simulation | semi-implicit: linear "
              "theory | semi-implicit: co-simulation |", "|---|---|---|---|---|---|---|"]
    for frac in sorted({r[1] for r in stab}, reverse=True):
        e = next(r for r in stab if r[0] == "explicit" and r[1] == frac)
        i = next(r for r in stab if r[0] == "semi-implicit" and r[1] == frac)

        def cell(r):
            if r[4] == "diverged":
                return "diverged: " + r[7].replace("|", "\\|")
            return f"{r[4]}: \\|U - U_ss\\| = {r[5]:.1e} m/s at the end, max \\|U\\| = {r[6]:.3g} m/s"

        name = "tau" if frac == 1 else f"tau/{frac}"
        lines.append(f"| {name} | {e[2] * 1e3:.3g} | {e[3]:.3g} | {e[8]:.3f} | {cell(e)} | {i[8]:.3f} | {cell(i)} |")
    limit, h_limit, c0 = results["explicit_limit"]
    lines += ["", f"C = {c0:.4g} kg/s, C/M = {c0 / results['gas_mass']:.4g} 1/s at the start; linear theory: the "
              f"explicit coupling is unstable from h C/M = {limit:.3f} (h = {h_limit * 1e3:.2f} ms = "
              f"tau/{results['tau'] / h_limit:.1f})."]
    path.write_text("\n".join(lines) + "\n")
    return path


def main(argv=None) -> int:
    parser = arguments(__doc__, out=DEFAULT_OUT)
    parser.add_argument("--quick", action="store_true", help="a small subset (the test's), a few seconds")
    parser.add_argument("--cloud-fmu", type=pathlib.Path, default=None,
                        help="the cloud FMU (default: build examples/scenes/coupled-riser.toml with cargo xtask scene)")
    parser.add_argument("--gas-fmu", type=pathlib.Path, default=None,
                        help="the gas FMU (default: build examples/gas_plant/riser_gas.py with pythonfmu)")
    args = parser.parse_args(argv)

    if args.gas_fmu is None:
        args.gas_fmu = build_gas_fmu()
        print(f"built {args.gas_fmu} (pythonfmu)")
    if args.cloud_fmu is None:
        args.cloud_fmu = build_cloud_fmu()
        print(f"built {args.cloud_fmu} (cargo xtask scene {SCENE_FILE.relative_to(REPO)})")
    args.out.mkdir(parents=True, exist_ok=True)
    settings = Settings.quick() if args.quick else Settings.full()

    with tempfile.TemporaryDirectory(prefix="coupled-riser-") as tmp:
        workdir = pathlib.Path(tmp)
        plant = Plant(Fmu(args.gas_fmu, workdir), Fmu(args.cloud_fmu, workdir), Riser(), Cloud.from_scene())
        print(f"riser: gas mass {plant.riser.gas_mass:.6g} kg, no-load operating point U0 = {plant.u0:.9g} m/s; "
              f"cloud: {plant.scene.count} parcels, grain mass {plant.scene.grain_mass:.5g} kg, "
              f"tau = {plant.scene.tau * 1e3:.2f} ms (Stokes)")
        start = time.perf_counter()
        results = study(plant, settings, args.out, workdir)
        wall = time.perf_counter() - start
        shutil.rmtree(workdir / plant.gas.name, ignore_errors=True)
    png = plot(results, args.out / "coupled_riser.png")
    tables = write_tables(results, args.out / "tables.md")
    print_written(args.out, "all studies", wall, args.out / "OspSystemStructure.xml", tables, png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
