#!/usr/bin/env python3
"""The cloud's work-precision figure from `cargo bench --bench cloud_precision` (its CSV).

    .venv/bin/python benches/plot_cloud_precision.py [--csv target/bench/cloud_precision.csv]
        [--out target/bench/cloud_precision.png]

Cost (wall time of 1 s of the cloud) against the position error, one line per method: the default
method labelled by tolerance, exponential Euler by its fixed step.
"""

import argparse
import csv
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LABELS = {"exponential_rosenbrock": "default (exponential_rosenbrock), by tolerance",
          "exponential_euler": "exponential Euler, by fixed step"}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--csv", type=pathlib.Path, default=pathlib.Path("target/bench/cloud_precision.csv"))
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("target/bench/cloud_precision.png"))
    args = parser.parse_args()
    rows = list(csv.DictReader(args.csv.open()))
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for method, label in LABELS.items():
        mine = [r for r in rows if r["method"] == method]
        errors = [float(r["position_error"]) for r in mine]
        seconds = [float(r["seconds"]) for r in mine]
        (line,) = ax.loglog(errors, seconds, marker="o", label=label)
        for r, x, y in zip(mine, errors, seconds, strict=True):
            ax.annotate(f"{float(r['setting']):.0e}", (x, y), textcoords="offset points", xytext=(4, 4),
                        fontsize=7, color=line.get_color())
    ax.set_xlabel("position error at 1 s (largest over parcels, relative to the largest distance travelled)")
    ax.set_ylabel("wall time of 1 s of the cloud [s]")
    ax.set_title("A polydisperse cloud over 1 s: cost against error", fontsize=11)
    ax.invert_xaxis()
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
