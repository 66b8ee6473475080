#!/usr/bin/env python3
"""Identify a grain's radius and density from a noisy measured trajectory, driving the FMU.

    python examples/identify.py [--fmu target/fmu/ParticleDrag.fmu] [--out out] [--seed 1] [--noise 1e-3]
                                [--radius 50e-6] [--density 2650] [--guess 80e-6 1500]
                                [--throw 5 5] [--duration 0.5] [--step 0.01]

The "measurement": a sand grain (radius 50 um, density 2650 kg/m3) thrown at (5, 0, 5) m/s into
still air with gravity and buoyancy, its position (x, z) recorded every 0.01 s for 0.5 s with
independent Gaussian noise of 1 mm (seeded). The synthetic data come from the independent reference
model (python/particle_drag_reference: the same equations through scipy's DOP853 at rtol 1e-12),
not from the FMU, so the fit does not merely invert its own forward model.

The fit: scipy.optimize.least_squares over theta = (ln r, ln rho_p) (positive by construction;
relative changes of both are O(1) there, which conditions the problem), residuals = FMU position
minus measured position [m]. Every evaluation runs the same FMU instance: the FMU is extracted
once, fmi2Instantiate is called once, and each evaluation is fmi2Reset, fmi2SetupExperiment, the
parameters, fmi2EnterInitializationMode / fmi2ExitInitializationMode and the fmi2DoStep loop. The
FMU runs at a master tolerance of 1e-12 so that the finite-difference Jacobian (relative step 1e-5
of theta) is not polluted by the integrator's error.

The intervals: covariance(theta) = s^2 (J^T J)^-1 with J the Jacobian at the solution and s^2 =
SSR / (n - 2) the residual variance; 95 % intervals theta +- t(0.975, n - 2) sd, mapped back with
exp (so slightly asymmetric in r and rho_p). Radius and density are strongly anti-correlated (in
the Stokes regime only tau ~ rho_p r^2 is seen; they separate through the Reynolds-number
dependence of the Schiller-Naumann drag, Re ~ r), which is why the throw is fast (Re up to ~40).

Writes <out>/identify.csv (time, measured, fitted and initial-guess positions, residuals),
<out>/identify_parameters.csv (true, guess, estimate, standard deviation, 95 % interval) and
<out>/identify.png (data and fit in the x-z plane, residuals over time), and prints the result.
"""

from __future__ import annotations

import dataclasses
import os
import pathlib
import shutil
import sys
import time

import numpy as np

from common import REPO, arguments, missing_fmu, print_estimates, pyplot, save_figure, write_rows

DEFAULT_FMU = pathlib.Path(os.environ.get("PARTICLE_DRAG_FMU", REPO / "target" / "fmu" / "ParticleDrag.fmu"))
FLUID = {"fluid.velocity.x": 0.0, "fluid.velocity.y": 0.0, "fluid.velocity.z": 0.0,
         "fluid.density": 1.2, "fluid.viscosity": 1.8e-5}  # still air
SWITCHES = {"gravity.enabled": True, "buoyancy.enabled": True}


@dataclasses.dataclass(frozen=True)
class Experiment:
    """The throw that is measured: initial velocity in the x-z plane, sampling times."""

    throw: tuple[float, float] = (5.0, 5.0)  # (vx, vz) [m/s]
    duration: float = 0.5  # [s]
    step: float = 0.01  # [s], the camera's frame interval and the FMU's communication step

    @property
    def times(self) -> np.ndarray:
        return np.arange(round(self.duration / self.step) + 1) * self.step


def measure(experiment: Experiment, radius: float, density: float, noise: float, seed: int) -> np.ndarray:
    """The synthetic measurement: (x, z) at experiment.times[1:] from the reference model, plus
    N(0, noise^2) on every coordinate (numpy default_rng(seed)). Shape (N, 2)."""
    sys.path.insert(0, str(REPO / "python"))
    import particle_drag_reference as ref

    scene = ref.Scene(radius=radius, particle_density=density, gravity_enabled=True, buoyancy_enabled=True,
                      initial_velocity=(experiment.throw[0], 0.0, experiment.throw[1]))
    x, _ = ref.trajectory(scene, experiment.times)
    clean = x[1:, [0, 2]]
    return clean + np.random.default_rng(seed).normal(0.0, noise, clean.shape)


