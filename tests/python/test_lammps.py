"""The FMU's `velocity_verlet` against LAMMPS itself (the `lammps` wheel pinned in requirements.txt).

LAMMPS integrates one sphere with `fix nve/sphere` (half kick, drift, force, half kick) under a
drag force written with atom-style variables for `fix addforce`, which is the Schiller-Naumann
law of the FMU exactly (the wheel has no `fix viscous/nonlinear`):

    w = v - u_f,  Re = rho_f*|w|*2r/mu_f,  k = 6*pi*mu_f*r*(1 + 0.15*Re^0.687),  F = -k*w + m*g

in ONE continuous `run` (the force of each timestep is carried into the first half kick of the
next, and the setup evaluates it once, at the initial velocity), printing x and v every K
timesteps at full precision. The FMU, with solver.method = velocity_verlet and solver.step = the
LAMMPS timestep, is driven through fmpy with communication steps of K timesteps: at every
communication point it must agree with LAMMPS to round-off (1e-12 relative), which it can only if it
carries the force across communication points as LAMMPS carries it across timesteps.

No expected value is written down here: both trajectories are computed, from the same numbers.
LAMMPS is a pinned requirement, so a missing or broken LAMMPS fails the test, never skips it.
"""

from __future__ import annotations

import importlib.metadata
import importlib.util
import json
import os
import pathlib
import shutil
import subprocess
import sys

import numpy as np
import pytest

# A 100 um sand grain thrown sideways and down into a slanted updraft, with gravity: the slip is
# never aligned with an axis, so all three components of the drag matter.
RADIUS = 50e-6  # m
PARTICLE_DENSITY = 2650.0  # kg/m3
FLUID_DENSITY = 1.2  # kg/m3
VISCOSITY = 1.8e-5  # Pa.s
FLUID_VELOCITY = (0.25, -0.1, 0.4)  # m/s
GRAVITY = (0.0, 0.0, -9.80665)  # m/s2
INITIAL_VELOCITY = (1.0, 0.5, -0.5)  # m/s; the grain starts at the origin

TIMESTEP = 1e-5  # s: the LAMMPS timestep and the FMU's solver.step
K = 1000  # timesteps per communication step (0.01 s)
N = 50  # communication steps (0.5 s)
TOLERANCE = 1e-12  # relative, position and velocity, at every communication point

VELOCITY_VERLET = 3  # solver.method item value (checked against the model description below)


def lammps_input(output: pathlib.Path) -> str:
    """The LAMMPS input script: one continuous run of N*K timesteps, printing every K."""
    # repr() writes the shortest decimal that reads back as the same double, so LAMMPS gets
    # bit for bit the numbers the FMU gets.
    ux, uy, uz = (repr(c) for c in FLUID_VELOCITY)
    gx, gy, gz = (repr(c) for c in GRAVITY)
    vx, vy, vz = (repr(c) for c in INITIAL_VELOCITY)
    rho, mu = repr(FLUID_DENSITY), repr(VISCOSITY)
    values = " ".join(f"$({q}[1]:%.17g)" for q in ("x", "y", "z", "vx", "vy", "vz"))
    return f"""
units           si
atom_style      sphere
atom_modify     map array
boundary        f f f
region          box block -100 100 -100 100 -100 100
create_box      1 box
create_atoms    1 single 0 0 0
set             atom 1 diameter {2 * RADIUS!r}
set             atom 1 density {PARTICLE_DENSITY!r}
velocity        all set {vx} {vy} {vz}
timestep        {TIMESTEP!r}

variable        wx atom vx-({ux})
variable        wy atom vy-({uy})
variable        wz atom vz-({uz})
variable        re atom {rho}*sqrt(v_wx*v_wx+v_wy*v_wy+v_wz*v_wz)*2*radius/{mu}
variable        k atom 6*PI*{mu}*radius*(1+0.15*v_re^0.687)
variable        fx atom -v_k*v_wx+mass*({gx})
variable        fy atom -v_k*v_wy+mass*({gy})
variable        fz atom -v_k*v_wz+mass*({gz})
fix             drag all addforce v_fx v_fy v_fz
fix             move all nve/sphere
fix             out all print {K} "$(step) {values}" file {output} screen no

run             {N * K}
"""


# Runs in a child process, so that LD_LIBRARY_PATH (read only when a process starts) can point
# the loader at the MPI library; one process, no mpirun: a single MPI rank.
DRIVER = """
import json, sys
from lammps import lammps
lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
styles = {s: lmp.has_style(*s.split(" ")) for s in ("atom sphere", "fix nve/sphere", "fix addforce", "fix print")}
lmp.file(sys.argv[1])
print(json.dumps({"version": lmp.version(), "ranks": lmp.extract_setting("world_size"), "styles": styles}))
lmp.close()
"""


def _loader_paths() -> dict[str, str]:
    """Shared-library name -> path, from the dynamic loader's cache."""
    ldconfig = shutil.which("ldconfig") or "/sbin/ldconfig"
    listing = subprocess.run([ldconfig, "-p"], capture_output=True, text=True, check=True).stdout
    paths = {}
    for line in listing.splitlines()[1:]:
        name, _, path = line.partition(" => ")
        if path and "x86-64" in name:  # the FMU is linux64: 64-bit libraries only
            paths.setdefault(name.split()[0], path.strip())
    return paths


