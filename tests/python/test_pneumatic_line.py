"""examples/pneumatic_line/: a gas model of K cells and a sand cloud of K cells, coupled cell by cell.

The example runs once (``--quick``, into a temporary folder; it builds the gas FMUs with pythonfmu and
the cloud FMUs with ``cargo xtask scene``), and its CSV files are checked against expectations computed
here, never from an FMU run:

* the grain's own equation of motion (solve_ivp, DOP853): a monodisperse feed at rest into a gas of
  velocity U, m du/dt = 6 pi mu r (1 + 0.15 Re^0.687)(U - u) - m g (1 - rho_f/rho_p), dz/dt = u; from it
  the time T_k a grain spends in cell k and its speed at each face;
* the steady momentum balance by hand: at the steady state the feed repeats exactly from step to step
  (512 parcels per second, a step of 2^-7 s), so the momentum the sand takes from cell k's gas per
  second is the feed times (g' T_k + the speed gained across the cell), g' = g (1 - rho_f/rho_p); the gas
  velocity solves A dp_fan(A U) - F_wall(U) = that summed over the cells (brentq, the ODE inside);
* the parcels present at the last step's end: one fed every 1/512 s, so at ages i/512 s, each at the
  height the ODE gives for its age;
* the force at a step's end: the drag of those parcels at their ODE speeds.

libcosimpy and pythonfmu are pinned requirements: without them this module fails to import.
"""

from __future__ import annotations

import math
import pathlib
import tomllib

import libcosimpy  # noqa: F401  (a requirement: fail, not skip, without it)
import numpy as np
import pytest
import pythonfmu  # noqa: F401
from fmpy import read_model_description
from fmpy.validation import validate_fmu
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from conftest import assert_masters_agree, load_example, read_csv

REPO = pathlib.Path(__file__).resolve().parents[2]
SCENE = REPO / "examples" / "scenes" / "pneumatic-line.toml"
SYSTEM = REPO / "examples" / "pneumatic_line" / "OspSystemStructure.xml"

line_example = load_example("pneumatic_line/pneumatic_line", "example_pneumatic_line")


# ---------------------------------------------------------------------------------------------
# Independent expectations


def sand() -> dict:
    """The scene's sand, gas and feed."""
    data = tomllib.loads(SCENE.read_text())
    f, inj, domain = data["fluid"], data["cloud"]["injection"], data["cloud"]["domain"]
    r, rho_p = inj["radius"], inj["density"]
    g = -data["effects"]["gravity"]["acceleration"][2]
    return {"rho_f": f["density"], "mu": f["viscosity"], "r": r, "rho_p": rho_p,
            "m": rho_p * 4.0 / 3.0 * math.pi * r**3,
            "g_eff": g * (1.0 - f["density"] / rho_p), "feed": inj["mass_flow"], "rate": inj["parcels_per_second"],
            "length": domain["max"][2] - domain["min"][2], "cells": data["fluid"]["profile"]["cells"]}


def drag(s: dict, slip: float) -> float:
    """The Schiller-Naumann drag on one grain at a slip U - u [N], written from the LAMMPS form."""
    re = s["rho_f"] * abs(slip) * 2.0 * s["r"] / s["mu"]
    return 6.0 * math.pi * s["mu"] * s["r"] * (1.0 + 0.15 * re**0.687) * slip


