"""The ParticleDrag model written as a pythonfmu slave: the peer (b) of benches/peers.py.

``pythonfmu build -f benches/peers_pythonfmu.py`` makes ``ParticleDragPy.fmu`` (benches/peers.py
does it in a temporary directory). pythonfmu ships its FMI export library prebuilt
(``binaries/linux64/*.so``); no C compiler is needed. The FMU runs this file in the Python of the
process that loads it (fmpy's), so numpy and scipy must be importable there.

The equations are written here again, in plain Python floats, from the physics of docs/physics.md (not from
the Rust code nor from particle_drag_reference): Schiller-Naumann drag, optionally divided by the
Cunningham factor, gravity and buoyancy,

    m dv/dt = -k(|w|)/Cc w + m g [gravity] - rho_f V g [buoyancy],  dx/dt = v,  w = v - u_f
    k = 6 pi mu r (1 + 0.15 Re^0.687),  Re = rho_f |w| 2r / mu,  Cc = 1 + Kn (1.257 + 0.4 e^(-1.1/Kn))

Each do_step is one ``scipy.integrate.solve_ivp`` call over [0, h] from the current state with the
inputs held (``solver.method``, default LSODA: it switches to BDF by itself on stiff scenes such as
the 0.1 um aerosol, so one setting serves every scene; rtol = ``solver.tolerance``, default 1e-9 as
the Rust FMU's). The absolute tolerances follow the Rust FMU's error norm: velocities against the
step's velocity scale (the largest of |v|, |w| and the terminal slip a/beta of Stokes drag),
positions against that scale times h. The module-level functions are also what benches/peers.py
times as the hand-written scipy script (c), so (b) and (c) differ only by the FMI layer.
"""

from __future__ import annotations

import dataclasses
import math

from pythonfmu import Boolean, Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real, String
from pythonfmu.enums import Fmi2Status
from scipy.integrate import solve_ivp

SN_COEFFICIENT, SN_EXPONENT = 0.15, 0.687


@dataclasses.dataclass(frozen=True)
class Physics:
    """The parameters and (held) inputs of one communication step."""

    radius: float
    particle_density: float
    fluid_density: float
    fluid_viscosity: float
    fluid_velocity: tuple[float, float, float]
    #: None: no gravity.
    gravity: tuple[float, float, float] | None
    buoyancy: bool
    #: None or 0: no slip correction.
    mean_free_path: float | None

    @property
    def mass(self) -> float:
        return self.particle_density * 4.0 / 3.0 * math.pi * self.radius**3

    @property
    def stokes_coefficient(self) -> float:
        """6 pi mu r / Cc [kg/s]."""
        k0 = 6.0 * math.pi * self.fluid_viscosity * self.radius
        if self.mean_free_path:
            kn = self.mean_free_path / self.radius
            k0 /= 1.0 + kn * (1.257 + 0.4 * math.exp(-1.1 / kn))
        return k0

    @property
    def body_acceleration(self) -> tuple[float, float, float]:
        """g, g (1 - rho_f/rho_p) with buoyancy, or 0 [m/s2]."""
        if self.gravity is None:
            return (0.0, 0.0, 0.0)
        factor = 1.0 - self.fluid_density / self.particle_density if self.buoyancy else 1.0
        return tuple(factor * g for g in self.gravity)


def right_hand_side(p: Physics):
    """f(t, y) of y = (x, v), as a list (plain floats: cheaper than numpy for six components)."""
    ux, uy, uz = p.fluid_velocity
    ax, ay, az = p.body_acceleration
    rate0 = p.stokes_coefficient / p.mass
    re_per_speed = 2.0 * p.radius * p.fluid_density / p.fluid_viscosity

    def f(_t, y):
        vx, vy, vz = y[3], y[4], y[5]
        wx, wy, wz = vx - ux, vy - uy, vz - uz
        speed = math.sqrt(wx * wx + wy * wy + wz * wz)
        rate = rate0 * (1.0 + SN_COEFFICIENT * (re_per_speed * speed) ** SN_EXPONENT)
        return [vx, vy, vz, ax - rate * wx, ay - rate * wy, az - rate * wz]

    return f


def absolute_tolerances(p: Physics, y, h: float, tolerance: float) -> list[float]:
    """tolerance x (scale h, scale h, scale h, scale, scale, scale), scale = the step's velocity scale."""
    v = [abs(c) for c in y[3:]]
    w = [abs(y[3 + i] - p.fluid_velocity[i]) for i in range(3)]
    terminal = max(abs(a) for a in p.body_acceleration) * p.mass / p.stokes_coefficient
    scale = max(max(v), max(w), terminal, 2.2250738585072014e-308)
    return [tolerance * scale * h] * 3 + [tolerance * scale] * 3


