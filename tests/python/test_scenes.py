"""Scene FMUs (issue C): every effect a scene can declare, each against an independent reference.

The FMUs are built from scene files -- the examples (``examples/scenes/bubble-in-water.toml``,
``examples/scenes/aerosol.toml``) and scenes this file writes into a temporary directory, each
with a model name of its own (``Test...``) -- by ONE ``cargo xtask scene`` call for the session
(fixture ``scenes``). They are driven through ``fmpy.fmi2.FMU2Slave`` (conftest's
:class:`LoggedSlave`, whose logger collects every message).

Every expected value is computed here, from the equations alone: the SI force balance of
``particle_drag_reference.effects`` (written from the physics notes, never calling the crate)
integrated by scipy's ``solve_ivp`` at rtol 1e-12, a brentq root, or a closed form derived in
the test. The parameters of the reference are read from the same scene text with ``tomllib``.

Cases (the numbers of issue C's test list):

1. terminal velocities (brentq) of the bubble and of the aerosol; the bubble's transient
   (added mass) against solve_ivp;
2. a Stokes particle in a linearly accelerating fluid against the closed form, with the fluid
   acceleration given as input derivatives, as ``fluid.acceleration.*`` inputs, and as both
   (the derivative wins);
3. a neutrally buoyant particle follows an accelerating fluid exactly, with every method that
   has no truncation error on that path; the two first-order methods (explicit Euler,
   velocity Verlet) against their own recurrence;
4. a scene without an effect gives bit for bit the numbers of the scene with the effect's
   coefficient at zero (added mass, slip correction, pressure gradient without acceleration);
5. the capped Schiller-Naumann law: Newton drag Cd = 0.424 above Re = 1000, Schiller-Naumann
   below;
6. bad scene files are refused at build time naming the file, the line and the key; a
   corrupted ``resources/scene.toml`` inside an FMU gives a NULL instance with a log line;
7. the stiff bubble with every unconditionally stable method and communication steps from
   1e-4 s to 1 s lands on the brentq terminal velocity; the explicit fixed-step methods
   sub-step, stay finite and land there too.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import pathlib
import re
import shutil
import tomllib

import numpy as np
import pytest
from fmpy import extract, read_model_description

import particle_drag_reference as ref
from conftest import LoggedSlave, package_scenes, xtask_scene

EffectScene = ref.effects.EffectScene

REPO = pathlib.Path(__file__).resolve().parents[2]
BUBBLE_FILE = REPO / "examples" / "scenes" / "bubble-in-water.toml"
AEROSOL_FILE = REPO / "examples" / "scenes" / "aerosol.toml"

G = (0.0, 0.0, -ref.STANDARD_GRAVITY)
WATER = {"density": 998.0, "viscosity": 1.0e-3}
AIR = {"density": 1.2, "viscosity": 1.8e-5}

#: solver.method item values (checked against the model description by `test_method_items`).
METHODS = {
    "exponential_rosenbrock": 1,
    "exponential_euler": 2,
    "velocity_verlet": 3,
    "explicit_euler": 4,
    "rk4": 5,
    "dopri5": 6,
    "exponential_rosenbrock_43": 7,
}
UNCONDITIONALLY_STABLE = ["exponential_rosenbrock", "exponential_euler", "exponential_rosenbrock_43"]
EXPLICIT_FIXED_STEP = ["velocity_verlet", "explicit_euler", "rk4"]


# ---------------------------------------------------------------------------------------------
# Scene files


def toml_value(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, list | tuple):
        return "[" + ", ".join(toml_value(v) for v in value) + "]"
    return repr(float(value))


def scene_text(name: str, tables: dict[str, dict]) -> str:
    """A scene file: [model] name = `name`, then one table per entry of `tables`."""
    lines = ["[model]", f"name = {toml_value(name)}", ""]
    for table, entries in tables.items():
        lines.append(f"[{table}]")
        lines.extend(f"{key} = {toml_value(value)}" for key, value in entries.items())
        lines.append("")
    return "\n".join(lines)


def without(tables: dict[str, dict], *names: str) -> dict[str, dict]:
    return {t: e for t, e in tables.items() if t not in names}


# Case 2: a Stokes particle, 1.5 times as dense as water, every effect on.
STOKES_ACCELERATING = {
    "fluid": WATER,
    "particle": {"radius": 1.0e-4, "density": 1500.0},
    "effects.drag": {"law": "stokes"},
    "effects.gravity": {"acceleration": G},
    "effects.buoyancy": {},
    "effects.pressure_gradient": {},
    "effects.added_mass": {"coefficient": 0.5},
}
# Case 3: a neutrally buoyant particle (rho_p = rho_f), Schiller-Naumann, every effect on.
NEUTRALLY_BUOYANT = {
    "fluid": WATER,
    "particle": {"radius": 2.0e-4, "density": WATER["density"]},
    "effects.gravity": {"acceleration": G},
    "effects.buoyancy": {},
    "effects.pressure_gradient": {},
    "effects.added_mass": {"coefficient": 0.5},
}
# Case 4: pairs of scenes that must give the same numbers bit for bit.
SAND_IN_WATER = {
    "fluid": WATER,
    "particle": {"radius": 1.5e-4, "density": 2650.0},
    "effects.gravity": {"acceleration": (0.3, -0.2, -9.8)},
    "effects.buoyancy": {},
    "effects.pressure_gradient": {},
}
SMALL_AEROSOL = {
    "fluid": AIR,
    "particle": {"radius": 2.0e-7, "density": 1800.0},
    "effects.gravity": {"acceleration": G},
}
SAND_IN_UPDRAFT = {
    "fluid": WATER,
    "particle": {"radius": 1.0e-4, "density": 2650.0},
    "effects.gravity": {"acceleration": G},
    "effects.buoyancy": {},
}
# Case 5: a 2 mm sphere in water under the capped law (Re = 1996 per m/s of slip).
CAPPED = {
    "fluid": WATER,
    "particle": {"radius": 1.0e-3, "density": 2650.0},
    "effects.drag": {"law": "schiller_naumann_capped"},
}
# Case 7: the bubble of the example without its added mass: relaxation time ~15 us.
BUBBLE_NO_ADDED_MASS = {
    "fluid": WATER,
    "particle": {"radius": 0.5e-3, "density": 1.2},
    "effects.gravity": {"acceleration": G},
    "effects.buoyancy": {},
    "effects.pressure_gradient": {},
}

TEST_SCENES = {
    "TestStokesAccelerating": STOKES_ACCELERATING,
    "TestNeutrallyBuoyant": NEUTRALLY_BUOYANT,
    "TestAddedMassZero": {**SAND_IN_WATER, "effects.added_mass": {"coefficient": 0.0}},
    "TestNoAddedMass": SAND_IN_WATER,
    "TestSlipCorrectionZero": {**SMALL_AEROSOL, "effects.slip_correction": {"mean_free_path": 0.0}},
    "TestNoSlipCorrection": SMALL_AEROSOL,
    "TestPressureGradientOnly": {**SAND_IN_UPDRAFT, "effects.pressure_gradient": {}},
    "TestNoPressureGradient": SAND_IN_UPDRAFT,
    "TestCappedDrag": CAPPED,
    "TestBubbleNoAddedMass": BUBBLE_NO_ADDED_MASS,
}


def reference_of(data: dict) -> EffectScene:
    """The reference model of a scene file's TOML (`tomllib` data), with the documented
    defaults of a scene (air, a 50 um sand grain, standard gravity, C_vm = 0.5, lambda = 6.65e-8 m)."""
    fluid, particle, effects = data.get("fluid", {}), data.get("particle", {}), data.get("effects", {})
    gravity = effects.get("gravity")
    added_mass = effects.get("added_mass")
    slip = effects.get("slip_correction")
    return EffectScene(
        radius=particle.get("radius", 50e-6),
        particle_density=particle.get("density", 2650.0),
        fluid_density=fluid.get("density", 1.2),
        fluid_viscosity=fluid.get("viscosity", 1.8e-5),
        drag_law=effects.get("drag", {}).get("law", "schiller_naumann"),
        gravity=None if gravity is None else tuple(gravity.get("acceleration", G)),
        buoyancy="buoyancy" in effects,
        pressure_gradient="pressure_gradient" in effects,
        added_mass=None if added_mass is None else added_mass.get("coefficient", 0.5),
        mean_free_path=None if slip is None else slip.get("mean_free_path", 6.65e-8),
    )


@dataclasses.dataclass
class BuiltScene:
    """A scene file, its FMU (extracted), its model description and its reference model."""

    name: str
    file: pathlib.Path
    fmu: pathlib.Path
    unzipdir: str
    model_description: object
    reference: EffectScene


def fmu_dir() -> pathlib.Path:
    """Where `cargo xtask scene` writes the FMUs: <target dir>/fmu."""
    return pathlib.Path(os.environ.get("CARGO_TARGET_DIR", str(REPO / "target"))) / "fmu"


@pytest.fixture(scope="session")
def scenes(tmp_path_factory) -> dict[str, BuiltScene]:
    """Every scene of this file, built by one `cargo xtask scene` call and extracted."""
    directory = tmp_path_factory.mktemp("scenes")
    files = [BUBBLE_FILE, AEROSOL_FILE]
    for name, tables in TEST_SCENES.items():
        path = directory / f"{name}.toml"
        path.write_text(scene_text(name, tables))
        files.append(path)
    built = {}
    for file, data, fmu in package_scenes(files):
        name = data["model"]["name"]
        unzipdir = extract(str(fmu), unzipdir=str(tmp_path_factory.mktemp(name)))
        md = read_model_description(unzipdir)
        assert md.coSimulation.modelIdentifier == name
        built[name] = BuiltScene(name, file, fmu, unzipdir, md, reference_of(data))
    return built


@pytest.fixture
def open_scene(scenes):
    """``open_scene(name)``: a fresh, instantiated LoggedSlave of scene `name` (freed at teardown)."""
    made: list[LoggedSlave] = []

    def factory(name: str, **kwargs) -> LoggedSlave:
        built = scenes[name]
        s = LoggedSlave(built.unzipdir, built.model_description, instance_name=name, **kwargs)
        made.append(s)
        return s

    yield factory
    for s in made:
        s.free()


def test_method_items(scenes):
    """The solver.method values used below are the FMU's SolverMethod items."""
    md = scenes["BubbleInWater"].model_description
    method = next(v for v in md.modelVariables if v.name == "solver.method")
    assert {i.name: int(i.value) for i in method.declaredType.items} == METHODS


