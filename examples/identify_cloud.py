#!/usr/bin/env python3
"""Identify the median and spread of a log-normal cloud from a measured settling curve, driving the FMU.

    python examples/identify_cloud.py [--fmu target/fmu/SettlingColumn.fmu] [--out out] [--seed 1]
                                      [--noise 0.005] [--median 15e-6] [--gsd 1.5] [--guess 25e-6 1.25]
                                      [--times 2 600 40] [--quick]

The column (examples/scenes/settling-column.toml, built into SettlingColumn.fmu with ``cargo xtask
scene`` when the FMU is missing or was built from another version of the scene): glass beads (2500
kg/m3) settling through H = 10 cm of still water onto the pan of a sedimentation balance, under
Schiller-Naumann drag, gravity and buoyancy. The powder is the scene's cloud: 2000 size classes
whose radii are the log-normal quantiles (median, geometric standard deviation, truncated to 5-50 um)
of fixed seeded uniforms, so that each class's radius r_i is a smooth function of the two
parameters (common random numbers from one evaluation to the next).

The observable: the balance reading, the fraction of the mass below the column's floor (on the
pan) at time t. In a homogeneous suspension every class starts spread uniformly over the height,
and a bead's fall distance d_i(t) does not depend on where it starts (still, uniform water, dilute),
so the fraction of class i on the pan is min(1, d_i(t)/H) and

    W(t) = sum_i m_i min(1, d_i(t)/H) / sum_i m_i,     m_i ~ r_i^3

(Oden's sedimentation-balance equation, for a finite set of classes). The FMU provides d_i: every
parcel starts at the top of the column, and the per-parcel output particle[i].position.z gives
d_i = H - z_i. W is continuous in (median, spread) and piecewise smooth: r_i, d_i and m_i are
smooth, and min(1, .) only bends where a class has just settled completely. The FMU's own balance
output cloud.escaped_mass.bottom counts a point parcel at the instant it crosses the floor: at a
fixed time a staircase in the parameters (a jump where a class reaches the pan, and between the
jumps a slope that is not the curve's; here of the opposite sign), useless for a finite-difference
Jacobian. It is W's integrand at one start height: W is its mean over start heights (which
tests/python/test_identify_cloud.py checks), and the plot's scan shows both.

The "measurement": W at 40 times log-spaced from 2 s to 600 s for the true (median, spread), plus
independent Gaussian noise of 0.005 (0.5 % of the powder's mass; seeded). It comes from an
independent model, not from the FMU: the radii from this file's own implementation of the FMU's
seeded draw (splitmix64 uniforms, the truncated log-normal quantile through scipy.special), the
fall distances from the equations of python/particle_drag_reference (the terminal velocity by
brentq, the start-up transient integrated with DOP853 at rtol 1e-12).

The fit: scipy.optimize.least_squares over theta = (ln median, ln sigma), sigma = ln(geometric std)
the standard deviation of ln r (both positive by construction), residuals = FMU curve minus
measured curve, a forward-difference Jacobian with relative step 1e-6. Every evaluation runs the
same FMU instance: extracted once, instantiated once, and for each evaluation fmi2Reset,
fmi2SetupExperiment (tolerance 1e-9: at Re < 1 the default exponential Rosenbrock method is all
but exact, the FMU's curve is the reference's to 1e-15, so the integrator does not pollute the
Jacobian), cloud.radius.median and cloud.radius.geometric_std, initialization and 40 fmi2DoStep
calls ending on the measurement times.

The intervals: covariance(theta) = s^2 (J^T J)^-1 at the solution, s^2 = SSR / (n - 2); 95 %
intervals theta +- t(0.975, n - 2) sd, mapped back (median = e^theta_0, geometric std =
e^(e^theta_1)). The two are strongly anti-correlated: the curve sees the mass median most sharply,
median e^(3 sigma^2), and the spread through the curve's steepness.

Writes <out>/identify_cloud.csv (time, measured, fitted and initial-guess curves, residuals, and
the point parcels' pan fraction cloud.escaped_mass.bottom / mass at the fit),
<out>/identify_cloud_parameters.csv (true, guess, estimate, standard deviation of theta, 95 %
interval, correlation, residual sd, evaluations, wall time), <out>/identify_cloud_scan.csv (W and
the point parcels' pan fraction at the reading nearest W = 1/2, over the median within +-1 % of the
estimate: 41 more simulations of one doStep, on the same instance) and <out>/identify_cloud.png
(data and fit, residuals, the scan, the size distribution by mass), printing a line per FMU
simulation of the fit and the result. --quick measures at 20 times instead of 40 and scans 21
medians (half the cost).
"""

