"""Where the work-precision study reads its scenes and writes its outputs."""

from __future__ import annotations

import pathlib

REPO = pathlib.Path(__file__).resolve().parents[2]
SCENES_PATH = REPO / "benches" / "scenes.json"
OUT_DIR = REPO / "target" / "bench"
REFERENCE_DIR = OUT_DIR / "reference"
RUST_CSV = OUT_DIR / "rust_runs.csv"
COMBINED_CSV = OUT_DIR / "work_precision.csv"
PLOT_PATH = OUT_DIR / "work_precision.png"
DOCS_PLOT_PATH = REPO / "docs" / "work_precision.png"
SUMMARY_PATH = OUT_DIR / "summary.md"