class Grain:
    """A grain fed at rest at z = 0 into a gas of velocity U, integrated to the top."""

    def __init__(self, s: dict, u_gas: float):
        self.s = s

        def rhs(_t, y):
            return [y[1], drag(s, u_gas - y[1]) / s["m"] - s["g_eff"]]

        def top(_t, y):
            return y[0] - s["length"]

        top.terminal = True
        self.sol = solve_ivp(rhs, (0.0, 60.0), [0.0, 0.0], method="DOP853", rtol=1e-13, atol=1e-15,
                             events=top, dense_output=True)
        assert self.sol.status == 1, "the grain reaches the top"
        self.exit_time = float(self.sol.t_events[0][0])
        self.u_gas = u_gas

    def time_at(self, z: float) -> float:
        if z <= 0.0:
            return 0.0
        if z >= self.s["length"]:
            return self.exit_time
        return brentq(lambda t: self.sol.sol(t)[0] - z, 0.0, self.exit_time, xtol=1e-15, rtol=1e-15)

    def taken_per_cell(self) -> np.ndarray:
        """The momentum the feed takes from each cell's gas per second [N]: feed x (g' T_k + du_k)."""
        s = self.s
        faces = np.linspace(0.0, s["length"], s["cells"] + 1)
        times = [self.time_at(z) for z in faces]
        speeds = [self.sol.sol(t)[1] for t in times]
        return np.array([s["feed"] * (s["g_eff"] * (times[k + 1] - times[k]) + speeds[k + 1] - speeds[k])
                         for k in range(s["cells"])])

    def present(self) -> list[tuple[float, float]]:
        """(height, speed) of the parcels in the riser at a step's end: fed at ages i/rate."""
        ages = np.arange(0.0, self.exit_time, 1.0 / self.s["rate"])
        return [tuple(self.sol.sol(a)) for a in ages]


def gas_parameters() -> dict:
    """The gas FMU's parameter start values, from its model description (built by the example: a test
    that calls this takes the ``example`` fixture)."""
    md = read_model_description(str(line_example.FMU_DIR / f"PneumaticLine{line_example.SCENE_CELLS}.fmu"))
    return {v.name: float(v.start) for v in md.modelVariables if v.causality == "parameter"}


def area(p: dict) -> float:
    return math.pi * p["diameter"] ** 2 / 4.0


def wall_force(p: dict, u: float) -> float:
    return area(p) * p["friction_factor"] * p["length"] / p["diameter"] * 0.5 * p["gas_density"] * u * abs(u)


def gas_force(p: dict, u: float) -> float:
    """A dp_fan(A U) - F_wall(U), from the equations of line_gas.py's docstring."""
    q = area(p) * u / p["fan.q_max"]
    return area(p) * p["fan.dp0"] * (1.0 - q * abs(q)) - wall_force(p, u)


def steady_velocity(p: dict, s: dict) -> float:
    """The U at which the fan and the walls leave exactly what the feed takes (brentq)."""
    return brentq(lambda u: gas_force(p, u) - Grain(s, u).taken_per_cell().sum(), 5.0, 12.0, xtol=1e-13,
                  rtol=1e-14)


# ---------------------------------------------------------------------------------------------
# The example, run once


@pytest.fixture(scope="module")
def example(tmp_path_factory):
    """Runs ``examples/pneumatic_line/pneumatic_line.py --quick``; returns its output folder."""
    out = tmp_path_factory.mktemp("pneumatic_line")
    assert line_example.main(["--quick", "--out", str(out)]) == 0
    for name in ("steady", "history", "masters", "convergence"):
        assert (out / f"{name}.csv").is_file(), name
    assert (out / "pneumatic_line.png").stat().st_size > 50_000
    return out


def test_gas_fmus_pass_fmpy_validate(example):
    """Every gas FMU the example built (one per K) has the InitialUnknowns pythonfmu leaves out
    (examples/gas_plant/build.py adds them): fmpy's validation finds nothing."""
    for cells in line_example.Settings.quick().cells:
        fmu = line_example.FMU_DIR / f"PneumaticLine{cells}.fmu"
        assert validate_fmu(str(fmu)) == [], fmu.name


def test_scene_and_gas_agree_on_the_line(example):
    """The cloud's cells are the gas model's: the same length, the same K, the same gas density.

    (It reads the gas FMU that the example builds, so it needs the example run first.)"""
    s, p = sand(), gas_parameters()
    assert s["length"] == p["length"]
    assert s["cells"] == line_example.SCENE_CELLS
    assert tomllib.loads(SCENE.read_text())["fluid"]["density"] == p["gas_density"]
    # One step of the example feeds a whole number of parcels.
    assert (s["rate"] * line_example.STEP).is_integer()