from __future__ import annotations

import dataclasses
import math
import os
import pathlib
import shutil
import subprocess
import sys
import time
import tomllib
import zipfile

import numpy as np

from common import FMU_DIR, REPO, arguments, print_estimates, pyplot, save_figure, write_rows

SCENE_FILE = REPO / "examples" / "scenes" / "settling-column.toml"
DEFAULT_FMU = FMU_DIR / "SettlingColumn.fmu"
PARAMETERS = ("cloud.radius.median", "cloud.radius.geometric_std")
TRUTH = (15e-6, 1.5)
GUESS = (25e-6, 1.25)


# ---------------------------------------------------------------------------------------------
# The FMU file


def build_fmu(scene: pathlib.Path = SCENE_FILE) -> pathlib.Path:
    """``cargo xtask scene <scene>`` (the venv first on PATH, one build job); returns the FMU written."""
    env = dict(os.environ, CARGO_BUILD_JOBS=os.environ.get("CARGO_BUILD_JOBS", "1"))
    venv_bin = REPO / ".venv" / "bin"
    if venv_bin.is_dir():
        env["PATH"] = f"{venv_bin}{os.pathsep}{env.get('PATH', '')}"
    done = subprocess.run(["cargo", "xtask", "scene", str(scene)], cwd=REPO, env=env, capture_output=True, text=True)
    # Each scene's main FMU (the ARM Linux one, <Name>-aarch64.fmu, is written beside it).
    written = [line.removeprefix("wrote ").strip() for line in done.stdout.splitlines()
               if line.startswith("wrote ") and not line.strip().endswith("-aarch64.fmu")]
    if done.returncode != 0 or len(written) != 1:
        raise RuntimeError(f"cargo xtask scene failed (exit {done.returncode}):\n{done.stdout}{done.stderr}")
    return pathlib.Path(written[0])


def scene_text(fmu: pathlib.Path | str) -> str:
    """The scene an FMU was built from (its resources/scene.toml)."""
    with zipfile.ZipFile(fmu) as z:
        return z.read("resources/scene.toml").decode("utf-8")


def default_fmu() -> pathlib.Path:
    """target/fmu/SettlingColumn.fmu, (re)built when missing or built from another scene text."""
    if DEFAULT_FMU.is_file() and scene_text(DEFAULT_FMU) == SCENE_FILE.read_text(encoding="utf-8"):
        return DEFAULT_FMU
    print(f"building {DEFAULT_FMU.name} from {SCENE_FILE.relative_to(REPO)} (cargo xtask scene) ...", flush=True)
    return build_fmu()


# ---------------------------------------------------------------------------------------------
# The column, as the scene describes it


@dataclasses.dataclass(frozen=True)
class Column:
    """What the scene fixes: the cloud's draw (count, seed, truncation) and the physics."""

    count: int
    seed: int
    parcel_size: float
    radius_min: float
    radius_max: float
    particle_density: float
    fluid_density: float
    viscosity: float
    gravity: float  # |g| [m/s2]
    top: float  # z where every class starts [m]
    floor: float  # z of the pan (the domain's bottom face) [m]

    @property
    def height(self) -> float:
        return self.top - self.floor

    @classmethod
    def from_scene(cls, text: str) -> Column:
        s = tomllib.loads(text)
        cloud, fluid = s["cloud"], s.get("fluid", {})
        lognormal = cloud["radius"]["lognormal"]
        gravity = s["effects"]["gravity"].get("acceleration", [0.0, 0.0, -9.80665])
        if "buoyancy" not in s["effects"] or gravity[0] or gravity[1] or gravity[2] >= 0:
            raise ValueError("the column needs gravity along -z and buoyancy")
        return cls(
            count=int(cloud["count"]),
            seed=int(cloud.get("seed", 0)),
            parcel_size=float(cloud.get("parcel_size", 1.0)),
            radius_min=float(lognormal["min"]),
            radius_max=float(lognormal["max"]),
            particle_density=float(cloud["density"]),
            fluid_density=float(fluid.get("density", 1.2)),
            viscosity=float(fluid.get("viscosity", 1.8e-5)),
            gravity=-float(gravity[2]),
            top=float(cloud["initial_position"][2]),
            floor=float(cloud["domain"]["min"][2]),
        )