# ---------------------------------------------------------------------------------------------
# Driving a scene FMU


@dataclasses.dataclass
class Run:
    """What the FMU reported at t = 0 and after each communication step."""

    time: np.ndarray
    position: np.ndarray
    velocity: np.ndarray
    drag_force: np.ndarray | None
    reynolds: np.ndarray | None
    fluid_velocity: np.ndarray  # the fluid.velocity input as read back after each step
    steps: np.ndarray  # solver.steps of each communication step


def set_value(slave: LoggedSlave, name: str, value) -> None:
    if slave.types[name] == "Enumeration":
        slave.fmu.setInteger([slave.vr[name]], [int(value)])
    else:
        slave.set(name, value)


def vector_values(stem: str, value) -> dict:
    return {f"{stem}.{c}": float(value[i]) for i, c in enumerate("xyz")}


def simulate(
    slave: LoggedSlave,
    h: float,
    n: int,
    *,
    start: dict | None = None,
    u0=None,
    a=None,
    via: str | None = None,
    decoy=None,
) -> Run:
    """`n` communication steps of `h` from t = 0.

    With `a` the fluid velocity is u0 + a t: the master sets fluid.velocity = u0 + a t_k at each
    communication point t_k and gives the acceleration `via` "derivative" (first input
    derivatives of fluid.velocity.*), "acceleration" (the fluid.acceleration.* inputs), "both"
    (derivatives a, and fluid.acceleration.* = `decoy`) or "decoy" (fluid.acceleration.* =
    `decoy` alone: a master whose acceleration input disagrees with its velocity samples).
    """
    starts = dict(start or {})
    if u0 is not None:
        starts.update(vector_values("fluid.velocity", u0))
    slave.fmu.setupExperiment(startTime=0.0)
    for name, value in starts.items():
        set_value(slave, name, value)
    slave.fmu.enterInitializationMode()
    slave.fmu.exitInitializationMode()
    has_drag = "particle.drag_force.x" in slave.vr
    has_re = "particle.reynolds" in slave.vr
    fluid_vrs = [slave.vr[f"fluid.velocity.{c}"] for c in "xyz"]
    times, xs, vs, fs, res, us, steps = [], [], [], [], [], [], []

    def record(t):
        times.append(t)
        xs.append(slave.get_vector("particle.position"))
        vs.append(slave.get_vector("particle.velocity"))
        us.append(slave.get_vector("fluid.velocity"))
        if has_drag:
            fs.append(slave.get_vector("particle.drag_force"))
        if has_re:
            res.append(slave.get("particle.reynolds"))

    t = 0.0
    record(t)
    for k in range(n):
        if a is not None:
            slave.fmu.setReal(fluid_vrs, list(np.asarray(u0, dtype=float) + np.asarray(a, dtype=float) * t))
            if via in ("derivative", "both"):
                slave.fmu.setRealInputDerivatives(fluid_vrs, [1, 1, 1], [float(c) for c in a])
            if via == "acceleration":
                slave.set_many(vector_values("fluid.acceleration", a))
            if via in ("both", "decoy"):
                slave.set_many(vector_values("fluid.acceleration", decoy))
        slave.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t = (k + 1) * h
        steps.append(slave.get("solver.steps"))
        record(t)
    assert slave.errors() == [], slave.log_text()
    return Run(
        time=np.array(times),
        position=np.array(xs),
        velocity=np.array(vs),
        drag_force=np.array(fs) if has_drag else None,
        reynolds=np.array(res) if has_re else None,
        fluid_velocity=np.array(us),
        steps=np.array(steps),
    )


