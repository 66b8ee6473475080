"""Independent reference model of the ParticleDrag FMU, in numpy/scipy only.

Nothing here loads or calls the FMU: every expectation of the Python test-suite
(``tests/python``) and every reference trajectory of the work-precision study
(``benches/work_precision.py``) is computed from these equations (or from closed forms), never
from numbers the FMU produced.

* ``model``: the equations (Schiller-Naumann drag, body forces), a ``Scene`` with the FMU's
  start values, the ODE's right-hand side and the closed forms (Stokes regime, terminal
  velocity).
* ``cosim``: the co-simulation of a scene with ``solve_ivp`` restarted at every communication
  point with the inputs held, as a fixed-step FMI master does.
* ``effects``: the effects a scene file can declare beyond drag (drag laws, slip correction,
  gravity, buoyancy, pressure gradient, added mass) as SI force balances, their terminal
  velocities (brentq) and trajectories (solve_ivp); used as ``ref.effects.EffectScene`` etc.

Everything is re-exported here: ``import particle_drag_reference as ref``.
"""

from . import effects
from .cosim import communication_grid, cosimulate, cosimulate_rhs, trajectory
from .model import (
    SN_COEFFICIENT,
    SN_EXPONENT,
    STANDARD_GRAVITY,
    Fluid,
    Scene,
    body_acceleration,
    drag_coefficient,
    drag_force,
    norm3,
    particle_mass,
    reynolds,
    rhs_factory,
    sn_correction,
    stokes_position,
    stokes_time,
    stokes_velocity,
    terminal_slip_speed,
    terminal_velocity,
    vec3,
)

__all__ = [
    "SN_COEFFICIENT",
    "SN_EXPONENT",
    "STANDARD_GRAVITY",
    "Fluid",
    "Scene",
    "body_acceleration",
    "communication_grid",
    "cosimulate",
    "cosimulate_rhs",
    "drag_coefficient",
    "drag_force",
    "effects",
    "norm3",
    "particle_mass",
    "reynolds",
    "rhs_factory",
    "sn_correction",
    "stokes_position",
    "stokes_time",
    "stokes_velocity",
    "terminal_slip_speed",
    "terminal_velocity",
    "trajectory",
    "vec3",
]
