"""benches/peers.py in its quick mode: every peer's trajectory is as accurate as its method allows.

One scene (SandInUpdraft), ten communication steps of 0.01 s, three timing rounds; the Rust peer
(d) is built with the dev profile that `cargo test` has already built (its timings mean nothing
then, and nothing here looks at a timing: they belong to the benchmark). What is checked is the
table's accuracy columns, from the CSV the script writes:

* every row's error against the reference (particle_drag_reference at rtol 1e-13) is within what
  its method at its tolerance gives (BOUNDS);
* the Rust core without FMI (d) is the FMU's (a) trajectory to the bit;
* the pythonfmu FMU (b) agrees with ours (a) to the sum of their bounds, and is the hand-written
  script's LSODA (c) to the bit (the same functions, with and without pythonfmu's FMI layer).
"""

from __future__ import annotations

import csv
import os
import pathlib
import subprocess
import sys

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
SCRIPT = REPO / "benches" / "peers.py"
FMU = REPO / "target" / "fmu" / "SandInUpdraft.fmu"
STEPS = 10

#: (peer, method) -> largest error against the reference, at tolerance 1e-9 over ten 0.01 s steps.
BOUNDS = {
    # The default exponential Rosenbrock method (exprb54s4 at tolerance 1e-9): measured 1e-11.
    ("a", "exponential_rosenbrock"): 1e-8,
    ("d", "exponential_rosenbrock"): 1e-8,
    # DOP853 is eighth order: far below its tolerance (measured 1e-13).
    ("c", "DOP853"): 1e-8,
    ("c", "RK45"): 1e-8,
    ("c", "Radau"): 1e-8,
    # LSODA's error control is the loosest (measured 4e-9 at rtol 1e-9): ten times the tolerance
    # per step, a hundred over the run.
    ("c", "LSODA"): 1e-7,
    ("b", "LSODA"): 1e-7,
}


@pytest.fixture(scope="module")
def run(tmp_path_factory) -> tuple[list[dict], str]:
    """(the CSV rows, the markdown) of one quick run."""
    if not FMU.is_file():
        pytest.fail(f"{FMU} not found: build it with `cargo xtask scene examples/scenes/sand-in-updraft.toml`",
                    pytrace=False)
    out = tmp_path_factory.mktemp("peers") / "peers"
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(filter(None, [str(REPO / "python"),
                                                                  os.environ.get("PYTHONPATH")])))
    command = [sys.executable, str(SCRIPT), "--quick", "--scenes", "sand", "--steps", str(STEPS),
               "--cargo-profile", "dev", "--out", str(out)]
    result = subprocess.run(command, cwd=REPO, env=env, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, f"{' '.join(command)} failed:\n{result.stdout}\n{result.stderr}"
    with out.with_suffix(".csv").open(newline="") as f:
        table = list(csv.DictReader(f))
    return table, out.with_suffix(".md").read_text()


@pytest.fixture(scope="module")
def rows(run) -> list[dict]:
    return run[0]


def row(rows, peer, method=None) -> dict:
    found = [r for r in rows if r["peer"] == peer and (method is None or r["method"] == method)]
    assert len(found) == 1, f"expected one row ({peer}, {method}), got {found}"
    return found[0]


def test_every_peer_has_a_row_over_every_step(rows):
    assert {(r["peer"], r["method"]) for r in rows} == set(BOUNDS)
    for r in rows:
        assert r["scene"] == "SandInUpdraft"
        assert int(r["steps_run"]) == int(r["steps_planned"]) == STEPS, r
        assert r["status"] == "ok", r
        # A time was measured (its value is not checked: no timing assertions in a test).
        assert float(r["median_s_per_step"]) > 0.0


@pytest.mark.parametrize(("peer", "method"), BOUNDS, ids=[f"{p}-{m}" for p, m in BOUNDS])
def test_error_against_the_reference_is_within_the_methods_bound(rows, peer, method):
    error = float(row(rows, peer, method)["error"])
    assert 0.0 <= error <= BOUNDS[peer, method], f"({peer}) {method}: error {error:.2e}"


def test_the_rust_core_is_the_fmus_trajectory_to_the_bit(rows, run):
    assert "SandInUpdraft: the Rust core's trajectory (d) and the FMU's (a) are identical to the bit" in run[1]
    assert float(row(rows, "d")["deviation_from_ours"]) == 0.0
    assert row(rows, "d")["error"] == row(rows, "a")["error"]
    assert row(rows, "d")["internal_steps_per_step"] == row(rows, "a")["internal_steps_per_step"]


def test_the_pythonfmu_fmu_agrees_with_ours_and_with_its_script(rows, run):
    assert "SandInUpdraft: the pythonfmu FMU (b) and the script's LSODA (c) are identical to the bit" in run[1]
    python_fmu = row(rows, "b")
    bound = BOUNDS["b", "LSODA"] + BOUNDS["a", "exponential_rosenbrock"]
    assert float(python_fmu["deviation_from_ours"]) <= bound
    # The same solve_ivp calls with and without pythonfmu's FMI layer: the same numbers.
    script = row(rows, "c", "LSODA")
    assert python_fmu["error"] == script["error"]
    assert python_fmu["deviation_from_ours"] == script["deviation_from_ours"]
    assert python_fmu["internal_steps_per_step"] == script["internal_steps_per_step"]