def rel_max_error(got: np.ndarray, expected: np.ndarray) -> float:
    """max |got - expected| over the run, relative to max |expected| (Euclidean norms)."""
    scale = float(np.max(ref.norm3(expected)))
    assert scale > 0.0, "degenerate reference"
    return float(np.max(ref.norm3(got - expected))) / scale


def rel_error(got, expected) -> float:
    return float(ref.norm3(np.asarray(got) - np.asarray(expected)) / ref.norm3(np.asarray(expected)))


# ---------------------------------------------------------------------------------------------
# 1. Terminal velocities (brentq) and the bubble's transient (solve_ivp)


def test_bubble_rises_at_the_brentq_terminal_velocity_with_the_added_mass_transient(open_scene, scenes):
    """The 1 mm air bubble of examples/scenes/bubble-in-water.toml, released at rest in still
    water (drag, gravity, buoyancy, added mass C_vm = 0.5, pressure gradient).

    Reference, from the equations: m_e dv/dt = -k(|w|) w + (m - rho_f V) g with m_e = m +
    C_vm rho_f V (in still water the fluid acceleration is 0: the pressure gradient and the
    fluid part of the added mass vanish).
    * terminal velocity: k(s) s = (rho_f V - m) |g| by brentq, upwards; the added mass does not
      change it. After 1 s (~170 relaxation times m_e/k) to 1e-9 relative;
    * transient: solve_ivp (DOP853, rtol 1e-12) of that ODE at every communication point, to
      1e-9 of the largest velocity (the scene's solver.tolerance) and of the largest
      displacement. Without added mass the relaxation would be ~500x faster: C_vm shows.
    """
    built = scenes["BubbleInWater"]
    bubble = built.reference
    assert bubble.added_mass == 0.5 and bubble.pressure_gradient and bubble.buoyancy
    h, n = 2e-3, 500
    run = simulate(open_scene("BubbleInWater"), h, n)
    expected_terminal = ref.effects.terminal_velocity(bubble)
    assert expected_terminal[2] > 0.0  # it rises
    terminal_error = rel_error(run.velocity[-1], expected_terminal)
    x_ref, v_ref = ref.effects.solve(bubble, run.time)
    v_error = rel_max_error(run.velocity, v_ref)
    x_error = rel_max_error(run.position, x_ref)
    print(f"bubble: terminal {terminal_error:.2e}, transient v {v_error:.2e}, x {x_error:.2e}")
    assert terminal_error <= 1e-9, (run.velocity[-1], expected_terminal)
    assert v_error <= 1e-9
    assert x_error <= 1e-9
    # The transient is the added mass's: below 90 % of the terminal speed after m_e/(2k), when
    # the bubble's own mass (m/k ~ 14 us) would long have reached it.
    tau_e = bubble.effective_mass / bubble.drag_coefficient(float(expected_terminal[2]))
    assert run.velocity[round(0.5 * tau_e / h), 2] < 0.9 * expected_terminal[2]