# ---------------------------------------------------------------------------------------------
# The cloud's draw, written out from src/scene/sampling.rs (independent of the FMU's code)

_MASK = (1 << 64) - 1
_GAMMA = 0x9E37_79B9_7F4A_7C15
RADIUS_STREAM = 1


def _mix(z: int) -> int:
    z = ((z ^ (z >> 30)) * 0xBF58_476D_1CE4_E5B9) & _MASK
    z = ((z ^ (z >> 27)) * 0x94D0_49BB_1331_11EB) & _MASK
    return z ^ (z >> 31)


def unit_draws(seed: int, stream: int, count: int) -> np.ndarray:
    """The FMU's uniform draws u_i in (0, 1) of `stream`, i = 0..count-1 (splitmix64, keyed; the
    midpoints of 2^52 cells)."""
    key = _mix((_mix(seed) + (stream + 1) * _GAMMA) & _MASK)
    out = np.empty(count)
    for i in range(count):
        h = _mix((key + (i + 1) * _GAMMA) & _MASK)
        out[i] = ((_mix(h ^ key) >> 12) + 0.5) * 2.0**-52
    return out


def lognormal_quantile(u: np.ndarray, median: float, geometric_std: float, lo: float, hi: float) -> np.ndarray:
    """The inverse CDF of the log-normal truncated to [lo, hi] at u (as the FMU computes it: u maps
    into [F(lo), F(hi)]; the upper half from the upper tail)."""
    from scipy.special import ndtr, ndtri

    sigma = math.log(geometric_std)
    if sigma == 0.0:
        return np.clip(np.full_like(u, median), lo, hi)
    za, zb = math.log(lo / median) / sigma, math.log(hi / median) / sigma
    below, above = ndtr(za), ndtr(-zb)
    mass = ndtr(zb) - below if zb <= 0 else (ndtr(-za) - above if za >= 0 else 1.0 - below - above)
    p = below + u * mass
    lower = p <= 0.5
    z = np.empty_like(u)
    z[lower] = ndtri(p[lower])
    z[~lower] = -ndtri(above + (1.0 - u[~lower]) * mass)
    return np.clip(median * np.exp(sigma * z), lo, hi)


def class_radii(column: Column, median: float, geometric_std: float) -> np.ndarray:
    return lognormal_quantile(unit_draws(column.seed, RADIUS_STREAM, column.count), median, geometric_std,
                              column.radius_min, column.radius_max)


# ---------------------------------------------------------------------------------------------
# The reference model of the measurement and the observable