class FmuThrow:
    """The FMU as a function (radius, density) -> positions at the experiment's times.

    One extraction, one FMU2Slave, one fmi2Instantiate for the object's life; every call after the
    first starts with fmi2Reset. ``simulations`` counts the calls; ``close()`` frees the instance.
    """

    def __init__(self, fmu: pathlib.Path | str, experiment: Experiment, tolerance: float = 1e-12):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave

        self.experiment = experiment
        self.tolerance = tolerance
        self.model_description = md = read_model_description(str(fmu))
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        missing = [n for n in ["particle.radius", "particle.density", "particle.position.x"] if n not in self.vr]
        if missing:
            raise ValueError(f"{fmu} has no {', '.join(missing)}")
        self.unzipdir = extract(str(fmu))
        self.slave = FMU2Slave(guid=md.guid, unzipDirectory=self.unzipdir,
                               modelIdentifier=md.coSimulation.modelIdentifier, instanceName="identify")
        self.slave.instantiate()
        self.simulations = 0
        self._positions = [self.vr[f"particle.position.{c}"] for c in "xz"]

    def __call__(self, radius: float, density: float) -> np.ndarray:
        """(x, z) at experiment.times[1:], shape (N, 2)."""
        s, e = self.slave, self.experiment
        if self.simulations:
            s.reset()
        self.simulations += 1
        t = e.times
        s.setupExperiment(tolerance=self.tolerance, startTime=0.0, stopTime=float(t[-1]))
        reals = {"particle.radius": radius, "particle.density": density,
                 "particle.initial_velocity.x": e.throw[0], "particle.initial_velocity.z": e.throw[1], **FLUID}
        reals = {k: v for k, v in reals.items() if k in self.vr}
        s.setReal([self.vr[k] for k in reals], [float(v) for v in reals.values()])
        switches = {k: v for k, v in SWITCHES.items() if k in self.vr}
        if switches:
            s.setBoolean([self.vr[k] for k in switches], list(switches.values()))
        s.enterInitializationMode()
        s.exitInitializationMode()
        out = np.empty((len(t) - 1, 2))
        for k in range(len(t) - 1):
            s.doStep(currentCommunicationPoint=float(t[k]), communicationStepSize=float(t[k + 1] - t[k]))
            out[k] = s.getReal(self._positions)
        return out

    def close(self) -> None:
        self.slave.freeInstance()
        shutil.rmtree(self.unzipdir, ignore_errors=True)


@dataclasses.dataclass
class Fit:
    names: tuple[str, str]
    estimate: np.ndarray  # [r, rho_p]
    sd_log: np.ndarray  # standard deviations of ln r, ln rho_p
    correlation: float
    interval: np.ndarray  # (2, 2): [[r_lo, r_hi], [rho_lo, rho_hi]], 95 %
    residual_sd: float  # s [m]
    dof: int
    evaluations: int  # FMU simulations (residuals and Jacobian)
    nfev: int
    njev: int
    wall_time: float  # [s]
    guess: np.ndarray
    fitted: np.ndarray  # (N, 2)
    residuals: np.ndarray  # (N, 2)


def identify(model: FmuThrow, measured: np.ndarray, guess: tuple[float, float]) -> Fit:
    """least_squares in log space from `guess`, with 95 % intervals from the Jacobian."""
    from scipy.optimize import least_squares
    from scipy.stats import t as student

    start = model.simulations
    clock = time.perf_counter()

    def residuals(theta):
        return (model(*np.exp(theta)) - measured).ravel()

    result = least_squares(residuals, np.log(guess), method="trf", jac="2-point", diff_step=1e-5,
                           x_scale=1.0, xtol=1e-10, ftol=1e-12, gtol=1e-12)
    wall = time.perf_counter() - clock
    if not result.success:
        raise RuntimeError(f"least_squares did not converge: {result.message}")
    n, p = result.fun.size, result.x.size
    dof = n - p
    s2 = float(result.fun @ result.fun) / dof
    cov = s2 * np.linalg.inv(result.jac.T @ result.jac)
    sd = np.sqrt(np.diag(cov))
    half = student.ppf(0.975, dof) * sd
    return Fit(
        names=("particle.radius", "particle.density"),
        estimate=np.exp(result.x),
        sd_log=sd,
        correlation=float(cov[0, 1] / (sd[0] * sd[1])),
        interval=np.exp(np.column_stack((result.x - half, result.x + half))),
        residual_sd=float(np.sqrt(s2)),
        dof=dof,
        evaluations=model.simulations - start,
        nfev=int(result.nfev),
        njev=int(result.njev),
        wall_time=wall,
        guess=np.asarray(guess, dtype=float),
        fitted=result.fun.reshape(measured.shape) + measured,
        residuals=result.fun.reshape(measured.shape),
    )


def write_csv(out: pathlib.Path, experiment: Experiment, measured, fit: Fit, guessed, truth) -> tuple:
    table, parameters = out / "identify.csv", out / "identify_parameters.csv"
    write_rows(table, ["time", "x_measured", "z_measured", "x_fit", "z_fit", "x_residual", "z_residual",
                       "x_guess", "z_guess"],
               ((float(t), *measured[k], *fit.fitted[k], *fit.residuals[k], *guessed[k])
                for k, t in enumerate(experiment.times[1:])))
    write_rows(parameters, ["parameter", "true", "guess", "estimate", "sd_log", "ci95_low", "ci95_high", "unit"],
               ([name, float(truth[i]), fit.guess[i], fit.estimate[i], fit.sd_log[i], fit.interval[i, 0],
                 fit.interval[i, 1], unit]
                for i, (name, unit) in enumerate(zip(fit.names, ["m", "kg/m3"], strict=True))))
    return table, parameters