def test_aerosol_settles_at_the_slip_corrected_terminal_velocity(open_scene, scenes):
    """The 0.1 um aerosol particle of examples/scenes/aerosol.toml (drag / Cc, gravity).

    Reference: k(s)/Cc s = m |g| by brentq, Cc = 1 + Kn (1.257 + 0.4 e^(-1.1/Kn)), Kn = lambda/r
    (Re ~ 1e-10: the Schiller-Naumann term is 1e-8 and is kept). After 0.1 s (~1.6e5
    relaxation times) to 1e-9 relative. Also the first 3 us of its relaxation (h = 1e-7 s, a
    few relaxation times; the relaxation time is Cc times the continuum one) against solve_ivp
    (rtol 1e-12) to 1e-9.
    """
    aerosol = scenes["Aerosol"].reference
    assert aerosol.mean_free_path == 6.65e-8 and not aerosol.buoyancy
    assert 1.8 < aerosol.cunningham < 2.0
    run = simulate(open_scene("Aerosol"), 1e-3, 100)
    expected = ref.effects.terminal_velocity(aerosol)
    terminal_error = rel_error(run.velocity[-1], expected)

    short = simulate(open_scene("Aerosol"), 1e-7, 30)
    x_ref, v_ref = ref.effects.solve(aerosol, short.time)
    v_error = rel_max_error(short.velocity, v_ref)
    x_error = rel_max_error(short.position, x_ref)
    print(f"aerosol: terminal {terminal_error:.2e}, transient v {v_error:.2e}, x {x_error:.2e}")
    assert terminal_error <= 1e-9, (run.velocity[-1], expected)
    assert v_error <= 1e-9
    assert x_error <= 1e-9


# ---------------------------------------------------------------------------------------------
# 2. A Stokes particle in a linearly accelerating fluid: closed form


def stokes_closed_form(scene: EffectScene, t, x0, v0, u0, a):
    """Position and velocity of a Stokes particle in the fluid u_f(t) = u0 + a t.

    Derivation. With every effect on, m_e dv/dt = -k w + m g - rho_f V g + rho_f V a +
    C rho_f V a, k = 6 pi mu r (Stokes), m_e = m + C rho_f V. The slip w = v - u_f has
    dw/dt = dv/dt - a, so

        m_e dw/dt = -k w + (m - rho_f V) g + (1 + C) rho_f V a - (m + C rho_f V) a
                  = -k w + (m - rho_f V) (g - a),

    a linear ODE dw/dt = -w/tau + b with tau = m_e/k and b = (m - rho_f V)/m_e (g - a):

        w(t) = w_inf + (w0 - w_inf) e^(-t/tau),         w_inf = tau b,
        v(t) = u0 + a t + w(t),
        x(t) = x0 + u0 t + a t^2/2 + w_inf t + (w0 - w_inf) tau (1 - e^(-t/tau)).
    """
    assert scene.drag_law == "stokes" and scene.buoyancy and scene.pressure_gradient
    c = scene.added_mass
    m, m_f = scene.mass, scene.displaced_mass
    m_e = m + c * m_f
    k = 6.0 * math.pi * scene.fluid_viscosity * scene.radius
    tau = m_e / k
    b = (m - m_f) / m_e * (np.asarray(scene.gravity) - np.asarray(a))
    w_inf = tau * b
    w0 = np.asarray(v0) - np.asarray(u0)
    t = np.asarray(t, dtype=float)[:, None]
    decay = np.exp(-t / tau)
    v = np.asarray(u0) + np.asarray(a) * t + w_inf + (w0 - w_inf) * decay
    x = np.asarray(x0) + np.asarray(u0) * t + 0.5 * np.asarray(a) * t**2 + w_inf * t + (w0 - w_inf) * tau * (
        -np.expm1(-t / tau)
    )
    return x, v


STOKES_X0 = (0.01, 0.02, -0.03)
STOKES_V0 = (0.0, 0.2, 0.0)
STOKES_U0 = (0.1, 0.0, -0.05)
STOKES_A = (0.8, -0.5, 2.0)
STOKES_DECOY = (-3.0, 4.0, 7.5)


def run_stokes(open_scene, via, decoy=None):
    start = {
        **vector_values("particle.initial_position", STOKES_X0),
        **vector_values("particle.initial_velocity", STOKES_V0),
    }
    return simulate(open_scene("TestStokesAccelerating"), 2e-3, 50, start=start, u0=STOKES_U0, a=STOKES_A,
                    via=via, decoy=decoy)


@pytest.mark.parametrize("via", ["derivative", "acceleration"])
def test_stokes_particle_in_an_accelerating_fluid_follows_the_closed_form(open_scene, scenes, via):
    """Stokes drag, gravity, buoyancy, pressure gradient, added mass; u_f = u0 + a t with a
    given as input derivatives or as the fluid.acceleration inputs. 50 steps of 2 ms (~23
    relaxation times tau = m_e/k = 4.4 ms): the transient and the drift at w_inf.
    Reference: the closed form of `stokes_closed_form` (derived there), to 1e-12 relative
    (the exponential methods solve the linear part exactly)."""
    scene = scenes["TestStokesAccelerating"].reference
    run = run_stokes(open_scene, via)
    x_ref, v_ref = stokes_closed_form(scene, run.time, STOKES_X0, STOKES_V0, STOKES_U0, STOKES_A)
    v_error, x_error = rel_max_error(run.velocity, v_ref), rel_max_error(run.position, x_ref)
    # The FMU's own account of the fluid: the input extrapolated to the end of each step.
    u_error = rel_max_error(run.fluid_velocity, np.asarray(STOKES_U0) + np.outer(run.time, STOKES_A))
    print(f"stokes ({via}): v {v_error:.2e}, x {x_error:.2e}, fluid {u_error:.2e}")
    assert v_error <= 1e-12
    assert x_error <= 1e-12
    assert u_error <= 1e-14


