"""examples/gust.py, the fmpy workflow with a time-varying input: the gas speed steps (or ramps)
from 0 to 5 m/s at t = 0.2 s while the 100 um grain of the default FMU settles under gravity and
buoyancy.

The example is run through its ``main`` (a small configuration, written to a temporary folder),
and its CSV is checked against expectations computed here from the equations, never from an FMU
run:

* after the gust the horizontal slip w_x = v_x - u obeys dw_x/dt = -(k/m) w_x exactly (gravity is
  vertical, the gas velocity constant): it decays at least as fast as the Stokes rate 1/tau, and,
  once the particle has settled (the slip vertical at the terminal speed s_t of a brentq root), at
  the rate k(s_t)/m of the drag across the slip;
* the whole trajectory matches solve_ivp (DOP853, rtol 1e-12) with the same piecewise input.

Tolerance of the trajectory comparison, 1e-8 of the trajectory's largest magnitude (as
test_physics.py): the FMU runs at its default solver.tolerance 1e-9, a local relative error per
internal step; the dynamics are contractive (the drag damps every velocity error at rate >= 1/tau)
so the local errors do not pile up beyond a small multiple, and the position error, the integral
of the velocity error over <= 1 s, stays below it too. DOP853 at rtol 1e-12 adds ~1e-12. The
measured errors are printed (pytest -s): 2.5e-11 (velocity) and 5e-12 (position). A gust one
communication step (10 ms) late would be off by ~1e-2 in position and ~0.1 in velocity
(relative), so 1e-8 still tells a right input timing from a wrong one by six orders of magnitude.
"""

from __future__ import annotations

import csv
import math
import pathlib

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import particle_drag_reference as ref
from conftest import load_example

REPO = pathlib.Path(__file__).resolve().parents[2]
SPEED, T_GUST, STOP, STEP = 5.0, 0.2, 1.0, 0.01
# The default FMU's grain with gravity and buoyancy, as the example switches them on; at rest.
SCENE = ref.Scene(gravity_enabled=True, buoyancy_enabled=True)
TOLERANCE = 1e-8


gust = load_example("gust")


def run_example(fmu_path, out: pathlib.Path, *extra: str) -> dict[str, np.ndarray]:
    """Runs the example's main; returns its CSV as columns."""
    argv = ["--fmu", str(fmu_path), "--out", str(out), "--speed", str(SPEED), "--time", str(T_GUST),
            "--stop-time", str(STOP), "--step", str(STEP), *extra]
    assert gust.main(argv) == 0
    assert (out / "gust.png").stat().st_size > 10_000
    with (out / "gust.csv").open() as f:
        rows = list(csv.reader(f))
    return {name: np.array([float(r[i]) for r in rows[1:]]) for i, name in enumerate(rows[0])}


def vectors(table, stem: str) -> np.ndarray:
    return np.column_stack([table[f"{stem}.{c}"] for c in "xyz"])


def rel_max_error(got: np.ndarray, expected: np.ndarray) -> float:
    return float(np.max(ref.norm3(got - expected)) / np.max(ref.norm3(expected)))


def piecewise_solution(times: np.ndarray, pieces) -> tuple[np.ndarray, np.ndarray]:
    """DOP853 (rtol 1e-12) through `pieces` = [(t_start, t_end, fluid velocity function), ...] in
    turn, continuous in time (no restart at communication points); states at `times`."""
    y = np.zeros(6)
    out = np.full((len(times), 6), np.nan)
    mass, stokes = SCENE.mass, 6.0 * math.pi * SCENE.fluid_viscosity * SCENE.radius
    re_per_speed = 2.0 * SCENE.radius * SCENE.fluid_density / SCENE.fluid_viscosity
    a_body = SCENE.body_acceleration()
    for t0, t1, u_of_t in pieces:

        def rhs(t, s, u_of_t=u_of_t):
            w = s[3:] - u_of_t(t)
            k = stokes * (1.0 + ref.SN_COEFFICIENT * (re_per_speed * ref.norm3(w)) ** ref.SN_EXPONENT)
            return np.concatenate((s[3:], a_body - k / mass * w))

        sol = solve_ivp(rhs, (t0, t1), y, method="DOP853", rtol=1e-12, atol=1e-15, dense_output=True)
        assert sol.success, sol.message
        inside = (times >= t0 - 1e-12) & (times <= t1 + 1e-12)
        out[inside] = sol.sol(times[inside]).T
        y = sol.y[:, -1]
    assert not np.isnan(out).any()
    return out[:, :3], out[:, 3:]