def test_steady_state_against_the_hand_momentum_balance(example):
    """At the steady state (5 s; the feed's grains cross in about 1 s): the gas velocity against the hand
    balance A dp_fan - F_wall = sum_k feed (g' T_k + du_k); each cell's momentum source against
    -feed (g' T_k + du_k); each cell's pressure drop against (F_wall/K + feed (g' T_k + du_k))/A, and the
    inlet pressure against their sum: all to 1e-10 relative (the issue asks 1e-8; measured within 1e-11 with
    the scene's tolerance of 1e-12)."""
    s, p = sand(), gas_parameters()
    u = steady_velocity(p, s)
    rows = read_csv(example / "steady.csv")
    last = read_csv(example / "history.csv")[-1]
    print(f"U = {last['U_m_s']:.13g} m/s, hand balance {u:.13g} m/s")
    assert last["U_m_s"] == pytest.approx(u, rel=1e-10)
    taken = Grain(s, last["U_m_s"]).taken_per_cell()
    source = np.array([r["momentum_source_N"] for r in rows])
    drop = np.array([r["pressure_drop_Pa"] for r in rows])
    expected_drop = (wall_force(p, last["U_m_s"]) / s["cells"] + taken) / area(p)
    print("source / expected - 1:", source / -taken - 1.0)
    print("drop / expected - 1:", drop / expected_drop - 1.0)
    np.testing.assert_allclose(source, -taken, rtol=1e-10, atol=0.0)
    np.testing.assert_allclose(drop, expected_drop, rtol=1e-10, atol=0.0)
    assert last["inlet_pressure_Pa"] == pytest.approx((wall_force(p, u) + taken.sum()) / area(p), rel=1e-10)
    # The sand accelerates near the inlet: there it takes more than its weight from the gas.
    first_cell_weight = s["feed"] * s["g_eff"] * Grain(s, u).time_at(s["length"] / s["cells"])
    assert taken[0] > 1.5 * first_cell_weight


def test_holdup_per_cell_is_the_feed_at_its_ode_heights(example):
    """The parcels in each cell at the last step's end are those the ODE puts there, fed every 1/512 s:
    the same count in every cell, exactly, and the holdup that count times a parcel's mass to 1e-12; the
    holdup is densest in the first cell, where the sand is slowest (1.43 times the last's, by the ODE)."""
    s = sand()
    last = read_csv(example / "history.csv")[-1]
    grain = Grain(s, last["U_m_s"])
    width = s["length"] / s["cells"]
    heights = np.array([z for z, _ in grain.present()])
    inner_faces = np.arange(1, s["cells"]) * width
    assert np.min(np.abs(heights[:, None] - inner_faces[None, :])) > 1e-6, "no parcel at a face between cells"
    expected = np.bincount(np.floor(heights / width).astype(int), minlength=s["cells"])
    rows = read_csv(example / "steady.csv")
    count = np.array([r["count"] for r in rows])
    holdup = np.array([r["holdup_kg"] for r in rows])
    print("count:", count.astype(int).tolist(), "ODE:", expected.tolist())
    np.testing.assert_array_equal(count, expected)
    np.testing.assert_allclose(holdup, expected * s["feed"] / s["rate"], rtol=1e-12)
    assert holdup[0] == holdup.max() and holdup[0] > 1.3 * holdup[-1]


