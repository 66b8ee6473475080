"""Step 2 of the study: the rows (one per run, Rust or scipy), their CSV format, and the Rust runs.

The Rust runs come from ``cargo bench --bench work_precision`` (benches/work_precision.rs),
which reads the references of step 1 and writes ``target/bench/rust_runs.csv`` in the
ROW_FIELDS format; the scipy rows (peers) use the same format.
"""

from __future__ import annotations

import csv
import dataclasses
import math
import pathlib
import subprocess
import time
from collections.abc import Iterable, Sequence

from .paths import REFERENCE_DIR, REPO, RUST_CSV

ROW_FIELDS = [
    "scene",
    "method",
    "parameter_kind",
    "parameter",
    "error",
    "seconds_per_step",
    "internal_steps_per_step",
    "status",
]
COMBINED_FIELDS = ROW_FIELDS + ["speedup_vs_lammps"]

#: Rust methods in plotting order (the bench may add others; they are plotted after these).
RUST_METHODS = [
    "exponential_rosenbrock",
    "exponential_rosenbrock_43",
    "exponential_euler",
    "velocity_verlet",
    "explicit_euler",
    "rk4",
    "dopri5",
]
#: The scipy peers; their rows are named SCIPY_PREFIX + method.
SCIPY_METHODS = ["RK45", "DOP853", "LSODA", "Radau"]
SCIPY_PREFIX = "scipy_"

#: Safety net for the Rust bench (it compiles first).
CARGO_TIMEOUT_S = 30 * 60


# ---------------------------------------------------------------------------------------------
# Rows


@dataclasses.dataclass
class Row:
    """One run: a CSV row of rust_runs.csv / work_precision.csv."""

    scene: str
    method: str
    parameter_kind: str
    parameter: float
    error: float | None
    seconds_per_step: float | None
    internal_steps_per_step: float | None
    status: str
    speedup_vs_lammps: float | None = None
    #: For `timeout` rows: the run needed more than this (budget / N); not written to CSV.
    seconds_per_step_above: float | None = None

    @property
    def usable(self) -> bool:
        """ok, with a finite error and a finite positive time: a point of a work-precision curve."""
        return (
            self.status == "ok"
            and self.error is not None
            and self.seconds_per_step is not None
            and math.isfinite(self.error)
            and math.isfinite(self.seconds_per_step)
            and self.error >= 0.0
            and self.seconds_per_step > 0.0
        )

    def as_csv(self, fields: Sequence[str]) -> list[str]:
        def fmt(value):
            if value is None:
                return ""
            return repr(float(value)) if isinstance(value, (float, int)) else str(value)

        return [fmt(getattr(self, name)) for name in fields]


def _optional_float(text: str) -> float | None:
    """float(text), or None for an empty cell."""
    text = (text or "").strip()
    return float(text) if text else None


def read_rows(path: pathlib.Path) -> list[Row]:
    """Rows of a CSV in the ROW_FIELDS format (the Rust bench's output)."""
    with path.open(newline="") as f:
        reader = csv.DictReader(f)
        missing = set(ROW_FIELDS) - set(reader.fieldnames or [])
        if missing:
            raise ValueError(f"{path}: missing columns {sorted(missing)}")
        return [
            Row(
                scene=r["scene"],
                method=r["method"],
                parameter_kind=r["parameter_kind"],
                parameter=float(r["parameter"]),
                error=_optional_float(r["error"]),
                seconds_per_step=_optional_float(r["seconds_per_step"]),
                internal_steps_per_step=_optional_float(r["internal_steps_per_step"]),
                status=r["status"].strip(),
            )
            for r in reader
        ]


def write_rows(path: pathlib.Path, rows: Iterable[Row], fields: Sequence[str]) -> None:
    """Write rows with the given columns."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(fields)
        for row in rows:
            w.writerow(row.as_csv(fields))


# ---------------------------------------------------------------------------------------------
# Rust runs


def run_rust_bench(quick: bool) -> str | None:
    """cargo bench --bench work_precision -- <reference dir> <rust_runs.csv>.

    Returns None on success, else why it did not succeed.

    Any old rust_runs.csv is removed first so that a failed run cannot pass off stale rows.
    In quick mode `--quick` is passed on, for the Rust bench's own shorter sweep.
    """
    print("\n== Rust runs: cargo bench --bench work_precision ==", flush=True)
    if not (REPO / "benches" / "work_precision.rs").exists():
        reason = "benches/work_precision.rs does not exist (yet)"
        print(reason)
        return reason
    RUST_CSV.unlink(missing_ok=True)
    command = [
        "cargo", "bench", "--bench", "work_precision", "--",
        str(REFERENCE_DIR.relative_to(REPO)), str(RUST_CSV.relative_to(REPO)),
    ] + (["--quick"] if quick else [])
    print(" ".join(command), flush=True)
    start = time.perf_counter()
    try:
        result = subprocess.run(command, cwd=REPO, timeout=CARGO_TIMEOUT_S)
    except (OSError, subprocess.TimeoutExpired) as e:
        reason = f"cargo bench could not run: {e}"
        print(reason)
        return reason
    print(f"cargo bench: exit code {result.returncode}, {time.perf_counter() - start:.1f} s")
    if result.returncode != 0:
        reason = f"cargo bench FAILED (exit code {result.returncode})"
        print(f"{reason}: continuing with the scipy rows only.")
        return reason
    return None


def load_rust_rows(scene_names: Sequence[str]) -> list[Row]:
    """The Rust rows of the selected scenes, or [] (with a message) if there are none."""
    if not RUST_CSV.exists():
        print(f"{RUST_CSV.relative_to(REPO)} is absent: continuing with the scipy rows only.")
        return []
    try:
        rows = read_rows(RUST_CSV)
    except (ValueError, KeyError) as e:
        print(f"cannot read {RUST_CSV.relative_to(REPO)} ({e}): continuing with the scipy rows only.")
        return []
    selected = [r for r in rows if r.scene in scene_names]
    unknown = sorted({r.method for r in rows} - set(RUST_METHODS))
    print(f"{len(selected)} Rust rows ({len(rows)} in the file)"
          + (f"; methods not in the brief's list: {unknown}" if unknown else ""))
    return selected
