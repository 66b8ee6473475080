"""The physics of the reference model of the ParticleDrag FMU, and its closed forms.

The model: one rigid sphere of radius r and density rho_p in a uniform fluid of velocity u_f,
density rho_f and dynamic viscosity mu,

    dx/dt = v
    m dv/dt = F_drag + F_body

    w      = v - u_f                                  (slip velocity)
    Re     = rho_f |w| 2r / mu                        (particle Reynolds number)
    F_drag = -6 pi mu r (1 + 0.15 Re^0.687) w         (Schiller-Naumann)
    m      = 4/3 pi r^3 rho_p
    F_body = m g                     with gravity only,
             m g (1 - rho_f/rho_p)   with gravity and buoyancy,
             0                       without gravity (buoyancy alone does nothing).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Sequence

import numpy as np
from scipy.optimize import brentq

#: Schiller-Naumann coefficient and exponent.
SN_COEFFICIENT = 0.15
SN_EXPONENT = 0.687

#: Standard gravity [m/s2], the FMU's default gravity.z is -STANDARD_GRAVITY.
STANDARD_GRAVITY = 9.80665


# ---------------------------------------------------------------------------------------------
# Small vector helpers


def norm3(w) -> np.ndarray | float:
    """Euclidean norm over the last axis that neither overflows nor underflows.

    np.hypot scales internally, so |w| is right for components of 1e200 (where the naive
    sqrt(x^2 + y^2 + z^2) gives inf) and of 1e-200 (where it gives 0).
    """
    w = np.asarray(w, dtype=float)
    return np.hypot(np.hypot(w[..., 0], w[..., 1]), w[..., 2])


def vec3(v: Sequence[float]) -> np.ndarray:
    """A float64 3-vector."""
    a = np.asarray(v, dtype=float).reshape(3)
    return a.copy()


# ---------------------------------------------------------------------------------------------
# The physics


def particle_mass(radius: float, density: float) -> float:
    """m = 4/3 pi r^3 rho_p [kg]."""
    return 4.0 / 3.0 * math.pi * radius**3 * density


def stokes_time(radius: float, particle_density: float, viscosity: float) -> float:
    """Stokes response time tau = m / (6 pi mu r) = rho_p (2r)^2 / (18 mu) [s]."""
    return particle_mass(radius, particle_density) / (6.0 * math.pi * viscosity * radius)


def reynolds(w, radius: float, fluid_density: float, viscosity: float):
    """Re = rho_f |w| 2r / mu for slip velocity w (last axis = components)."""
    return fluid_density * norm3(w) * 2.0 * radius / viscosity


def sn_correction(re):
    """Schiller-Naumann correction q = 0.15 Re^0.687 (0 at Re = 0)."""
    return SN_COEFFICIENT * np.power(re, SN_EXPONENT)


def drag_coefficient(w, radius: float, fluid_density: float, viscosity: float):
    """k(|w|) = 6 pi mu r (1 + 0.15 Re^0.687) [kg/s]; the drag force is -k w."""
    re = reynolds(w, radius, fluid_density, viscosity)
    return 6.0 * math.pi * viscosity * radius * (1.0 + sn_correction(re))


def drag_force(v, u_f, radius: float, fluid_density: float, viscosity: float) -> np.ndarray:
    """F_drag = -k(|v - u_f|) (v - u_f) [N]; v and u_f may be (..., 3) arrays."""
    w = np.asarray(v, dtype=float) - np.asarray(u_f, dtype=float)
    k = drag_coefficient(w, radius, fluid_density, viscosity)
    return -np.asarray(k)[..., None] * w


def body_acceleration(
    gravity: Sequence[float],
    gravity_enabled: bool,
    buoyancy_enabled: bool,
    particle_density: float,
    fluid_density: float,
) -> np.ndarray:
    """Acceleration from the body forces: 0, g, or g (1 - rho_f/rho_p)."""
    if not gravity_enabled:
        return np.zeros(3)
    g = vec3(gravity)
    if buoyancy_enabled:
        return g * (1.0 - fluid_density / particle_density)
    return g


# ---------------------------------------------------------------------------------------------
# A scene: parameters and (constant) inputs, with the FMU's defaults


@dataclasses.dataclass(frozen=True)
class Fluid:
    """The fluid inputs over one communication interval."""

    velocity: tuple = (0.0, 0.0, 0.0)
    density: float = 1.2
    viscosity: float = 1.8e-5


@dataclasses.dataclass(frozen=True)
class Scene:
    """Everything that defines a run. The defaults are the FMU's documented start values."""

    radius: float = 50e-6
    particle_density: float = 2650.0
    initial_position: tuple = (0.0, 0.0, 0.0)
    initial_velocity: tuple = (0.0, 0.0, 0.0)
    gravity_enabled: bool = False
    gravity: tuple = (0.0, 0.0, -STANDARD_GRAVITY)
    buoyancy_enabled: bool = False
    fluid_velocity: tuple = (0.0, 0.0, 0.0)
    fluid_density: float = 1.2
    fluid_viscosity: float = 1.8e-5

    @property
    def mass(self) -> float:
        return particle_mass(self.radius, self.particle_density)

    @property
    def fluid(self) -> Fluid:
        """The constant fluid of the scene (the inputs' start values)."""
        return Fluid(tuple(self.fluid_velocity), self.fluid_density, self.fluid_viscosity)

    def tau(self, viscosity: float | None = None) -> float:
        """Stokes response time in the scene's fluid (or in `viscosity`)."""
        mu = self.fluid_viscosity if viscosity is None else viscosity
        return stokes_time(self.radius, self.particle_density, mu)

    def body_acceleration(self, fluid_density: float | None = None) -> np.ndarray:
        rho_f = self.fluid_density if fluid_density is None else fluid_density
        return body_acceleration(
            self.gravity, self.gravity_enabled, self.buoyancy_enabled, self.particle_density, rho_f
        )

    def start_values(self) -> dict:
        """The scene as fmpy start values (variable name -> value)."""
        sv = {
            "particle.radius": self.radius,
            "particle.density": self.particle_density,
            "gravity.enabled": bool(self.gravity_enabled),
            "buoyancy.enabled": bool(self.buoyancy_enabled),
            "fluid.density": self.fluid_density,
            "fluid.viscosity": self.fluid_viscosity,
        }
        for i, c in enumerate("xyz"):
            sv[f"particle.initial_position.{c}"] = float(self.initial_position[i])
            sv[f"particle.initial_velocity.{c}"] = float(self.initial_velocity[i])
            sv[f"gravity.{c}"] = float(self.gravity[i])
            sv[f"fluid.velocity.{c}"] = float(self.fluid_velocity[i])
        return sv