def test_the_momentum_source_makes_no_momentum_and_the_step_end_force_does(example):
    """D(t) = sum of (handed to the gas - taken by the sand) h: with the momentum source, 0 to rounding
    (1e-12 of the momentum exchanged); with the force at the step's end, it grows at steady state at the
    rate the ODE gives: the drag of the parcels present at a step's end less the steady source (to 1e-9;
    measured 3e-12),
    a few per cent of what is exchanged."""
    s = sand()
    rows = read_csv(example / "history.csv")
    exchanged = sum(abs(r["source_N"]) for r in rows) * line_example.STEP
    assert max(abs(r["imbalance_Ns"]) for r in rows) <= 1e-12 * exchanged
    last = rows[-1]
    grain = Grain(s, last["U_force_m_s"])
    parcels = s["feed"] / s["rate"] / s["m"]
    at_end = -parcels * sum(drag(s, grain.u_gas - v) for _, v in grain.present())
    rate = at_end + grain.taken_per_cell().sum()
    measured = [r for r in read_csv(example / "convergence.csv")
                if r["source"] == "force_on_fluid" and r["study"] == "cells" and r["cells"] == s["cells"]][0]
    print(f"imbalance rate with the force at the step's end: {measured['imbalance_rate_N']:.9g} N, ODE {rate:.9g} N "
          f"({rate / grain.taken_per_cell().sum() * 100:.2f} % of the source)")
    assert measured["imbalance_rate_N"] == pytest.approx(rate, rel=1e-9)
    assert abs(rate) > 0.01 * abs(grain.taken_per_cell().sum())


def test_steady_state_does_not_depend_on_cells_or_step_with_the_momentum_source(example):
    """The exact source gives the same steady gas for every K and every step (to 1e-9: the parcels' crossings
    of more faces are located to the method's tolerance); the U error over the run falls with the step."""
    rows = [r for r in read_csv(example / "convergence.csv") if r["source"] == "momentum_source"]
    speeds = [r["U_m_s"] for r in rows]
    assert max(speeds) - min(speeds) <= 1e-9 * speeds[0]
    steps = sorted((r for r in rows if r["study"] == "step"), key=lambda r: -r["step_s"])
    assert steps[0]["largest_U_error_m_s"] > 0.0 and steps[-1]["largest_U_error_m_s"] == 0.0


def test_fmpy_loop_and_libcosim_agree(example):
    """The fmpy Jacobi loop and libcosim's fixed-step algorithm make the same calls: the same numbers to
    1e-12 relative, over a run in which the gas slows as the sand fills the riser."""
    rows = read_csv(example / "masters.csv")
    cells = line_example.SCENE_CELLS
    assert_masters_agree(rows, ("U", "inlet_pressure", "source_1", f"source_{cells}"))
    u = np.array([r["U_fmpy"] for r in rows])
    assert u[0] - u[-1] > 0.1, "the gas slowed: the comparison is not of two constant series"


def test_checked_in_system_structure_runs_in_libcosim(example, tmp_path):
    """examples/pneumatic_line/OspSystemStructure.xml itself (its sources in target/fmu/, where the example
    built both FMUs; with another CARGO_TARGET_DIR, the example's copy) steps in libcosim, every cell's
    velocity and source connected."""
    import xml.etree.ElementTree as ET

    ns = {"o": line_example.OSP_NS}
    root = ET.parse(SYSTEM).getroot()
    pairs = (c.findall("o:Variable", ns) for c in root.iterfind("o:Connections/o:VariableConnection", ns))
    connections = {(a.get("simulator"), a.get("name"), b.get("simulator"), b.get("name")) for a, b in pairs}
    cells = range(1, line_example.SCENE_CELLS + 1)
    assert connections == ({("gas", f"velocity[{k}]", "cloud", f"fluid.velocity[{k}].z") for k in cells}
                           | {("cloud", f"cloud.momentum_source[{k}].z", "gas", f"solids_force[{k}]") for k in cells})
    system = SYSTEM
    if line_example.FMU_DIR.resolve() != (REPO / "target" / "fmu").resolve():
        system = example / "OspSystemStructure.xml"
    line = line_example.Line(line_example.SCENE_CELLS,
                             *(line_example.Fmu(line_example.FMU_DIR / f, tmp_path)
                               for f in ("PneumaticLine16.fmu", "PneumaticLineCloud.fmu")))
    rows = line_example.run_libcosim(system, line, 40)
    assert rows[-1, 0] == pytest.approx(40 * line_example.STEP)
    assert rows[-1, 3] < 0.0, "the sand in cell 1 takes momentum from the gas"