def test_when_both_are_given_the_input_derivative_wins(open_scene, scenes):
    """Input derivatives a and fluid.acceleration = a decoy: the run is bit for bit the run
    with the derivatives alone (and so the closed form with a); the fluid.acceleration inputs
    alone (= a) give those same numbers, and the decoy alone another motion."""
    scene = scenes["TestStokesAccelerating"].reference
    both = run_stokes(open_scene, "both", decoy=STOKES_DECOY)
    derivative = run_stokes(open_scene, "derivative")
    assert np.array_equal(both.position, derivative.position)
    assert np.array_equal(both.velocity, derivative.velocity)
    # The two paths alone give the same fluid acceleration, hence the same numbers.
    acceleration = run_stokes(open_scene, "acceleration")
    assert np.array_equal(acceleration.position, derivative.position)
    assert np.array_equal(acceleration.velocity, derivative.velocity)
    x_ref, v_ref = stokes_closed_form(scene, both.time, STOKES_X0, STOKES_V0, STOKES_U0, STOKES_A)
    assert rel_max_error(both.velocity, v_ref) <= 1e-12
    # The control: the decoy acceleration alone changes the motion.
    decoy = run_stokes(open_scene, "decoy", decoy=STOKES_DECOY)
    assert rel_max_error(decoy.velocity, v_ref) > 1e-2


# ---------------------------------------------------------------------------------------------
# 3. A neutrally buoyant particle follows the fluid


NEUTRAL_U0 = (0.2, -0.1, 0.3)
NEUTRAL_A = (1.5, -0.7, 2.5)
NEUTRAL_X0 = (-0.5, 0.25, 1.0)
NEUTRAL_H, NEUTRAL_N = 0.01, 50
#: The methods that solve the particle's ODE to their tolerance or exactly on this problem (no
#: truncation error on a linear fluid path: the exponential methods are exact in the slip frame,
#: RK4 and DOPRI5 integrate the quadratic x(t) exactly). Explicit Euler and velocity Verlet are
#: first order: `test_first_order_methods_on_the_fluid_path_are_their_own_recurrence`.
FOLLOWING_METHODS = ["exponential_rosenbrock", "exponential_euler", "rk4", "dopri5", "exponential_rosenbrock_43"]


def run_neutral(open_scene, method, via):
    start = {
        **vector_values("particle.initial_position", NEUTRAL_X0),
        **vector_values("particle.initial_velocity", NEUTRAL_U0),
        "solver.method": METHODS[method],
    }
    return simulate(open_scene("TestNeutrallyBuoyant"), NEUTRAL_H, NEUTRAL_N, start=start, u0=NEUTRAL_U0,
                    a=NEUTRAL_A, via=via)


@pytest.mark.parametrize("via", ["derivative", "acceleration"])
@pytest.mark.parametrize("method", FOLLOWING_METHODS)
def test_neutrally_buoyant_particle_follows_an_accelerating_fluid(open_scene, scenes, method, via):
    """rho_p = rho_f, released at the fluid velocity in u_f = u0 + a t, with gravity, buoyancy,
    pressure gradient and added mass on (Schiller-Naumann drag), 50 steps of 10 ms (~4
    relaxation times).

    Reference: solve_ivp (DOP853, rtol 1e-12) of the SI force balance m_e dv/dt = -k w + m g -
    rho_f V g + (1 + C) rho_f V a; with m = rho_f V the forces without drag are m_e a, so the
    reference stays on v = u0 + a t, x = x0 + u0 t + a t^2/2 (checked too). The FMU to 1e-12 of
    the largest velocity and of the largest displacement.
    """
    scene = scenes["TestNeutrallyBuoyant"].reference
    assert scene.particle_density == scene.fluid_density
    run = run_neutral(open_scene, method, via)
    x_ref, v_ref = ref.effects.solve(scene, run.time, NEUTRAL_X0, NEUTRAL_U0, NEUTRAL_U0, NEUTRAL_A)
    v_error = rel_max_error(run.velocity, v_ref)
    x_error = rel_max_error(run.position - np.asarray(NEUTRAL_X0), x_ref - np.asarray(NEUTRAL_X0))
    print(f"neutral ({method}, {via}): v {v_error:.2e}, x {x_error:.2e}")
    assert v_error <= 1e-12
    assert x_error <= 1e-12
    # The reference itself is on the fluid's path.
    t = run.time[:, None]
    fluid = np.asarray(NEUTRAL_U0) + np.asarray(NEUTRAL_A) * t
    carried = np.asarray(NEUTRAL_X0) + np.asarray(NEUTRAL_U0) * t + 0.5 * np.asarray(NEUTRAL_A) * t**2
    assert rel_max_error(v_ref, fluid) <= 1e-13 and rel_max_error(x_ref, carried) <= 1e-13


def first_order_recurrence(scene: EffectScene, method: str, h: float, n: int, x0, v0, u0, a):
    """The states of explicit Euler or of velocity Verlet (LAMMPS fix nve/sphere: half kick,
    drift, the force at the half-step velocity with the fluid of the end of the step, half
    kick; the force at the initial velocity to start), one step per communication step, with
    the reference force balance."""
    x0, v0, u0, a = (np.asarray(c, dtype=float) for c in (x0, v0, u0, a))

    def accel(v, t):
        return scene.acceleration(v, u0 + a * t, a)

    xs, vs = [x0], [v0]
    x, v = x0, v0
    carried = accel(v0, 0.0)
    for k in range(n):
        t = k * h
        if method == "explicit_euler":
            x, v = x + h * v, v + h * accel(v, t)
        else:
            half = v + 0.5 * h * carried
            x = x + h * half
            carried = accel(half, (k + 1) * h)
            v = half + 0.5 * h * carried
        xs.append(x)
        vs.append(v)
    return np.array(xs), np.array(vs)


