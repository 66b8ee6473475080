"""Clouds (issue H) through fmpy: the drawn radii, the cut in a riser, thread-count independence, seeds
and reset, and examples/cloud.py.

The FMUs are built once for the session by ONE ``cargo xtask scene`` call (fixture ``clouds``): the
example scenes ``polydisperse-cloud.toml`` (10^4 parcels, with every parcel's position as an output)
and ``riser.toml``, and small variants this file writes into a temporary directory, each with a
model name of its own (``TestCloud...``). Every expected value is computed here from the equations
and the scene files (read with ``tomllib``), never from an FMU run:

1. the 10^4 drawn radii of PolydisperseCloud against the truncated log-normal CDF written here
   (Kolmogorov-Smirnov, ``scipy.stats.kstest``), which must also reject a median 5 % larger; every
   density is the scene's; without truncation bounds a new ``cloud.radius.median`` scales every
   radius by the same factor (bit for bit for a factor of 2);
2. the cut in a small riser: a parcel leaves through the top exactly when its terminal velocity
   (brentq on the Schiller-Naumann force balance with buoyancy) is below the gas speed, at a time
   between d/|u - v_t| and d/|u - v_t| + tau_Stokes; the escape outputs equal the sums over the
   per-parcel data; FMU states (and their bytes) hold the escapes, and fmi2Reset empties them;
3. 3000 parcels (above the parallel threshold of 1024) give the same output bits with 1, 2 and 3
   threads of the instance's own pool (``cloud.threads``, in fresh processes; none is left once the
   instance is freed), for the default method and for
   exponential Euler at a fixed step (the vector-lane path);
4. the same seed gives the same radii in a fresh process, and fmi2Reset draws the start cloud again;
5. ``examples/cloud.py --quick`` runs and writes its files; its numbers hold the force on the gas at
   t = 0 (every parcel at rest in the updraft) against the drag law summed over the radii, and the
   riser's mass balance.

scipy (and fmpy, numpy) are pinned requirements: without them this module fails to import (an error,
never a skip).
"""

from __future__ import annotations

import csv
import functools
import json
import math
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from scipy.integrate import solve_ivp
from scipy.optimize import brentq
from scipy.special import ndtr
from scipy.stats import kstest

from conftest import load_example, package_scenes

REPO = pathlib.Path(__file__).resolve().parents[2]
SCENES = REPO / "examples" / "scenes"
CLOUD_FILE = SCENES / "polydisperse-cloud.toml"
RISER_FILE = SCENES / "riser.toml"

cloud_example = load_example("cloud")

# ---------------------------------------------------------------------------------------------
# Test scenes

#: The example's radius distribution, for the variants.
LOGNORMAL = "{ lognormal = { median = 30e-6, geometric_std = 1.6, min = 10e-6, max = 100e-6 } }"
PHYSICS = "[effects.gravity]\nacceleration = [0.0, 0.0, -9.80665]\n\n[effects.buoyancy]\n"
#: Every output a step's parallel part can change: the parcels' motion and the aggregates. (The drag
#: force and Reynolds number of a parcel are computed from its motion when read, on the caller's thread.)
STATE_OUTPUTS = """[outputs]
particle = ["position", "velocity"]
cloud = ["count", "mass", "mean_position", "mean_velocity", "max_reynolds", "force_on_fluid", "force_coefficient",
         "escaped"]
solver = ["steps"]
"""

#: The log-normal of the example without bounds: changing its median must scale every radius.
NO_TRUNCATION = f"""[model]
name = "TestCloudNoTruncation"

[fluid]
velocity = [0.0, 0.0, 0.3]

[cloud]
count = 200
seed = 5
radius = {{ lognormal = {{ median = 30e-6, geometric_std = 1.6 }} }}
density = 2650.0
initial_position = {{ box = {{ min = [0.0, 0.0, 0.0], max = [0.1, 0.1, 0.1] }} }}

{PHYSICS}"""

#: The riser's cloud, 300 parcels from a 0.2 m layer in the middle of a 1 m riser, with the position
#: of every parcel as an output.
RISER_CUT = f"""[model]
name = "TestCloudRiserCut"

[fluid]
density = 1.2
viscosity = 1.8e-5
velocity = [0.0, 0.0, 0.3]

[cloud]
count = 300
parcel_size = 10.0
seed = 9
radius = {LOGNORMAL}
density = 2650.0
initial_position = {{ box = {{ min = [-0.01, -0.01, 0.4], max = [0.01, 0.01, 0.6] }} }}

[cloud.domain]
min = [-0.05, -0.05, 0.0]
max = [0.05, 0.05, 1.0]
faces = ["top", "bottom"]

{PHYSICS}
[outputs]
particle = ["position"]
cloud = ["count", "mass", "escaped"]
"""