def still(_t):
    return np.zeros(3)


def blowing(_t):
    return np.array([SPEED, 0.0, 0.0])


@pytest.mark.parametrize("t_gust", [T_GUST, 0.205], ids=["on-grid", "between-grid-points"])
def test_step_gust_matches_piecewise_reference(fmu_path, tmp_path, t_gust):
    """A step at t_g, on the communication grid and between two of its points: fmpy ends a step
    exactly at t_g (an input event) and the FMU sees 0 before and 5 m/s after, so the trajectory
    is that of the continuous ODE with u(t) = 0 for t < t_g and 5 m/s after."""
    table = run_example(fmu_path, tmp_path, "--time", str(t_gust))
    t = table["time"]
    assert np.isclose(t, t_gust, rtol=0, atol=1e-12).sum() == 1, "no communication point at the gust"
    assert len(t) == round(STOP / STEP) + 1 + (0 if t_gust == T_GUST else 1)
    x_ref, v_ref = piecewise_solution(t, [(0.0, t_gust, still), (t_gust, STOP, blowing)])
    ex = rel_max_error(vectors(table, "particle.position"), x_ref)
    ev = rel_max_error(vectors(table, "particle.velocity"), v_ref)
    print(f"t_g = {t_gust}: position error {ex:.2e}, velocity error {ev:.2e} (relative to the largest magnitude)")
    assert ex <= TOLERANCE and ev <= TOLERANCE, (ex, ev)
    # The recorded input is the one of the step that ends at each point: 0 up to t_g, then 5 m/s.
    # (to rounding: fmpy interpolates w0*5 + w1*5 between equal rows, which may be 5 +- 1 ulp)
    np.testing.assert_allclose(table["fluid.velocity.x"], np.where(t <= t_gust + 1e-12, 0.0, SPEED), rtol=1e-15, atol=0)


def test_horizontal_velocity_relaxes_to_the_gust_speed(fmu_path, tmp_path):
    """After the gust the horizontal slip w_x = v_x - 5 m/s decays as dw_x/dt = -(k(|w|)/m) w_x:

    * bound: k >= 6 pi mu r, so |w_x(t)| <= 5 m/s * exp(-(t - t_g)/tau) at every point
      (tau = the Stokes time, 82 ms);
    * rate: once the grain has settled again its slip is vertical at the terminal slip speed s_t
      (brentq root of k(s) s = m g (1 - rho_f/rho_p)), and w_x, across the slip, decays at
      beta = k(s_t)/m: ln|w_x| falls linearly with slope -beta over 0.6...0.9 s (to 0.1 %);
    * at t = 1 s, v_x is the gust speed to 5e-5 relative (the bound allows 5.7e-5).
    """
    table = run_example(fmu_path, tmp_path)
    t, vx = table["time"], table["particle.velocity.x"]
    assert np.all(vx[t <= T_GUST + 1e-12] == 0.0)
    after = t > T_GUST + 1e-12
    wx = vx[after] - SPEED
    tau = SCENE.tau()
    bound = SPEED * np.exp(-(t[after] - T_GUST) / tau)
    assert np.all(np.abs(wx) <= bound * (1 + 1e-6) + 1e-8), np.max(np.abs(wx) / bound)
    assert np.all(wx < 0.0), "a particle blown from rest cannot overtake the gas"

    s_t = ref.terminal_slip_speed(SCENE.radius, SCENE.particle_density, SCENE.fluid_density,
                                  SCENE.fluid_viscosity, ref.STANDARD_GRAVITY, buoyancy=True)
    beta = float(ref.drag_coefficient(np.array([0.0, 0.0, s_t]), SCENE.radius, SCENE.fluid_density,
                                      SCENE.fluid_viscosity)) / SCENE.mass
    window = (t >= 0.6 - 1e-12) & (t <= 0.9 + 1e-12)
    slope = np.polyfit(t[window], np.log(np.abs(vx[window] - SPEED)), 1)[0]
    print(f"decay rate of the horizontal slip {-slope:.5g} 1/s, expected k(s_t)/m = {beta:.5g} 1/s "
          f"(Stokes 1/tau = {1 / tau:.5g} 1/s), s_t = {s_t:.5g} m/s")
    assert -slope == pytest.approx(beta, rel=1e-3)
    assert abs(vx[-1] - SPEED) <= 5e-5 * SPEED
    # and the grain settles through the gas at the terminal slip speed meanwhile
    assert table["particle.velocity.z"][-1] == pytest.approx(-s_t, rel=1e-6)