@pytest.mark.parametrize("via", ["derivative", "acceleration"])
@pytest.mark.parametrize("method", ["explicit_euler", "velocity_verlet"])
def test_first_order_methods_on_the_fluid_path_are_their_own_recurrence(open_scene, scenes, method, via):
    """The same neutrally buoyant particle with the two first-order methods, which do not follow
    the fluid exactly: explicit Euler keeps v = u_f(t) but its position lags by a h t/2; velocity
    Verlet evaluates the drag at the half-step velocity against the fluid at the end of the step
    and settles a h/2 ahead of the fluid (as LAMMPS would). Reference: each method's recurrence
    (`first_order_recurrence`) on the reference force balance, to 1e-12; and the two closed
    forms of these offsets."""
    scene = scenes["TestNeutrallyBuoyant"].reference
    run = run_neutral(open_scene, method, via)
    x_ref, v_ref = first_order_recurrence(scene, method, NEUTRAL_H, NEUTRAL_N, NEUTRAL_X0, NEUTRAL_U0, NEUTRAL_U0,
                                          NEUTRAL_A)
    v_error = rel_max_error(run.velocity, v_ref)
    x_error = rel_max_error(run.position - np.asarray(NEUTRAL_X0), x_ref - np.asarray(NEUTRAL_X0))
    print(f"first order ({method}, {via}): v {v_error:.2e}, x {x_error:.2e}")
    assert v_error <= 1e-12
    assert x_error <= 1e-12
    t = run.time[:, None]
    a, fluid = np.asarray(NEUTRAL_A), np.asarray(NEUTRAL_U0) + np.asarray(NEUTRAL_A) * t
    if method == "explicit_euler":
        lagging = np.asarray(NEUTRAL_X0) + np.asarray(NEUTRAL_U0) * t + 0.5 * a * t * (t - NEUTRAL_H)
        assert rel_max_error(run.velocity, fluid) <= 1e-12
        assert rel_max_error(run.position - np.asarray(NEUTRAL_X0), lagging - np.asarray(NEUTRAL_X0)) <= 1e-12
    else:
        assert rel_error(run.velocity[-1] - fluid[-1], 0.5 * NEUTRAL_H * a) <= 1e-6


# ---------------------------------------------------------------------------------------------
# 4. An effect at zero is no effect, bit for bit


def assert_same_runs(a: Run, b: Run) -> None:
    for field in ("position", "velocity", "drag_force", "reynolds", "fluid_velocity", "steps"):
        x, y = getattr(a, field), getattr(b, field)
        assert (x is None) == (y is None), field
        if x is not None:
            assert np.array_equal(x, y), f"{field} differs: max |diff| = {np.max(np.abs(x - y))}"


EXACT_START = {
    **vector_values("particle.initial_position", (0.1, -0.2, 0.3)),
    **vector_values("particle.initial_velocity", (0.05, 0.02, -0.01)),
}


@pytest.mark.parametrize("method", list(METHODS))
def test_added_mass_with_coefficient_zero_is_no_added_mass(open_scene, method):
    """Sand in water with gravity, buoyancy and pressure gradient in an accelerating fluid
    (input derivatives): [effects.added_mass] coefficient = 0 and no added mass give identical
    trajectories, every output at every step compared exactly."""
    runs = [
        simulate(open_scene(name), 5e-3, 40, start={**EXACT_START, "solver.method": METHODS[method]},
                 u0=(0.02, 0.0, 0.1), a=(0.4, -0.3, 1.2), via="derivative")
        for name in ("TestAddedMassZero", "TestNoAddedMass")
    ]
    assert_same_runs(*runs)


@pytest.mark.parametrize("method", list(METHODS))
def test_slip_correction_with_zero_mean_free_path_is_no_slip_correction(open_scene, method):
    """A 0.2 um particle settling in a moving gas: mean_free_path = 0 and no slip correction
    give identical trajectories (exactly)."""
    start = {**EXACT_START, "solver.method": METHODS[method], **vector_values("fluid.velocity", (1e-3, 0.0, 2e-3))}
    runs = [simulate(open_scene(name), 1e-6, 40, start=start)
            for name in ("TestSlipCorrectionZero", "TestNoSlipCorrection")]
    assert_same_runs(*runs)
    # The control: with the default mean free path the motion differs.
    corrected = simulate(open_scene("TestSlipCorrectionZero"), 1e-6, 40,
                         start={**start, "slip_correction.mean_free_path": 6.65e-8})
    assert not np.array_equal(corrected.velocity, runs[0].velocity)


@pytest.mark.parametrize("method", list(METHODS))
def test_pressure_gradient_without_fluid_acceleration_is_no_pressure_gradient(open_scene, method):
    """Sand in a steady upward water stream (gravity, buoyancy): a declared pressure gradient
    with fluid.acceleration = 0 and no input derivatives gives exactly the numbers of the scene
    without it."""
    start = {**EXACT_START, "solver.method": METHODS[method], **vector_values("fluid.velocity", (0.0, 0.01, 0.05))}
    runs = [simulate(open_scene(name), 5e-3, 40, start=start)
            for name in ("TestPressureGradientOnly", "TestNoPressureGradient")]
    assert_same_runs(*runs)


# ---------------------------------------------------------------------------------------------
# 5. The capped Schiller-Naumann law


CAPPED_FLUID = (0.1, 0.2, -0.3)