def threads_scene(name: str, solver: str, outputs: str) -> str:
    """3000 parcels of two drawn properties, thrown in every direction in a box they leave through
    every face: no output, the escapes included, may depend on the thread count."""
    return f"""[model]
name = "{name}"

[fluid]
velocity = [0.05, 0.0, 0.3]

[cloud]
count = 3000
parcel_size = 100.0
seed = 77
radius = {LOGNORMAL}
density = {{ uniform = {{ min = 2000.0, max = 3000.0 }} }}
initial_position = {{ box = {{ min = [-0.04, -0.04, 0.05], max = [0.04, 0.04, 0.95] }} }}
initial_velocity = {{ box = {{ min = [-1.0, -1.0, -1.0], max = [1.0, 1.0, 1.0] }} }}

[cloud.domain]
min = [-0.05, -0.05, 0.0]
max = [0.05, 0.05, 1.0]
faces = ["west", "east", "south", "north", "bottom", "top"]

{PHYSICS}
{solver}
{outputs}"""


TEST_SCENES = {
    "TestCloudNoTruncation": NO_TRUNCATION,
    "TestCloudRiserCut": RISER_CUT,
    "TestCloudThreads": threads_scene("TestCloudThreads", "", STATE_OUTPUTS),
    # Exponential Euler at a fixed step runs in vector lanes: a parallel path of its own.
    "TestCloudThreadsLanes": threads_scene(
        "TestCloudThreadsLanes", '[solver]\nmethod = "exponential_euler"\nstep = 2e-3\n', STATE_OUTPUTS
    ),
}


# ---------------------------------------------------------------------------------------------
# Building and opening the FMUs


class Built:
    """A scene file's data and its FMU; extracted, and its model description read, on first use (a
    10^4-parcel description takes seconds)."""

    def __init__(self, name: str, scene: dict, fmu: pathlib.Path, workdir: pathlib.Path):
        self.name, self.scene, self.fmu, self.workdir = name, scene, fmu, workdir

    @functools.cached_property
    def unzipdir(self) -> str:
        return extract(str(self.fmu), unzipdir=str(self.workdir))

    @functools.cached_property
    def md(self):
        md = read_model_description(self.unzipdir)
        assert md.coSimulation.modelIdentifier == self.name
        return md

    @functools.cached_property
    def vr(self) -> dict[str, int]:
        return {v.name: v.valueReference for v in self.md.modelVariables}

    def parcel_names(self, stem: str) -> list[str]:
        count = self.scene["cloud"]["count"]
        return [f"particle[{i}].{stem}" for i in range(1, count + 1)]

    def slave(self, name: str = "test") -> FMU2Slave:
        fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzipdir,
                        modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        fmu.instantiate()
        return fmu


@pytest.fixture(scope="session")
def clouds(tmp_path_factory) -> dict[str, Built]:
    """Every scene of this file, built by one `cargo xtask scene` call."""
    directory = tmp_path_factory.mktemp("cloud-scenes")
    files = [CLOUD_FILE, RISER_FILE]
    for name, text in TEST_SCENES.items():
        path = directory / f"{name}.toml"
        path.write_text(text)
        files.append(path)
    built = {}
    for _, scene, fmu in package_scenes(files):
        name = scene["model"]["name"]
        built[name] = Built(name, scene, fmu, tmp_path_factory.mktemp(name))
    return built


def initialized(built: Built, start: dict | None = None, name: str = "test") -> FMU2Slave:
    fmu = built.slave(name)
    fmu.setupExperiment(startTime=0.0)
    for key, value in (start or {}).items():
        fmu.setReal([built.vr[key]], [value])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return fmu


def read(built: Built, fmu: FMU2Slave, names: list[str]) -> np.ndarray:
    return np.array(fmu.getReal([built.vr[n] for n in names]))