def advance(p: Physics, y, h: float, method: str = "LSODA", tolerance: float = 1e-9, rhs=None):
    """(state after h, accepted steps): one solve_ivp call over [0, h] from y. Raises RuntimeError."""
    f = right_hand_side(p) if rhs is None else rhs
    sol = solve_ivp(f, (0.0, h), list(y), method=method, rtol=tolerance, atol=absolute_tolerances(p, y, h, tolerance))
    if not sol.success:
        raise RuntimeError(f"{method}: {sol.message}")
    return [float(c) for c in sol.y[:, -1]], len(sol.t) - 1


AXES = "xyz"


class ParticleDragPy(Fmi2Slave):
    """A sphere under Schiller-Naumann drag (optional slip correction, gravity, buoyancy), pythonfmu."""

    author = "particle-drag-fmu"
    description = "Peer of ParticleDrag.fmu for benches/peers.py: the same model in Python, solve_ivp per step"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        # The start values of the default ParticleDrag.fmu; the bench sets each scene's.
        self.values = {
            "particle.radius": 50e-6,
            "particle.density": 2650.0,
            "fluid.density": 1.2,
            "fluid.viscosity": 1.8e-5,
            "slip_correction.mean_free_path": 0.0,
            "solver.tolerance": 1e-9,
            "gravity.enabled": False,
            "buoyancy.enabled": False,
            "solver.method": "LSODA",
            "solver.steps": 0,
        }
        for c, g in zip(AXES, (0.0, 0.0, -9.80665), strict=True):
            self.values[f"gravity.{c}"] = g
        for stem in ("particle.initial_position", "particle.initial_velocity", "fluid.velocity"):
            for c in AXES:
                self.values[f"{stem}.{c}"] = 0.0
        self.state = [0.0] * 6

        parameter = {"causality": Fmi2Causality.parameter, "variability": Fmi2Variability.tunable}
        real_parameters = ["particle.radius", "particle.density", "slip_correction.mean_free_path", "solver.tolerance"]
        real_parameters += [f"{stem}.{c}" for stem in ("particle.initial_position", "particle.initial_velocity",
                                                       "gravity") for c in AXES]
        for name in real_parameters:
            self.register_variable(Real(name, **parameter, **self.accessors(name)))
        for name in ("gravity.enabled", "buoyancy.enabled"):
            self.register_variable(Boolean(name, **parameter, **self.accessors(name)))
        self.register_variable(String("solver.method", **parameter, **self.accessors("solver.method")))
        for name in ["fluid.density", "fluid.viscosity"] + [f"fluid.velocity.{c}" for c in AXES]:
            self.register_variable(Real(name, causality=Fmi2Causality.input, **self.accessors(name)))
        for i, name in enumerate(f"particle.{q}.{c}" for q in ("position", "velocity") for c in AXES):
            self.register_variable(
                Real(name, causality=Fmi2Causality.output, getter=lambda i=i: self.state[i], setter=None)
            )
        steps = Integer("solver.steps", causality=Fmi2Causality.output, variability=Fmi2Variability.discrete,
                        getter=lambda: self.values["solver.steps"], setter=None)
        self.register_variable(steps)

    def accessors(self, name: str) -> dict:
        def setter(value, name=name):
            self.values[name] = value

        return {"getter": lambda: self.values[name], "setter": setter}

    def physics(self) -> Physics:
        v = self.values
        gravity = tuple(v[f"gravity.{c}"] for c in AXES) if v["gravity.enabled"] else None
        return Physics(
            radius=v["particle.radius"],
            particle_density=v["particle.density"],
            fluid_density=v["fluid.density"],
            fluid_viscosity=v["fluid.viscosity"],
            fluid_velocity=tuple(v[f"fluid.velocity.{c}"] for c in AXES),
            gravity=gravity,
            buoyancy=bool(v["buoyancy.enabled"]) and gravity is not None,
            mean_free_path=v["slip_correction.mean_free_path"] or None,
        )

    def exit_initialization_mode(self):
        self.state = [self.values[f"particle.initial_{q}.{c}"] for q in ("position", "velocity") for c in AXES]

    def do_step(self, current_time: float, step_size: float) -> bool:
        try:
            self.state, self.values["solver.steps"] = advance(
                self.physics(), self.state, step_size, self.values["solver.method"], self.values["solver.tolerance"]
            )
        except RuntimeError as e:
            self.log(f"do_step at t = {current_time}: {e}", Fmi2Status.error)
            return False
        return True