def reference_fall(column: Column, radii: np.ndarray, times: np.ndarray) -> np.ndarray:
    """Fall distances d_i(t_k) from rest, shape (N, K), from python/particle_drag_reference's
    equations, independent of the FMU.

    Class i in its own units (Stokes time tau_i, Stokes terminal speed a tau_i, a = g (1 - rho_f/rho_p)):
    dv/ds = 1 - (1 + 0.15 (Re_i v)^0.687) v, dd/ds = v, all classes in one DOP853 run over s in [0,
    S = 40] at rtol 1e-12. Beyond S tau_i the velocity is terminal to e^-40, so d = d(S) + v_t (t -
    S tau_i) with v_t by brentq (particle_drag_reference.terminal_slip_speed); before it, the dense
    output.
    """
    if str(REPO / "python") not in sys.path:
        sys.path.insert(0, str(REPO / "python"))
    from scipy.integrate import solve_ivp

    import particle_drag_reference as ref

    c = column
    radii = np.asarray(radii, dtype=float)
    times = np.asarray(times, dtype=float)
    tau = np.array([ref.stokes_time(r, c.particle_density, c.viscosity) for r in radii])
    a = c.gravity * (1.0 - c.fluid_density / c.particle_density)
    v_stokes = a * tau
    re_stokes = c.fluid_density * v_stokes * 2.0 * radii / c.viscosity
    n, span = radii.size, 40.0

    def rhs(_s, y):
        v = y[:n]
        return np.concatenate((1.0 - (1.0 + ref.SN_COEFFICIENT * (re_stokes * v) ** ref.SN_EXPONENT) * v, v))

    sol = solve_ivp(rhs, (0.0, span), np.zeros(2 * n), method="DOP853", rtol=1e-12, atol=1e-15, dense_output=True)
    if not sol.success:
        raise RuntimeError(sol.message)
    v_t = np.array([ref.terminal_slip_speed(r, c.particle_density, c.fluid_density, c.viscosity, c.gravity,
                                            buoyancy=True) for r in radii])
    scale = v_stokes * tau
    s = times[None, :] / tau[:, None]
    fall = (scale * sol.y[n:, -1])[:, None] + v_t[:, None] * (times[None, :] - span * tau[:, None])
    for i, k in zip(*np.nonzero(s < span), strict=True):  # still in the start-up transient
        fall[i, k] = scale[i] * sol.sol(s[i, k])[n + i]
    return fall


def settled_fraction(masses: np.ndarray, fall: np.ndarray, height: float) -> np.ndarray:
    """W(t_k) = sum_i m_i min(1, d_i(t_k)/H) / sum_i m_i for fall distances (N, K)."""
    return masses @ np.minimum(1.0, fall / height) / masses.sum()


def class_masses(column: Column, radii: np.ndarray) -> np.ndarray:
    """The mass of one bead of each class [kg]."""
    return 4.0 / 3.0 * math.pi * column.particle_density * np.asarray(radii) ** 3


@dataclasses.dataclass(frozen=True)
class Experiment:
    """When the balance is read: `count` times log-spaced from `first` to `last` [s]."""

    first: float = 2.0
    last: float = 600.0
    count: int = 40

    @property
    def times(self) -> np.ndarray:
        return np.geomspace(self.first, self.last, self.count)


def reference_curve(column: Column, experiment: Experiment, median: float, geometric_std: float) -> np.ndarray:
    radii = class_radii(column, median, geometric_std)
    return settled_fraction(class_masses(column, radii), reference_fall(column, radii, experiment.times),
                            column.height)


def measure(column: Column, experiment: Experiment, median: float, geometric_std: float, noise: float,
            seed: int) -> np.ndarray:
    """The synthetic balance readings: the reference curve plus N(0, noise^2) (default_rng(seed))."""
    clean = reference_curve(column, experiment, median, geometric_std)
    return clean + np.random.default_rng(seed).normal(0.0, noise, clean.shape)


# ---------------------------------------------------------------------------------------------
# The FMU as a function (median, spread) -> settling curve