def lammps_environment(directory: pathlib.Path) -> dict[str, str]:
    """The environment of the LAMMPS process.

    The wheel's liblammps.so is linked against MPICH by its ABI name libmpi.so.12. Debian's
    libmpich12 ships that very library as libmpich.so.12 (Debian 12 has no libmpi.so.12 name for
    it), so when the loader knows only that name, a link libmpi.so.12 -> libmpich.so.12 in a
    directory of this test's own is put on LD_LIBRARY_PATH. Nothing outside the test's temporary
    directory changes.
    """
    env = dict(os.environ, OMP_NUM_THREADS="1")
    known = _loader_paths()
    if "libmpi.so.12" not in known:
        mpich = known.get("libmpich.so.12")
        if mpich is None:
            pytest.fail(
                "MPICH (libmpi.so.12 or libmpich.so.12) not found: the lammps wheel needs Debian's libmpich12 "
                "(scripts/setup installs it)",
                pytrace=False,
            )
        directory.mkdir()
        (directory / "libmpi.so.12").symlink_to(mpich)
        env["LD_LIBRARY_PATH"] = os.pathsep.join(p for p in (str(directory), env.get("LD_LIBRARY_PATH")) if p)
    return env


def run_lammps(tmp_path: pathlib.Path):
    """(info, steps, positions, velocities) of the continuous LAMMPS run."""
    if importlib.util.find_spec("lammps") is None:
        pytest.fail("the Python package lammps is not installed: run scripts/setup (requirements.txt)", pytrace=False)
    output = tmp_path / "lammps.txt"
    script = tmp_path / "in.drag"
    script.write_text(lammps_input(output))
    done = subprocess.run(
        [sys.executable, "-c", DRIVER, str(script)],
        cwd=tmp_path,  # whatever LAMMPS might write lands in the test's temporary directory
        env=lammps_environment(tmp_path / "mpi"),
        capture_output=True,
        text=True,
        timeout=600,
    )
    if done.returncode != 0:
        pytest.fail(f"LAMMPS failed (exit {done.returncode}):\n{done.stdout}\n{done.stderr}", pytrace=False)
    info = json.loads(done.stdout.strip().splitlines()[-1])
    table = np.loadtxt(output, comments="#", ndmin=2)
    return info, table[:, 0].astype(int), table[:, 1:4], table[:, 4:7]


def run_fmu(make_slave, model_description):
    """(positions, velocities) of the FMU at t = 0 and after each of the N communication steps."""
    method = next(v for v in model_description.modelVariables if v.name == "solver.method")
    items = {item.name: int(item.value) for item in method.declaredType.items}
    assert items["velocity_verlet"] == VELOCITY_VERLET, items
    slave = make_slave()
    slave.fmu.setupExperiment(startTime=0.0)
    slave.fmu.enterInitializationMode()
    slave.fmu.setInteger([slave.vr["solver.method"]], [VELOCITY_VERLET])
    starts = {
        "solver.step": TIMESTEP,
        "gravity.enabled": True,
        "particle.radius": RADIUS,
        "particle.density": PARTICLE_DENSITY,
        "fluid.density": FLUID_DENSITY,
        "fluid.viscosity": VISCOSITY,
    }
    for i, c in enumerate("xyz"):
        starts[f"fluid.velocity.{c}"] = FLUID_VELOCITY[i]
        starts[f"gravity.{c}"] = GRAVITY[i]
        starts[f"particle.initial_position.{c}"] = 0.0
        starts[f"particle.initial_velocity.{c}"] = INITIAL_VELOCITY[i]
    slave.set_many(starts)
    slave.fmu.exitInitializationMode()
    positions, velocities = [], []
    for n in range(N + 1):
        if n > 0:
            slave.fmu.doStep(currentCommunicationPoint=(n - 1) * K * TIMESTEP, communicationStepSize=K * TIMESTEP)
            assert slave.get("solver.steps") == K
        positions.append(slave.get_vector("particle.position"))
        velocities.append(slave.get_vector("particle.velocity"))
    return np.array(positions), np.array(velocities)


def relative_deviation(got: np.ndarray, expected: np.ndarray) -> np.ndarray:
    """|got - expected| / |expected| at each point (Euclidean norms)."""
    return np.linalg.norm(got - expected, axis=1) / np.linalg.norm(expected, axis=1)


def test_velocity_verlet_reproduces_a_continuous_lammps_run(make_slave, model_description, tmp_path):
    info, steps, x_lammps, v_lammps = run_lammps(tmp_path)
    print(f"LAMMPS {info['version']} (wheel {importlib.metadata.version('lammps')}), {info['ranks']} MPI rank(s)")
    assert all(info["styles"].values()), info["styles"]
    assert info["ranks"] == 1
    np.testing.assert_array_equal(steps, np.arange(N + 1) * K)

    x_fmu, v_fmu = run_fmu(make_slave, model_description)
    # Both start from the same numbers.
    np.testing.assert_array_equal(x_fmu[0], x_lammps[0])
    np.testing.assert_array_equal(v_fmu[0], v_lammps[0])
    # The grain really moves in 3-D and the drag really changes the velocity.
    assert np.all(np.abs(x_lammps[-1]) > 1e-3), x_lammps[-1]
    assert np.linalg.norm(v_lammps[-1] - v_lammps[0]) > 0.1 * np.linalg.norm(v_lammps[0])

    dx = relative_deviation(x_fmu[1:], x_lammps[1:])
    dv = relative_deviation(v_fmu[1:], v_lammps[1:])
    print(
        f"largest relative deviation from LAMMPS over {N} communication steps of {K} timesteps: "
        f"position {dx.max():.3e}, velocity {dv.max():.3e}"
    )
    worst = int(np.argmax(np.maximum(dx, dv)))
    assert dx.max() <= TOLERANCE and dv.max() <= TOLERANCE, (
        f"at t = {(worst + 1) * K * TIMESTEP:g} s: position {x_fmu[worst + 1]} vs LAMMPS {x_lammps[worst + 1]} "
        f"(relative {dx[worst]:.3e}), velocity {v_fmu[worst + 1]} vs {v_lammps[worst + 1]} (relative {dv[worst]:.3e})"
    )
