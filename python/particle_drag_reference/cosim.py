"""Co-simulation of the reference model with scipy's ``solve_ivp``, as a fixed-step FMI master.

Co-simulation semantics: the fluid inputs (velocity, density, viscosity) are held constant
over each communication interval [t_k, t_{k+1}] at the value they have at its left end t_k,
exactly as a master that sets the inputs and then calls fmi2DoStep(t_k, t_{k+1} - t_k). The
reference therefore restarts the integration at every communication point with the new
inputs.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
from scipy.integrate import solve_ivp

from .model import Fluid, Scene, norm3, rhs_factory, vec3


def communication_grid(start: float, stop: float, step: float) -> np.ndarray:
    """The communication points of a fixed-step master: start + n*step, n = 0.. (as fmpy).

    fmpy computes each point as ``start_time + (n_steps + 1) * output_interval``; this uses the
    same floating-point expression so that inputs tabulated on the grid are sampled exactly.
    """
    n = int(round((stop - start) / step))
    return start + np.arange(n + 1) * step


def cosimulate(
    scene: Scene,
    fluids: Sequence[Fluid],
    steps: Sequence[float],
    y0: np.ndarray,
    *,
    method: str,
    rtol: float,
    atol,
    wrap_rhs: Callable[[Callable], Callable] | None = None,
) -> tuple[np.ndarray, int]:
    """States y = (x, v) at the communication points (shape (N+1, 6)) and the accepted steps.

    Communication step k lasts ``steps[k]`` with the fluid ``fluids[k]`` held constant; it is a
    fresh ``solve_ivp(method, rtol, atol)`` call in local time [0, steps[k]] (the interval of a
    doStep(t_k, h)) from the previous end state. ``wrap_rhs``, if given, wraps each interval's
    right-hand side (e.g. to enforce a wall-clock budget). Raises RuntimeError when a call fails.
    The second value is the total number of accepted solver steps.
    """
    if len(fluids) != len(steps):
        raise ValueError(f"{len(steps)} steps but {len(fluids)} fluids")
    rhss = [rhs_factory(scene, fluid) for fluid in fluids]
    return cosimulate_rhs(rhss, steps, y0, method=method, rtol=rtol, atol=atol, wrap_rhs=wrap_rhs)


def cosimulate_rhs(
    rhss: Sequence[Callable],
    steps: Sequence[float],
    y0: np.ndarray,
    *,
    method: str,
    rtol: float,
    atol,
    wrap_rhs: Callable[[Callable], Callable] | None = None,
) -> tuple[np.ndarray, int]:
    """As `cosimulate`, with the right-hand side of every communication step given.

    Communication step k lasts ``steps[k]`` and integrates ``rhss[k]``, a function f(t, y) of
    the local time t in [0, steps[k]] (so a fluid that varies over the step, as with input
    derivatives, is the right-hand side's business, e.g. ``effects.EffectScene.rhs(u0, a_f)``).
    Returns the states at the communication points (shape (N+1, 6)) and the accepted steps.
    """
    states = np.empty((len(steps) + 1, 6))
    states[0] = y = y0
    accepted = 0
    for k, (h, rhs) in enumerate(zip(steps, rhss, strict=True)):
        if wrap_rhs is not None:
            rhs = wrap_rhs(rhs)
        sol = solve_ivp(rhs, (0.0, h), y, method=method, rtol=rtol, atol=atol)
        if not sol.success:
            raise RuntimeError(f"{method} failed in communication step {k} (h = {h}): {sol.message}")
        y = sol.y[:, -1]
        states[k + 1] = y
        accepted += len(sol.t) - 1
    return states, accepted


def trajectory(
    scene: Scene,
    times: Sequence[float],
    fluid_at: Callable[[float], Fluid] | None = None,
    rtol: float = 1e-12,
) -> tuple[np.ndarray, np.ndarray]:
    """Position and velocity at the communication points `times` (shape (N, 3) each).

    Over [times[k], times[k+1]] the fluid is `fluid_at(times[k])` (default: the scene's constant
    fluid), held constant, and the ODE is integrated with DOP853 at `rtol` and an absolute
    tolerance far below it, restarting at every communication point.
    """
    times = np.asarray(times, dtype=float)
    if fluid_at is None:
        constant = scene.fluid
        fluid_at = lambda _t: constant  # noqa: E731

    x0, v0 = vec3(scene.initial_position), vec3(scene.initial_velocity)

    # Absolute tolerances: 1e-16 of the velocity and displacement scales of the run (the
    # largest of the initial, fluid and terminal-Stokes velocities), so that rtol governs.
    fluids = [fluid_at(t) for t in times[:-1]]
    v_scale = max(
        [float(norm3(v0))]
        + [float(norm3(vec3(f.velocity))) for f in fluids]
        + [float(norm3(scene.body_acceleration(f.density))) * scene.tau(f.viscosity) for f in fluids]
    )
    duration = float(times[-1] - times[0]) if len(times) > 1 else 0.0
    x_scale = max(float(norm3(x0)), v_scale * duration)
    tiny = np.finfo(float).tiny
    atol = np.array([max(1e-16 * x_scale, tiny)] * 3 + [max(1e-16 * v_scale, tiny)] * 3)

    # steps[k] = times[k + 1] - times[k], the h of each doStep.
    states, _ = cosimulate(
        scene, fluids, np.diff(times), np.concatenate((x0, v0)), method="DOP853", rtol=rtol, atol=atol
    )
    return states[:, :3], states[:, 3:]
