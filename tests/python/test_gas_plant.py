"""examples/coupled_riser.py and its gas FMU (examples/gas_plant/): a riser's gas coupled both ways with
the particle cloud of examples/scenes/coupled-riser.toml, under an fmpy master loop and libcosim.

The example runs once (``--quick``, into a temporary folder; it builds RiserGas.fmu with pythonfmu and the
cloud FMU with ``cargo xtask scene``), and its CSV files are checked against expectations computed here
from the equations, never from an FMU run:

* the gas FMU alone (no particles) against scipy's solve_ivp of M dU/dt = A dp_fan(A U) - F_wall(U) and
  against the operating point A dp_fan(A U) = F_wall(U) (brentq);
* the steady gas velocity at each loading against the steady momentum balance
  A dp_fan(A U) - F_wall(U) = W, W = N m_p g (1 - rho_g/rho_p) (brentq, the parameters read from the scene
  file and the gas FMU's model description), and the gas slowing as the loading rises;
* the fmpy loop and libcosim give the same numbers (both are Jacobi masters making the same calls);
* the coupled result converges at first order (a zero-order hold of the inputs over each step) as the
  communication step shrinks;
* stability: the explicit coupling's amplification factor is about 1 - h C/M, with C the particles'
  force coefficient at the initial slip (computed here from the drag law): at h = tau (h C/M = 16) the
  explicit coupling does not converge and the semi-implicit one does; at h = tau/32 (h C/M = 0.5) both
  converge.

libcosimpy and pythonfmu are pinned requirements: without them this module fails to import (an error,
never a skip).
"""

from __future__ import annotations

import math
import pathlib
import tomllib
import xml.etree.ElementTree as ET

import libcosimpy  # noqa: F401  (a requirement: fail, not skip, without it)
import numpy as np
import pytest
import pythonfmu  # noqa: F401
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from conftest import assert_masters_agree, load_example, read_csv

REPO = pathlib.Path(__file__).resolve().parents[2]
SCENE = REPO / "examples" / "scenes" / "coupled-riser.toml"
SYSTEM = REPO / "examples" / "gas_plant" / "OspSystemStructure.xml"
G = 9.80665

riser_example = load_example("coupled_riser")
gas_build = load_example("gas_plant/build", "gas_plant_build")


# ---------------------------------------------------------------------------------------------
# Independent expectations


def gas_parameters(gas_fmu) -> dict:
    """RiserGas's parameter start values, from its model description."""
    md = read_model_description(str(gas_fmu))
    return {v.name: float(v.start) for v in md.modelVariables if v.causality == "parameter"}


def gas_force(p: dict, u: float) -> float:
    """A dp0 (1 - Q|Q|/Q_max^2) - A f (L/D) rho_g U|U|/2, Q = A U, written from the equations of docs/workflows.md."""
    a = math.pi * p["diameter"] ** 2 / 4.0
    q = a * u / p["fan.q_max"]
    fan = a * p["fan.dp0"] * (1.0 - q * abs(q))
    return fan - a * p["friction_factor"] * p["length"] / p["diameter"] * 0.5 * p["gas_density"] * u * abs(u)


def gas_mass(p: dict) -> float:
    return p["gas_density"] * math.pi * p["diameter"] ** 2 / 4.0 * p["length"]


def balance(p: dict, weight: float) -> float:
    """The steady gas velocity with the solids' weight W on the gas (brentq)."""
    return brentq(lambda u: gas_force(p, u) - weight, 0.0, 100.0, xtol=1e-14, rtol=1e-15)


def scene() -> dict:
    data = tomllib.loads(SCENE.read_text())
    c, f = data["cloud"], data["fluid"]
    grain = c["density"] * 4.0 / 3.0 * math.pi * c["radius"] ** 3
    return {"count": c["count"], "parcel_size": c["parcel_size"], "radius": c["radius"], "density": c["density"],
            "grain_mass": grain, "rho_f": f["density"], "mu": f["viscosity"], "v0": c["initial_velocity"][2],
            "g": -data["effects"]["gravity"]["acceleration"][2]}