class FmuColumn:
    """One extraction, one FMU2Slave, one fmi2Instantiate for the object's life; every call after the
    first starts with fmi2Reset. ``simulations`` counts the calls; ``last`` holds the last call's
    radii, masses, fall distances and pan fraction of the point parcels; ``close()`` frees it."""

    def __init__(self, fmu: pathlib.Path | str, experiment: Experiment, tolerance: float = 1e-9,
                 progress: bool = False):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave

        self.experiment = experiment
        self.tolerance = tolerance
        self.progress = progress
        self.column = Column.from_scene(scene_text(fmu))
        self.model_description = md = read_model_description(str(fmu))
        self.vr = vr = {v.name: v.valueReference for v in md.modelVariables}
        n = self.column.count
        names = [*PARAMETERS, "cloud.mass", "cloud.escaped_mass.bottom",
                 *(f"particle[{i}].{q}" for i in (1, n) for q in ("radius", "density", "position.z"))]
        missing = [name for name in names if name not in vr]
        if missing:
            raise ValueError(f"{fmu} has no {', '.join(missing)}")
        self._z = [vr[f"particle[{i}].position.z"] for i in range(1, n + 1)]
        self._radius = [vr[f"particle[{i}].radius"] for i in range(1, n + 1)]
        self._density = [vr[f"particle[{i}].density"] for i in range(1, n + 1)]
        self._balance = [vr["cloud.escaped_mass.bottom"]]
        self._mass = [vr["cloud.mass"]]
        self.unzipdir = extract(str(fmu))
        self.slave = FMU2Slave(guid=md.guid, unzipDirectory=self.unzipdir,
                               modelIdentifier=md.coSimulation.modelIdentifier, instanceName="identify_cloud")
        self.slave.instantiate()
        self.simulations = 0
        self.last: dict[str, np.ndarray] = {}
        self._clock = time.perf_counter()

    def __call__(self, median: float, geometric_std: float, start: dict[str, float] | None = None,
                 times: np.ndarray | None = None) -> np.ndarray:
        """W at `times` (default: the experiment's), shape (K,). `start`: further parameters to set
        (e.g. cloud.initial_position.z, from which the fall distances are then taken)."""
        s = self.slave
        t = self.experiment.times if times is None else np.asarray(times, dtype=float)
        if self.simulations:
            s.reset()
        self.simulations += 1
        s.setupExperiment(tolerance=self.tolerance, startTime=0.0, stopTime=float(t[-1]))
        reals = {PARAMETERS[0]: median, PARAMETERS[1]: geometric_std, **(start or {})}
        s.setReal([self.vr[k] for k in reals], [float(v) for v in reals.values()])
        s.enterInitializationMode()
        s.exitInitializationMode()
        top = float(reals.get("cloud.initial_position.z", self.column.top))
        radii, density = np.array(s.getReal(self._radius)), np.array(s.getReal(self._density))
        masses = 4.0 / 3.0 * math.pi * density * radii**3
        total = s.getReal(self._mass)[0]  # parcel_size * sum of masses, at the start
        fall, balance = np.empty((radii.size, t.size)), np.empty(t.size)
        now = 0.0
        for k, tk in enumerate(t):
            s.doStep(currentCommunicationPoint=now, communicationStepSize=float(tk - now))
            now = float(tk)
            fall[:, k] = top - np.array(s.getReal(self._z))
            balance[k] = s.getReal(self._balance)[0] / total
        curve = settled_fraction(masses, fall, self.column.height)
        self.last = {"radii": radii, "masses": masses, "fall": fall, "balance": balance, "total": np.array(total)}
        if self.progress:
            print(f"  FMU simulation {self.simulations:3d}: median {median * 1e6:9.5f} um, geometric std "
                  f"{geometric_std:.6f}  ({time.perf_counter() - self._clock:6.2f} s)", flush=True)
        return curve

    def close(self) -> None:
        self.slave.freeInstance()
        shutil.rmtree(self.unzipdir, ignore_errors=True)


# ---------------------------------------------------------------------------------------------
# The fit


def to_theta(median: float, geometric_std: float) -> np.ndarray:
    return np.array([math.log(median), math.log(math.log(geometric_std))])


def from_theta(theta) -> np.ndarray:
    return np.array([math.exp(theta[0]), math.exp(math.exp(theta[1]))])


@dataclasses.dataclass
class Fit:
    names: tuple[str, str]
    estimate: np.ndarray  # [median, geometric std]
    theta: np.ndarray  # [ln median, ln ln geometric std]
    sd_theta: np.ndarray  # standard deviations of theta
    correlation: float
    interval: np.ndarray  # (2, 2): [[median_lo, median_hi], [gsd_lo, gsd_hi]], 95 %
    residual_sd: float  # s
    dof: int
    evaluations: int  # FMU simulations (residuals and Jacobian)
    nfev: int
    njev: int
    wall_time: float  # [s]
    guess: np.ndarray
    fitted: np.ndarray  # (K,)
    residuals: np.ndarray  # (K,)
    balance: np.ndarray  # (K,) the point parcels' pan fraction at the estimate


