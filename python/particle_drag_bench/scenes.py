"""Step 1 of the study: the scenes, their co-simulation with ``solve_ivp``, the error measure
and the references.

Each scene of ``benches/scenes.json`` is a ``particle_drag_reference.Scene`` (the physics) plus
the co-simulation set-up (communication step, duration, fluid velocity over time). Its reference
is the trajectory at the communication points at REFERENCE_RTOL, cross-checked by a second
method (see compute_reference); ``target/bench/reference/<scene>.csv`` is what the Rust bench
measures its runs against.

A scene may also declare ``added_mass`` (the coefficient C_vm), ``pressure_gradient`` and
``input_derivatives`` (the master gives du_f/dt at every communication point, so the fluid
velocity varies linearly over the step and its acceleration acts). Such a scene is integrated
with the force balance of ``particle_drag_reference.effects`` (m_e dv/dt = F_drag + (m - rho_f V) g
+ (1 + C) rho_f V a_f with the effective mass m_e = m + C rho_f V, i.e. m_e dw/dt = F_drag +
(m - rho_f V)(g - a_f) for the slip w = v - u_f); a scene without these keys is what it was.
"""

from __future__ import annotations

import csv
import dataclasses
import json
import math
import pathlib
import time
from collections.abc import Callable, Sequence

import numpy as np
from scipy.integrate import solve_ivp

import particle_drag_reference as ref

from .paths import REFERENCE_DIR, REPO, SCENES_PATH

#: Reference: tight tolerances (atol = REFERENCE_RTOL * scale, per component).
REFERENCE_RTOL = 1e-13
#: The reference is trusted when its check method agrees to this (same error measure).
REFERENCE_AGREEMENT = 1e-12
#: A scene is stiff when its duration spans more Stokes relaxation times than this: an explicit
#: method is then held to steps of order tau by stability, i.e. > 1e4 steps for the run.
STIFF_RELAXATION_TIMES = 1e4
#: After this many Stokes times the velocity deviation from terminal is < e^-50 ~ 2e-22 of its
#: start (the Schiller-Naumann term only speeds the relaxation up): see settled_trajectory.
SETTLING_TIMES = 50.0
#: Pilot run that only sizes the absolute tolerances of the reference.
PILOT_METHOD, PILOT_RTOL = "LSODA", 1e-8


# ---------------------------------------------------------------------------------------------
# Scenes


@dataclasses.dataclass(frozen=True)
class BenchScene:
    """One scene of scenes.json: the physical model plus the co-simulation set-up."""

    name: str
    title: str
    model: ref.Scene
    comm_step: float
    n_steps: int
    fluid_velocity: dict
    #: The force balance with the effects beyond gravity and buoyancy, for a scene that declares
    #: added mass, the pressure gradient or input derivatives (None: ``model`` says it all).
    effects: ref.effects.EffectScene | None = None
    #: Whether the master gives du_f/dt at every communication point (fmi2SetRealInputDerivatives).
    input_derivatives: bool = False

    def times(self) -> np.ndarray:
        """Communication points t_k = k * comm_step, k = 0..N."""
        return np.arange(self.n_steps + 1) * self.comm_step

    def fluid_velocity_at(self, t: float) -> np.ndarray:
        """u_f(t): constant, or offset + amplitude * sin(omega t)."""
        spec = self.fluid_velocity
        if spec["kind"] == "constant":
            return ref.vec3(spec["value"])
        if spec["kind"] == "sine":
            return ref.vec3(spec["offset"]) + ref.vec3(spec["amplitude"]) * math.sin(spec["omega"] * t)
        raise ValueError(f"scene {self.name}: unknown fluid_velocity kind {spec['kind']!r}")

    def fluid_acceleration_at(self, t: float) -> np.ndarray:
        """du_f/dt at t as the master gives it: the derivative of u_f with input derivatives, else 0."""
        spec = self.fluid_velocity
        if not self.input_derivatives or spec["kind"] == "constant":
            return np.zeros(3)
        if spec["kind"] == "sine":
            return ref.vec3(spec["amplitude"]) * (spec["omega"] * math.cos(spec["omega"] * t))
        raise ValueError(f"scene {self.name}: unknown fluid_velocity kind {spec['kind']!r}")

    def fluid_at(self, t: float) -> ref.Fluid:
        """The fluid inputs held over the communication step that starts at t."""
        return ref.Fluid(
            tuple(self.fluid_velocity_at(t)), self.model.fluid_density, self.model.fluid_viscosity
        )

    def initial_state(self) -> np.ndarray:
        """y0 = (x0, v0)."""
        return np.concatenate((ref.vec3(self.model.initial_position), ref.vec3(self.model.initial_velocity)))

    @property
    def tau(self) -> float:
        """Stokes relaxation time, the longest relaxation time of the particle (of its effective
        mass m_e = m + C rho_f V with added mass)."""
        if self.effects is not None:
            return self.effects.effective_mass / (6.0 * math.pi * self.model.fluid_viscosity * self.model.radius)
        return self.model.tau()

    @property
    def duration(self) -> float:
        return self.n_steps * self.comm_step

    @property
    def stiff(self) -> bool:
        """True when explicit methods are stability-limited to far more steps than accuracy needs."""
        return self.duration / self.tau > STIFF_RELAXATION_TIMES