@pytest.mark.parametrize("re", [1.0, 100.0, 999.0, 1001.0, 2000.0, 1e5])
def test_capped_drag_is_newton_above_re_1000_and_schiller_naumann_below(open_scene, scenes, re):
    """The drag force right after initialization, at a slip of Reynolds number `re` along
    (1, -2, 2)/3 in a moving fluid.

    Reference: above Re = 1000, F = -1/2 0.424 rho_f pi r^2 |w| w (Cd = 0.424, the Newton
    regime); below, F = -6 pi mu r (1 + 0.15 Re^0.687) w (Schiller-Naumann, the package's
    original reference). To 1e-13 relative; particle.reynolds to 1e-13 too."""
    scene = scenes["TestCappedDrag"].reference
    r, rho, mu = scene.radius, scene.fluid_density, scene.fluid_viscosity
    speed = re * mu / (rho * 2.0 * r)
    v0 = np.asarray(CAPPED_FLUID) + speed * np.array([1.0, -2.0, 2.0]) / 3.0
    w = v0 - np.asarray(CAPPED_FLUID)  # the slip exactly as the FMU forms it
    start = {**vector_values("particle.initial_velocity", v0), **vector_values("fluid.velocity", CAPPED_FLUID)}
    run = simulate(open_scene("TestCappedDrag"), 1e-3, 0, start=start)
    if re > 1000.0:
        expected = -0.5 * 0.424 * rho * math.pi * r**2 * float(ref.norm3(w)) * w
    else:
        expected = ref.drag_force(v0, CAPPED_FLUID, r, rho, mu)
    assert rel_error(run.drag_force[0], expected) <= 1e-13, (run.drag_force[0], expected)
    assert abs(run.reynolds[0] / ref.reynolds(w, r, rho, mu) - 1.0) <= 1e-13
    assert abs(run.reynolds[0] / re - 1.0) <= 1e-12


# ---------------------------------------------------------------------------------------------
# 6. Bad scenes: refused at build time, or at fmi2Instantiate when the FMU's copy is corrupted


BAD_SCENES = {
    "unknown-key": ("[model]\nname = \"TestBadKey\"\n\n[particle]\nradius = 1e-4\ncolour = \"red\"\n",
                    6, "particle.colour", "unknown field"),
    "wrong-type": ("[model]\nname = \"TestBadType\"\n\n[fluid]\ndensity = \"heavy\"\n",
                   5, "fluid.density", "invalid type"),
    "negative-radius": ("[model]\nname = \"TestBadRadius\"\n[fluid]\ndensity = 998.0\n[particle]\n"
                        "density = 1.2\nradius = -5e-4\n", 7, "particle.radius", "-0.0005"),
    "negative-added-mass": ("[model]\nname = \"TestBadAddedMass\"\n[effects.gravity]\n[effects.added_mass]\n"
                            "coefficient = -1.0\n", 5, "effects.added_mass.coefficient", "-1"),
    "buoyancy-without-gravity": ("[model]\nname = \"TestBadBuoyancy\"\n[fluid]\ndensity = 998.0\n\n"
                                 "[effects.buoyancy]\n", 6, "effects.buoyancy", "gravity"),
}


@pytest.mark.parametrize("case", list(BAD_SCENES))
def test_bad_scene_is_refused_at_build_time_naming_file_line_and_key(tmp_path, case):
    """`cargo xtask scene bad.toml` exits non-zero, writes no FMU, and its stderr names the
    file, the line and the key as FILE:LINE: KEY: ..., and says what is wrong."""
    text, line, key, what = BAD_SCENES[case]
    path = tmp_path / f"{case}.toml"
    path.write_text(text)
    name = tomllib.loads(text)["model"]["name"]
    fmu = fmu_dir() / f"{name}.fmu"
    fmu.unlink(missing_ok=True)
    done = xtask_scene(path)
    assert done.returncode != 0, done.stdout
    assert f"{path}:{line}: {key}: " in done.stderr, done.stderr
    message = done.stderr.split(f"{path}:{line}: {key}: ", 1)[1].splitlines()[0]
    assert what in message, done.stderr
    assert not fmu.exists()


def corrupt_wrong_type(text: str) -> str:
    return re.sub(r"(?m)^radius = .*$", 'radius = "half a millimetre"', text)


def corrupt_negative_radius(text: str) -> str:
    return re.sub(r"(?m)^radius = .*$", "radius = -0.5e-3", text)


def corrupt_unknown_key(text: str) -> str:
    return text.replace("[effects.added_mass]\n", "[effects.added_mass]\nmass = 1.0\n")


def corrupt_other_scene(text: str) -> str:
    return re.sub(r"(?m)^radius = .*$", "radius = 0.6e-3", text)


def line_of(text: str, needle: str) -> int:
    return text[: text.index(needle)].count("\n") + 1


