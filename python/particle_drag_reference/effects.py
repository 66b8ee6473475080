"""The effects a scene can declare beyond drag, as reference equations (numpy/scipy only).

Written from the equations of the physics notes ("Effects beyond drag, in the slip frame"),
never from the FMU's code. The force balance is written in SI units, force by force, in the
particle's (not the slip) frame:

    V   = 4/3 pi r^3,  m = rho_p V,  C = added-mass coefficient (0 without added mass)
    m_e = m + C rho_f V                                      (effective mass)
    w   = v - u_f(t),  a_f = du_f/dt                         (slip; uniform fluid, Du_f/Dt = a_f)

    m_e dv/dt = F_drag
              + m g                 [gravity]
              - rho_f V g           [buoyancy, only with gravity]
              + rho_f V a_f         [pressure gradient]
              + C rho_f V a_f       [added mass: the fluid's part; its -C rho_f V dv/dt is in m_e]

    F_drag = -k(|w|) / Cc * w
    k      = 6 pi mu r                                       (stokes)
             6 pi mu r (1 + 0.15 Re^0.687)                   (schiller_naumann)
             as schiller_naumann for Re <= 1000, and
             1/2 * 0.424 * rho_f * pi r^2 |w|  above         (schiller_naumann_capped: Cd = 0.424)
    Re     = rho_f |w| 2r / mu
    Cc     = 1 + Kn (1.257 + 0.4 exp(-1.1/Kn)),  Kn = lambda/r   (Cunningham; 1 without it)

The fluid velocity of a run is linear in time, u_f(t) = u0 + a_f t (a_f = 0: a steady fluid).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Sequence

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from .model import SN_COEFFICIENT, SN_EXPONENT, STANDARD_GRAVITY, norm3, vec3

#: Drag coefficient of the capped law above CAP_REYNOLDS (the Newton regime).
CAPPED_CD = 0.424
#: Reynolds number above which the capped law holds Cd at CAPPED_CD.
CAP_REYNOLDS = 1000.0

DRAG_LAWS = ("schiller_naumann", "stokes", "schiller_naumann_capped")


def cunningham_factor(mean_free_path: float | None, radius: float) -> float:
    """Cc = 1 + Kn (1.257 + 0.4 e^(-1.1/Kn)), Kn = lambda/r (Davies 1945); 1 for None or lambda = 0."""
    if not mean_free_path:
        return 1.0
    kn = mean_free_path / radius
    return 1.0 + kn * (1.257 + 0.4 * math.exp(-1.1 / kn))


@dataclasses.dataclass(frozen=True)
class EffectScene:
    """A particle and a fluid with the effects a scene declares (None / False: not declared)."""

    radius: float
    particle_density: float
    fluid_density: float
    fluid_viscosity: float
    drag_law: str = "schiller_naumann"
    gravity: tuple | None = None
    buoyancy: bool = False
    pressure_gradient: bool = False
    added_mass: float | None = None
    mean_free_path: float | None = None

    def __post_init__(self):
        if self.drag_law not in DRAG_LAWS:
            raise ValueError(f"unknown drag law {self.drag_law!r}")
        if self.buoyancy and self.gravity is None:
            raise ValueError("buoyancy needs gravity")

    # -- masses --------------------------------------------------------------------------

    @property
    def volume(self) -> float:
        return 4.0 / 3.0 * math.pi * self.radius**3

    @property
    def mass(self) -> float:
        return self.particle_density * self.volume

    @property
    def displaced_mass(self) -> float:
        """rho_f V: the mass of the fluid the particle displaces."""
        return self.fluid_density * self.volume

    @property
    def effective_mass(self) -> float:
        """m_e = m + C rho_f V."""
        c = self.added_mass or 0.0
        return self.mass + c * self.displaced_mass

    # -- drag ----------------------------------------------------------------------------

    @property
    def cunningham(self) -> float:
        return cunningham_factor(self.mean_free_path, self.radius)

    def reynolds(self, speed: float) -> float:
        return self.fluid_density * speed * 2.0 * self.radius / self.fluid_viscosity

    def drag_coefficient(self, speed: float) -> float:
        """k(|w|)/Cc [kg/s]: the drag force is -(this) w."""
        stokes = 6.0 * math.pi * self.fluid_viscosity * self.radius
        re = self.reynolds(speed)
        if self.drag_law == "stokes":
            k = stokes
        elif self.drag_law == "schiller_naumann_capped" and re > CAP_REYNOLDS:
            k = 0.5 * CAPPED_CD * self.fluid_density * math.pi * self.radius**2 * speed
        else:
            k = stokes * (1.0 + SN_COEFFICIENT * re**SN_EXPONENT)
        return k / self.cunningham

    def drag_force(self, w) -> np.ndarray:
        """F_drag = -k(|w|)/Cc w [N] at slip w."""
        w = vec3(w)
        return -self.drag_coefficient(float(norm3(w))) * w

    # -- the other forces ----------------------------------------------------------------

    def body_force(self) -> np.ndarray:
        """m g [gravity] - rho_f V g [buoyancy] [N]."""
        if self.gravity is None:
            return np.zeros(3)
        g = vec3(self.gravity)
        force = self.mass * g
        if self.buoyancy:
            force = force - self.displaced_mass * g
        return force

    def fluid_acceleration_force(self, a_f) -> np.ndarray:
        """rho_f V a_f [pressure gradient] + C rho_f V a_f [added mass, the fluid's part] [N]."""
        a_f = vec3(a_f)
        force = np.zeros(3)
        if self.pressure_gradient:
            force = force + self.displaced_mass * a_f
        if self.added_mass is not None:
            force = force + self.added_mass * self.displaced_mass * a_f
        return force

    def acceleration(self, v, u_f, a_f) -> np.ndarray:
        """dv/dt = (F_drag + body forces + fluid-acceleration forces) / m_e."""
        w = vec3(v) - vec3(u_f)
        total = self.drag_force(w) + self.body_force() + self.fluid_acceleration_force(a_f)
        return total / self.effective_mass

    def rhs(self, u0, a_f) -> Callable:
        """f(t, y) of y = (x, v) in a fluid u_f(t) = u0 + a_f t."""
        u0, a_f = vec3(u0), vec3(a_f)
        explicit = self.body_force() + self.fluid_acceleration_force(a_f)
        m_e = self.effective_mass

        def f(t, y):
            w = y[3:] - (u0 + a_f * t)
            speed = math.hypot(math.hypot(w[0], w[1]), w[2])
            dv = (explicit - self.drag_coefficient(speed) * w) / m_e
            return np.concatenate((y[3:], dv))

        return f


# ---------------------------------------------------------------------------------------------
# Terminal velocity in a fluid at rest (or in uniform motion)


def terminal_slip_speed(scene: EffectScene) -> float:
    """s > 0 with k(s)/Cc s = |m g - rho_f V g| (the body forces' magnitude), by brentq.

    In a steady fluid a_f = 0, so neither the pressure gradient nor the added mass acts on the
    terminal state (the added mass only slows the approach to it). Every law has k(s) >=
    6 pi mu r or grows with s, so the Stokes speed |F|/(6 pi mu r/Cc) bounds the root from
    above for the Schiller-Naumann laws.
    """
    force = float(norm3(scene.body_force()))
    if force == 0.0:
        return 0.0

    def residual(s):
        return scene.drag_coefficient(s) * s - force

    upper = force / scene.drag_coefficient(0.0)
    if scene.drag_law == "stokes":
        return upper
    return brentq(residual, 0.0, upper, xtol=1e-300, rtol=4 * np.finfo(float).eps, maxiter=500)


def terminal_velocity(scene: EffectScene, fluid_velocity=(0.0, 0.0, 0.0)) -> np.ndarray:
    """u_f + s F/|F| with F the body forces: where the particle settles (or rises) to."""
    force = scene.body_force()
    magnitude = float(norm3(force))
    u = vec3(fluid_velocity)
    if magnitude == 0.0:
        return u
    return u + terminal_slip_speed(scene) * force / magnitude


# ---------------------------------------------------------------------------------------------
# Trajectories by solve_ivp


def solve(
    scene: EffectScene,
    times: Sequence[float],
    x0=(0.0, 0.0, 0.0),
    v0=(0.0, 0.0, 0.0),
    u0=(0.0, 0.0, 0.0),
    a_f=(0.0, 0.0, 0.0),
    *,
    rtol: float = 1e-12,
    method: str = "DOP853",
) -> tuple[np.ndarray, np.ndarray]:
    """Position and velocity at `times` (shape (N, 3) each) in the fluid u_f(t) = u0 + a_f t.

    The integration restarts at every point of `times` (no dense-output interpolation), with
    absolute tolerances 1e-16 of the run's velocity and displacement scales (so `rtol`
    governs, also for a slip that stays near zero).
    """
    times = np.asarray(times, dtype=float)
    f = scene.rhs(u0, a_f)
    u0, a_f = vec3(u0), vec3(a_f)
    duration = float(times[-1] - times[0]) if len(times) > 1 else 0.0
    v_scale = max(
        float(norm3(vec3(v0))),
        float(norm3(u0)),
        float(norm3(a_f)) * duration,
        float(norm3(terminal_velocity(scene))),
        1e-300,
    )
    x_scale = max(float(norm3(vec3(x0))), v_scale * max(duration, 1e-300))
    atol = np.array([1e-16 * x_scale] * 3 + [1e-16 * v_scale] * 3)
    states = np.empty((len(times), 6))
    states[0] = y = np.concatenate((vec3(x0), vec3(v0)))
    for k in range(len(times) - 1):
        sol = solve_ivp(f, (times[k], times[k + 1]), y, method=method, rtol=rtol, atol=atol)
        if not sol.success:
            raise RuntimeError(f"{method} failed on [{times[k]}, {times[k + 1]}]: {sol.message}")
        y = sol.y[:, -1]
        states[k + 1] = y
    return states[:, :3], states[:, 3:]


__all__ = [
    "CAPPED_CD",
    "CAP_REYNOLDS",
    "DRAG_LAWS",
    "STANDARD_GRAVITY",
    "EffectScene",
    "cunningham_factor",
    "solve",
    "terminal_slip_speed",
    "terminal_velocity",
]