def weight_at(s: dict, loading: float, m_gas: float) -> float:
    """W = N m_p g (1 - rho_f/rho_p) at a loading N m_p / M_gas."""
    return loading * m_gas * s["g"] * (1.0 - s["rho_f"] / s["density"])


def force_coefficient(s: dict, slip: float) -> float:
    """C = N k (1 + alpha) at a slip speed: k = 6 pi mu r (1 + 0.15 Re^0.687), alpha = 0.687 q/(1 + q)."""
    q = 0.15 * (s["rho_f"] * slip * 2.0 * s["radius"] / s["mu"]) ** 0.687
    k = 6.0 * math.pi * s["mu"] * s["radius"] * (1.0 + q)
    return s["count"] * s["parcel_size"] * k * (1.0 + 0.687 * q / (1.0 + q))


# ---------------------------------------------------------------------------------------------
# The example, run once


@pytest.fixture(scope="module")
def example(tmp_path_factory):
    """Runs ``examples/coupled_riser.py --quick``; returns (output folder, gas FMU, cloud FMU)."""
    out = tmp_path_factory.mktemp("coupled_riser")
    assert riser_example.main(["--quick", "--out", str(out)]) == 0
    for name in ("masters", "loading", "convergence", "methods", "stability"):
        assert (out / f"{name}.csv").is_file(), name
    assert (out / "coupled_riser.png").stat().st_size > 50_000
    return out, riser_example.FMU_DIR / "RiserGas.fmu", riser_example.FMU_DIR / "CoupledRiserCloud.fmu"


def test_initial_unknowns_are_the_outputs_not_exact_and_the_calculated_parameters():
    """FMI 2.0's InitialUnknowns of a Co-Simulation model, on a description that has each kind: an output
    without initial (calculated by default), outputs that are approx, calculated and exact, a calculated
    parameter, a parameter, an input and a local."""
    kinds = [("parameter", None), ("output", None), ("input", None), ("output", "exact"), ("output", "approx"),
             ("calculatedParameter", None), ("local", None), ("output", "calculated")]
    variables = "".join(f'<ScalarVariable name="v{i}" causality="{c}"' + (f' initial="{init}"' if init else "")
                        + "><Real/></ScalarVariable>" for i, (c, init) in enumerate(kinds))
    description = ET.fromstring(f"<fmiModelDescription><ModelVariables>{variables}</ModelVariables>"
                                "<ModelStructure/></fmiModelDescription>")
    assert gas_build.initial_unknowns(description) == [2, 5, 6, 8]


def test_gas_fmu_passes_fmpy_validate(example):
    """pythonfmu 0.7.0 writes no InitialUnknowns; the build adds them, so fmpy's validation finds nothing."""
    _, gas_fmu, _ = example
    assert validate_fmu(str(gas_fmu)) == []


def test_gas_fmu_alone_reaches_the_fan_operating_point(example):
    """RiserGas from rest with no particles, both couplings: the trajectory of solve_ivp (DOP853, rtol 1e-11) of
    M dU/dt = A dp_fan(A U) - F_wall(U) to 1e-7 m/s (the FMU controls its sub-steps to a local error of
    1e-10 x (|U| + 12 m/s); measured 5e-10), and after 2 s the operating point A dp_fan(A U) = F_wall(U)
    (brentq) to 1e-9 relative."""
    _, gas_fmu, _ = example
    p = gas_parameters(gas_fmu)
    m = gas_mass(p)
    sol = solve_ivp(lambda _t, y: [gas_force(p, y[0]) / m], (0.0, 2.0), [0.0], method="DOP853", rtol=1e-11,
                    atol=1e-12, dense_output=True)
    u_op = balance(p, 0.0)
    assert gas_force(p, u_op) == pytest.approx(0.0, abs=1e-9)
    for coupling in (1, 2):
        result = simulate_fmu(str(gas_fmu), stop_time=2.0, output_interval=0.01, output=["velocity"],
                              start_values={"coupling": coupling})
        t, u = result["time"], result["velocity"]
        error = float(np.max(np.abs(u - sol.sol(t)[0])))
        print(f"coupling {coupling}: largest difference to solve_ivp {error:.2e} m/s; U(2 s) = {u[-1]:.12g}, "
              f"operating point {u_op:.12g} m/s")
        assert error < 1e-7
        assert u[-1] == pytest.approx(u_op, rel=1e-9)


