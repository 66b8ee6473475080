"""The FMU's motion against the independent reference model (python/particle_drag_reference).

Every expected value is computed from the equations of motion -- by scipy's DOP853 at
rtol = 1e-12, by a closed form, or by a brentq root -- never copied from an FMU run.
All runs go through ``fmpy.simulate_fmu`` (the FMU's default solver tolerance unless stated).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import particle_drag_reference as ref

SAND_IN_AIR = ref.Scene()  # the FMU's defaults: 100 um sand grain (r = 50 um) in air


def rel_max_error(got: np.ndarray, expected: np.ndarray) -> float:
    """max |got - expected| over the whole trajectory, relative to max |expected|."""
    scale = float(np.max(ref.norm3(expected)))
    assert scale > 0.0, "degenerate reference trajectory"
    return float(np.max(ref.norm3(got - expected))) / scale


def assert_on_grid(traj, times):
    """The master communicated at exactly the points the reference restarts at."""
    assert traj.time.shape == times.shape, (traj.time, times)
    np.testing.assert_allclose(traj.time, times, rtol=0, atol=1e-12)


# ---------------------------------------------------------------------------------------------
# 2. At rest


def test_default_fmu_keeps_a_particle_at_rest_exactly(simulate):
    """With no start values at all (fluid at rest, particle at rest, no gravity) the particle
    must stay exactly at rest: position, velocity, drag and Re exactly 0.0 at every output.

    Expectation: x = v = 0 is an exact equilibrium of dv/dt = -k w / m with w = 0; any
    integrator that adds round-off or a spurious force breaks the exact zeros.
    """
    traj = simulate(start_values={}, stop_time=1.0, output_interval=0.01)
    assert len(traj.time) == 101
    for name, arr in [
        ("position", traj.position),
        ("velocity", traj.velocity),
        ("drag_force", traj.drag_force),
        ("reynolds", traj.reynolds),
    ]:
        assert np.all(arr == 0.0), f"{name} is not exactly 0.0: max |.| = {np.max(np.abs(arr))}"


def test_buoyancy_without_gravity_does_nothing(simulate):
    """buoyancy.enabled alone (gravity off) applies no force: the particle stays exactly at
    rest. Expectation from the model: buoyancy is -rho_f V g, and g is off."""
    traj = simulate(start_values={"buoyancy.enabled": True}, stop_time=0.5, output_interval=0.05)
    assert np.all(traj.position == 0.0) and np.all(traj.velocity == 0.0)


# ---------------------------------------------------------------------------------------------
# 3. Relaxation to the fluid velocity


def test_particle_relaxes_to_uniform_fluid_velocity(simulate):
    """A particle released at rest in a uniform stream (no gravity) takes on the fluid velocity.

    Expectation from the ODE alone: the slip w = v - u_f obeys dw/dt = -(k(|w|)/m) w, so
    * |w| decays monotonically, faster than e^(-t/tau) (k >= 6 pi mu r), hence after
      t = 3 s ~ 37 Stokes times |w| <= e^(-37) |w0| ~ 1e-16 |w0|: v = u_f to 1e-9 relative;
    * w keeps its direction (w(t) is parallel to w0);
    * the particle starts exactly at particle.initial_position.
    """
    u_f = np.array([0.3, -0.2, 0.5])
    x0 = np.array([1.0, 2.0, -3.0])
    scene = ref.Scene(fluid_velocity=tuple(u_f), initial_position=tuple(x0))
    traj = simulate(scene.start_values(), stop_time=3.0, output_interval=0.05)

    assert np.all(traj.position[0] == x0)
    assert np.all(traj.velocity[0] == 0.0)

    slip = traj.velocity - u_f
    slip_speed = ref.norm3(slip)
    w0 = -u_f
    assert slip_speed[-1] <= 1e-9 * ref.norm3(u_f), f"final slip {slip[-1]} m/s"
    np.testing.assert_allclose(traj.velocity[-1], u_f, rtol=1e-9, atol=1e-9 * ref.norm3(u_f))
    # Monotone decay (allowing only round-off once the slip is negligible).
    assert np.all(np.diff(slip_speed) <= 1e-15 * ref.norm3(u_f)), "slip speed grew"
    # Bounded by the Stokes decay, the slowest possible one.
    tau = scene.tau()
    assert np.all(slip_speed <= ref.norm3(w0) * np.exp(-traj.time / tau) * (1 + 1e-9) + 1e-15)
    # Direction kept: |w x w0| << |w| |w0|, up to the round-off of forming w = v - u_f.
    cross = ref.norm3(np.cross(slip, w0))
    roundoff = 4 * np.finfo(float).eps * ref.norm3(u_f)
    assert np.all(cross <= (1e-9 * slip_speed + roundoff) * ref.norm3(w0))


# ---------------------------------------------------------------------------------------------
# 4. Stokes regime


def test_stokes_regime_matches_closed_form_and_dop853(simulate):
    """A 10 um sand grain (r = 5 um) in air with slips of a few 1e-8 m/s, a weak gravity
    (1e-5 m/s2) and a slow stream: Re ~ 3e-8, so 0.15 Re^0.687 ~ 1e-6.

    Expectations:
    * the Stokes closed form v(t) = u_f + a tau + (v0 - u_f - a tau) e^(-t/tau) (and its
      integral for x). The neglected correction q = 0.15 Re^0.687 changes the slip by at most
      q_max * max|w| (from de/dt = -e/tau - q w/tau), and the position by that times t, so
      the tolerance is that bound (plus 1e-9 of the scale for the integrator);
    * the full Schiller-Naumann ODE by DOP853, to 1e-8 of the trajectory's scale.
    """
    scene = ref.Scene(
        radius=5e-6,
        initial_velocity=(-0.5e-8, 1.5e-8, 2.0e-8),
        fluid_velocity=(2e-8, -1e-8, 0.0),
        gravity_enabled=True,
        gravity=(0.0, 0.0, -1e-5),
    )
    tau = scene.tau()
    assert 5e-4 < tau < 1e-3
    times = ref.communication_grid(0.0, 6 * tau, tau / 10)
    traj = simulate(scene.start_values(), stop_time=float(times[-1]), output_interval=tau / 10)
    assert_on_grid(traj, times)

    x_dop, v_dop = ref.trajectory(scene, times)
    w_max = float(np.max(ref.norm3(v_dop - np.array(scene.fluid_velocity))))
    re_max = ref.reynolds(np.array([w_max, 0, 0]), scene.radius, scene.fluid_density, scene.fluid_viscosity)
    q_max = float(ref.sn_correction(re_max))
    assert q_max < 2e-6, f"not the Stokes regime: q_max = {q_max}"

    a = scene.body_acceleration()
    v_stokes = ref.stokes_velocity(times, scene.initial_velocity, scene.fluid_velocity, a, tau)
    x_stokes = ref.stokes_position(times, scene.initial_position, scene.initial_velocity, scene.fluid_velocity, a, tau)

    v_scale = float(np.max(ref.norm3(v_dop)))
    v_err = ref.norm3(traj.velocity - v_stokes)
    v_bound = 1.01 * q_max * w_max + 1e-9 * v_scale
    assert np.all(v_err <= v_bound), f"max velocity error vs Stokes {v_err.max():.3e} > {v_bound:.3e}"

    x_scale = float(np.max(ref.norm3(x_dop)))
    x_err = ref.norm3(traj.position - x_stokes)
    x_bound = 1.01 * q_max * w_max * times + 1e-9 * x_scale
    assert np.all(x_err <= x_bound), f"max position error vs Stokes {np.max(x_err - x_bound):.3e} over bound"

    assert rel_max_error(traj.velocity, v_dop) <= 1e-8
    assert rel_max_error(traj.position, x_dop) <= 1e-8


# ---------------------------------------------------------------------------------------------
# 5. Terminal velocity


TERMINAL_CASES = {
    "sand-in-air-gravity": ref.Scene(gravity_enabled=True),
    "sand-in-air-gravity-buoyancy": ref.Scene(gravity_enabled=True, buoyancy_enabled=True),
    "glass-in-water-gravity-buoyancy": ref.Scene(
        radius=0.25e-3, particle_density=2500.0, fluid_density=998.0, fluid_viscosity=1.0e-3,
        gravity_enabled=True, buoyancy_enabled=True,
    ),
    "glass-in-water-gravity-only": ref.Scene(
        radius=0.25e-3, particle_density=2500.0, fluid_density=998.0, fluid_viscosity=1.0e-3,
        gravity_enabled=True,
    ),
    "light-bead-rising-in-water": ref.Scene(
        radius=0.1e-3, particle_density=500.0, fluid_density=1000.0, fluid_viscosity=1.0e-3,
        gravity_enabled=True, buoyancy_enabled=True,
    ),
    "tilted-gravity-in-a-stream": ref.Scene(
        gravity_enabled=True, buoyancy_enabled=True, gravity=(3.0, -1.0, -9.0),
        fluid_velocity=(0.2, 0.1, 0.05), initial_velocity=(-1.0, 0.5, 2.0),
    ),
}


@pytest.mark.parametrize("scene", TERMINAL_CASES.values(), ids=TERMINAL_CASES.keys())
def test_terminal_velocity_matches_brentq_root(simulate, scene):
    """After >= 40 Stokes times the particle moves at the terminal velocity u_f + s g_hat
    (s the brentq root of k(s) s = m |g| |1 - rho_f/rho_p| with buoyancy, m |g| without;
    g_hat along the net weight, so a particle lighter than the fluid rises), to 1e-9 relative.

    The Stokes time bounds the slowest relaxation (drag >= Stokes drag), so 40 tau leave
    e^(-40) ~ 4e-18 of the initial transient. The Reynolds output must equal rho_f s 2r/mu.
    """
    tau = scene.tau()
    stop = 40.0 * tau
    traj = simulate(scene.start_values(), stop_time=stop, output_interval=stop / 50)
    expected = ref.terminal_velocity(scene)
    err = float(ref.norm3(traj.velocity[-1] - expected))
    assert err <= 1e-9 * float(ref.norm3(expected)), (
        f"final velocity {traj.velocity[-1]} m/s, terminal (brentq) {expected} m/s, "
        f"relative error {err / ref.norm3(expected):.3e}"
    )
    s = float(ref.norm3(expected - np.array(scene.fluid_velocity)))
    re_terminal = scene.fluid_density * s * 2 * scene.radius / scene.fluid_viscosity
    assert math.isclose(traj.reynolds[-1], re_terminal, rel_tol=1e-8)
    if scene.buoyancy_enabled and scene.particle_density < scene.fluid_density:
        assert traj.velocity[-1][2] > 0.0, "a particle lighter than the fluid must rise"


def test_buoyancy_changes_terminal_speed_by_the_density_ratio(simulate):
    """Sanity of the buoyancy factor on its own: in water the glass bead's terminal slip with
    buoyancy is the brentq root for the reduced weight (1 - 998/2500 ~ 0.6), clearly below the
    one without; the FMU must reproduce both (checked to 1e-9 in the terminal test) and their
    ratio, which is independent of everything else."""
    base = TERMINAL_CASES["glass-in-water-gravity-only"]
    with_b = TERMINAL_CASES["glass-in-water-gravity-buoyancy"]
    stop = 40.0 * base.tau()
    v_without = simulate(base.start_values(), stop_time=stop, output_interval=stop / 50).velocity[-1]
    v_with = simulate(with_b.start_values(), stop_time=stop, output_interval=stop / 50).velocity[-1]
    expected_ratio = ref.norm3(ref.terminal_velocity(with_b)) / ref.norm3(ref.terminal_velocity(base))
    assert expected_ratio < 0.8
    assert math.isclose(ref.norm3(v_with) / ref.norm3(v_without), expected_ratio, rel_tol=2e-9)


# ---------------------------------------------------------------------------------------------
# 6. Full trajectory


THROWN_GRAIN = ref.Scene(
    initial_velocity=(1.0, 0.0, 2.0),
    gravity_enabled=True,
    fluid_velocity=(0.5, 0.0, 0.4),
)


def test_full_trajectory_matches_dop853(simulate):
    """A 100 um sand grain thrown at (1, 0, 2) m/s into a (0.5, 0, 0.4) m/s air stream under
    gravity, 1 s with 0.01 s communication steps, at the FMU's default tolerance: position and
    velocity match solve_ivp(DOP853, rtol=1e-12) to 1e-8 of the trajectory's largest
    magnitude (each separately), at every communication point.

    Re starts near 16 here, so the Schiller-Naumann correction (~1.0) is fully exercised.
    """
    times = ref.communication_grid(0.0, 1.0, 0.01)
    traj = simulate(THROWN_GRAIN.start_values(), stop_time=1.0, output_interval=0.01)
    assert_on_grid(traj, times)
    x_ref, v_ref = ref.trajectory(THROWN_GRAIN, times)
    assert np.all(traj.position[0] == 0.0)
    assert np.all(traj.velocity[0] == np.array(THROWN_GRAIN.initial_velocity))
    ex = rel_max_error(traj.position, x_ref)
    ev = rel_max_error(traj.velocity, v_ref)
    assert ex <= 1e-8, f"position error {ex:.3e} (relative to max |x| = {np.max(ref.norm3(x_ref)):.4g} m)"
    assert ev <= 1e-8, f"velocity error {ev:.3e} (relative to max |v| = {np.max(ref.norm3(v_ref)):.4g} m/s)"


def test_master_tolerance_is_honoured(simulate):
    """With fmi2SetupExperiment(tolerance=1e-12) the trajectory still matches DOP853, to
    1e-10 (a tighter master tolerance must never make the result worse)."""
    times = ref.communication_grid(0.0, 0.5, 0.01)
    traj = simulate(THROWN_GRAIN.start_values(), stop_time=0.5, output_interval=0.01, relative_tolerance=1e-12)
    x_ref, v_ref = ref.trajectory(THROWN_GRAIN, times)
    assert rel_max_error(traj.position, x_ref) <= 1e-10
    assert rel_max_error(traj.velocity, v_ref) <= 1e-10


# ---------------------------------------------------------------------------------------------
# 7. Time-varying inputs


def _step_signal(t_step, before, after, stop):
    """A step from `before` to `after` at t_step, as fmpy input rows (duplicated time = event)."""
    return [(0.0, before), (t_step, before), (t_step, after), (stop, after)]


def test_step_in_fluid_velocity(simulate):
    """fluid.velocity.x steps from 0 to 1 m/s at t = 0.25 s (an fmpy input event on the
    communication grid), gravity on.

    fmpy sets the inputs at the left end of each step, taking the value after the event at
    t = 0.25, so the reference holds u_x(t_k) = (0 if t_k < 0.25 else 1) over [t_k, t_{k+1}].
    Compared with DOP853 to 1e-8.
    """
    stop, dt, t_step = 0.6, 0.01, 0.25
    rows = _step_signal(t_step, 0.0, 1.0, stop)
    signals = np.array(rows, dtype=[("time", np.float64), ("fluid.velocity.x", np.float64)])
    scene = ref.Scene(gravity_enabled=True, initial_velocity=(0.0, 0.3, 0.5))
    times = ref.communication_grid(0.0, stop, dt)

    traj = simulate(scene.start_values(), stop_time=stop, output_interval=dt, input=signals)
    assert_on_grid(traj, times)

    def fluid_at(t):
        ux = 0.0 if t < t_step else 1.0
        return ref.Fluid((ux, 0.0, 0.0), scene.fluid_density, scene.fluid_viscosity)

    x_ref, v_ref = ref.trajectory(scene, times, fluid_at)
    assert rel_max_error(traj.velocity, v_ref) <= 1e-8
    assert rel_max_error(traj.position, x_ref) <= 1e-8
    # The step must have had an effect: it is visible in v_x.
    assert traj.velocity[-1, 0] > 0.9


def test_sinusoidal_fluid_velocity(simulate):
    """fluid.velocity.x = 0.3 cos(2 pi t), fluid.velocity.z = 0.5 sin(6 pi t), tabulated on the
    communication grid: fmpy samples the table at each step's left end t_k, so the reference
    holds u_f(t_k) over [t_k, t_{k+1}]. Compared with DOP853 to 1e-8."""
    stop, dt = 1.0, 0.01
    times = ref.communication_grid(0.0, stop, dt)

    def u(t):
        return np.array([0.3 * np.cos(2 * np.pi * t), 0.0, 0.5 * np.sin(6 * np.pi * t)])

    table = np.array([u(t) for t in times])
    signals = np.zeros(
        len(times), dtype=[("time", np.float64), ("fluid.velocity.x", np.float64), ("fluid.velocity.z", np.float64)]
    )
    signals["time"] = times
    signals["fluid.velocity.x"] = table[:, 0]
    signals["fluid.velocity.z"] = table[:, 2]

    scene = ref.Scene(gravity_enabled=True, buoyancy_enabled=True, initial_velocity=(0.1, 0.0, 0.0))
    traj = simulate(scene.start_values(), stop_time=stop, output_interval=dt, input=signals)
    assert_on_grid(traj, times)
    x_ref, v_ref = ref.trajectory(
        scene, times, lambda t: ref.Fluid(tuple(u(t)), scene.fluid_density, scene.fluid_viscosity)
    )
    assert rel_max_error(traj.velocity, v_ref) <= 1e-8
    assert rel_max_error(traj.position, x_ref) <= 1e-8


def test_step_in_fluid_density_and_viscosity(simulate):
    """The fluid properties are inputs too: at t = 0.3 s the viscosity doubles and the density
    halves (both as input events). The reference restarts with the new rho_f and mu (which
    change the drag, the Reynolds number and, with buoyancy on, the net weight)."""
    stop, dt, t_step = 0.6, 0.01, 0.3
    signals = np.array(
        [(0.0, 1.2, 1.8e-5), (t_step, 1.2, 1.8e-5), (t_step, 0.6, 3.6e-5), (stop, 0.6, 3.6e-5)],
        dtype=[("time", np.float64), ("fluid.density", np.float64), ("fluid.viscosity", np.float64)],
    )
    scene = ref.Scene(gravity_enabled=True, buoyancy_enabled=True, initial_velocity=(1.0, 0.0, 1.0),
                      fluid_velocity=(0.0, 0.2, 0.0))
    times = ref.communication_grid(0.0, stop, dt)
    traj = simulate(scene.start_values(), stop_time=stop, output_interval=dt, input=signals)
    assert_on_grid(traj, times)

    def fluid_at(t):
        return ref.Fluid(scene.fluid_velocity, *((1.2, 1.8e-5) if t < t_step else (0.6, 3.6e-5)))

    x_ref, v_ref = ref.trajectory(scene, times, fluid_at)
    assert rel_max_error(traj.velocity, v_ref) <= 1e-8
    assert rel_max_error(traj.position, x_ref) <= 1e-8


# ---------------------------------------------------------------------------------------------
# 9. Outputs derived from the state


def test_solver_steps_reynolds_and_drag_outputs(simulate):
    """For the thrown grain, at every communication point:
    * solver.steps >= 1 after each fmi2DoStep (an error-controlled integrator took a step);
    * particle.reynolds = rho_f |v - u_f| 2r / mu, from the velocity outputs;
    * particle.drag_force = -6 pi mu r (1 + 0.15 Re^0.687) (v - u_f), from the velocity
      outputs (both to 1e-12: they are the same formula at the same state).
    """
    scene = THROWN_GRAIN
    traj = simulate(scene.start_values(), stop_time=1.0, output_interval=0.01)
    assert np.all(traj.steps[1:] >= 1), f"solver.steps: {traj.steps}"
    u_f = np.array(scene.fluid_velocity)
    w = traj.velocity - u_f
    re = ref.reynolds(w, scene.radius, scene.fluid_density, scene.fluid_viscosity)
    np.testing.assert_allclose(traj.reynolds, re, rtol=1e-12, atol=0)
    f = ref.drag_force(traj.velocity, u_f, scene.radius, scene.fluid_density, scene.fluid_viscosity)
    err = ref.norm3(traj.drag_force - f)
    assert np.all(err <= 1e-12 * ref.norm3(f)), f"max relative drag error {np.max(err / ref.norm3(f)):.3e}"


def test_drag_output_uses_the_current_inputs(simulate):
    """With fluid.velocity.x stepping at t = 0.25 s, the drag force and Re recorded at t_k
    (after the step [t_{k-1}, t_k]) must use the fluid velocity the master set for that step,
    u_f(t_{k-1}) (at t_0: u_f(t_0)), and the particle velocity output at t_k."""
    stop, dt, t_step = 0.5, 0.01, 0.25
    signals = np.array(
        _step_signal(t_step, 0.0, 2.0, stop), dtype=[("time", np.float64), ("fluid.velocity.x", np.float64)]
    )
    scene = ref.Scene(gravity_enabled=True)
    traj = simulate(scene.start_values(), stop_time=stop, output_interval=dt, input=signals)
    times = ref.communication_grid(0.0, stop, dt)
    assert_on_grid(traj, times)
    left = np.concatenate(([times[0]], times[:-1]))
    u_f = np.column_stack([np.where(left < t_step, 0.0, 2.0), np.zeros_like(left), np.zeros_like(left)])
    f = ref.drag_force(traj.velocity, u_f, scene.radius, scene.fluid_density, scene.fluid_viscosity)
    err = ref.norm3(traj.drag_force - f)
    assert np.all(err <= 1e-12 * ref.norm3(f) + 1e-300)
    re = ref.reynolds(traj.velocity - u_f, scene.radius, scene.fluid_density, scene.fluid_viscosity)
    np.testing.assert_allclose(traj.reynolds, re, rtol=1e-12, atol=0)
    assert np.all(traj.steps[1:] >= 1)


# ---------------------------------------------------------------------------------------------
# Communication step sizes chosen by the master


@pytest.mark.parametrize(
    "steps",
    [
        pytest.param(list(np.random.default_rng(7).uniform(1e-4, 0.1, 25)), id="irregular"),
        pytest.param([1.0], id="one-step-of-12-tau"),
        pytest.param([1e-6] * 3 + [0.5, 1e-3, 2.0], id="tiny-then-huge"),
    ],
)
def test_variable_communication_steps(slave, steps):
    """canHandleVariableCommunicationStepSize="true": any sequence of step sizes (irregular,
    one step much longer than the relaxation time, tiny ones) gives the DOP853 solution at the
    communication points, to 1e-8, at the default tolerance; solver.steps >= 1 each time."""
    scene = THROWN_GRAIN
    slave.initialize(scene.start_values())
    times, xs, vs = [0.0], [slave.get_vector("particle.position")], [slave.get_vector("particle.velocity")]
    for h in steps:
        slave.step(float(h))
        assert slave.get("solver.steps") >= 1
        times.append(slave.time)
        xs.append(slave.get_vector("particle.position"))
        vs.append(slave.get_vector("particle.velocity"))
    assert slave.errors() == [], slave.log_text()
    x_ref, v_ref = ref.trajectory(scene, np.array(times))
    assert rel_max_error(np.array(vs), v_ref) <= 1e-8
    assert rel_max_error(np.array(xs), x_ref) <= 1e-8