def identify(model: FmuColumn, measured: np.ndarray, guess: tuple[float, float]) -> Fit:
    """least_squares in theta from `guess`, with 95 % intervals from the Jacobian."""
    from scipy.optimize import least_squares
    from scipy.stats import t as student

    start = model.simulations
    clock = time.perf_counter()

    def residuals(theta):
        return model(*from_theta(theta)) - measured

    result = least_squares(residuals, to_theta(*guess), method="trf", jac="2-point", diff_step=1e-6,
                           x_scale=1.0, xtol=1e-8, ftol=1e-10, gtol=1e-10)
    wall = time.perf_counter() - clock
    if not result.success:
        raise RuntimeError(f"least_squares did not converge: {result.message}")
    evaluations = model.simulations - start
    n, p = result.fun.size, result.x.size
    dof = n - p
    s2 = float(result.fun @ result.fun) / dof
    cov = s2 * np.linalg.inv(result.jac.T @ result.jac)
    sd = np.sqrt(np.diag(cov))
    half = student.ppf(0.975, dof) * sd
    lo, hi = result.x - half, result.x + half
    fitted = model(*from_theta(result.x))  # once more, for the point parcels' staircase at the estimate
    return Fit(
        names=PARAMETERS,
        estimate=from_theta(result.x),
        theta=result.x,
        sd_theta=sd,
        correlation=float(cov[0, 1] / (sd[0] * sd[1])),
        interval=np.array([[math.exp(lo[0]), math.exp(hi[0])], [math.exp(math.exp(lo[1])), math.exp(math.exp(hi[1]))]]),
        residual_sd=float(math.sqrt(s2)),
        dof=dof,
        evaluations=evaluations,
        nfev=int(result.nfev),
        njev=int(result.njev),
        wall_time=wall,
        guess=np.asarray(guess, dtype=float),
        fitted=fitted,
        residuals=fitted - measured,
        balance=model.last["balance"].copy(),
    )


# ---------------------------------------------------------------------------------------------
# Output


def write_csv(out: pathlib.Path, experiment: Experiment, measured, fit: Fit, guessed, truth) -> tuple:
    table, parameters = out / "identify_cloud.csv", out / "identify_cloud_parameters.csv"
    write_rows(table, ["time", "measured", "fit", "residual", "guess", "point_parcels_on_pan_at_fit"],
               ([float(v) for v in (t, measured[k], fit.fitted[k], fit.residuals[k], guessed[k], fit.balance[k])]
                for k, t in enumerate(experiment.times)))
    write_rows(parameters, ["parameter", "true", "guess", "estimate", "sd_theta", "ci95_low", "ci95_high", "unit",
                            "correlation", "residual_sd", "dof", "evaluations", "wall_time_s"],
               ([name, float(truth[i]), fit.guess[i], fit.estimate[i], fit.sd_theta[i], fit.interval[i, 0],
                 fit.interval[i, 1], unit, fit.correlation, fit.residual_sd, fit.dof, fit.evaluations, fit.wall_time]
                for i, (name, unit) in enumerate(zip(fit.names, ["m", "1"], strict=True))))
    return table, parameters


@dataclasses.dataclass
class Scan:
    """The observable and the point parcels' pan fraction at one time, over a fine scan of the median."""

    time: float  # [s]
    medians: np.ndarray
    curve: np.ndarray  # W(time)
    point_parcels: np.ndarray  # cloud.escaped_mass.bottom / mass at time


def scan(model: FmuColumn, estimate, time: float, span: float = 0.01, count: int = 41) -> Scan:
    """W and the FMU's own pan fraction (all parcels released at the top) at `time`, for the median
    within +-`span` (relative) of `estimate`'s, the spread held: one doStep per simulation, on the same
    instance."""
    medians = estimate[0] * (1.0 + np.linspace(-span, span, count))
    curve, point_parcels = np.empty(count), np.empty(count)
    progress, model.progress = model.progress, False
    try:
        for j, m in enumerate(medians):
            curve[j] = model(m, estimate[1], times=[time])[0]
            point_parcels[j] = model.last["balance"][0]
    finally:
        model.progress = progress
    return Scan(time, medians, curve, point_parcels)