@pytest.mark.parametrize(
    "case",
    ["wrong-type", "negative-radius", "unknown-key", "other-scene", "not-utf8", "missing"],
)
def test_corrupted_scene_inside_the_fmu_gives_a_null_instance_with_a_reason(scenes, tmp_path, case):
    """The BubbleInWater FMU extracted, its resources/scene.toml corrupted, then instantiated
    through FMU2Slave with that unzipDirectory: fmi2Instantiate returns NULL (fmpy raises), and
    the logged error says why -- naming resources/scene.toml, the line and the key for a bad
    scene, the GUID for a valid scene that is not the one described, the file for an unreadable
    or missing one."""
    built = scenes["BubbleInWater"]
    unzipdir = tmp_path / "fmu"
    shutil.copytree(built.unzipdir, unzipdir)
    scene_file = unzipdir / "resources" / "scene.toml"
    text = scene_file.read_text()
    if case == "wrong-type":
        text = corrupt_wrong_type(text)
        expect = [f"resources/scene.toml:{line_of(text, 'radius = ')}: particle.radius", "invalid type"]
    elif case == "negative-radius":
        text = corrupt_negative_radius(text)
        expect = [f"resources/scene.toml:{line_of(text, 'radius = ')}: particle.radius", "> 0"]
    elif case == "unknown-key":
        text = corrupt_unknown_key(text)
        expect = [f"resources/scene.toml:{line_of(text, 'mass = 1.0')}: effects.added_mass.mass", "unknown field"]
    elif case == "other-scene":
        text = corrupt_other_scene(text)
        expect = ["fmuGUID", built.model_description.guid, "resources/scene.toml"]
    if case == "not-utf8":
        scene_file.write_bytes(b"[model]\nname = \"BubbleInWater\xff\xfe\"\n")
        expect = ["scene.toml", "cannot read"]
    elif case == "missing":
        scene_file.unlink()
        expect = ["scene.toml", "cannot read"]
    else:
        scene_file.write_text(text)
    s = LoggedSlave(str(unzipdir), built.model_description, instance_name="corrupted", instantiate=False)
    try:
        with pytest.raises(Exception, match="instantiate"):
            s.instantiate()
        errors = "\n".join(m.message for m in s.errors())
        assert errors.startswith("fmi2Instantiate"), s.log_text()
        for needle in expect:
            assert needle in errors, s.log_text()
    finally:
        s.free()


# ---------------------------------------------------------------------------------------------
# 7. The stiff bubble: every unconditionally stable method, steps from 1e-4 s to 1 s


COMMUNICATION_STEPS = [1e-4, 1e-3, 1e-2, 0.1, 1.0]


def steps_to_terminal(h: float) -> int:
    """1 s of simulated time (175 relaxation times of the bubble), and at least 60 communication
    steps: exponential Euler freezes the drag coefficient over a step, so with one step per
    second it reaches the terminal slip by fixed-point iteration."""
    return max(round(1.0 / h), 60)


@pytest.mark.parametrize("name", ["BubbleInWater", "TestBubbleNoAddedMass"])
@pytest.mark.parametrize("h", COMMUNICATION_STEPS)
@pytest.mark.parametrize("method", UNCONDITIONALLY_STABLE)
def test_stiff_bubble_lands_on_the_terminal_velocity_with_unconditionally_stable_methods(
    open_scene, scenes, name, h, method
):
    """The bubble (rho_p/rho_f = 1.2e-3) from rest, with added mass (relaxation time ~6 ms) and
    without (~15 us: h/tau up to 7e4). Every output finite at every step, and the velocity on
    the brentq terminal velocity to 1e-9 at the end."""
    bubble = scenes[name].reference
    run = simulate(open_scene(name), h, steps_to_terminal(h), start={"solver.method": METHODS[method]})
    for field in (run.position, run.velocity, run.drag_force, run.reynolds):
        assert np.all(np.isfinite(field))
    error = rel_error(run.velocity[-1], ref.effects.terminal_velocity(bubble))
    print(f"stiff {name} {method} h={h}: terminal {error:.2e}, steps/comm {run.steps.max()}")
    assert error <= 1e-9


@pytest.mark.parametrize("name", ["BubbleInWater", "TestBubbleNoAddedMass"])
@pytest.mark.parametrize("h", COMMUNICATION_STEPS)
@pytest.mark.parametrize("method", EXPLICIT_FIXED_STEP)
def test_stiff_bubble_explicit_methods_sub_step_and_stay_finite(open_scene, scenes, name, h, method):
    """The explicit fixed-step methods with solver.step = 0: where h exceeds the stability limit
    c/(beta (1 + alpha)) at the terminal slip (c = 2; 2.785 for RK4) they sub-step (solver.steps
    at least h/limit, never fmi2Discard) and every output stays finite at every step.

    Every one of them also lands on the brentq terminal velocity to 1e-9. For RK4 this needs the
    check at the end of each automatic sub-step: sized to 0.9 of its limit at the slip where it
    starts, an RK4 step from rest overshoots to a slip with several times the stiffness, and
    before the check the bubble's velocity jumped by orders of magnitude from step to step
    (finite, never settling).
    """
    bubble = scenes[name].reference
    terminal = ref.effects.terminal_velocity(bubble)
    # The stiffest rate at the terminal slip, beta (1 + alpha) with alpha = 0.687 q/(1 + q).
    s = float(terminal[2])
    q = ref.SN_COEFFICIENT * bubble.reynolds(s) ** ref.SN_EXPONENT
    rate = bubble.drag_coefficient(s) / bubble.effective_mass * (1.0 + ref.SN_EXPONENT * q / (1.0 + q))
    limit = (2.785 if method == "rk4" else 2.0) / rate
    steps = steps_to_terminal(h)
    if method == "rk4" and h <= limit:
        # One RK4 step per communication step damps an error by |R(-h*rate)|, R the method's
        # stability polynomial: close to the limit that is near 1 (0.87 at h = 0.966 of it), so
        # the run is made long enough for the error to fall below 1e-11.
        z = -h * rate
        damping = abs(1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24)
        steps = max(steps, math.ceil(math.log(1e-11) / math.log(damping)))
    start = {"solver.method": METHODS[method], "solver.step": 0.0}
    run = simulate(open_scene(name), h, steps, start=start)
    for field in (run.position, run.velocity, run.drag_force, run.reynolds):
        assert np.all(np.isfinite(field))
    if h > limit:
        assert run.steps[-1] >= math.floor(h / limit), (run.steps[-1], h / limit)
    error = rel_error(run.velocity[-1], terminal)
    print(f"explicit {name} {method} h={h}: terminal {error:.2e}, steps {run.steps.max()}, h/limit {h / limit:.3g}")
    assert error <= 1e-9