# ---------------------------------------------------------------------------------------------
# The ODE over one communication interval


def rhs_factory(scene: Scene, fluid: Fluid) -> Callable:
    """The right-hand side f(t, y) of the 6-dimensional ODE y = (x, v), with `fluid` held constant."""
    u = vec3(fluid.velocity)
    a_body = scene.body_acceleration(fluid.density)
    inv_m = 1.0 / scene.mass
    stokes = 6.0 * math.pi * fluid.viscosity * scene.radius
    re_per_speed = 2.0 * scene.radius * fluid.density / fluid.viscosity

    def rhs(_t, y):
        w = y[3:] - u
        speed = math.hypot(math.hypot(w[0], w[1]), w[2])
        k = stokes * (1.0 + SN_COEFFICIENT * (re_per_speed * speed) ** SN_EXPONENT)
        dv = a_body - (k * inv_m) * w
        return np.concatenate((y[3:], dv))

    return rhs


# ---------------------------------------------------------------------------------------------
# Closed forms


def stokes_velocity(t, v0, u_f, a, tau) -> np.ndarray:
    """Stokes-regime velocity v(t) = u_f + a tau + (v0 - u_f - a tau) e^(-t/tau).

    Exact for the linear drag -6 pi mu r w with a constant body acceleration a; valid for the
    Schiller-Naumann law only while 0.15 Re^0.687 << 1. `t` may be an array (result (N, 3)).
    """
    t = np.asarray(t, dtype=float)[..., None]
    v_inf = vec3(u_f) + vec3(a) * tau
    return v_inf + (vec3(v0) - v_inf) * np.exp(-t / tau)


def stokes_position(t, x0, v0, u_f, a, tau) -> np.ndarray:
    """Integral of stokes_velocity: x0 + (u_f + a tau) t + (v0 - u_f - a tau) tau (1 - e^(-t/tau))."""
    t = np.asarray(t, dtype=float)[..., None]
    v_inf = vec3(u_f) + vec3(a) * tau
    return vec3(x0) + v_inf * t + (vec3(v0) - v_inf) * tau * (-np.expm1(-t / tau))


def terminal_slip_speed(
    radius: float,
    particle_density: float,
    fluid_density: float,
    viscosity: float,
    g: float = STANDARD_GRAVITY,
    buoyancy: bool = False,
) -> float:
    """Terminal slip speed s > 0 with k(s) s = m g (1 - rho_f/rho_p) (or m g), by brentq.

    The net weight is taken in magnitude: a particle lighter than the fluid rises at this
    speed. k(s) >= 6 pi mu r, so the Stokes terminal speed bounds the root from above.
    """
    m = particle_mass(radius, particle_density)
    factor = (1.0 - fluid_density / particle_density) if buoyancy else 1.0
    weight = m * abs(g) * abs(factor)
    if weight == 0.0:
        return 0.0
    stokes = 6.0 * math.pi * viscosity * radius
    re_per_speed = 2.0 * radius * fluid_density / viscosity

    def residual(s):
        return stokes * (1.0 + SN_COEFFICIENT * (re_per_speed * s) ** SN_EXPONENT) * s - weight

    upper = weight / stokes
    return brentq(residual, 0.0, upper, xtol=1e-300, rtol=4 * np.finfo(float).eps, maxiter=500)


def terminal_velocity(scene: Scene) -> np.ndarray:
    """The velocity the scene's particle tends to: u_f + (terminal slip) along the net weight."""
    a = scene.body_acceleration()
    u = vec3(scene.fluid_velocity)
    a_norm = float(norm3(a))
    if a_norm == 0.0:
        return u
    g_norm = float(norm3(vec3(scene.gravity)))
    s = terminal_slip_speed(
        scene.radius,
        scene.particle_density,
        scene.fluid_density,
        scene.fluid_viscosity,
        g_norm,
        scene.buoyancy_enabled,
    )
    return u + s * a / a_norm