@pytest.fixture(scope="session")
def cloud_radii(clouds) -> np.ndarray:
    """The drawn radii of PolydisperseCloud's 10^4 parcels, after exitInitializationMode."""
    built = clouds["PolydisperseCloud"]
    fmu = initialized(built)
    try:
        return read(built, fmu, built.parcel_names("radius"))
    finally:
        fmu.terminate()
        fmu.freeInstance()


# ---------------------------------------------------------------------------------------------
# Independent physics


def truncated_lognormal_cdf(x, median: float, geometric_std: float, lo: float, hi: float) -> np.ndarray:
    """P(R <= x) of a log-normal (ln R normal with mean ln median, std ln geometric_std) conditioned on
    lo <= R <= hi."""
    sigma = math.log(geometric_std)
    phi = lambda v: ndtr(np.log(np.asarray(v, dtype=float) / median) / sigma)  # noqa: E731
    below, inside = phi(lo), phi(hi) - phi(lo)
    return np.clip((phi(np.clip(x, lo, hi)) - below) / inside, 0.0, 1.0)


def drag_coefficient(radius, slip, rho_f: float, mu: float):
    """k = 6 pi mu r (1 + 0.15 Re^0.687), Re = rho_f |w| 2r / mu (the LAMMPS viscous/nonlinear law)."""
    re = rho_f * np.abs(slip) * 2.0 * radius / mu
    return 6.0 * math.pi * mu * radius * (1.0 + 0.15 * re**0.687)


def terminal_speed(radius: float, rho_p: float, rho_f: float, mu: float, g: float) -> float:
    """The settling slip s: k(s) s = (rho_p - rho_f) V g, by brentq in (0, Stokes speed]."""
    weight = (rho_p - rho_f) * 4.0 / 3.0 * math.pi * radius**3 * g
    stokes = weight / (6.0 * math.pi * mu * radius)
    return brentq(lambda s: drag_coefficient(radius, s, rho_f, mu) * s - weight, 0.0, stokes, xtol=1e-16, rtol=1e-15)


def sphere_mass(radius, density):
    return density * 4.0 / 3.0 * math.pi * np.asarray(radius) ** 3


# ---------------------------------------------------------------------------------------------
# 1. The drawn radii and densities


def test_the_drawn_radii_pass_kolmogorov_smirnov_against_the_truncated_lognormal(clouds, cloud_radii):
    spec = clouds["PolydisperseCloud"].scene["cloud"]["radius"]["lognormal"]
    median, gsd, lo, hi = spec["median"], spec["geometric_std"], spec["min"], spec["max"]
    assert (median, gsd, lo, hi) == (30e-6, 1.6, 1e-5, 1e-4)
    radii = cloud_radii
    assert len(radii) == 10_000
    assert radii.min() >= lo and radii.max() <= hi
    assert len(np.unique(radii)) == len(radii)
    test = kstest(radii, lambda x: truncated_lognormal_cdf(x, median, gsd, lo, hi))
    larger = kstest(radii, lambda x: truncated_lognormal_cdf(x, 1.05 * median, gsd, lo, hi))
    print(f"KS against the scene's distribution: D = {test.statistic:.5f}, p = {test.pvalue:.3f}; "
          f"against a median 5 % larger: D = {larger.statistic:.5f}, p = {larger.pvalue:.2e}")
    assert test.pvalue > 0.01
    # The power of the test at n = 10^4: a 5 % shift of the median is found.
    assert larger.pvalue < 1e-3


def test_every_density_is_the_scenes(clouds):
    built = clouds["PolydisperseCloud"]
    fmu = initialized(built)
    try:
        densities = read(built, fmu, built.parcel_names("density"))
        assert built.vr.get("cloud.density") is not None
        assert fmu.getReal([built.vr["cloud.density"]]) == [2650.0]
    finally:
        fmu.freeInstance()
    assert built.scene["cloud"]["density"] == 2650.0
    assert np.all(densities == 2650.0)


def test_without_truncation_a_new_median_scales_every_radius_by_the_same_factor(clouds):
    built = clouds["TestCloudNoTruncation"]
    names = built.parcel_names("radius")
    median = built.scene["cloud"]["radius"]["lognormal"]["median"]
    radii = {}
    for factor in (1.0, 2.0, 1.37, 0.25):
        fmu = initialized(built, {"cloud.radius.median": factor * median})
        try:
            radii[factor] = read(built, fmu, names)
        finally:
            fmu.freeInstance()
    base = radii[1.0]
    # A power of two changes the exponent only: median*exp(sigma*z) doubles exactly.
    assert np.array_equal(radii[2.0], 2.0 * base)
    assert np.array_equal(radii[0.25], 0.25 * base)
    # Otherwise the product with the new median is rounded once more.
    ratio = radii[1.37] / base
    assert np.max(np.abs(ratio / 1.37 - 1.0)) <= 4.5e-16, np.max(np.abs(ratio / 1.37 - 1.0))
    # The draws are a log-normal of the new median (the median of 200 draws, to its sampling error).
    assert abs(np.median(radii[1.37]) / (1.37 * median) - 1.0) < 0.1