def load_scenes(path: pathlib.Path = SCENES_PATH) -> list[BenchScene]:
    """Parse scenes.json into BenchScenes."""
    scenes = []
    for s in json.loads(path.read_text()):
        gravity = s["gravity"]
        model = ref.Scene(
            radius=s["particle"]["radius"],
            particle_density=s["particle"]["density"],
            initial_position=tuple(s["initial_position"]),
            initial_velocity=tuple(s["initial_velocity"]),
            gravity_enabled=gravity is not None,
            gravity=tuple(gravity) if gravity is not None else (0.0, 0.0, 0.0),
            buoyancy_enabled=bool(s["buoyancy"]),
            fluid_density=s["fluid"]["density"],
            fluid_viscosity=s["fluid"]["viscosity"],
        )
        added_mass = s.get("added_mass")
        pressure_gradient = bool(s.get("pressure_gradient", False))
        input_derivatives = bool(s.get("input_derivatives", False))
        effects = None
        if added_mass is not None or pressure_gradient or input_derivatives:
            effects = ref.effects.EffectScene(
                radius=model.radius,
                particle_density=model.particle_density,
                fluid_density=model.fluid_density,
                fluid_viscosity=model.fluid_viscosity,
                gravity=tuple(gravity) if gravity is not None else None,
                buoyancy=model.buoyancy_enabled,
                pressure_gradient=pressure_gradient,
                added_mass=None if added_mass is None else float(added_mass),
            )
        scenes.append(
            BenchScene(
                name=s["name"],
                title=s.get("title", s["name"]),
                model=model,
                comm_step=float(s["comm_step"]),
                n_steps=int(round(s["duration"] / s["comm_step"])),
                fluid_velocity=s["fluid_velocity"],
                effects=effects,
                input_derivatives=input_derivatives,
            )
        )
    return scenes


# ---------------------------------------------------------------------------------------------
# Co-simulation with solve_ivp


class BudgetExceeded(Exception):
    """Raised from inside the right-hand side when a run overruns its wall-clock budget."""


def with_deadline(rhs: Callable, deadline: float) -> Callable:
    """`rhs` that raises BudgetExceeded once time.perf_counter() passes `deadline`."""

    def guarded(t, y):
        if time.perf_counter() > deadline:
            raise BudgetExceeded
        return rhs(t, y)

    return guarded