def write_plot(path: pathlib.Path, experiment: Experiment, measured, fit: Fit, guessed, noise: float) -> None:
    plt = pyplot()

    t = experiment.times[1:]
    origin = np.zeros((1, 2))  # the throw starts at (0, 0)
    fitted, guessed = np.vstack((origin, fit.fitted)), np.vstack((origin, guessed))
    fig, (ax_path, ax_res) = plt.subplots(1, 2, figsize=(12, 4.5), constrained_layout=True)
    ax_path.plot(measured[:, 0], measured[:, 1], ".", color="k", ms=4, label=f"measured (noise {noise * 1e3:g} mm)")
    ax_path.plot(fitted[:, 0], fitted[:, 1], color="tab:red",
                 label=f"fit: r = {fit.estimate[0] * 1e6:.2f} um, rho = {fit.estimate[1]:.0f} kg/m3")
    ax_path.plot(guessed[:, 0], guessed[:, 1], "--", color="tab:gray",
                 label=f"guess: r = {fit.guess[0] * 1e6:.0f} um, rho = {fit.guess[1]:.0f} kg/m3")
    ax_path.set(xlabel="x [m]", ylabel="z [m]", title="Thrown grain: data and fit (x-z)")
    ax_path.legend(fontsize=8)
    for c, color, k in [("x", "tab:blue", 0), ("z", "tab:red", 1)]:
        ax_res.plot(t, fit.residuals[:, k] * 1e3, "o-", ms=3, lw=0.8, color=color, label=f"{c} residual")
    for sign in (-1, 1):
        ax_res.axhline(sign * 2 * fit.residual_sd * 1e3, color="k", ls=":", lw=1)
    sigma = f"{fit.residual_sd * 1e3:.3g} mm"
    ax_res.set(xlabel="time [s]", ylabel="fit - measured [mm]", title=f"Residuals (dotted: +-2 sigma, sigma = {sigma})")
    ax_res.legend(fontsize=8)
    for ax in (ax_path, ax_res):
        ax.grid(True, alpha=0.3)
    save_figure(fig, path, dpi=110)


def main(argv=None) -> int:
    parser = arguments(__doc__, out=pathlib.Path("out"), fmu=DEFAULT_FMU)
    parser.add_argument("--seed", type=int, default=1, help="seed of the measurement noise (default: 1)")
    parser.add_argument("--noise", type=float, default=1e-3, help="position noise sd [m] (default: 1e-3)")
    parser.add_argument("--radius", type=float, default=50e-6, help="true radius [m] (default: 50e-6)")
    parser.add_argument("--density", type=float, default=2650.0, help="true density [kg/m3] (default: 2650)")
    parser.add_argument("--guess", type=float, nargs=2, default=(80e-6, 1500.0), metavar=("R", "RHO"),
                        help="initial guess (default: 80e-6 1500)")
    parser.add_argument("--throw", type=float, nargs=2, default=(5.0, 5.0), metavar=("VX", "VZ"),
                        help="initial velocity [m/s] (default: 5 5)")
    parser.add_argument("--duration", type=float, default=0.5, help="measured time [s] (default: 0.5)")
    parser.add_argument("--step", type=float, default=0.01, help="sampling interval [s] (default: 0.01)")
    args = parser.parse_args(argv)

    if not args.fmu.is_file():
        print(missing_fmu(args.fmu, "cargo xtask package") + " or pass --fmu",
              file=sys.stderr)
        return 2

    experiment = Experiment(tuple(args.throw), args.duration, args.step)
    measured = measure(experiment, args.radius, args.density, args.noise, args.seed)
    model = FmuThrow(args.fmu, experiment)
    try:
        fit = identify(model, measured, tuple(args.guess))
        guessed = model(*args.guess)
    finally:
        model.close()

    args.out.mkdir(parents=True, exist_ok=True)
    table, parameters = write_csv(args.out, experiment, measured, fit, guessed, (args.radius, args.density))
    png = args.out / "identify.png"
    write_plot(png, experiment, measured, fit, guessed, args.noise)

    n = measured.size
    print(f"Measured: {n // 2} positions (x, z) of a grain thrown at ({args.throw[0]:g}, 0, {args.throw[1]:g}) m/s, "
          f"noise sd {args.noise:g} m, seed {args.seed}")
    print_estimates(fit, [("radius", "um", 1e6, args.radius), ("density", "kg/m3", 1.0, args.density)], digits=4)
    print(f"  correlation(ln r, ln rho_p) = {fit.correlation:.4f}; residual sd s = {fit.residual_sd:.3e} m "
          f"({fit.dof} degrees of freedom)")
    print(f"  {fit.evaluations} FMU simulations on one instance (least_squares: nfev = {fit.nfev}, "
          f"njev = {fit.njev}) in {fit.wall_time:.3f} s wall time; 1 more for the guess's curve")
    print(f"  wrote {table}, {parameters} and {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
