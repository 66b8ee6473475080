"""examples/sweep.py: the parameter sweep on Dask distributed equals the single-process sweep case for case,
and its terminal velocities and settling times agree with the reference model.

The cluster is a LocalCluster of two worker processes (one thread each) on 127.0.0.1 without a dashboard,
started and closed here; the sweep runs on it from this process (a Client) and from the command line
(`--scheduler`), and the test checks that nothing is left behind.
"""

from __future__ import annotations

import math
import pathlib
import subprocess
import sys
import time

import psutil
import pytest
from distributed import Client, LocalCluster

import particle_drag_reference as ref
from conftest import load_example

SCRIPT = pathlib.Path(__file__).resolve().parents[2] / "examples" / "sweep.py"


@pytest.fixture(scope="module")
def sweep():
    """examples/sweep.py as the module `sweep`."""
    module = load_example("sweep", module_name="sweep")
    yield module
    sys.modules.pop("sweep", None)


@pytest.fixture(scope="module")
def cases(sweep):
    """40 cases: 5 diameters x 4 densities x air and water."""
    cases = sweep.make_cases(5, 4, ["air", "water"])
    assert len(cases) == 40
    return cases


@pytest.fixture(scope="module")
def single(sweep, cases, fmu_path):
    """The sweep in this process, all 40 cases on one FMU instance (fmi2Reset between them)."""
    return sweep.run_sweep(cases, fmu_path, client=None, partition_size=len(cases))


def _children() -> set[int]:
    """This process's descendants, but for multiprocessing's resource tracker: one per Python process, started
    with the first worker process, it stays until this process exits (it watches a pipe from it)."""
    pids = set()
    for p in psutil.Process().children(recursive=True):
        try:
            if "multiprocessing.resource_tracker" not in " ".join(p.cmdline()):
                pids.add(p.pid)
        except psutil.NoSuchProcess:
            pass
    return pids


def _worker_scratch(pattern: str, dask_worker=None) -> list[str]:
    """Runs on a worker (client.run): what is left of the sweep's FMU extractions in its directory."""
    return sorted(str(p) for p in pathlib.Path(dask_worker.local_directory).glob(pattern))


def test_distributed_equals_single_process(sweep, cases, single, fmu_path, tmp_path):
    before = _children()
    with (
        LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                     dashboard_address=None) as cluster,
        Client(cluster) as client,
    ):
        assert cluster.scheduler_address.startswith("tcp://127.0.0.1:")
        assert len(client.scheduler_info()["workers"]) == 2
        # 7 partitions of at most 6 cases, so each worker runs several, each on its own instance.
        distributed = sweep.run_sweep(cases, fmu_path, client=client, partition_size=6, show_progress=False,
                                      timeout=120)
        # The plugin's teardown removed the FMU each worker had extracted.
        left = client.run(_worker_scratch, "sweep-fmu-*")
        assert all(not found for found in left.values()), left
        # The same sweep from the command line against this running scheduler (--scheduler).
        command = [sys.executable, str(SCRIPT), "--scheduler", cluster.scheduler_address, "--fmu", fmu_path,
                   "--diameters", "5", "--densities", "4", "--partition-size", "6", "--no-plot", "--no-progress",
                   "--out", str(tmp_path / "cli")]
        run = subprocess.run(command, capture_output=True, text=True, timeout=120, check=False)
        assert run.returncode == 0, run.stdout + run.stderr
        assert "40 cases in" in run.stdout and "cases/s" in run.stdout, run.stdout
    deadline = time.monotonic() + 20.0
    while (_children() - before) and time.monotonic() < deadline:
        time.sleep(0.2)
    assert not (_children() - before), f"processes left behind: {sorted(_children() - before)}"

    assert [row[0] for row in distributed] == list(range(len(cases)))
    a = sweep.write_csv(single, tmp_path / "single" / "sweep.csv")
    b = sweep.write_csv(distributed, tmp_path / "distributed" / "sweep.csv")
    rows_a, rows_b = sweep.read_csv(a), sweep.read_csv(b)
    assert len(rows_a) == len(rows_b) == len(cases)
    for x, y in zip(rows_a, rows_b, strict=True):
        assert x == y, f"case {x['case']}: single process {x} != distributed {y}"  # exact: the FMU is deterministic
    assert a.read_text() == b.read_text() == (tmp_path / "cli" / "sweep.csv").read_text()


def test_terminal_velocity_and_settling_time(sweep, cases, single):
    col = {name: i for i, name in enumerate(sweep.RESULT_COLUMNS)}
    for row in single:
        case, fluid, d, rho_p, rho_f, mu = row[:6]
        assert (case, fluid, d, rho_p, rho_f, mu) == cases[case]
        # brentq of k(v) v = m g (1 - rho_f/rho_p), in magnitude; a particle lighter than the fluid rises.
        speed = ref.terminal_slip_speed(d / 2, rho_p, rho_f, mu, ref.STANDARD_GRAVITY, buoyancy=True)
        expected = -speed if rho_p > rho_f else speed
        v = row[col["v_terminal_m_s"]]
        assert abs(v - expected) <= 1e-9 * speed, f"case {case}: v_t {v} vs brentq {expected}"

        tau = rho_p * d * d / (18 * mu)
        assert row[col["tau_s"]] == pytest.approx(ref.stokes_time(d / 2, rho_p, mu), rel=1e-12)
        assert row[col["stop_time_s"]] == pytest.approx(25 * tau, rel=1e-12)
        assert row[col["settled"]] is True
        assert row[col["residual"]] < 1e-9
        # t99 <= tau ln 100 (drag never weaker than Stokes); t99 >= 0.99 |v_t| / g' (v <= g' t).
        t99 = row[col["t99_s"]]
        g_net = ref.STANDARD_GRAVITY * abs(1 - rho_f / rho_p)
        assert 0.99 * speed / g_net <= t99 <= tau * math.log(100) * (1 + 1e-6), f"case {case}: t99 {t99}"
        assert row[col["t99_over_tau"]] == t99 / tau

    # In the Stokes regime (Re << 1) the approach is exp(-t/tau) and t99 = tau ln 100.
    stokes = [row for row in single if row[col["reynolds_terminal"]] < 1e-6]
    assert stokes
    for row in stokes:
        assert row[col["t99_over_tau"]] == pytest.approx(math.log(100), rel=1e-4)


def test_command_line_in_process(sweep, fmu_path, tmp_path, capsys):
    sweep.main(["--workers", "0", "--fmu", fmu_path, "--diameters", "3", "--densities", "2", "--out", str(tmp_path)])
    out = capsys.readouterr().out
    assert "12 cases" in out and "cases/s" in out
    rows = sweep.read_csv(tmp_path / "sweep.csv")
    assert len(rows) == 12
    # What the command line wrote is the physics: each case's terminal velocity against brentq.
    for row in rows:
        rho_p, rho_f = row["particle_density_kg_m3"], row["fluid_density_kg_m3"]
        speed = ref.terminal_slip_speed(row["diameter_m"] / 2, rho_p, rho_f, row["viscosity_Pa_s"],
                                        ref.STANDARD_GRAVITY, buoyancy=True)
        expected = -speed if rho_p > rho_f else speed
        v = row["v_terminal_m_s"]
        assert abs(v - expected) <= 1e-9 * speed, f"case {row['case']}: v_t {v} vs brentq {expected}"
    assert (tmp_path / "sweep.png").stat().st_size > 10_000