def cosimulate(
    scene: BenchScene,
    method: str,
    rtol: float,
    atol: np.ndarray,
    deadline: float | None = None,
) -> tuple[np.ndarray, int]:
    """States at all communication points (shape (N+1, 6)) and the total accepted steps.

    Each communication step [t_k, t_k + comm_step] is a fresh solve_ivp call in local time
    [0, comm_step] from the previous end state, with the fluid frozen at u_f(t_k): the
    semantics of fmi2DoStep under a fixed-step master (particle_drag_reference.cosimulate).
    A scene with effects integrates their force balance instead, in the fluid u_f(t_k) + a_k s
    over the local time s of the step (a_k = du_f/dt at t_k with input derivatives, else 0).
    With a `deadline`, the run raises BudgetExceeded once time.perf_counter() passes it.
    """
    steps = [scene.comm_step] * scene.n_steps
    wrap = None if deadline is None else (lambda rhs: with_deadline(rhs, deadline))
    if scene.effects is not None:
        rhss = [
            scene.effects.rhs(scene.fluid_velocity_at(t_k), scene.fluid_acceleration_at(t_k))
            for t_k in scene.times()[:-1]
        ]
        return ref.cosimulate_rhs(
            rhss, steps, scene.initial_state(), method=method, rtol=rtol, atol=atol, wrap_rhs=wrap
        )
    fluids = [scene.fluid_at(t_k) for t_k in scene.times()[:-1]]
    return ref.cosimulate(
        scene.model, fluids, steps, scene.initial_state(), method=method, rtol=rtol, atol=atol, wrap_rhs=wrap
    )


def normalisation(states: np.ndarray) -> tuple[float, float]:
    """(P, V) = (max_k |x_k|_inf, max_k |v_k|_inf) of a trajectory."""
    return float(np.abs(states[:, :3]).max()), float(np.abs(states[:, 3:]).max())


def component_scale(p: float, v: float) -> np.ndarray:
    """Per-component scale (P, P, P, V, V, V): atol = tolerance * scale."""
    return np.array([p] * 3 + [v] * 3)


def trajectory_error(states: np.ndarray, reference: np.ndarray) -> float:
    """max over k >= 1 of max(|x_k - x_ref,k|_inf / P, |v_k - v_ref,k|_inf / V)."""
    p, v = normalisation(reference)
    dx = np.abs(states[1:, :3] - reference[1:, :3]).max() / p
    dv = np.abs(states[1:, 3:] - reference[1:, 3:]).max() / v
    return float(max(dx, dv))


# ---------------------------------------------------------------------------------------------
# References


@dataclasses.dataclass
class Reference:
    """The reference trajectory of a scene and how it was obtained and checked."""

    states: np.ndarray
    method: str
    seconds: float
    checks: dict  # check name -> error measure of (check - reference)

    @property
    def scale(self) -> np.ndarray:
        return component_scale(*normalisation(self.states))


def pilot_scale(scene: BenchScene) -> np.ndarray:
    """Component scale (P, V) from a cheap LSODA run, to size the reference's atol.

    The pilot's own atol comes from the largest physical speed v (initial, fluid, terminal
    slip) and the distance x = v * min(tau, duration); it only has to get P and V right to a
    few per cent, which rtol = 1e-8 does.
    """
    model = scene.model
    terminal_slip = ref.terminal_slip_speed(
        model.radius,
        model.particle_density,
        model.fluid_density,
        model.fluid_viscosity,
        float(ref.norm3(ref.vec3(model.gravity))) if model.gravity_enabled else 0.0,
        model.buoyancy_enabled,
    )
    fluid_speeds = [float(np.abs(scene.fluid_velocity_at(t)).max()) for t in scene.times()]
    v = max([float(np.abs(scene.initial_state()[3:]).max()), terminal_slip] + fluid_speeds)
    x = v * min(scene.tau, scene.duration)
    states, _ = cosimulate(scene, PILOT_METHOD, PILOT_RTOL, PILOT_RTOL * component_scale(x, v))
    return component_scale(*normalisation(states))