def test_with_truncation_a_new_median_does_not_scale_the_radii_uniformly(clouds, cloud_radii):
    """The contrast: with the bounds of the example the draws are mapped into [F(min), F(max)] of the
    new distribution, so the ratio varies (and no radius leaves the bounds)."""
    built = clouds["PolydisperseCloud"]
    fmu = initialized(built, {"cloud.radius.median": 2.0 * 30e-6})
    try:
        doubled = read(built, fmu, built.parcel_names("radius"))
    finally:
        fmu.freeInstance()
    ratio = doubled / cloud_radii
    assert ratio.min() < 1.9 and ratio.max() > 1.0
    assert doubled.min() >= 1e-5 and doubled.max() <= 1e-4


# ---------------------------------------------------------------------------------------------
# 2. The cut in a riser


def test_in_a_riser_each_parcel_leaves_by_the_face_its_terminal_velocity_says(clouds):
    built = clouds["TestCloudRiserCut"]
    scene = built.scene
    n, size = scene["cloud"]["count"], scene["cloud"]["parcel_size"]
    rho_f, mu = scene["fluid"]["density"], scene["fluid"]["viscosity"]
    u = scene["fluid"]["velocity"][2]
    g = -scene["effects"]["gravity"]["acceleration"][2]
    bottom, top = scene["cloud"]["domain"]["min"][2], scene["cloud"]["domain"]["max"][2]
    stop, h = 30.0, 0.05
    names = {c: built.parcel_names(f"position.{c}") for c in "xyz"}
    aggregates = ["cloud.count", "cloud.mass", "cloud.escaped_count", "cloud.escaped_mass",
                  "cloud.escaped_mass.top", "cloud.escaped_mass.bottom", "cloud.mean_residence_time"]
    output = frozenset(aggregates + names["x"] + names["y"] + names["z"]
                       + built.parcel_names("radius") + built.parcel_names("density"))
    result = simulate_fmu(built.unzipdir, model_description=built.md, stop_time=stop, output_interval=h,
                          output=output)
    t = result["time"]
    assert len(t) == round(stop / h) + 1 and abs(t[-1] - stop) < 1e-9
    radius = np.array([result[r][0] for r in built.parcel_names("radius")])
    density = np.array([result[r][0] for r in built.parcel_names("density")])
    z = np.column_stack([result[c] for c in names["z"]])  # (times, parcels)
    for c in "xy":  # the motion is vertical: nothing moves sideways
        xy = np.column_stack([result[n_] for n_ in names[c]])
        assert np.array_equal(xy, np.broadcast_to(xy[0], xy.shape))
    mass = size * sphere_mass(radius, density)
    v_t = np.array([terminal_speed(r, p, rho_f, mu, g) for r, p in zip(radius, density, strict=True)])
    s = u - v_t  # the terminal velocity of a parcel: > 0 rises
    z0 = z[0]
    assert np.all((z0 >= 0.4) & (z0 <= 0.6))
    distance = np.where(s > 0, top - z0, z0 - bottom)
    tau = 2.0 * density * radius**2 / (9.0 * mu)  # Stokes relaxation time m / (6 pi mu r)

    # From rest, the velocity approaches u - v_t monotonically, and at least at the Stokes rate (the
    # drag's derivative k (1 + alpha) is never below 6 pi mu r): a parcel has covered between
    # |s| (t - tau) and |s| t by time t. So it reaches its face between d/|s| and d/|s| + tau.
    earliest = distance / np.abs(s)
    latest = earliest + tau
    must_leave = latest < stop * (1.0 - 1e-6)
    left_top, left_bottom = z[-1] > top, z[-1] < bottom
    left = left_top | left_bottom
    print(f"{n} parcels: {left_top.sum()} out through the top, {left_bottom.sum()} through the bottom, "
          f"{n - left.sum()} inside; {n - must_leave.sum()} exempt (|u - v_t| too small to reach a face in "
          f"{stop:g} s: |u - v_t| <= {np.abs(s[~must_leave]).max():.4f} m/s)")
    assert np.array_equal(left_top, left & (s > 0)), "a parcel left through the wrong face"
    assert np.array_equal(left_bottom, left & (s < 0)), "a parcel left through the wrong face"
    assert np.all(left[must_leave]), np.flatnonzero(must_leave & ~left)
    assert left_top.sum() >= 10 and left_bottom.sum() >= 10 and (~must_leave).sum() <= 0.1 * n

    # An escaped parcel stays where it crossed its face (located on its own integration, beyond the
    # face by at most the crossing's bracket): the first communication point outside is the end of
    # the step it left in.
    outside = (z > top) | (z < bottom)
    assert np.all(outside[1:] >= outside[:-1]), "a parcel came back"
    leave_row = np.where(left, np.argmax(outside, axis=0), -1)
    stepped_at = np.full(n, np.nan)
    for p in np.flatnonzero(left):
        k = leave_row[p]
        assert np.all(z[k:, p] == z[k, p]), f"parcel {p + 1} moved after it escaped"
        face = top if left_top[p] else bottom
        assert abs(z[k, p] - face) <= 1e-9, f"parcel {p + 1} stays {z[k, p] - face:.3e} m beyond its face"
        stepped_at[p] = t[k]

    # Each escape time, independently: the parcel's vertical motion from rest integrated by scipy's
    # DOP853 with an event at each face.
    def escape_time(r: float, rho_p: float, z_start: float) -> float:
        m = sphere_mass(r, rho_p)
        weight = -(1.0 - rho_f / rho_p) * g

        def rhs(_, y):
            w = y[1] - u
            return [y[1], -drag_coefficient(r, abs(w), rho_f, mu) / m * w + weight]

        def at_face(face):
            def event(_, y):
                return y[0] - face
            event.terminal = True
            return event

        sol = solve_ivp(rhs, (0.0, stop), [z_start, 0.0], method="DOP853", rtol=1e-12, atol=1e-15,
                        events=[at_face(top), at_face(bottom)])
        times = [e[0] for e in sol.t_events if len(e)]
        return min(times) if times else math.nan

    escaped_at = np.array([escape_time(radius[p], density[p], z0[p]) if left[p] else np.nan for p in range(n)])
    assert np.all(np.isfinite(escaped_at[left])), "scipy finds every escape the FMU counts"
    assert np.all(escaped_at[left] <= stepped_at[left]) and np.all(escaped_at[left] > stepped_at[left] - h)
    # Each escape time lies in its window, with no communication step of slack now.
    assert np.all(escaped_at[left] >= earliest[left]), np.min(escaped_at[left] - earliest[left])
    assert np.all(escaped_at[left] <= latest[left]), np.max(escaped_at[left] - latest[left])

    # The outputs at every communication point against the per-parcel data.
    count_out = outside.sum(axis=1)
    assert np.array_equal(result["cloud.escaped_count"], count_out)
    assert np.array_equal(result["cloud.count"], n - count_out)
    top_mass = ((z > top) * mass).sum(axis=1)
    bottom_mass = ((z < bottom) * mass).sum(axis=1)
    np.testing.assert_allclose(result["cloud.escaped_mass.top"], top_mass, rtol=1e-12, atol=0)
    np.testing.assert_allclose(result["cloud.escaped_mass.bottom"], bottom_mass, rtol=1e-12, atol=0)
    np.testing.assert_allclose(result["cloud.escaped_mass"], top_mass + bottom_mass, rtol=1e-12, atol=0)
    np.testing.assert_allclose(result["cloud.mass"], mass.sum() - top_mass - bottom_mass,
                               rtol=1e-12, atol=1e-15 * mass.sum())
    weights = mass[left] / mass[left].sum()
    residence = result["cloud.mean_residence_time"][-1]
    # The FMU integrates at its tolerance (1e-9 relative per step), scipy at 1e-12.
    assert abs(residence - weights @ escaped_at[left]) <= 1e-8 * residence, residence - weights @ escaped_at[left]
    # To the communication step from the step-end times alone.
    assert weights @ stepped_at[left] - h <= residence <= weights @ stepped_at[left]
    reference = weights @ escaped_at[left]
    print(f"mean residence time {residence:.9f} s (from scipy's escape times {reference:.9f} s: "
          f"{residence / reference - 1.0:+.1e})")