def write_scan_csv(out: pathlib.Path, s: Scan) -> pathlib.Path:
    return write_rows(out / "identify_cloud_scan.csv", ["time", "median", "curve", "point_parcels_on_pan"],
                      ([s.time, s.medians[j], s.curve[j], s.point_parcels[j]] for j in range(s.medians.size)))


def mass_undersize(column: Column, median: float, geometric_std: float, radii: np.ndarray) -> np.ndarray:
    """The fraction of the powder's mass in beads smaller than `radii` (the truncated log-normal's
    third-moment distribution: log-normal with median e^(3 sigma^2) median, truncated as the cloud)."""
    from scipy.special import ndtr

    sigma = math.log(geometric_std)
    mass_median = median * math.exp(3.0 * sigma**2)

    def cdf(r):
        return ndtr(np.log(np.asarray(r) / mass_median) / sigma)

    lo, hi = cdf(column.radius_min), cdf(column.radius_max)
    return np.clip((cdf(radii) - lo) / (hi - lo), 0.0, 1.0)


def write_plot(path: pathlib.Path, column: Column, experiment: Experiment, measured, fit: Fit, guessed,
               truth, noise: float, s: Scan) -> None:
    plt = pyplot()

    t = experiment.times
    fig, axes = plt.subplots(2, 2, figsize=(13, 9), constrained_layout=True)
    (ax_curve, ax_res), (ax_scan, ax_size) = axes
    ax_curve.semilogx(t, measured, ".", color="k", ms=5, label=f"measured (noise sd {noise:g})")
    ax_curve.semilogx(t, fit.fitted, color="tab:red",
                      label=f"fit: median {fit.estimate[0] * 1e6:.2f} um, gsd {fit.estimate[1]:.3f}")
    ax_curve.semilogx(t, guessed, "--", color="tab:gray",
                      label=f"guess: median {fit.guess[0] * 1e6:.0f} um, gsd {fit.guess[1]:.2f}")
    ax_curve.set(xlabel="time [s]", ylabel="mass fraction on the pan",
                 title=f"Settling curve: {column.count} size classes, H = {column.height * 100:g} cm of water")
    ax_curve.legend(fontsize=8, loc="upper left")
    ax_res.semilogx(t, fit.residuals, "o-", ms=3, lw=0.8, color="tab:red")
    for sign in (-1, 1):
        ax_res.axhline(sign * 2 * fit.residual_sd, color="k", ls=":", lw=1)
    ax_res.set(xlabel="time [s]", ylabel="fit - measured", title="Residuals (dotted: +-2 s, s the residual sd)")
    change = (s.medians / fit.estimate[0] - 1.0) * 100
    mid = s.medians.size // 2
    ax_scan.plot(change, s.curve - s.curve[mid], color="tab:red", label="W: each class spread over the height")
    ax_scan.step(change, s.point_parcels - s.point_parcels[mid], where="mid", color="tab:blue", lw=1,
                 label="cloud.escaped_mass.bottom / mass:\npoint parcels released at the top")
    ax_scan.set(xlabel="change of the median from the estimate [%] (spread held)",
                ylabel="change of the pan fraction",
                title=f"Why W: the objective near the estimate, at t = {s.time:.3g} s")
    ax_scan.legend(fontsize=8)
    r = np.geomspace(column.radius_min, column.radius_max, 300)
    for (median, gsd), style, label in [
        (truth, dict(color="k", lw=3, alpha=0.3), f"true: median {truth[0] * 1e6:g} um, gsd {truth[1]:g}"),
        (fit.estimate, dict(color="tab:red"), "fit"),
        (fit.guess, dict(color="tab:gray", ls="--"), "guess"),
    ]:
        ax_size.semilogx(r * 2e6, mass_undersize(column, median, gsd, r), **style, label=label)
    ax_size.set(xlabel="bead diameter [um]", ylabel="mass fraction finer",
                title=f"Size distribution by mass ({column.radius_min * 2e6:g}-{column.radius_max * 2e6:g} um)")
    ax_size.legend(fontsize=8)
    for ax in axes.ravel():
        ax.grid(True, alpha=0.3, which="both")
    save_figure(fig, path, dpi=100)