def settled_trajectory(scene: BenchScene, atol: np.ndarray) -> np.ndarray:
    """Closed-form check for steps much longer than the relaxation time (the stiff scene).

    Over each step the initial transient is integrated with DOP853 (rtol 1e-13) for
    SETTLING_TIMES Stokes times only; by then v equals the terminal velocity
    u_f + s a/|a| (s from brentq in terminal_slip_speed) to ~e^-50, so the rest of
    the step is exact: v = v_term, x += v_term (h - t_settle).
    """
    t_settle = SETTLING_TIMES * scene.tau
    assert t_settle < scene.comm_step, "settled_trajectory needs comm_step >> tau"
    states = np.empty((scene.n_steps + 1, 6))
    states[0] = y = scene.initial_state()
    for k, t_k in enumerate(scene.times()[:-1]):
        fluid = scene.fluid_at(t_k)
        rhs = ref.rhs_factory(scene.model, fluid)
        sol = solve_ivp(rhs, (0.0, t_settle), y, method="DOP853", rtol=REFERENCE_RTOL, atol=atol)
        if not sol.success:
            raise RuntimeError(f"settling transient failed in step {k}: {sol.message}")
        v_term = ref.terminal_velocity(dataclasses.replace(scene.model, fluid_velocity=fluid.velocity))
        x = sol.y[:3, -1] + v_term * (scene.comm_step - t_settle)
        states[k + 1] = y = np.concatenate((x, v_term))
    return states


def compute_reference(scene: BenchScene) -> Reference:
    """Reference trajectory at REFERENCE_RTOL, cross-checked by an independent method.

    Non-stiff scenes: DOP853 (the most accurate explicit scipy method), checked with Radau.
    Stiff scenes (duration >> tau): DOP853 is limited by stability to steps of a few tau
    whatever rtol (for the 0.1 um particle ~5e5 steps, ~1e7 Python-level right-hand sides,
    minutes), so the reference is Radau (implicit, L-stable: ~200 steps per communication
    step, well under a second), checked with LSODA (BDF in its stiff phase) and with the
    settled closed form, which does not depend on any stiff integrator.
    """
    atol = REFERENCE_RTOL * pilot_scale(scene)
    primary, check = ("Radau", "LSODA") if scene.stiff else ("DOP853", "Radau")
    start = time.perf_counter()
    states, _ = cosimulate(scene, primary, REFERENCE_RTOL, atol)
    seconds = time.perf_counter() - start
    checks = {check: trajectory_error(cosimulate(scene, check, REFERENCE_RTOL, atol)[0], states)}
    # The settled closed form knows drag, gravity and buoyancy in a held fluid only.
    if scene.comm_step > SETTLING_TIMES * scene.tau and scene.effects is None:
        checks["settled closed form"] = trajectory_error(settled_trajectory(scene, atol), states)
    return Reference(states, f"{primary} rtol={REFERENCE_RTOL:g}", seconds, checks)


def write_reference_csv(scene: BenchScene, reference: Reference, directory: pathlib.Path) -> pathlib.Path:
    """target/bench/reference/<scene>.csv: t,x,y,z,vx,vy,vz in full (repr) precision."""
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / f"{scene.name}.csv"
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t", "x", "y", "z", "vx", "vy", "vz"])
        for t, state in zip(scene.times(), reference.states, strict=True):
            w.writerow([repr(float(t))] + [repr(float(c)) for c in state])
    return path


def build_references(scenes: Sequence[BenchScene]) -> dict[str, Reference]:
    """Compute, check, write and report the reference of every scene."""
    print("== References ==")
    print(f"{'scene':<14}{'method':<20}{'seconds':>9}  check (difference, error measure)")
    references = {}
    for scene in scenes:
        reference = compute_reference(scene)
        write_reference_csv(scene, reference, REFERENCE_DIR)
        checks = ", ".join(f"{name}: {diff:.2e}" for name, diff in reference.checks.items())
        worst = max(reference.checks.values())
        verdict = "ok" if worst <= REFERENCE_AGREEMENT else f"WARNING > {REFERENCE_AGREEMENT:g}"
        print(f"{scene.name:<14}{reference.method:<20}{reference.seconds:9.2f}  {checks}  [{verdict}]")
        references[scene.name] = reference
    print(f"written to {REFERENCE_DIR.relative_to(REPO)}/")
    return references