def test_steady_gas_velocity_against_the_momentum_balance(example):
    """At a steady state every grain settles through the gas at its terminal slip, so the drag on it carries
    its weight less buoyancy and the force on the gas is -W whatever U: the steady U solves
    A dp_fan(A U) - F_wall(U) = W. The co-simulation's last value (8 s, semi-implicit) to 1e-6 relative, -F_p
    to W to 1e-6, and U falls as the loading rises."""
    out, gas_fmu, _ = example
    p, s = gas_parameters(gas_fmu), scene()
    m_gas = gas_mass(p)
    rows = read_csv(out / "loading.csv")
    assert [r["loading"] for r in rows] == [0.0, 5.0, 10.0]
    for r in rows:
        w = weight_at(s, r["loading"], m_gas)
        expected = balance(p, w)
        print(f"loading {r['loading']:g}: U = {r['U_cosim_m_s']:.10g}, balance {expected:.10g} m/s; "
              f"-F_p = {r['minus_F_p_N']:.8g} N, W = {w:.8g} N")
        assert r["U_cosim_m_s"] == pytest.approx(expected, rel=1e-6)
        assert r["minus_F_p_N"] == pytest.approx(w, rel=1e-6, abs=1e-12)
    speeds = [r["U_cosim_m_s"] for r in rows]
    assert speeds[0] > speeds[1] > speeds[2]
    # The scene's own loading is 10 (the parcel size in the scene file is chosen for it).
    assert s["count"] * s["parcel_size"] * s["grain_mass"] / m_gas == pytest.approx(10.0, rel=1e-8)


def test_fmpy_loop_and_libcosim_agree(example):
    """The fmpy Jacobi loop and libcosim's fixed-step algorithm hand the FMUs the same values at the same
    points: the same numbers to 1e-12 relative (libcosim passes the step as integer nanoseconds)."""
    out, _, _ = example
    rows = read_csv(out / "masters.csv")
    assert len(rows) == 50
    assert_masters_agree(rows, ("U", "v_p", "F_p", "C"))
    u = np.array([r["U_fmpy"] for r in rows])
    assert u[0] - u[-1] > 1.0, "the gas slowed: the comparison is not of two constant series"


def test_checked_in_system_structure_runs_in_libcosim(example, tmp_path):
    """examples/gas_plant/OspSystemStructure.xml itself (its sources relative to it, in target/fmu/, where
    the example built both FMUs) loads and steps in libcosim, with the connections the example describes.
    (With another CARGO_TARGET_DIR, a copy pointing there.)"""
    import xml.etree.ElementTree as ET

    _, gas, cloud = example
    system = SYSTEM
    if riser_example.FMU_DIR.resolve() != (REPO / "target" / "fmu").resolve():
        u0 = float(next(v.get("value") for v in ET.parse(SYSTEM).iter(f"{{{riser_example.OSP_NS}}}Real")))
        system = riser_example.write_system(tmp_path / "OspSystemStructure.xml", gas, cloud, 0.01, u0, 2)
    ns = {"o": riser_example.OSP_NS}
    root = ET.parse(SYSTEM).getroot()
    pairs = (c.findall("o:Variable", ns) for c in root.iterfind("o:Connections/o:VariableConnection", ns))
    connections = {(a.get("simulator"), a.get("name"), b.get("simulator"), b.get("name")) for a, b in pairs}
    assert connections == {("gas", "velocity", "cloud", "fluid.velocity.z"),
                           ("cloud", "cloud.force_on_fluid.z", "gas", "force_on_fluid"),
                           ("cloud", "cloud.force_coefficient", "gas", "force_coefficient")}
    rows = riser_example.run_libcosim(system, 5)
    assert rows.shape == (5, 5) and np.all(np.isfinite(rows))
    assert rows[-1, 1] < rows[0, 1]