def test_ramp_gust_is_held_over_each_step(fmu_path, tmp_path):
    """A ramp from 0 to 5 m/s over 0.2...0.3 s: fmpy samples it at the left end of every step and
    holds it (no input derivatives), so the reference restarts at every communication point with
    u(t_k) held, as a fixed-step master does (ref.trajectory). The staircase differs from the true
    ramp by an amount first order in the step, far above the FMU's error: the comparison sees it."""
    table = run_example(fmu_path, tmp_path, "--shape", "ramp", "--ramp-duration", "0.1")
    t = table["time"]
    np.testing.assert_allclose(t, ref.communication_grid(0.0, STOP, STEP), rtol=0, atol=1e-12)

    def ramp(s):
        return SPEED * min(max((s - T_GUST) / 0.1, 0.0), 1.0)

    x_ref, v_ref = ref.trajectory(SCENE, t, lambda s: ref.Fluid((ramp(s), 0.0, 0.0)))
    x, v = vectors(table, "particle.position"), vectors(table, "particle.velocity")
    ex, ev = rel_max_error(x, x_ref), rel_max_error(v, v_ref)
    # The continuous ramp (what an FMU given input derivatives would follow).
    x_lin, v_lin = piecewise_solution(t, [(0.0, T_GUST, still), (T_GUST, T_GUST + 0.1, lambda s: np.array(
        [ramp(s), 0.0, 0.0])), (T_GUST + 0.1, STOP, blowing)])
    staircase = rel_max_error(v_ref, v_lin)
    print(f"ramp: position error {ex:.2e}, velocity error {ev:.2e}; staircase vs ramp {staircase:.2e}")
    assert ex <= TOLERANCE and ev <= TOLERANCE, (ex, ev)
    assert staircase > 1e3 * TOLERANCE


def test_fmpy_passes_no_input_derivatives(fmu_path):
    """What the example's docstring says of fmpy 0.3.32: simulate_fmu never calls
    fmi2SetRealInputDerivatives by default, although the FMU can interpolate inputs; and with
    set_input_derivatives=True it fails on this FMU (a derivative buffer of fixed length 9). If
    the second part fails, fmpy has changed: update examples/gust.py's docstring."""
    from fmpy import read_model_description, simulate_fmu

    md = read_model_description(fmu_path)
    assert md.coSimulation.canInterpolateInputs
    signals = gust.gust_signals(md, "x", SPEED, T_GUST, 0.3)
    calls: list[str] = []
    simulate_fmu(fmu_path, stop_time=0.3, output_interval=0.05, input=signals, fmi_call_logger=calls.append)
    assert any(c.startswith("fmi2DoStep") for c in calls)
    assert not any("InputDerivatives" in c for c in calls)
    with pytest.raises(ValueError, match="same size"):
        simulate_fmu(fmu_path, stop_time=0.3, output_interval=0.05, input=signals, set_input_derivatives=True)