def main(argv=None) -> int:
    parser = arguments(__doc__, out=pathlib.Path("out"))
    parser.add_argument("--fmu", type=pathlib.Path, default=None,
                        help=f"the FMU (default: {DEFAULT_FMU}, built from {SCENE_FILE.name} when missing or stale)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the measurement noise (default: 1)")
    parser.add_argument("--noise", type=float, default=0.005, help="noise sd of the mass fraction (default: 0.005)")
    parser.add_argument("--median", type=float, default=TRUTH[0], help=f"true median radius [m] (default: {TRUTH[0]})")
    parser.add_argument("--gsd", type=float, default=TRUTH[1], help=f"true geometric std (default: {TRUTH[1]})")
    parser.add_argument("--guess", type=float, nargs=2, default=GUESS, metavar=("MEDIAN", "GSD"),
                        help=f"initial guess (default: {GUESS[0]} {GUESS[1]})")
    parser.add_argument("--times", type=float, nargs=3, default=None, metavar=("FIRST", "LAST", "COUNT"),
                        help="measurement times, log-spaced (default: 2 600 40; --quick: 2 600 20)")
    parser.add_argument("--quick", action="store_true", help="20 measurement times instead of 40")
    args = parser.parse_args(argv)

    if args.fmu is None:
        fmu = default_fmu()
    elif args.fmu.is_file():
        fmu = args.fmu
    else:
        print(f"error: FMU not found at {args.fmu}", file=sys.stderr)
        return 2
    if args.times is None:
        experiment = Experiment(count=20 if args.quick else 40)
    else:
        experiment = Experiment(args.times[0], args.times[1], int(args.times[2]))
    truth = (args.median, args.gsd)

    column = Column.from_scene(scene_text(fmu))
    print(f"Measuring: {column.count} size classes, true median {truth[0] * 1e6:g} um and geometric std "
          f"{truth[1]:g}, {experiment.count} balance readings from {experiment.first:g} s to {experiment.last:g} s, "
          f"noise sd {args.noise:g}, seed {args.seed} (reference model)", flush=True)
    measured = measure(column, experiment, *truth, args.noise, args.seed)
    print(f"Fitting with {fmu} from the guess ({args.guess[0] * 1e6:g} um, {args.guess[1]:g}):", flush=True)
    model = FmuColumn(fmu, experiment, progress=True)
    try:
        fit = identify(model, measured, tuple(args.guess))
        guessed = model(*args.guess)
        middle = float(experiment.times[np.argmin(np.abs(fit.fitted - 0.5))])
        clock = time.perf_counter()
        smoothness = scan(model, fit.estimate, middle, count=21 if args.quick else 41)
        print(f"Scanned the median +-1 % at t = {middle:.3g} s: {smoothness.medians.size} more simulations "
              f"(one doStep each) in {time.perf_counter() - clock:.2f} s", flush=True)
    finally:
        model.close()

    args.out.mkdir(parents=True, exist_ok=True)
    table, parameters = write_csv(args.out, experiment, measured, fit, guessed, truth)
    scan_table = write_scan_csv(args.out, smoothness)
    png = args.out / "identify_cloud.png"
    write_plot(png, column, experiment, measured, fit, guessed, truth, args.noise, smoothness)

    print_estimates(fit, [("median", "um", 1e6, truth[0]), ("geometric std", "", 1.0, truth[1])], digits=5)
    print(f"  correlation(ln median, ln sigma) = {fit.correlation:.4f}; residual sd s = {fit.residual_sd:.3e} "
          f"({fit.dof} degrees of freedom)")
    print(f"  {fit.evaluations} FMU simulations on one instance (least_squares: nfev = {fit.nfev}, "
          f"njev = {fit.njev}) in {fit.wall_time:.2f} s wall time; 2 more for the curves at the estimate and the guess")
    print(f"  wrote {table}, {parameters}, {scan_table} and {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