def test_convergence_in_the_communication_step(example):
    """Against a reference with a 16 times smaller step, the time-averaged error in U of both couplings halves
    with the step (order 1: the inputs are held over each step), to within 0.75...1.35 over the last halving."""
    out, _, _ = example
    rows = read_csv(out / "convergence.csv")
    for coupling in ("explicit", "semi-implicit"):
        errors = [r["mean_error_U_m_s"] for r in rows if r["coupling"] == coupling]
        orders = [r["observed_order_mean"] for r in rows if r["coupling"] == coupling][1:]
        print(f"{coupling}: mean errors {errors}, orders {orders}")
        assert len(errors) == 4 and all(math.isfinite(e) for e in errors)
        assert all(b < a for a, b in zip(errors, errors[1:], strict=False))
        assert 0.75 < orders[-1] < 1.35


def test_semi_implicit_coupling_is_stable_where_explicit_is_not(example):
    """Loading 10, h = tau (Stokes, 82 ms) and tau/32. The stability number h C/M, C from the drag law at the
    initial slip (the scene's initial particle velocity below the gas's no-load operating point), matches the
    CSV's (from the FMU's cloud.force_coefficient) to 1e-9; the explicit coupling amplifies a gas velocity
    error by ~ 1 - h C/M per step: at h C/M = 0.5 it converges to the steady balance, at h C/M = 16 it does
    not (oscillating or diverged). The semi-implicit coupling converges at both steps (to the balance within
    1e-2 m/s after 4 s)."""
    out, gas_fmu, _ = example
    p, s = gas_parameters(gas_fmu), scene()
    m_gas = gas_mass(p)
    u_ss = balance(p, weight_at(s, 10.0, m_gas))
    tau = s["density"] * (2.0 * s["radius"]) ** 2 / (18.0 * s["mu"])
    c0 = force_coefficient(s, balance(p, 0.0) - s["v0"])
    rows = {(r["coupling"], int(r["tau_over_step"])): r for r in read_csv(out / "stability.csv")}
    assert set(rows) == {(c, f) for c in ("explicit", "semi-implicit") for f in (32, 1)}
    for (coupling, frac), r in rows.items():
        number = tau / frac * c0 / m_gas
        print(f"{coupling} h = tau/{frac}: h C/M = {r['h_C_over_M']:.6g} (expected {number:.6g}), {r['status']}, "
              f"end error {r['end_error_m_s']:.3g} m/s")
        assert r["step_s"] == pytest.approx(tau / frac, rel=1e-12)
        assert r["h_C_over_M"] == pytest.approx(number, rel=1e-9)
    assert rows[("explicit", 32)]["h_C_over_M"] < 1.0 and rows[("explicit", 1)]["h_C_over_M"] > 4.0
    assert rows[("explicit", 32)]["status"] == "converged"
    assert rows[("explicit", 32)]["end_error_m_s"] < 1e-2
    assert rows[("explicit", 1)]["status"] in ("oscillating", "diverged")
    for frac in (32, 1):
        r = rows[("semi-implicit", frac)]
        assert r["status"] == "converged"
        assert r["end_error_m_s"] < 1e-2
        assert r["max_abs_U_m_s"] <= balance(p, 0.0) * (1 + 1e-12)
    assert u_ss < balance(p, 0.0)


def test_method_table(example):
    """Every solver.method gives a finite, stable coupled run at h = 10 ms with the semi-implicit coupling, its
    error within a factor 2 of the default method's (the coupling error dominates at this step)."""
    out, _, _ = example
    rows = read_csv(out / "methods.csv")
    assert [r["method"] for r in rows] == ["exponential_rosenbrock", "exponential_euler", "velocity_verlet"]
    base = rows[0]["mean_error_U_m_s"]
    for r in rows:
        assert math.isfinite(r["mean_error_U_m_s"]) and not r.get("diverged")
        assert 0.5 * base < r["mean_error_U_m_s"] < 2.0 * base
        assert r["wall_s"] > r["cloud_dostep_s"] > 0.0