def test_fmu_states_and_reset_hold_the_escapes(clouds):
    """A state taken after parcels have escaped brings back the cloud and its escape sums, also through its
    bytes in another instance; residence times count from the start time (here 2 s); reset empties them."""
    built = clouds["TestCloudRiserCut"]
    reals = [v.valueReference for v in built.md.modelVariables if v.type == "Real" and v.causality == "output"]
    integers = [v.valueReference for v in built.md.modelVariables if v.type == "Integer" and v.causality == "output"]

    def start(name):
        fmu = built.slave(name)
        fmu.setupExperiment(startTime=2.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        return fmu

    def run(fmu, t, n, h=0.1):
        for k in range(n):
            fmu.doStep(currentCommunicationPoint=t + k * h, communicationStepSize=h)
        return fmu.getReal(reals), fmu.getInteger(integers)

    fmu, other = start("states"), start("other")
    try:
        _, (count, escaped) = run(fmu, 2.0, 30)
        assert escaped > 0 and count + escaped == 300
        assert 0 < fmu.getReal([built.vr["cloud.mean_residence_time"]])[0] < 3.0
        state = fmu.getFMUstate()
        serialized = fmu.serializeFMUstate(state)
        end = run(fmu, 5.0, 40)
        assert end[1][1] > escaped
        fmu.setFMUstate(state)
        assert run(fmu, 5.0, 40) == end
        other.setFMUstate(other.deSerializeFMUstate(serialized))
        assert run(other, 5.0, 40) == end
        fmu.freeFMUstate(state)
        fmu.reset()
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        assert fmu.getInteger(integers) == [300, 0]
        assert fmu.getReal([built.vr[n] for n in ("cloud.escaped_mass", "cloud.mean_residence_time")]) == [0.0, 0.0]
    finally:
        fmu.freeInstance()
        other.freeInstance()


# ---------------------------------------------------------------------------------------------
# 3 and 4. Fresh processes: thread counts, seeds

#: Runs in a fresh Python: instantiates an FMU, records the given Real and Integer variables after
#: initialization and after each of `steps` communication steps, and the process's thread count before
#: and after the first step.
CHILD = r"""
import json, sys, numpy as np
from fmpy.fmi2 import FMU2Slave
job = json.load(open(sys.argv[1]))
def threads():
    with open("/proc/self/status") as f:
        return int(next(line for line in f if line.startswith("Threads:")).split()[1])
fmu = FMU2Slave(guid=job["guid"], unzipDirectory=job["unzipdir"], modelIdentifier=job["model"], instanceName="child")
fmu.instantiate()
if job["threads"] is not None:
    fmu.setInteger([job["threads_vr"]], [job["threads"]])
fmu.setupExperiment(startTime=0.0)
fmu.enterInitializationMode()
fmu.exitInitializationMode()
reals, integers, counts = [], [], [threads()]
def sample():
    reals.append(fmu.getReal(job["reals"]))
    integers.append(fmu.getInteger(job["integers"]) if job["integers"] else [])
sample()
t = 0.0
for k in range(job["steps"]):
    fmu.doStep(currentCommunicationPoint=t, communicationStepSize=job["h"])
    t += job["h"]
    if k == 0:
        counts.append(threads())
    sample()
fmu.terminate()
fmu.freeInstance()
counts.append(threads())
np.save(job["out"] + ".reals.npy", np.array(reals, dtype=np.float64))
np.save(job["out"] + ".integers.npy", np.array(integers, dtype=np.int64))
json.dump({"threads": counts}, open(job["out"] + ".json", "w"))
"""


def start_child(built: Built, reals: list[str], integers: list[str], steps: int, h: float, out: pathlib.Path,
                threads: int | None = None):
    """Starts CHILD on `built`; `finish` waits for it and returns what it recorded."""
    job = {"guid": built.md.guid, "unzipdir": str(built.unzipdir), "model": built.name, "steps": steps, "h": h,
           "threads": threads, "threads_vr": built.vr["cloud.threads"],
           "reals": [built.vr[n] for n in reals], "integers": [built.vr[n] for n in integers], "out": str(out)}
    env = dict(os.environ)
    # The instance's own pool is sized by cloud.threads alone here (0, its default, would read
    # RAYON_NUM_THREADS).
    env.pop("RAYON_NUM_THREADS", None)
    pathlib.Path(f"{out}.job.json").write_text(json.dumps(job))
    process = subprocess.Popen([sys.executable, "-c", CHILD, f"{out}.job.json"], env=env, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
    return process, out


def finish(child) -> tuple[np.ndarray, np.ndarray, list[int]]:
    process, out = child
    _, stderr = process.communicate(timeout=300)
    assert process.returncode == 0, stderr
    info = json.loads(pathlib.Path(f"{out}.json").read_text())
    return np.load(f"{out}.reals.npy"), np.load(f"{out}.integers.npy"), info["threads"]


@pytest.mark.parametrize("scene", ["TestCloudThreads", "TestCloudThreadsLanes"])
def test_no_output_bit_depends_on_the_number_of_threads(clouds, scene, tmp_path):
    built = clouds[scene]
    real = [v.name for v in built.md.modelVariables
            if v.type == "Real" and v.causality in ("output", "calculatedParameter")]
    integer = [v.name for v in built.md.modelVariables if v.type == "Integer" and v.causality == "output"]
    # Per parcel its radius, density, position and velocity; 20 aggregates.
    assert len(real) == 3000 * 8 + 20 and integer == ["cloud.count", "cloud.escaped_count", "solver.steps"]
    # In fresh processes side by side (the pool's size is fixed when a process first uses it).
    children = {k: start_child(built, real, integer, 20, 0.05, tmp_path / f"threads{k}", threads=k) for k in (1, 2, 3)}
    runs = {k: finish(child) for k, child in children.items()}
    for k, (_, _, counts) in runs.items():
        # The first parallel step starts the instance's pool of cloud.threads = k threads (none for
        # one: the step runs on the calling thread), and freeing the instance ends them.
        assert counts[1] - counts[0] == (0 if k == 1 else k), (k, counts)
        assert counts[2] == counts[0], (k, counts)
    reals, integers, _ = runs[1]
    assert np.all(np.isfinite(reals))
    for k in (2, 3):
        other_reals, other_integers, _ = runs[k]
        differs = np.flatnonzero(np.any(reals.view(np.uint64) != other_reals.view(np.uint64), axis=0))
        assert differs.size == 0, f"{k} threads: {[real[i] for i in differs[:5]]} differ from 1 thread's"
        assert np.array_equal(integers, other_integers)
    # The run exercises the escapes: parcels left through every face, and more than 1024 stayed
    # in the cloud (so the last step ran in parallel too).
    column = {name: i for i, name in enumerate(real)}
    faces = ["west", "east", "south", "north", "bottom", "top"]
    assert all(reals[-1, column[f"cloud.escaped_mass.{f}"]] > 0 for f in faces), reals[-1, :20]
    assert integers[-1, 1] > 100 and integers[-2, 0] >= 1024, integers[-1]


def test_the_same_seed_draws_the_same_radii_in_a_fresh_process(clouds, cloud_radii, tmp_path):
    built = clouds["PolydisperseCloud"]
    reals, _, _ = finish(start_child(built, built.parcel_names("radius"), [], 0, 0.0, tmp_path / "fresh"))
    assert np.array_equal(reals[0].view(np.uint64), cloud_radii.view(np.uint64))


def test_reset_draws_the_start_cloud_again(clouds, cloud_radii):
    built = clouds["PolydisperseCloud"]
    positions = [name for c in "xyz" for name in built.parcel_names(f"position.{c}")]
    fmu = built.slave("reset")
    try:
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        start = read(built, fmu, positions)
        for k in range(3):
            fmu.doStep(currentCommunicationPoint=0.1 * k, communicationStepSize=0.1)
        assert not np.array_equal(read(built, fmu, positions), start)
        # Reset, then a different median: another cloud, drawn from the same draws.
        fmu.reset()
        fmu.setupExperiment(startTime=0.0)
        fmu.setReal([built.vr["cloud.radius.median"]], [33e-6])
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        other = read(built, fmu, built.parcel_names("radius"))
        assert np.all(other >= cloud_radii) and np.any(other > cloud_radii)
        fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)
        # Reset returns every parameter to its start value: the scene's cloud, bit for bit.
        fmu.reset()
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        assert fmu.getReal([built.vr["cloud.radius.median"]]) == [30e-6]
        assert np.array_equal(read(built, fmu, built.parcel_names("radius")), cloud_radii)
        assert np.array_equal(read(built, fmu, positions), start)
    finally:
        fmu.freeInstance()


# ---------------------------------------------------------------------------------------------
# 5. The example


def columns(path: pathlib.Path) -> dict[str, np.ndarray]:
    with path.open() as f:
        rows = list(csv.reader(f))
    out = {}
    for i, name in enumerate(rows[0]):
        try:
            out[name] = np.array([float(r[i]) for r in rows[1:]])
        except ValueError:
            out[name] = np.array([r[i] for r in rows[1:]])
    return out


def test_the_example_runs_and_its_numbers_hold_the_drag_law_and_the_mass_balance(clouds, cloud_radii, tmp_path):
    cloud, riser = clouds["PolydisperseCloud"], clouds["Riser"]
    out = tmp_path / "out"
    assert cloud_example.main(["--quick", "--out", str(out), "--cloud-fmu", str(cloud.fmu),
                               "--riser-fmu", str(riser.fmu)]) == 0
    for name in ["PolydisperseCloud.csv", "Riser.csv", "PolydisperseCloud_parcels.csv", "Riser_parcels.csv"]:
        assert (out / name).stat().st_size > 1000, name
    for name in ["cloud.png", "riser.png"]:
        assert (out / name).stat().st_size > 20_000, name
    series, parcels = columns(out / "PolydisperseCloud.csv"), columns(out / "PolydisperseCloud_parcels.csv")
    riser_series, riser_parcels = columns(out / "Riser.csv"), columns(out / "Riser_parcels.csv")
    # The radii it wrote are the FMU's, bit for bit; the riser's cloud is the same draw.
    assert np.array_equal(parcels["radius"], cloud_radii)
    assert np.array_equal(riser_parcels["radius"], cloud_radii)
    np.testing.assert_allclose(series["time"], np.arange(21) * 0.05, rtol=0, atol=1e-9)
    np.testing.assert_allclose(riser_series["time"], np.arange(81) * 0.05, rtol=0, atol=1e-9)

    scene = cloud.scene
    rho_f, mu, u = scene["fluid"]["density"], scene["fluid"]["viscosity"], scene["fluid"]["velocity"][2]
    size, rho_p = scene["cloud"]["parcel_size"], scene["cloud"]["density"]
    g = -scene["effects"]["gravity"]["acceleration"][2]
    radius = cloud_radii
    # t = 0: every parcel at rest, slip -u: the gas feels -sum n k(u) u.
    force = -np.sum(size * drag_coefficient(radius, u, rho_f, mu) * u)
    for s in (series, riser_series):
        assert abs(s["cloud.force_on_fluid.z"][0] / force - 1.0) < 1e-12, (s["cloud.force_on_fluid.z"][0], force)
        assert s["cloud.force_on_fluid.x"][0] == 0.0 and s["cloud.force_on_fluid.y"][0] == 0.0
    mass = size * sphere_mass(radius, rho_p)
    assert abs(series["cloud.mass"][0] / mass.sum() - 1.0) < 1e-12
    assert np.all(series["cloud.mass"] == series["cloud.mass"][0])  # no domain: nothing leaves

    # The riser's mass balance at every communication point, and the escapes by the predicted faces.
    m0 = riser_series["cloud.mass"][0]
    assert abs(m0 / mass.sum() - 1.0) < 1e-12
    np.testing.assert_allclose(riser_series["cloud.mass"] + riser_series["cloud.escaped_mass"], m0, rtol=1e-12)
    np.testing.assert_allclose(riser_series["cloud.escaped_mass.top"] + riser_series["cloud.escaped_mass.bottom"],
                               riser_series["cloud.escaped_mass"], rtol=1e-12, atol=0)
    assert np.all(riser_series["cloud.count"] + riser_series["cloud.escaped_count"] == len(radius))
    rises = np.array([terminal_speed(r, rho_p, rho_f, mu, g) < u for r in radius])
    assert np.array_equal(riser_parcels["predicted_face"] == "top", rises)
    end = {k: v[-1] for k, v in riser_series.items()}
    assert 0 < end["cloud.escaped_mass.top"] <= mass[rises].sum() * (1 + 1e-12)
    assert 0 < end["cloud.escaped_mass.bottom"] <= mass[~rises].sum() * (1 + 1e-12)
    assert 0 < end["cloud.mean_residence_time"] < 4.0
